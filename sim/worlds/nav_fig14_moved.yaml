# fig14 on its own L with the posts moved (supervisor/missions/fig14.yaml
# with --world nav_fig14_moved): nav_fig14's walls; the first post further
# along and larger, so that AVOID meets it in turn-corner's approach (the
# first follow-wall ends on the corner 3.5 m ahead, at x = 4.6), the second
# nearer the target, across go-to-object's line (its edge at x = 9.0, the
# robot's centre there at about 9.0). On that line itself, at (9.25, 6.6),
# go-to-object times out in front of it (supervisor/missions/README.md).
name: nav_fig14_moved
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
  - {centre: [5.5, -0.45], radius: 0.25, height: 0.6, gray: 100}  # in turn-corner's approach
  - {centre: [8.8, 7.4], radius: 0.2, height: 0.6, gray: 110}     # in go-to-object's way
targets:
  # fig05's target, on the end wall (face y = 9.95), facing -y, its centre at
  # the camera's height: the goal view (s* from 1 m) is fig05's.
  - centre: [8.9, 9.94, 1.05]
    yaw: -1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
