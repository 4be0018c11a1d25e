# Hibre2Bis-like robot (paper, Section V and Fig. 8-10): a ~0.6 m wide indoor
# differential-drive base with a camera held by an arm used as a pan joint.
# The paper gives no numbers; these are plausible values for such a robot.
name: hibre2bis
wheel_radius: 0.10        # r (m)
half_axle: 0.25           # DY (m): wheels 0.5 m apart
pan_axis_forward: 0.15    # DX (m): C to the pan axis (the arm's first joint)
camera_forward: 0.10      # a (m): optical centre ahead of the pan axis
camera_left: 0.0          # b (m)
camera_height: 1.05       # optical centre above the floor (m)
footprint:
  # 0.8 m x 0.6 m, the wheel axle 0.05 m behind the middle; counter-clockwise.
  polygon: [[-0.45, -0.30], [0.35, -0.30], [0.35, 0.30], [-0.45, 0.30]]
wheel_speed_max: 6.0      # rad/s (0.6 m/s)
wheel_accel_max: 10.0     # rad/s^2 (1 m/s^2)
pan_min: -2.6             # rad
pan_max: 2.6              # rad
pan_rate_max: 1.2         # rad/s
