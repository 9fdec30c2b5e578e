# Energy-shaping stabiliser. Load with:
#   stabiliser --ros-args --params-file config/stabiliser.yaml
stabiliser:
  ros__parameters:
    system: cart_pendulum      # cart_pendulum | satellite
    law: full                  # kinetic | full | lqr | off
    control_rate: 100.0
    max_effort: 50.0
    measurement_timeout: 0.5
    kappa: 20.0                # > M/m
    rho: -0.1
    epsilon: -0.5
    damping: 5.0
    rotor_gain: 0.8            # > 1 - I3/lambda2 (0.524 for the default satellite)
    spin_rate: 1.0
