# Stabiliser of the rigid satellite with a rotor (Bloch §1.9): the spin about the middle
# axis held by the rotor. Load with:
#   stabiliser --ros-args --params-file config/stabiliser_satellite.yaml
# beside satellite_sim started from config/satellite_sim.yaml (spinning about the middle
# axis at 1 rad/s, perturbed). Event-driven as config/stabiliser.yaml; it answers every
# odom + joint_states pair of one stamp with effort_cmd [rotor torque].
/**/stabiliser:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    system: satellite
    law: full                  # kinetic (the rotor law) | full (with rotor damping) | lqr | 'off'
    control_rate: 100.0        # zero-order hold in stamp time (Hz); >= publish_rate: every stamp
    max_effort: 50.0
    measurement_timeout: 0.5   # odom and joint_states further apart (s, stamps): answer zero
    rotor_gain: 0.8            # k > 1 - I3/lambda2 (0.524 for the default satellite)
    damping: 5.0               # delta > 0: l3 - k Pi3 decays (law full)
    spin_rate: 1.0             # rad/s, the spin the LQR is designed for (law lqr)
    # The plant is read from the simulator node plant_node (default satellite_sim in this
    # node's namespace, from `system`) and followed at run time. This node's own plant
    # parameters (the simulator's names and defaults) are only the fallback, for
    # plant_source: own or when no plant node answers.
    plant_source: node         # node | own
