# wall-doorway with the doorway moved and wider (supervisor/missions/
# wall-doorway.yaml with --world nav_wall_doorway_moved): the jamb 1.5 m
# further along the room's south wall (K = (7.5, -1.0)), the doorway and the
# corridor 2.0 m wide instead of 1.6 m, the post moved, the target 0.1 m off
# the line the corridor's follow-wall holds (d* = 0.8 m from x = 7.5).
name: nav_wall_doorway_moved
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: -0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, -1.05], to: [7.5, -1.05], thickness: 0.1, height: 2.5, gray: 200}  # the room's south wall, up to the jamb
  - {from: [7.45, -1.05], to: [7.45, -9.0], thickness: 0.1, height: 2.5, gray: 200}  # the corridor's west wall (face x = 7.5)
  - {from: [9.55, -9.0], to: [9.55, 3.0], thickness: 0.1, height: 2.5, gray: 190}    # the corridor's and the room's east wall
  - {from: [9.55, 3.0], to: [-1.0, 3.0], thickness: 0.1, height: 2.5, gray: 190}     # the room's north wall
  - {from: [-1.0, 3.0], to: [-1.0, -1.05], thickness: 0.1, height: 2.5, gray: 170}   # the room's west wall
  - {from: [7.45, -9.0], to: [9.55, -9.0], thickness: 0.1, height: 2.5, gray: 210}   # the corridor's end, with the target
circles:
  - {centre: [4.5, 0.8], radius: 0.2, height: 0.6, gray: 100}
targets:
  # fig05's target on the corridor's end wall (face y = -8.95), facing +y, at
  # the camera's height, 0.9 m from the corridor's west wall.
  - centre: [8.4, -8.94, 1.05]
    yaw: 1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
