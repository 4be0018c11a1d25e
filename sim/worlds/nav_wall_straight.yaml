# wall-follow (supervisor/missions/wall-follow.yaml): follow-wall on its own.
# A 16 m wall on the robot's left (the face y = 1.0), the robot starting
# 0.25 m too far from it and turned 0.15 rad toward it; a post 0.6 m high on
# the path's right, 6 m on.
name: nav_wall_straight
robot:
  preset: hibre2bis
  start: {x: 0.0, y: -0.25, theta: 0.15, pan: 0.25}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.05], to: [15.0, 1.05], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-1.0, -2.0], to: [15.0, -2.0], thickness: 0.1, height: 2.5, gray: 190}
  - {from: [-1.0, -2.0], to: [-1.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}
  - {from: [15.0, -2.0], to: [15.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}
circles:
  - {centre: [6.0, -0.75], radius: 0.2, height: 0.6, gray: 100}
