# Circles and polygons between the robot and its target, in the spirit of the
# paper's Fig. 12-13 (including a non-convex obstacle that could trap a
# potential field).
name: cluttered
robot:
  preset: hibre2bis
  start: {x: -3.5, y: 0.0, theta: 0.0, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-5, -4], to: [5, -4], gray: 200}
  - {from: [5, -4], to: [5, 4], gray: 200}
  - {from: [5, 4], to: [-5, 4], gray: 200}
  - {from: [-5, 4], to: [-5, -4], gray: 200}
circles:
  - {centre: [-1.5, 0.6], radius: 0.25, height: 1.0, gray: 90}
  - {centre: [-0.8, -1.2], radius: 0.35, height: 1.0, gray: 100}
  - {centre: [2.2, 1.6], radius: 0.2, height: 1.0, gray: 90}
polygons:
  # A U-shaped (non-convex) obstacle opening toward the robot.
  - vertices: [[0.5, -0.9], [1.5, -0.9], [1.5, 0.9], [0.5, 0.9], [0.5, 0.7], [1.3, 0.7], [1.3, -0.7], [0.5, -0.7]]
    height: 1.0
    gray: 130
  - {vertices: [[2.5, -2.0], [3.2, -1.6], [2.8, -1.0]], height: 0.8, gray: 120}
targets:
  - centre: [4.94, 0.0, 1.05]
    yaw: 3.141592653589793
    dots: {spacing: 0.2, radius: 0.025}
