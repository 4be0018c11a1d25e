# nav_utrap_moved: nav_utrap with its obstacles moved by (0.3, -0.3) m (the U farther and lower): the mission's
# parameters were not tuned on it (`hibre run MISSION --world nav_utrap_moved`).
# nav-utrap (supervisor/missions): fig05's room and target; a deep U-shaped
# trap (1.2 m wide, 1.0 m deep) opening toward the robot, its bottom facing
# the target, centred on the servo's path.
name: nav_utrap_moved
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
  - vertices: [[0.30, -0.80], [1.40, -0.80], [1.40, 0.60], [0.30, 0.60], [0.30, 0.50], [1.30, 0.50], [1.30, -0.70], [0.30, -0.70]]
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
