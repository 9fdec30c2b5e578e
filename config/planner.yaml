# Heisenberg steering planner (Bloch §1.8). Load with:
#   planner --ros-args --params-file config/planner.yaml
planner:
  ros__parameters:
    use_sim_time: true         # nh_sim odometry is stamped with simulation time
    horizon: 5.0
    strategy: optimal          # optimal | sinusoids
    control_rate: 50.0
    replan_period: 0.5
    goal_tolerance: [0.005, 0.01]
    correction_horizon: 0.5
    max_corrections: 3
