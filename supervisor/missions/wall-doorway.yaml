# wall-doorway: the Fig. 14 tasks on another layout, out of a room through a
# doorway with the wall on the right: follow-wall (right) until the jamb is
# seen 3.5 m ahead, turn-corner (right, a quarter turn, 0.8 m about the jamb:
# the middle of the 1.6 m doorway), follow-wall along the corridor's wall at
# 0.8 m (its middle), go-to-object on the target at the corridor's end.
description: "follow-wall (right), turn through a doorway, follow-wall in the corridor, go-to-object."
world: nav_wall_doorway
clock: sim
timeout_s: 240
seed: 1

modules:
  - name: sim               # the robot's hardware and the world (camera 10 frames/s, laser 40 Hz)
    binary: hibre-sim
  - name: base              # wheel and pan driver: limits, watchdog, odometry
    binary: hibre-base
  - name: sick              # the laser driver: validated scans
    binary: hibre-sick
  - name: lines             # the wall/floor boundary as a line (rho, theta), the wall's end
    binary: hibre-lines
  - name: tracker           # the 4-dot target in the camera frames
    binary: hibre-tracker
  - name: avoid             # AVOID's repulsive field: q_r^rep
    binary: hibre-avoid
    parameters: {v_max: 0.4, omega_max: 0.8, influence_distance: 0.6}
  - name: pancomp           # q^rep = (q_r^rep, the pan's compensation)
    binary: hibre-pancomp
  - name: servo             # FollowWall, TurnCorner, GotoObject and the blend (eq. 11), on HIBRE/servo/command
    binary: hibre-servo
    parameters: {mu_scale: 0.3}

tasks:
  - name: track-wall
    module: lines
    service: TrackLine      # DONE at the first detection; tracking (and re-detection) goes on
    args: {side: right, timeout_s: 3.0, min_contrast: 0}
    timeout_s: 4
  - name: follow-wall
    module: servo
    service: FollowWall
    args:
      side: right
      wall_distance_m: 1.0  # d*, from the base's centre to the wall's face
      pan: -0.35            # the camera looks along the wall, 20 degrees toward it
      speed: 0.3
      until: corner
      corner_ahead_m: 3.5   # nearer, the wall's end leaves the image (the floor shows from 2.6 m on)
      distance_m: 40        # no corner in 40 m: no_corner
      lambda_rho: 0.5
      lambda_theta: 0.5
      ramp_s: 1.0
      timeout_s: 150
    timeout_s: 155
  - name: turn-corner
    module: servo
    service: TurnCorner
    args: {side: right, radius_m: 0.8, angle: 1.5707963267948966, speed: 0.25, look_ahead_m: 3.0, exit_m: 2.0, timeout_s: 60}
    timeout_s: 65
  - name: follow-wall-2
    module: servo
    service: FollowWall
    args:
      side: right
      wall_distance_m: 0.8
      pan: -0.35
      speed: 0.3
      until: distance
      distance_m: 3.5
      corner_ahead_m: 0
      lambda_rho: 0.5
      lambda_theta: 0.5
      ramp_s: 0.5
      timeout_s: 60
    timeout_s: 65
  - name: track-target
    module: tracker
    service: Track          # DONE at the first detection; tracking goes on
    args: {n_dots: 4, threshold: 0, timeout_s: 2.0}
    timeout_s: 3
  - name: go-to-object
    module: servo
    service: GotoObject
    args:
      # fig05's goal view: the 0.2 m square of dots 1 m ahead, centred.
      s_star_px: [[260, 180], [380, 180], [380, 300], [260, 300]]
      z_star: 1.0
      depth: desired
      solver: svd
      gain_shape: diagonal
      gain_u: {kind: exponential, beta: 2.0, gamma: 10.0, delta: 0.05}
      gain_v: {kind: exponential, beta: 0.5, gamma: 10.0, delta: 0.1}
      tolerance_px: 2.0
      timeout_s: 100
    timeout_s: 105

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  min_clearance_m: 0.05
  max_final_feature_error_px: 3.0
