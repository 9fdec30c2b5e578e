# The rolling (Chaplygin) ball (Bloch §1.9, (1.9.6)-(1.9.19)). Load with:
#   ball_sim --ros-args --params-file config/ball_sim.yaml
/**/ball_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    mode: dynamic              # effort_cmd [u1, u2]: horizontal forces at the centre (N)
    integrator: dop853         # Dormand-Prince 8(5,3), landing on every publish instant
    tolerance: [1.0e-12, 1.0e-12]  # [relative, absolute] (integrator: rk4 steps by dt instead)
    publish_rate: 50.0
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    cmd_vel_timeout: 0.5
    # state_names: [x, y, q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3]
    # body angular velocity Omega (rad/s); the centre's velocity follows from rolling
    initial_state: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0, 1.0, 5.0]
    mass: 1.0                  # m (kg)
    radius: 0.1                # a (m)
    inertia: [0.003, 0.004, 0.005]  # (J1, J2, J3) principal, body frame (kg m^2)
    plate_rate: 0.0            # the plate's rate about the vertical through the origin (rad/s)
