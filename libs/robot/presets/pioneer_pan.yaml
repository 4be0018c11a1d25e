# A Pioneer 3-DX with a pan head, with the geometry of ViSP 3.5's vpPioneerPan
# (visp3/robot/vpPioneerPan.h), so that runs can be cross-checked against ViSP:
#  - set_mMp: the pan head's base frame is 0.103 m ahead of the wheels' midpoint
#    and 0.27 m above ViSP's mobile frame, which we put on the floor;
#  - set_cMe: the camera is 0.065 m above the pan axis point E, on the axis;
#  - set_pMe: ViSP's pan angle q turns the camera clockwise seen from above,
#    so q_visp = -pan and q1_dot_visp = -q_pl.
# ViSP models no wheels (its inputs are v, w); the wheel radius and axle are
# the Pioneer 3-DX's (195 mm wheels, about 0.33 m apart).
name: pioneer_pan
wheel_radius: 0.0975      # r (m)
half_axle: 0.165          # DY (m)
pan_axis_forward: 0.103   # DX (m), vpPioneerPan::set_mMp px
camera_forward: 0.0       # a (m), vpPioneerPan::set_cMe: camera on the pan axis
camera_left: 0.0          # b (m)
camera_height: 0.335      # 0.27 (set_mMp pz) + 0.065 (set_cMe cy)
footprint:
  # Pioneer 3-DX body: 0.455 m long, 0.381 m wide, axle 0.21 m from the front.
  polygon: [[-0.245, -0.19], [0.21, -0.19], [0.21, 0.19], [-0.245, 0.19]]
wheel_speed_max: 12.0     # rad/s (1.17 m/s)
wheel_accel_max: 5.0      # rad/s^2 (0.5 m/s^2)
pan_min: -2.96            # rad (about +-170 degrees)
pan_max: 2.96
pan_rate_max: 1.5         # rad/s
