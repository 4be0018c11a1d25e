# nav_fig12_check2: nav_fig12's room and target with four obstacles of other sizes in other places and
# the robot starting at (-2.6, -1.2): made (2026-12-15, issue 10) to check fig12 on a layout nobody tuned on.
name: nav_fig12_check2
robot:
  preset: hibre2bis
  start: {x: -2.6, y: -1.2, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
circles:
  - {centre: [-1.2, -0.8], radius: 0.25, height: 0.6, gray: 100}
  - {centre: [0.3, -0.3], radius: 0.2, height: 0.6, gray: 110}
  - {centre: [0.9, -1.05], radius: 0.18, height: 0.6, gray: 120}
  - {centre: [1.6, -0.1], radius: 0.3, height: 0.6, gray: 100}
targets:
  # fig05's target: on the wall x = 4, facing -x, its centre at the camera's
  # height, so that the goal view (s* from 1 m) is the same as fig05's.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
