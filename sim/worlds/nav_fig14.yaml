# fig14 (supervisor/missions/fig14.yaml; the paper's Fig. 14): an L corridor.
# The robot follows the wall on its left (the face y = 1.0) along +x, turns
# left round that wall's end (the corner K = (8.1, 1.0)) into the second
# corridor, follows the wall on its left there (the face x = 8.1) along +y,
# and goes to a place in front of fig05's target on the end wall. Light walls
# on a dark floor (a clear wall/floor boundary); two posts 0.6 m high (below
# the camera's line of sight, seen by the laser) stand in the way: the first
# in the band the first follow-wall sweeps (the robot, 0.6 m wide, holds y = 0
# at d* = 1 m; the post reaches y = -0.2: AVOID stops it, then pushes it off
# the line, toward the wall, and the task brings it back), the second between
# the second corridor's follow-wall and the target (go-to-object goes round
# it, as in fig12). A post across y = 0 itself is a fixed point of the
# follow-wall's blend (AVOID in repulse mode opposes the task's speed: the
# robot stops in front of it until the timeout): modules/servo/README.md.
name: nav_fig14
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.05], to: [8.1, 1.05], thickness: 0.1, height: 2.5, gray: 200}    # corridor 1, left: face y = 1.0
  - {from: [8.05, 1.05], to: [8.05, 10.0], thickness: 0.1, height: 2.5, gray: 200}   # corridor 2, left: face x = 8.1
  - {from: [-1.0, -1.6], to: [10.7, -1.6], thickness: 0.1, height: 2.5, gray: 190}   # corridor 1, right
  - {from: [10.7, -1.6], to: [10.7, 10.0], thickness: 0.1, height: 2.5, gray: 190}   # corridor 2, right
  - {from: [8.05, 10.0], to: [10.7, 10.0], thickness: 0.1, height: 2.5, gray: 210}   # the end wall, with the target
  - {from: [-1.0, -1.6], to: [-1.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}   # behind the start
circles:
  - {centre: [3.5, -0.4], radius: 0.2, height: 0.6, gray: 100}    # in the first follow-wall's way
  - {centre: [8.6, 6.8], radius: 0.2, height: 0.6, gray: 110}     # between follow-wall-2's end and the target
targets:
  # fig05's target, on the end wall (face y = 9.95), facing -y, its centre at
  # the camera's height: the goal view (s* from 1 m) is fig05's.
  - centre: [8.9, 9.94, 1.05]
    yaw: -1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
