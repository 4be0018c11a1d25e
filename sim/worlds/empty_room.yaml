# An empty 8 m x 6 m room with the paper's 4-dot target on the far wall:
# the "go to object" task of Fig. 15-16 without obstacles.
name: empty_room
robot:
  preset: hibre2bis
  start: {x: -2.5, y: 0.0, theta: 0.0, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
targets:
  # On the wall x = 4 (its face at x = 3.95), facing the robot (-x).
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
