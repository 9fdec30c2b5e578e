# Gait planner of the roller racer (Bloch §1.11). Load with:
#   gait_planner --ros-args --params-file config/gait_planner.yaml
# beside roller_racer_sim started from config/roller_racer_gait.yaml (dynamic mode, the
# same plant). Event-driven on the stamps of odom + joint_states; answers effort_cmd [u_phi].
/**/gait_planner:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    gait_frequency: 3.0        # Omega (rad/s)
    max_gait_frequency: 6.0    # Omega is raised to this when max_amplitude is not enough
    max_amplitude: 0.6         # rad
    max_speed: 0.12            # m/s, the cycle-end speed aimed at
    goal_tolerance: 0.02       # m
    handlebar_bandwidth: 10.0  # rad/s
    max_effort: 5.0            # N m
    max_attempts: 5
    # the plant, as in config/roller_racer_gait.yaml
    mass: 1.0
    inertia_body1: 0.1
    inertia_body2: 0.05
    d1: 0.5
    d2: 0.2
    wheel_damping: 0.1         # > 0: drag is what stops the racer
    phi_limit: 1.2
