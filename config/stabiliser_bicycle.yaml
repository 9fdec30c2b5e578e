# Stabiliser of the Whipple bicycle (Meijaard et al. 2007). Load with:
#   stabiliser --ros-args --params-file config/stabiliser_bicycle.yaml
# beside bicycle_sim started from config/bicycle_sim.yaml. Event-driven as
# config/stabiliser.yaml; it answers every new stamp of joint_states with effort_cmd
# [0, T_delta, 0]: the steer torque of an LQR law on the linearised equations (3.9),
# designed every 0.1 m/s from 0.5 to 10 m/s and scheduled on the measured speed.
/**/stabiliser:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    system: bicycle
    law: lqr                   # lqr | 'off'
    control_rate: 100.0
    max_effort: 50.0           # N m
    bicycle_speed: 5.0         # the speed of the delay margin in /diagnostics (m/s)
    # The plant is read from the simulator node plant_node (default bicycle_sim in this
    # node's namespace, from `system`) and followed at run time. This node's own plant
    # parameters (the simulator's names and defaults) are only the fallback, for
    # plant_source: own or when no plant node answers.
    plant_source: node         # node | own
