# The planner steering trailer_sim (steering_input: steering_rate) on flat plans of its last
# trailer's axle (nh_sim/control/flat_trailers.py). Load with:
#   trailer_sim --ros-args --params-file config/trailer_sim.yaml -p steering_input:=steering_rate
#   planner --ros-args --params-file config/planner_trailer.yaml
/**/planner:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    plant: trailer             # (read-only) odom + joint_states in, cmd_vel (v, phi_dot) out
    plant_node: trailer_sim    # trailers, wheelbase, trailer_length, the limits read from it
    control_rate: 50.0         # Hz of odometry stamp time (zero-order hold)
    goal_tolerance: [0.001, 0.001]  # m; rad of heading, of steering and of every hitch
    max_corrections: 10        # plans made from the measured state after the first
    max_speed: 1.0             # m/s: each plan is stretched until it stays below
