# fig04: the empty room with the robot 4.7 m from the target and 2.2 m to
# its left, facing it (the target at the image centre): reaching the goal
# takes a large sideways move of the camera.
name: vs_fig04
robot:
  preset: hibre2bis
  start: {x: -1.0, y: 2.2, theta: -0.4386, pan: 0.0}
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
