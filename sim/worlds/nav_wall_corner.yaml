# wall-turn (supervisor/missions/wall-turn.yaml): turn-corner on its own. The
# robot starts 1 m from the wall on its left (the face y = 1.0), 4 m before
# its end (K = (4.1, 1.0)), which the camera sees; beyond it, the wall's other
# face (x = 4.1) runs north.
name: nav_wall_corner
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.05], to: [4.1, 1.05], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4.05, 1.05], to: [4.05, 8.0], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-1.0, -1.6], to: [6.7, -1.6], thickness: 0.1, height: 2.5, gray: 190}
  - {from: [6.7, -1.6], to: [6.7, 8.0], thickness: 0.1, height: 2.5, gray: 190}
  - {from: [-1.0, -1.6], to: [-1.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}
