# The rolling (Chaplygin) ball on a plate turning about the vertical through the origin
# at the varying rate Omega(t) = Omega0 + eps sin(nu t) (Bloch §1.9, (1.9.14)–(1.9.19)
# with the plate's rate a function of the time): an SO(3) attitude (body angular
# velocities Omega1..3, spatial omega1..3 = R Omega) and two affine, time-dependent
# rolling constraints. The state ends with the time t. A homogeneous ball (J1 = J2 = J3
# = m k^2) keeps x' + beta Omega(t) y and y' - beta Omega(t) x, beta = k^2/(a^2 + k^2)
# (test/test_system_file_mechanics.py); with eps = 0 its centre moves on circles.
#   declared_sim --ros-args -p system_file:=ball_on_turning_plate.yaml
name: ball_on_turning_plate
title: The rolling ball on a plate turning at a varying rate (Bloch §1.9)
coordinates: [x, y]                 # the centre, inertial frame
attitudes:
  - {frame: body}                   # q_w..q_z, R_11..R_33; Omega1..3 body, omega1..3 spatial
parameters:
  mass: {symbol: m, default: 1.0, range: [1.0e-6, 1.0e6], unit: kg, meaning: mass of the ball}
  radius: {symbol: a, default: 0.1, range: [1.0e-6, 1.0e3], unit: m, meaning: radius of the ball}
  inertia1: {symbol: J1, default: 0.004, range: [1.0e-12, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 1}
  inertia2: {symbol: J2, default: 0.004, range: [1.0e-12, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 2}
  inertia3: {symbol: J3, default: 0.004, range: [1.0e-12, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 3}
  plate_rate: {symbol: Omega0, default: 1.0, range: [-1.0e3, 1.0e3], unit: rad/s,
               meaning: mean rate of the plate}
  plate_wobble: {symbol: eps, default: 0.5, range: [-1.0e3, 1.0e3], unit: rad/s,
                 meaning: amplitude of the plate rate's oscillation}
  wobble_frequency: {symbol: nu, default: 1.0, range: [0.0, 1.0e3], unit: rad/s,
                     meaning: frequency of the plate rate's oscillation}
definitions:
  plate: Omega0 + eps*sin(nu*t)     # the plate's rate at the time t
kinetic: m/2*(x_dot**2 + y_dot**2) + (J1*Omega1**2 + J2*Omega2**2 + J3*Omega3**2)/2
# the contact point r - a e3 moves with the plate: r' + omega x (-a e3) = plate e3 x r
constraints:
  - x_dot - a*omega2 + plate*y
  - y_dot + a*omega1 - plate*x
speeds: {Omega1: Omega1, Omega2: Omega2, Omega3: Omega3}
inputs: {force_x: x_dot, force_y: y_dot}   # forces at the centre
odometry: {x: x, y: y}
