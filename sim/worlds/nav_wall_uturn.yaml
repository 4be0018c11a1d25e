# wall-uturn (supervisor/missions/wall-uturn.yaml): a U turn round the free
# end of a partition. The robot follows the partition on its left (the face
# y = 1.0) along +x, turns round its end (K = (7, 1.0)) by half a turn, follows
# the partition's other face (y = 1.1) back along -x, and goes to fig05's
# target on the room's west wall. Posts 0.6 m high beside the path, one on
# each side of the partition.
name: nav_wall_uturn
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-0.5, 1.05], to: [7.0, 1.05], thickness: 0.1, height: 2.5, gray: 200}   # the partition
  - {from: [-2.0, -1.8], to: [10.5, -1.8], thickness: 0.1, height: 2.5, gray: 190}  # the room: south
  - {from: [10.5, -1.8], to: [10.5, 4.6], thickness: 0.1, height: 2.5, gray: 190}   # east
  - {from: [10.5, 4.6], to: [-2.0, 4.6], thickness: 0.1, height: 2.5, gray: 190}    # north
  - {from: [-2.0, 4.6], to: [-2.0, -1.8], thickness: 0.1, height: 2.5, gray: 210}   # west, with the target
circles:
  - {centre: [3.5, -0.75], radius: 0.2, height: 0.6, gray: 100}
  - {centre: [3.0, 2.85], radius: 0.2, height: 0.6, gray: 110}
targets:
  # fig05's target on the west wall (face x = -1.95), facing +x, at the
  # camera's height, in line with the return leg (y = 2.1).
  - centre: [-1.94, 2.1, 1.05]
    yaw: 0.0
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
