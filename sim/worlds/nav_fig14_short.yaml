# A --world variant of nav_fig14 (supervisor/missions/fig14.yaml runs on it
# unchanged): both legs of the L shorter (the corner at (6.6, 1.0), the end
# wall at y = 9), the posts moved: the first in the first follow-wall's way
# nearer the start, the second across go-to-object's line on its right (AVOID
# pushes the robot toward the wall). A post between follow-wall-2's line and
# the wall, e.g. at (7.1, 5.8), hides the wall's foot from the camera ahead:
# the line tracker loses the line (a limit of the tracker, not of the layout).
name: nav_fig14_short
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.05], to: [6.6, 1.05], thickness: 0.1, height: 2.5, gray: 200}    # corridor 1, left: face y = 1.0
  - {from: [6.55, 1.05], to: [6.55, 9.0], thickness: 0.1, height: 2.5, gray: 200}   # corridor 2, left: face x = 6.6
  - {from: [-1.0, -1.6], to: [9.2, -1.6], thickness: 0.1, height: 2.5, gray: 190}   # corridor 1, right
  - {from: [9.2, -1.6], to: [9.2, 9.0], thickness: 0.1, height: 2.5, gray: 190}   # corridor 2, right
  - {from: [6.55, 9.0], to: [9.2, 9.0], thickness: 0.1, height: 2.5, gray: 210}   # the end wall, with the target
  - {from: [-1.0, -1.6], to: [-1.0, 1.05], thickness: 0.1, height: 2.5, gray: 170}   # behind the start
circles:
  - {centre: [2.0, -0.4], radius: 0.2, height: 0.6, gray: 100}     # in the first follow-wall's way
  - {centre: [7.9, 6.5], radius: 0.2, height: 0.6, gray: 110}     # in go-to-object's way, right of its line
targets:
  # fig05's target, on the end wall (face y = 8.95), facing -y, its centre at
  # the camera's height: the goal view (s* from 1 m) is fig05's.
  - centre: [7.4, 8.94, 1.05]
    yaw: -1.5707963267948966
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
