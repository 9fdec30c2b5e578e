# The rattleback (Bloch §1.12), the ellipsoid of Kane and Levinson (1982), declared in a
# file as rattleback_sim's RATTLEBACK is in nh_sim/mechanics/systems.py: a convex body
# rolling without slipping on the plane, G at (x, y), the attitude R (body to space) with
# body angular velocities omega_1..3, the contact point r(gamma) of the ellipsoid where its
# outward normal is -gamma (gamma = the third row of R, the vertical in the body frame).
# `kept` keeps the contact point whole through the derivation (a function of R's entries,
# differentiated by the chain rule, written out at the end): without it the module takes
# minutes to generate and its rates are five times slower. Its rates equal
# rattleback_sim's (test/test_system_file_mechanics.py).
#   declared_sim --ros-args -p system_file:=rattleback.yaml
name: rattleback_file
title: The rattleback on an ellipsoid (Bloch §1.12), rolling without slipping
coordinates: [x, y]                 # G on the plane; its height is the contact's
attitudes:
  - {frame: body, body: [omega_1, omega_2, omega_3], spatial: [omega_x, omega_y, omega_z]}
parameters:
  mass: {symbol: m, default: 1.0, range: [1.0e-6, 1.0e6], unit: kg, meaning: mass}
  inertia_per_mass1: {symbol: A, default: 2.0e-4, range: [1.0e-12, 1.0e6], unit: m^2,
                      meaning: moment of inertia about G along the geometric axis 1 per mass}
  inertia_per_mass2: {symbol: B, default: 1.6e-3, range: [1.0e-12, 1.0e6], unit: m^2,
                      meaning: moment of inertia about G along the geometric axis 2 per mass}
  inertia_per_mass3: {symbol: C, default: 1.7e-3, range: [1.0e-12, 1.0e6], unit: m^2,
                      meaning: moment of inertia about G along the geometric axis 3 per mass}
  product_per_mass: {symbol: D, default: -2.0e-5, range: [-1.0e6, 1.0e6], unit: m^2,
                     meaning: the product of inertia I_12 / m in the a-b plane}
  gravity: {symbol: g, default: 9.81, range: [0.0, 1.0e3], unit: m/s^2,
            meaning: gravitational acceleration}
  semi_axis1: {symbol: a, default: 0.2, range: [1.0e-6, 1.0e3], unit: m,
               meaning: semi-axis of the ellipsoid along the body axis 1}
  semi_axis2: {symbol: b, default: 0.03, range: [1.0e-6, 1.0e3], unit: m,
               meaning: semi-axis of the ellipsoid along the body axis 2}
  semi_axis3: {symbol: c, default: 0.02, range: [1.0e-6, 1.0e3], unit: m,
               meaning: semi-axis of the ellipsoid along the body axis 3}
  com_offset: {symbol: h, default: 0.01, range: [-1.0e3, 1.0e3], unit: m,
               meaning: the ellipsoid centre lies h above the centre of mass}
definitions:
  gamma1: R_31
  gamma2: R_32
  gamma3: R_33
  support: sqrt(a**2*gamma1**2 + b**2*gamma2**2 + c**2*gamma3**2)
  r1: -a**2*gamma1/support          # r = (0, 0, h) - G gamma / sqrt(gamma' G gamma)
  r2: -b**2*gamma2/support
  r3: h - c**2*gamma3/support
  v1: r2*omega_3 - r3*omega_2       # v_G = r x omega (body frame): no slipping
  v2: r3*omega_1 - r1*omega_3
  v3: r1*omega_2 - r2*omega_1
  height: -(gamma1*r1 + gamma2*r2 + gamma3*r3)
  climb: gamma1*v1 + gamma2*v2 + gamma3*v3     # the rate of the height
kept: [r1, r2, r3]
kinetic: >-
  m/2*(x_dot**2 + y_dot**2 + climb**2)
  + m/2*(A*omega_1**2 + 2*D*omega_1*omega_2 + B*omega_2**2 + C*omega_3**2)
potential: m*g*height
constraints:                        # the horizontal part of v_G = R (r x omega)
  - x_dot - (R_11*v1 + R_12*v2 + R_13*v3)
  - y_dot - (R_21*v1 + R_22*v2 + R_23*v3)
speeds: {omega_1: omega_1, omega_2: omega_2, omega_3: omega_3}
odometry: {x: x, y: y}
