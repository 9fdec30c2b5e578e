# The nonlinear Whipple bicycle, the benchmark bicycle of Meijaard, Papadopoulos, Ruina &
# Schwab 2007 (Table 1). Load with:
#   bicycle_sim --ros-args --params-file config/bicycle_sim.yaml
/**/bicycle_sim:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    mode: dynamic              # effort_cmd [lean, steer, pedal] torques (N m)
    integrator: dopri5         # error-controlled, landing on every publish instant
    tolerance: [1.0e-10, 1.0e-10]  # [relative, absolute] (integrator: rk4 steps by dt instead)
    publish_rate: 50.0
    real_time_factor: 1.0
    publish_clock: true        # the time source of nodes run with use_sim_time:=true
    cmd_vel_timeout: 0.5
    # state_names: [x, y, yaw, roll, pitch, steer, rear_wheel, front_wheel,
    #               roll_rate, steer_rate, rear_wheel_rate]
    # the paper's axes (x forwards, y right, z down); 5 m/s (rear_wheel_rate = v/rR),
    # self-stable, with a roll of 0.05 rad that decays (the pitch is solved, not given)
    initial_state: [0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 16.666666666666668]
    wheelbase: 1.02                 # w (m)
    trail: 0.08                     # c (m)
    steer_axis_tilt: 0.3141592653589793  # λ (rad), π/10
    gravity: 9.81                   # g (m/s^2)
    rear_wheel_radius: 0.3          # rR (m)
    rear_wheel_mass: 2.0            # mR (kg)
    rear_wheel_inertia_xx: 0.0603   # IRxx (kg m^2)
    rear_wheel_inertia_yy: 0.12     # IRyy (kg m^2)
    rear_frame_com_x: 0.3           # xB (m)
    rear_frame_com_z: -0.9          # zB (m)
    rear_frame_mass: 85.0           # mB (kg)
    rear_frame_inertia_xx: 9.2      # IBxx (kg m^2)
    rear_frame_inertia_yy: 11.0     # IByy (kg m^2)
    rear_frame_inertia_zz: 2.8      # IBzz (kg m^2)
    rear_frame_inertia_xz: 2.4      # IBxz (kg m^2)
    front_frame_com_x: 0.9          # xH (m)
    front_frame_com_z: -0.7         # zH (m)
    front_frame_mass: 4.0           # mH (kg)
    front_frame_inertia_xx: 0.05892  # IHxx (kg m^2)
    front_frame_inertia_yy: 0.06    # IHyy (kg m^2)
    front_frame_inertia_zz: 0.00708  # IHzz (kg m^2)
    front_frame_inertia_xz: -0.00756  # IHxz (kg m^2)
    front_wheel_radius: 0.35        # rF (m)
    front_wheel_mass: 3.0           # mF (kg)
    front_wheel_inertia_xx: 0.1405  # IFxx (kg m^2)
    front_wheel_inertia_yy: 0.28    # IFyy (kg m^2)
