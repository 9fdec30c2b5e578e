# Effort planner of the Heisenberg system (Bloch §1.8): steers heisenberg_sim in dynamic
# mode to the position (x, y, z) of goal_pose. Load with:
#   planner --ros-args --params-file config/planner_heisenberg.yaml
# beside heisenberg_sim started from config/heisenberg_sim.yaml. The steering parameters
# are config/planner.yaml's defaults; it publishes effort_cmd [u1, u2] of (1.8.2)-(1.8.3).
/**/planner:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true         # control runs on odometry stamps: true and false both work
    actuation: effort          # effort_cmd of the plant in dynamic mode
    plant: heisenberg          # the goal is the position (x, y, z)
    # The plant is read from the simulator node plant_node (default heisenberg_sim in this
    # node's namespace) and followed at run time.
    plant_source: node         # node | own
