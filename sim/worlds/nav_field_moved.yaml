# nav_field_moved: nav_field with its obstacles moved by (0.15, -0.1) m (every post): the mission's
# parameters were not tuned on it (`hibre run MISSION --world nav_field_moved`).
# nav-field (supervisor/missions): fig05's room and target; a field of small
# posts (5 cm radius, about 0.9 m apart) between the robot and the target.
name: nav_field_moved
robot:
  preset: hibre2bis
  start: {x: -2.5, y: 1.8, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
circles:
  - {centre: [-1.35, 0.50], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [-0.65, 1.10], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [-0.45, 0.20], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [0.15, 0.80], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [0.35, -0.30], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [1.05, 0.40], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [1.25, -0.60], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [1.85, 0.20], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [2.05, -0.70], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [-0.05, 1.80], radius: 0.05, height: 0.6, gray: 90}
  - {centre: [0.85, 1.50], radius: 0.05, height: 0.6, gray: 90}
targets:
  # fig05's target: on the wall x = 4, facing -x, its centre at the camera's
  # height, so that the goal view (s* from 1 m) is the same as fig05's.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
