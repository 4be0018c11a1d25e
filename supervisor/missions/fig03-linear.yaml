# fig03-linear (paper, Fig. 3a): a scalar gain on |e|_max with a linear
# schedule, lambda(x) = 0.3 + 0.4 max(0, 1 - x / 0.2) (0.7 at the goal, 0.3
# for an error of 0.2 = 120 px and beyond), L(s*, z*). The robot starts 6.2 m
# from the target, 1 m to its right, turned toward it (sim/worlds/vs_fig03.yaml).
# fig03-exp runs the same task with eq. 5 (same gain at the goal): both reach
# the goal, and the linear schedule, with a larger gain for the initial error
# (0.33 against 0.12 at |e|_max = 0.18, 110 px), moves more at the start
# (2.6 times the path in the first 5 s) and converges sooner, as the paper says.
description: "Fig. 3a: linear gain schedule (scalar); reaches the goal, moving more at the start than eq. 5."
world: vs_fig03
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
      gain_shape: scalar
      gain: {kind: linear, lambda_zero: 0.7, lambda_far: 0.3, x_far: 0.2}
      tolerance_px: 2.0
      timeout_s: 110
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
