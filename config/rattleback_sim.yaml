# The rattleback (Bloch §1.12), the ellipsoid of Kane and Levinson (1982). Load with:
#   rattleback_sim --ros-args --params-file config/rattleback_sim.yaml
/**/rattleback_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    shape: ellipsoid           # or paraboloid (curvatures, vertex_depth)
    mode: dynamic              # no efforts: the body moves freely
    integrator: dop853         # Dormand-Prince 8(5,3), error-controlled, landing on every
                               # publish instant: within 1e-6 of the exact motion over 10 s
    tolerance: [1.0e-11, 1.0e-11]  # [relative, absolute] (integrator: rk4 steps by dt instead)
    publish_rate: 50.0
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    # state_names: [q_w, q_x, q_y, q_z, omega_1, omega_2, omega_3, x, y]
    # tilted 0.01 rad about the long axis, spinning at -5 rad/s about the vertical: the
    # direction that reverses (the yaw rate turns positive after about 4 s); +5 does not
    initial_state: [0.9999875, 0.0049999792, 0.0, 0.0, 0.0, 0.0, -5.0, 0.0, 0.0]
    mass: 1.0                  # m (kg)
    inertia_per_mass: [0.0002, 0.0016, 0.0017]   # (A, B, C) (m^2)
    product_per_mass: -0.00002 # D (m^2)
    semi_axes: [0.2, 0.03, 0.02]                 # (a, b, c) (m)
    com_offset: 0.01           # h: the centre of mass 0.01 m below the ellipsoid's centre
    gravity: 9.81              # g (m/s^2)
