# The Heisenberg system (Bloch §1.8). Load with:
#   heisenberg_sim --ros-args --params-file config/heisenberg_sim.yaml
/**/heisenberg_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    mode: dynamic              # effort_cmd [u1, u2] of (1.8.2)-(1.8.3); kinematic: cmd_vel
                               # linear.x, linear.y = (x', y') of (1.8.6)-(1.8.8)
    integrator: dopri5         # error-controlled, landing on every publish instant
    tolerance: [1.0e-12, 1.0e-12]  # [relative, absolute] (integrator: rk4 steps by dt instead)
    publish_rate: 50.0
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    cmd_vel_timeout: 0.5
    # state_names: [x, y, z, x_dot, y_dot, z_dot], z_dot = y x_dot - x y_dot (1.8.1)
    # from (1, 0, 0) moving along y at 0.5 m/s (z_dot = -0.5)
    initial_state: [1.0, 0.0, 0.0, 0.0, 0.5, -0.5]
