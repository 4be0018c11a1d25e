# goto4 (paper, Fig. 15-16, "go to object"): the experiment the paper ran on
# Hibre2Bis: L from s* and z* (computed once), the motion from the solution
# of eq. 6 by SVD with a diagonal Lambda, eq. 5 on each component, gains
# small enough that the commanded wheel and pan velocities stay within the
# robot's limits (hibre2bis: 6 rad/s, 10 rad/s^2 per wheel, pan 1.2 rad/s)
# all along; a 1 s soft start (ramp_s) so that the first command is not a
# step from rest. The robot starts 5.7 m away, 1 m to the target's left
# (sim/worlds/vs_goto4.yaml).
description: "Fig. 15: go to 4 points (L from s*, z*, eq. 6) within the robot's speed and acceleration limits."
world: vs_goto4
clock: sim
timeout_s: 120
seed: 1

modules:
  - name: sim               # the robot's hardware and the world (camera at 10 frames/s)
    binary: hibre-sim
  - name: base              # wheel and pan driver: speed and acceleration limits, watchdog
    binary: hibre-base
  - name: tracker           # the 4-dot target in the camera frames
    binary: hibre-tracker
  - name: servo             # gain-scheduled IBVS (eq. 4-7), commands on HIBRE/servo/command
    binary: hibre-servo

tasks:
  - name: track-target
    module: tracker
    service: Track          # DONE at the first detection; tracking goes on
    args: {n_dots: 4, threshold: 0, timeout_s: 2.0}
    timeout_s: 3
  - name: go-to-object
    module: servo
    service: GotoObject
    args:
      # The goal view: the 0.2 m square of dots 1 m ahead, centred
      # (hibre-sim's intrinsics: f = 600 px, centre (320, 240)); points
      # top-left, top-right, bottom-right, bottom-left, as the tracker orders them.
      s_star_px: [[260, 180], [380, 180], [380, 300], [260, 300]]
      z_star: 1.0
      depth: desired
      solver: svd
      gain_shape: diagonal
      gain_u: {kind: exponential, beta: 1.0, gamma: 10.0, delta: 0.03}
      gain_v: {kind: exponential, beta: 0.5, gamma: 10.0, delta: 0.02}
      tolerance_px: 2.0
      timeout_s: 110
      ramp_s: 1.0
    timeout_s: 115

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  max_features_out_of_view_frames: 0
  # The true dots (simulator) against s* at the end: within the tolerance (2 px
  # per component, so up to 2.8 px per point) and the tracker's error.
  max_final_feature_error_px: 3.0
