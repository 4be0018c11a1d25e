# A --world variant of nav_fig14 (supervisor/missions/fig14.yaml runs on it
# unchanged): both legs of the L longer (the corner at (11.1, 1.0), the end
# wall at y = 12), the posts elsewhere: the first in the first follow-wall's
# way further on, the second between follow-wall-2's end and the target.
name: nav_fig14_long
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.05], to: [11.1, 1.05], thickness: 0.1, height: 2.5, gray: 200}    # corridor 1, left: face y = 1.0
  - {from: [11.05, 1.05], to: [11.05, 12.0], thickness: 0.1, height: 2.5, gray: 200}   # corridor 2, left: face x = 11.1
  - {from: [-1.0, -1.6], to: [13.7, -1.6], thickness: 0.1, height: 2.5, gray: 190}   # corridor 1, right
  - {from: [13.7, -1.6], to: [13.7, 12.0], thickness: 0.1, height: 2.5, gray: 190}   # corridor 2, right
  - {from: [11.05, 12.0], to: [13.7, 12.0], thickness: 0.1, height: 2.5, gray: 210}   # the end wall, with the target
  - {from: [-1.0, -1.6], to: [-1.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}   # behind the start
circles:
  - {centre: [5.0, -0.4], radius: 0.2, height: 0.6, gray: 100}     # in the first follow-wall's way
  - {centre: [11.6, 8.8], radius: 0.2, height: 0.6, gray: 110}    # between follow-wall-2's end and the target
targets:
  # fig05's target, on the end wall (face y = 11.95), facing -y, its centre at
  # the camera's height: the goal view (s* from 1 m) is fig05's.
  - centre: [11.9, 11.94, 1.05]
    yaw: -1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
