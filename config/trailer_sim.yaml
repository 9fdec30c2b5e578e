# Kinematic car pulling N on-axle trailers (nh_sim.models.trailer). Load with:
#   trailer_sim --ros-args --params-file config/trailer_sim.yaml
/**/trailer_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    trailers: 2                # N (read-only): the state ends with the hitch angles
    steering_input: yaw_rate   # (read-only) cmd_vel (v, yaw rate r); steering_rate: (v, phi_dot)
    mode: kinematic
    integrator: rk4
    dt: 0.001                  # s
    publish_rate: 50.0         # Hz of simulation time
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    cmd_vel_timeout: 0.5       # s; 0 disables
    # state_names: [x, y, theta, phi, v, phi_dot, rear_left_wheel, rear_right_wheel,
    #               front_left_wheel, front_right_wheel, hitch_1, hitch_2]
    initial_state: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    wheelbase: 0.3             # l (m)
    track: 0.25                # t (m)
    wheel_radius: 0.05         # R (m)
    max_steering_angle: 0.6    # phi_max (rad)
    max_steering_rate: 3.0     # rad/s
    steering_time_constant: 0.05  # s
    trailer_length: 0.4        # d, hitch to trailer axle (m)
    max_hitch_angle: 1.2       # rad: reaching it is a jack-knife fault (~/reset clears it)
