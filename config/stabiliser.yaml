# Energy-shaping stabiliser. Load with:
#   stabiliser --ros-args --params-file config/stabiliser.yaml
# Event-driven: it answers every new stamp of joint_states (satellite: of the
# odom + joint_states pair) once, with the stamp as "now"; in lockstep its answers
# advance the simulator. It keeps no clock, so use_sim_time (as the simulators'
# configs run the system, with publish_clock) changes nothing in the control.
/**/stabiliser:  # any namespace: -r __ns:=/robot1 keeps this file's values
  ros__parameters:
    use_sim_time: true
    system: cart_pendulum      # cart_pendulum | satellite
    law: full                  # kinetic | full | lqr | 'off'
    control_rate: 100.0        # zero-order hold in stamp time (Hz); >= publish_rate: every stamp
    max_effort: 50.0
    measurement_timeout: 0.5   # satellite: odom and joint_states further apart (s, stamps)
    kappa_margin: 2.0          # kappa = 2 M/m, re-derived when the plant changes (> 1)
    kappa: 20.0                # > M/m; used with kappa_margin 0
    rho: -0.1                  # < 0 for law full
    epsilon: -0.5              # < 0 for law full
    damping: 5.0               # > 0 for law full
    rotor_gain: 0.8            # > 1 - I3/lambda2 (0.524 for the default satellite)
    spin_rate: 1.0
    # The plant is read from the simulator node plant_node (default cart_pendulum_sim in this
    # node's namespace, from `system`) and followed at run time. This node's own plant
    # parameters (the simulator's names and defaults) are only the fallback, for
    # plant_source: own or when no plant node answers.
    plant_source: node         # node | own
