# wall-turn: turn-corner on its own (nav_wall_corner: the robot 1 m from a
# wall whose end the camera sees 4 m ahead), with AVOID, pancomp and the
# blend active: round the end onto the wall's other face, until the line
# tracker holds it.
description: "turn-corner alone: round a wall's end onto its other face."
world: nav_wall_corner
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
  - name: turn-corner
    module: servo
    service: TurnCorner
    args: {side: left, radius_m: 1.0, angle: 1.5707963267948966, speed: 0.25, look_ahead_m: 3.0, exit_m: 2.0, timeout_s: 60}
    timeout_s: 65

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
  min_clearance_m: 0.05
