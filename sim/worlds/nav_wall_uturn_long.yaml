# wall-uturn on a longer U (supervisor/missions/wall-uturn.yaml with --world
# nav_wall_uturn_long): nav_wall_uturn with the partition 2 m longer (its end
# K = (9, 1.0)), the room 2 m deeper, the posts moved. The return leg's
# follow-wall covers the mission's 3.5 m, so go-to-object starts 2 m further
# from the target than on nav_wall_uturn (as fig14 on nav_fig14_long).
name: nav_wall_uturn_long
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-0.5, 1.05], to: [9.0, 1.05], thickness: 0.1, height: 2.5, gray: 200}   # the partition
  - {from: [-2.0, -1.8], to: [12.5, -1.8], thickness: 0.1, height: 2.5, gray: 190}  # the room: south
  - {from: [12.5, -1.8], to: [12.5, 4.6], thickness: 0.1, height: 2.5, gray: 190}   # east
  - {from: [12.5, 4.6], to: [-2.0, 4.6], thickness: 0.1, height: 2.5, gray: 190}    # north
  - {from: [-2.0, 4.6], to: [-2.0, -1.8], thickness: 0.1, height: 2.5, gray: 210}   # west, with the target
circles:
  - {centre: [5.2, -0.75], radius: 0.2, height: 0.6, gray: 100}
  - {centre: [4.6, 2.85], radius: 0.2, height: 0.6, gray: 110}
targets:
  # fig05's target on the west wall (face x = -1.95), facing +x, at the
  # camera's height, in line with the return leg (y = 2.1).
  - centre: [-1.94, 2.1, 1.05]
    yaw: 0.0
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
