# The planner steering car_sim (steering_input: steering_rate) through its chained form
# (Murray-Sastry sinusoids, nh_sim/control/chained.py). Load with:
#   car_sim --ros-args --params-file config/car_sim.yaml -p steering_input:=steering_rate
#   planner --ros-args --params-file config/planner_car.yaml
/**/planner:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    plant: car                 # (read-only) odom + joint_states in, cmd_vel (v, phi_dot) out
    plant_node: car_sim        # wheelbase, max_steering_angle, max_steering_rate read from it
    control_rate: 50.0         # Hz of odometry stamp time (zero-order hold)
    goal_tolerance: [0.001, 0.001]  # m; rad of heading and of steering
    max_corrections: 10        # manoeuvres planned from the measured state after the first
    max_speed: 1.0             # m/s: each step is stretched until it stays below
