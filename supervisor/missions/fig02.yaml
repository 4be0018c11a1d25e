# fig02 (paper, Fig. 2): the interaction matrix computed once from s* and z*
# (depth: desired) and a constant scalar gain lambda = 0.5 (eq. 4). The robot
# starts 6.2 m from the target and 1.8 m to its left (sim/worlds/vs_fig02.yaml):
# the target is small and 175 px right of the image centre. L(s*, z*) sees a
# sideways translation of the camera as nearly as effective as a pan (their
# columns in L* are alike at z* = 1 m, though the target is 6 m away), so the
# least-squares command asks for a large base rotation cancelled by the pan;
# the base, limited in acceleration, lags the pan, the camera turns away and
# the features leave the image within a few frames: the task ends with
# features_lost. fig05 runs the same task under the diagonal Lambda.
description: "Fig. 2: L from s* and z* with a constant scalar gain; the features leave the image."
world: vs_fig02
clock: sim
timeout_s: 70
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
      gain_shape: scalar
      gain: {kind: constant, value: 0.5}
      tolerance_px: 2.0
      timeout_s: 60
    timeout_s: 65

on_exception:
  default: abort

success:
  outcome: features_lost
  max_collisions: 0
