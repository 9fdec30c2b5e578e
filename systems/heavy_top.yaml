# The heavy top (Bloch §1.10's rigid body with gravity; the Lagrange top for I1 = I2): a
# rigid body with a fixed point, its centre of mass at l along body axis 3, attitude R
# (body to space, the quaternion q_w..q_z) with body angular velocities Omega1..3. The
# potential uses the rotation's entry R_33 = e3 . R e3. Conserved: the energy, the
# vertical angular momentum e3 . R I Omega and (I1 = I2) Omega3
# (test/test_system_file_mechanics.py).
#   declared_sim --ros-args -p system_file:=heavy_top.yaml
name: heavy_top
title: The heavy top, Euler-Poincare on SO(3) with gravity
coordinates: []
attitudes:
  - {frame: body, body: [Omega1, Omega2, Omega3]}
parameters:
  mass: {symbol: m, default: 1.0, range: [1.0e-6, 1.0e6], unit: kg, meaning: mass of the top}
  length: {symbol: l, default: 0.2, range: [-1.0e3, 1.0e3], unit: m,
           meaning: from the fixed point to the centre of mass along body axis 3}
  inertia1: {symbol: I1, default: 0.05, range: [1.0e-9, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 1 at the fixed point}
  inertia2: {symbol: I2, default: 0.05, range: [1.0e-9, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 2 at the fixed point}
  inertia3: {symbol: I3, default: 0.02, range: [1.0e-9, 1.0e9], unit: kg m^2,
             meaning: principal moment about body axis 3}
  gravity: {symbol: g, default: 9.81, range: [0.0, 1.0e3], unit: m/s^2,
            meaning: gravitational acceleration}
kinetic: (I1*Omega1**2 + I2*Omega2**2 + I3*Omega3**2)/2
potential: m*g*l*R_33
speeds: {Omega1: Omega1, Omega2: Omega2, Omega3: Omega3}
inputs: {spin: Omega3}              # a torque about body axis 3
