# nav_fig12_check: nav_fig12 with its obstacles moved and resized; made at the end of
# the 2026-12-15 session to check fig12 on a layout nobody tuned on. It failed (issue 10):
# features_lost at 26 s (dot 0 out of the image; clearance 0.142 m, no collision): pancomp's
# e = 0 law left only the servo's share mu Lambda e to recentre the target, which drifted out
# in 15 s, the pan far from its limit. With the decoupled law and its own pan gain (fig12.yaml):
# reached in 67 s, clearance 0.12 m, the target in every frame (test/nav/test_fig12.py).
name: nav_fig12_check
robot:
  preset: hibre2bis
  start: {x: -2.5, y: 1.8, theta: 0.0000, pan: 0.0}
appearance: {floor_gray: 60, background_gray: 150}
walls:
  - {from: [-4, -3], to: [4, -3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, -3], to: [4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [4, 3], to: [-4, 3], thickness: 0.1, height: 2.5, gray: 200}
  - {from: [-4, 3], to: [-4, -3], thickness: 0.1, height: 2.5, gray: 200}
circles:
  - {centre: [-1.0, 1.3], radius: 0.22, height: 0.6, gray: 100}
  - {centre: [0.5, 0.7], radius: 0.25, height: 0.6, gray: 110}
  - {centre: [2.0, 0.3], radius: 0.2, height: 0.6, gray: 100}
targets:
  # fig05's target: on the wall x = 4, facing -x, its centre at the camera's
  # height, so that the goal view (s* from 1 m) is the same as fig05's.
  - centre: [3.94, 0.0, 1.05]
    yaw: 3.141592653589793
    width: 0.4
    height: 0.4
    gray: 240
    dots: {spacing: 0.2, radius: 0.025, gray: 20}
