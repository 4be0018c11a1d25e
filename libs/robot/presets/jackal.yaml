# A Clearpath Jackal, BARN's robot (Perille et al. 2020), with a pan camera.
# Body 0.508 m x 0.430 m (the footprint of BARN's move_base configuration),
# wheels of 0.098 m radius on a 0.376 m track, 2.0 m/s top speed. Its four
# wheels are skid-steered; as a differential drive, C is the body's centre.
name: jackal
wheel_radius: 0.098       # r (m)
half_axle: 0.188          # DY (m): 0.376 m track
pan_axis_forward: 0.10    # DX (m): the pan head on the top plate, ahead of the centre
camera_forward: 0.03      # a (m)
camera_left: 0.0          # b (m)
camera_height: 0.45       # optical centre above the floor (m)
footprint:
  polygon: [[-0.254, -0.215], [0.254, -0.215], [0.254, 0.215], [-0.254, 0.215]]
wheel_speed_max: 20.4     # rad/s (2.0 m/s, the Jackal's top speed)
# 2 m/s^2 at the rim. jackal_control's controller would allow 20 m/s^2, a
# ceiling the 17 kg robot's motors do not reach; 2 m/s^2 is what they do.
wheel_accel_max: 20.4     # rad/s^2
pan_min: -2.8             # rad
pan_max: 2.8
pan_rate_max: 1.5         # rad/s
