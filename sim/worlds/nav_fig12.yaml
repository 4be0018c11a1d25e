# fig12 (supervisor/missions): fig05's room, start and target, with several
# obstacles on and beside the path the pure servo takes (Fig. 12): the robot
# must go around them with the target kept in view. Obstacles are 0.6 m high,
# below the camera's line of sight to the target (1.05 m), seen by the laser.
name: nav_fig12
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
  - {centre: [-0.6, 0.95], radius: 0.2, height: 0.6, gray: 100}
  - {centre: [0.8, 0.4], radius: 0.25, height: 0.6, gray: 110}
  - {centre: [2.2, 1.2], radius: 0.25, height: 0.6, gray: 100}
targets:
  # fig05's target: on the wall x = 4, facing -x, its centre at the camera's
  # height, so that the goal view (s* from 1 m) is the same as fig05's.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
