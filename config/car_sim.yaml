# The car, rear-axle reference (nh_sim.models.car; dynamic mode nh_sim.models.car_dynamics).
# Load with:
#   car_sim --ros-args --params-file config/car_sim.yaml
/**/car_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    steering_input: yaw_rate   # (read-only) cmd_vel (v, yaw rate r), steering atan(l r / v);
                               # steering_rate: cmd_vel (v, phi_dot), the chained form's inputs
    mode: kinematic            # (read-only) cmd_vel; dynamic: effort_cmd [drive (N), steering (N m)]
    integrator: rk4
    dt: 0.001                  # s
    publish_rate: 50.0         # Hz of simulation time
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    cmd_vel_timeout: 0.5       # s; 0 disables (a timed-out car stops and steers straight)
    # state_names: [x, y, theta, phi, v, phi_dot, rear_left_wheel, rear_right_wheel,
    #               front_left_wheel, front_right_wheel]  (rear-axle midpoint)
    initial_state: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    wheelbase: 0.3             # l (m)
    track: 0.25                # t (m)
    wheel_radius: 0.05         # R (m)
    max_steering_angle: 0.6    # phi_max (rad): commands past it are clipped, counted on /diagnostics
    max_steering_rate: 3.0     # rad/s
    steering_time_constant: 0.05  # s: the steering servo of yaw-rate commands
    # the dynamic mode's masses
    mass: 2.0                  # m (kg)
    yaw_inertia: 0.03          # I (kg m^2), about the centre of mass
    com_offset: 0.15           # b (m): the centre of mass ahead of the rear axle
    steering_inertia: 0.001    # J (kg m^2): the steered front axle about its steering axis
