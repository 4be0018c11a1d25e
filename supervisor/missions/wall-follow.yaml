# wall-follow: follow-wall on its own (nav_wall_straight: a straight wall,
# the robot off its distance and heading, a post beside the path), with
# AVOID, pancomp and the blend active: until 10 m are covered.
description: "follow-wall alone: 10 m along a wall at 1 m, a post beside the path."
world: nav_wall_straight
clock: sim
timeout_s: 90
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
    service: TrackLine
    args: {side: left, timeout_s: 3.0, min_contrast: 0}
    timeout_s: 4
  - name: follow-wall
    module: servo
    service: FollowWall
    args:
      side: left
      wall_distance_m: 1.0
      pan: 0.35
      speed: 0.3
      until: distance
      distance_m: 10.0
      corner_ahead_m: 0
      lambda_rho: 0.5
      lambda_theta: 0.5
      ramp_s: 1.0
      timeout_s: 60
    timeout_s: 65

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  min_clearance_m: 0.05
