# A 2.4 m wide, 14 m long corridor with a right-angle turn at its end, for
# follow-wall and turn-corner (Fig. 14): light walls on a dark floor, so the
# wall/floor boundary is a clear line in the camera image.
name: corridor
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.0}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, -1.2], to: [12.0, -1.2], thickness: 0.1, height: 2.5, gray: 210}   # right wall
  - {from: [-1.0, 1.2], to: [9.6, 1.2], thickness: 0.1, height: 2.5, gray: 190}     # left wall, up to the turn
  - {from: [9.6, 1.2], to: [9.6, 8.0], thickness: 0.1, height: 2.5, gray: 190}      # the corner's inner wall
  - {from: [12.0, -1.2], to: [12.0, 8.0], thickness: 0.1, height: 2.5, gray: 210}   # the far wall
  - {from: [-1.0, -1.2], to: [-1.0, 1.2], thickness: 0.1, height: 2.5, gray: 170}   # behind the start
targets:
  - centre: [10.8, 7.94, 1.05]
    yaw: -1.5707963267948966
    width: 0.4
    height: 0.4
    dots: {spacing: 0.2, radius: 0.025}
