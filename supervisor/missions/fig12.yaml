# fig12 (paper, Fig. 12): the camera brought in front of the target through
# several obstacles; the target is never lost.
# The loop of Sections III-IV as processes: sim, base, sick, tracker, avoid,
# pancomp and servo, each its own process. The tasks are fig05's (its target,
# s* its view from 1 m, the diagonal Lambda of eq. 5-7), unchanged, so this
# mission runs on any room with that target (--world); the servo blends q_vs
# with pancomp's q^rep by mu (eq. 11-12) whenever AVOID is active.
description: "Fig. 12: fig05's task through several obstacles, the target in view in every frame."
world: nav_fig12
clock: sim
timeout_s: 180
seed: 1

modules:
  - name: sim               # the robot's hardware and the world (camera 10 frames/s, laser 40 Hz)
    binary: hibre-sim
  - name: base              # wheel and pan driver: limits, watchdog, odometry
    binary: hibre-base
  - name: sick              # the laser driver: validated scans
    binary: hibre-sick
  - name: tracker           # the 4-dot target in the camera frames
    binary: hibre-tracker
  - name: avoid             # AVOID's repulsive field (repulse mode: no goal): q_r^rep
    binary: hibre-avoid
    parameters: {v_max: 0.4, omega_max: 0.8, influence_distance: 0.6}
  - name: pancomp           # q^rep = (q_r^rep, the pan of eq. 10 with Lambda e)
    binary: hibre-pancomp
    # decoupled, the pan's own Lambda, as in every nav mission: with e = 0 (cancel) only
    # mu Lambda e recentres a target the motion lets drift, and the servo's eq. 5 gains are
    # small at a large error (nav_fig12_check: the target drifted out of the image in 15 s)
    parameters: {pan_law: decoupled, pan_gain: 1.0}
  - name: servo             # eq. 4-7 and the blend (eq. 11-12), commands on HIBRE/servo/command
    binary: hibre-servo
    parameters: {mu_scale: 0.3}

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
      timeout_s: 170
    timeout_s: 175

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  max_features_out_of_view_frames: 0
  # The true dots (simulator) against s* at the end: within the tolerance (2 px
  # per component, so up to 2.8 px per point) and the tracker's error.
  max_final_feature_error_px: 3.0
  # Never near touching (the true footprint's clearance, from the simulator).
  min_clearance_m: 0.05
