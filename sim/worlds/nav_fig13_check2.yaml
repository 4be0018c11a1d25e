# nav_fig13_check2: nav_fig13's room and target with the U moved again and reshaped (1.36 m wide
# inside, 0.9 m deep, 0.12 m walls, its mouth at x = -0.2 facing the robot) and the robot starting at
# (-2.8, 0.5): made (2026-12-15, issue 10) to check fig13 on a layout nobody tuned on.
name: nav_fig13_check2
robot:
  preset: hibre2bis
  start: {x: -2.8, y: 0.5, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
polygons:
  - vertices: [[-0.2, -0.55], [0.82, -0.55], [0.82, 1.05], [-0.2, 1.05], [-0.2, 0.93], [0.7, 0.93], [0.7, -0.43], [-0.2, -0.43]]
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
