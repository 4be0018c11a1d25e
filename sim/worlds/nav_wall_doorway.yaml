# wall-doorway (supervisor/missions/wall-doorway.yaml): out of a room through
# a doorway, the wall on the robot's right. The robot follows the room's
# south wall (the face y = -1.0) along +x to the doorway's jamb (K = (6.0,
# -1.0)), turns right through the 1.6 m doorway into the corridor that leads
# south, follows the corridor's west wall (the face x = 6.0) along -y, and
# goes to fig05's target on the corridor's end wall. A post 0.6 m high in the
# room beside the path.
name: nav_wall_doorway
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: -0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, -1.05], to: [6.0, -1.05], thickness: 0.1, height: 2.5, gray: 200}  # the room's south wall, up to the jamb
  - {from: [5.95, -1.05], to: [5.95, -9.0], thickness: 0.1, height: 2.5, gray: 200}  # the corridor's west wall (face x = 6.0)
  - {from: [7.65, -9.0], to: [7.65, 3.0], thickness: 0.1, height: 2.5, gray: 190}    # the corridor's and the room's east wall
  - {from: [7.65, 3.0], to: [-1.0, 3.0], thickness: 0.1, height: 2.5, gray: 190}     # the room's north wall
  - {from: [-1.0, 3.0], to: [-1.0, -1.05], thickness: 0.1, height: 2.5, gray: 170}   # the room's west wall
  - {from: [5.95, -9.0], to: [7.65, -9.0], thickness: 0.1, height: 2.5, gray: 210}   # the corridor's end, with the target
circles:
  - {centre: [3.0, 0.75], radius: 0.2, height: 0.6, gray: 100}
targets:
  # fig05's target on the corridor's end wall (face y = -8.95), facing +y, at
  # the camera's height, on the corridor's axis (x = 6.8).
  - centre: [6.8, -8.94, 1.05]
    yaw: 1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
