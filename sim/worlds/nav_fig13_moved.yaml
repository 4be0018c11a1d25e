# nav_fig13_moved: nav_fig13 with its obstacles moved by (0.4, 0.3) m (the U farther and higher): the mission's
# parameters were not tuned on it (`hibre run MISSION --world nav_fig13_moved`).
# fig13 (supervisor/missions): fig05's room, start and target, with a
# nonconvex obstacle (a U opening toward the robot) across the pure servo's
# path (Fig. 13): a potential field alone could be trapped in its bottom.
name: nav_fig13_moved
robot:
  preset: hibre2bis
  start: {x: -2.5, y: 1.8, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
polygons:
  - vertices: [[0.80, -0.20], [1.60, -0.20], [1.60, 1.20], [0.80, 1.20], [0.80, 1.10], [1.50, 1.10], [1.50, -0.10], [0.80, -0.10]]
    height: 0.6
    gray: 130
targets:
  # fig05's target: on the wall x = 4, facing -x, its centre at the camera's
  # height, so that the goal view (s* from 1 m) is the same as fig05's.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
