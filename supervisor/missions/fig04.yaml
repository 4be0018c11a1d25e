# fig04 (paper, Fig. 4b): the diagonal Lambda, eq. 5 for each lambda_i, the
# x (u) components driven faster than the y (v) ones, L(s*, z*). The robot
# starts 4.7 m from the target and 2.2 m to its left, facing it
# (sim/worlds/vs_fig04.yaml): the goal needs a large sideways move of the
# camera, during which a scalar gain lets the target drift off the image
# centre (by ~45 px here); with Lambda its centre of gravity stays within a
# few pixels of the centre.
description: "Fig. 4: diagonal Lambda (eq. 5 per component); the target's centre of gravity stays near the image centre."
world: vs_fig04
clock: sim
timeout_s: 90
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
      gain_u: {kind: exponential, beta: 2.0, gamma: 10.0, delta: 0.05}
      gain_v: {kind: exponential, beta: 0.5, gamma: 10.0, delta: 0.1}
      tolerance_px: 2.0
      timeout_s: 80
    timeout_s: 85

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  max_features_out_of_view_frames: 0
  # The true dots (simulator) against s* at the end: within the tolerance (2 px
  # per component, so up to 2.8 px per point) and the tracker's error.
  max_final_feature_error_px: 3.0
