# goto4 (Fig. 15, go to 4 points): the empty room with the robot 5.7 m
# from the target, 1 m to its left, turned 0.1 rad left of it.
name: vs_goto4
robot:
  preset: hibre2bis
  start: {x: -2.0, y: 1.0, theta: -0.0740, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
targets:
  # On the wall x = 4 (its face at x = 3.95), facing the robot (-x), its
  # centre at the camera's height (1.05 m): the goal view 1 m in front of it
  # is reachable by a camera that only translates and pans horizontally.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
