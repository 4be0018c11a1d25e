# nav_fig13_check: nav_fig13 with its obstacles moved (the U lower, 0.9 m deep) and the robot starting at (-2.7, -1.6); made at the end of
# the 2026-12-15 session to check fig13 on a layout nobody tuned on. It failed (issue 10): timeout
# at 170 s, wedged at the U's upper arm (path 3.7 m, clearance 0.057 m): a trap AVOID declared in
# the open had been counted, so its first follow at the arm turned back into the U's mouth. Since
# only traps at a wall count (modules/avoid/README.md): reached in 50 s, clearance 0.12 m
# (test/nav/test_fig13.py).
name: nav_fig13_check
robot:
  preset: hibre2bis
  start: {x: -2.7, y: -1.6, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
polygons:
  - vertices: [[0.2, -1.0], [1.1, -1.0], [1.1, 0.6], [0.2, 0.6], [0.2, 0.5], [1.0, 0.5], [1.0, -0.9], [0.2, -0.9]]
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
