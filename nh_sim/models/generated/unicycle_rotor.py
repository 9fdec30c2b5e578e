"""The unicycle with rotor (Bloch §1.5; Zenkov, Bloch & Marsden 2002).

Generated from the declaration 'unicycle_rotor' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('theta', 'chi', 'psi', 'phi', 'x', 'y', 'theta_dot', 'chi_dot', 'psi_dot', 'phi_dot'),
inputs ('wheel', 'rotor'); each function takes the parameters
('mass', 'radius', 'inertia_axle', 'inertia_diameter', 'rotor_inertia', 'gravity') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z12 = (R*R)*m
    _z13 = I + _z12
    _z14 = J + _z12
    _z15 = C + _z14
    _z16 = 1/_z15
    _z17 = _z15/_z14
    _z18 = 2*_z12
    _z19 = 1/J
    _z0 = R*g*m
    _z1 = -J + _z13
    _z2 = -_z13
    _z3 = -C*_z16
    _z4 = -_z17
    _z6 = _z17/C
    _z7 = I + _z18
    _z8 = -2*I + 2*J - _z18
    _z9 = _z13*_z19
    _z10 = 1/_z13
    def rates(_state, _inputs):
        theta, _, _, phi, _, _, theta_dot, chi_dot, psi_dot, phi_dot = _state
        u_wheel, u_rotor = _inputs
        _z20 = R*psi_dot
        _z21 = sin(theta)
        _z22 = cos(theta)
        _z23 = _z22*phi_dot
        _z24 = _z21*_z22
        _z25 = _z0*_z21 + _z1*_z24*(phi_dot*phi_dot) + _z2*_z23*psi_dot
        _z26 = _z25*_z3 + u_rotor
        _z27 = _z23*_z7*theta_dot + u_wheel
        _z28 = (I*_z22*psi_dot*theta_dot + _z21*_z27 + _z24*_z8*phi_dot*theta_dot)/(_z22*_z22)
        return (theta_dot, chi_dot, psi_dot, phi_dot, _z20*cos(phi), _z20*sin(phi), _z16*(_z25 + _z26*_z4), _z26*_z6, _z10*(_z21*_z28*_z9 + _z27), _z19*_z28)
    return rates


def rates_batch(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z12 = R**2*m
    _z13 = I + _z12
    _z14 = J + _z12
    _z15 = C + _z14
    _z16 = _z15**(-1.0)
    _z17 = _z15/_z14
    _z18 = 2*_z12
    _z19 = J**(-1.0)
    _z0 = R*g*m
    _z1 = -J + _z13
    _z2 = -_z13
    _z3 = -C*_z16
    _z4 = -_z17
    _z6 = _z17/C
    _z7 = I + _z18
    _z8 = -2*I + 2*J - _z18
    _z9 = _z13*_z19
    _z10 = _z13**(-1.0)
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        theta, _, _, phi, _, _, theta_dot, chi_dot, psi_dot, phi_dot = _state
        u_wheel, u_rotor = _inputs
        _z20 = R*psi_dot
        _z21 = _numpy.sin(theta)
        _z22 = _numpy.cos(theta)
        _z23 = _z22*phi_dot
        _z24 = _z21*_z22
        _z25 = _z0*_z21 + _z1*_z24*phi_dot**2 + _z2*_z23*psi_dot
        _z26 = _z25*_z3 + u_rotor
        _z27 = _z23*_z7*theta_dot + u_wheel
        _z28 = (I*_z22*psi_dot*theta_dot + _z21*_z27 + _z24*_z8*phi_dot*theta_dot)/_z22**2
        return (theta_dot, chi_dot, psi_dot, phi_dot, _z20*_numpy.cos(phi), _z20*_numpy.sin(phi), _z16*(_z25 + _z26*_z4), _z26*_z6, _z10*(_z21*_z28*_z9 + _z27), _z19*_z28)
    return rates_batch


def rk4_step(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z12 = (R*R)*m
    _z13 = I + _z12
    _z14 = J + _z12
    _z15 = C + _z14
    _z16 = 1/_z15
    _z17 = _z15/_z14
    _z18 = 2*_z12
    _z19 = 1/J
    _z0 = R*g*m
    _z1 = -J + _z13
    _z2 = -_z13
    _z3 = -C*_z16
    _z4 = -_z17
    _z6 = _z17/C
    _z7 = I + _z18
    _z8 = -2*I + 2*J - _z18
    _z9 = _z13*_z19
    _z10 = 1/_z13
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot = _state
        u_wheel, u_rotor = _inputs
        _z20 = R*psi_dot
        _z21 = sin(theta)
        _z22 = cos(theta)
        _z23 = _z22*phi_dot
        _z24 = _z21*_z22
        _z25 = _z0*_z21 + _z1*_z24*(phi_dot*phi_dot) + _z2*_z23*psi_dot
        _z26 = _z25*_z3 + u_rotor
        _z27 = _z23*_z7*theta_dot + u_wheel
        _z28 = (I*_z22*psi_dot*theta_dot + _z21*_z27 + _z24*_z8*phi_dot*theta_dot)/(_z22*_z22)
        _k1_x = _z20*cos(phi)
        _k1_y = _z20*sin(phi)
        _k1_theta_dot = _z16*(_z25 + _z26*_z4)
        _k1_chi_dot = _z26*_z6
        _k1_psi_dot = _z10*(_z21*_z28*_z9 + _z27)
        _k1_phi_dot = _z19*_z28
        _s2_theta = theta + _half * theta_dot
        _s2_phi = phi + _half * phi_dot
        _s2_theta_dot = theta_dot + _half * _k1_theta_dot
        _s2_chi_dot = chi_dot + _half * _k1_chi_dot
        _s2_psi_dot = psi_dot + _half * _k1_psi_dot
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _z20_2 = R*_s2_psi_dot
        _z21_2 = sin(_s2_theta)
        _z22_2 = cos(_s2_theta)
        _z23_2 = _s2_phi_dot*_z22_2
        _z24_2 = _z21_2*_z22_2
        _z25_2 = (_s2_phi_dot*_s2_phi_dot)*_z1*_z24_2 + _s2_psi_dot*_z2*_z23_2 + _z0*_z21_2
        _z26_2 = _z25_2*_z3 + u_rotor
        _z27_2 = _s2_theta_dot*_z23_2*_z7 + u_wheel
        _z28_2 = (I*_s2_psi_dot*_s2_theta_dot*_z22_2 + _s2_phi_dot*_s2_theta_dot*_z24_2*_z8 + _z21_2*_z27_2)/(_z22_2*_z22_2)
        _k2_x = _z20_2*cos(_s2_phi)
        _k2_y = _z20_2*sin(_s2_phi)
        _k2_theta_dot = _z16*(_z25_2 + _z26_2*_z4)
        _k2_chi_dot = _z26_2*_z6
        _k2_psi_dot = _z10*(_z21_2*_z28_2*_z9 + _z27_2)
        _k2_phi_dot = _z19*_z28_2
        _s3_theta = theta + _half * _s2_theta_dot
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_theta_dot = theta_dot + _half * _k2_theta_dot
        _s3_chi_dot = chi_dot + _half * _k2_chi_dot
        _s3_psi_dot = psi_dot + _half * _k2_psi_dot
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _z20_3 = R*_s3_psi_dot
        _z21_3 = sin(_s3_theta)
        _z22_3 = cos(_s3_theta)
        _z23_3 = _s3_phi_dot*_z22_3
        _z24_3 = _z21_3*_z22_3
        _z25_3 = (_s3_phi_dot*_s3_phi_dot)*_z1*_z24_3 + _s3_psi_dot*_z2*_z23_3 + _z0*_z21_3
        _z26_3 = _z25_3*_z3 + u_rotor
        _z27_3 = _s3_theta_dot*_z23_3*_z7 + u_wheel
        _z28_3 = (I*_s3_psi_dot*_s3_theta_dot*_z22_3 + _s3_phi_dot*_s3_theta_dot*_z24_3*_z8 + _z21_3*_z27_3)/(_z22_3*_z22_3)
        _k3_x = _z20_3*cos(_s3_phi)
        _k3_y = _z20_3*sin(_s3_phi)
        _k3_theta_dot = _z16*(_z25_3 + _z26_3*_z4)
        _k3_chi_dot = _z26_3*_z6
        _k3_psi_dot = _z10*(_z21_3*_z28_3*_z9 + _z27_3)
        _k3_phi_dot = _z19*_z28_3
        _s4_theta = theta + _dt * _s3_theta_dot
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_theta_dot = theta_dot + _dt * _k3_theta_dot
        _s4_chi_dot = chi_dot + _dt * _k3_chi_dot
        _s4_psi_dot = psi_dot + _dt * _k3_psi_dot
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _z20_4 = R*_s4_psi_dot
        _z21_4 = sin(_s4_theta)
        _z22_4 = cos(_s4_theta)
        _z23_4 = _s4_phi_dot*_z22_4
        _z24_4 = _z21_4*_z22_4
        _z25_4 = (_s4_phi_dot*_s4_phi_dot)*_z1*_z24_4 + _s4_psi_dot*_z2*_z23_4 + _z0*_z21_4
        _z26_4 = _z25_4*_z3 + u_rotor
        _z27_4 = _s4_theta_dot*_z23_4*_z7 + u_wheel
        _z28_4 = (I*_s4_psi_dot*_s4_theta_dot*_z22_4 + _s4_phi_dot*_s4_theta_dot*_z24_4*_z8 + _z21_4*_z27_4)/(_z22_4*_z22_4)
        _k4_x = _z20_4*cos(_s4_phi)
        _k4_y = _z20_4*sin(_s4_phi)
        _k4_theta_dot = _z16*(_z25_4 + _z26_4*_z4)
        _k4_chi_dot = _z26_4*_z6
        _k4_psi_dot = _z10*(_z21_4*_z28_4*_z9 + _z27_4)
        _k4_phi_dot = _z19*_z28_4
        return (theta + _sixth * (theta_dot + 2.0 * (_s2_theta_dot + _s3_theta_dot) + _s4_theta_dot),
            chi + _sixth * (chi_dot + 2.0 * (_s2_chi_dot + _s3_chi_dot) + _s4_chi_dot),
            psi + _sixth * (psi_dot + 2.0 * (_s2_psi_dot + _s3_psi_dot) + _s4_psi_dot),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta_dot + _sixth * (_k1_theta_dot + 2.0 * (_k2_theta_dot + _k3_theta_dot) + _k4_theta_dot),
            chi_dot + _sixth * (_k1_chi_dot + 2.0 * (_k2_chi_dot + _k3_chi_dot) + _k4_chi_dot),
            psi_dot + _sixth * (_k1_psi_dot + 2.0 * (_k2_psi_dot + _k3_psi_dot) + _k4_psi_dot),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot))
    return rk4_step


def dopri5_pair(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z12 = (R*R)*m
    _z13 = I + _z12
    _z14 = J + _z12
    _z15 = C + _z14
    _z16 = 1/_z15
    _z17 = _z15/_z14
    _z18 = 2*_z12
    _z19 = 1/J
    _z0 = R*g*m
    _z1 = -J + _z13
    _z2 = -_z13
    _z3 = -C*_z16
    _z4 = -_z17
    _z6 = _z17/C
    _z7 = I + _z18
    _z8 = -2*I + 2*J - _z18
    _z9 = _z13*_z19
    _z10 = 1/_z13
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot = _state
        u_wheel, u_rotor = _inputs
        _k1_theta, _k1_chi, _k1_psi, _k1_phi, _k1_x, _k1_y, _k1_theta_dot, _k1_chi_dot, _k1_psi_dot, _k1_phi_dot = _rates
        _s2_theta = theta + _h * (0.2 * _k1_theta)
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_theta_dot = theta_dot + _h * (0.2 * _k1_theta_dot)
        _s2_chi_dot = chi_dot + _h * (0.2 * _k1_chi_dot)
        _s2_psi_dot = psi_dot + _h * (0.2 * _k1_psi_dot)
        _s2_phi_dot = phi_dot + _h * (0.2 * _k1_phi_dot)
        _z20_2 = R*_s2_psi_dot
        _z21_2 = sin(_s2_theta)
        _z22_2 = cos(_s2_theta)
        _z23_2 = _s2_phi_dot*_z22_2
        _z24_2 = _z21_2*_z22_2
        _z25_2 = (_s2_phi_dot*_s2_phi_dot)*_z1*_z24_2 + _s2_psi_dot*_z2*_z23_2 + _z0*_z21_2
        _z26_2 = _z25_2*_z3 + u_rotor
        _z27_2 = _s2_theta_dot*_z23_2*_z7 + u_wheel
        _z28_2 = (I*_s2_psi_dot*_s2_theta_dot*_z22_2 + _s2_phi_dot*_s2_theta_dot*_z24_2*_z8 + _z21_2*_z27_2)/(_z22_2*_z22_2)
        _k2_x = _z20_2*cos(_s2_phi)
        _k2_y = _z20_2*sin(_s2_phi)
        _k2_theta_dot = _z16*(_z25_2 + _z26_2*_z4)
        _k2_chi_dot = _z26_2*_z6
        _k2_psi_dot = _z10*(_z21_2*_z28_2*_z9 + _z27_2)
        _k2_phi_dot = _z19*_z28_2
        _s3_theta = theta + _h * (0.075 * _k1_theta + 0.225 * _s2_theta_dot)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_theta_dot = theta_dot + _h * (0.075 * _k1_theta_dot + 0.225 * _k2_theta_dot)
        _s3_chi_dot = chi_dot + _h * (0.075 * _k1_chi_dot + 0.225 * _k2_chi_dot)
        _s3_psi_dot = psi_dot + _h * (0.075 * _k1_psi_dot + 0.225 * _k2_psi_dot)
        _s3_phi_dot = phi_dot + _h * (0.075 * _k1_phi_dot + 0.225 * _k2_phi_dot)
        _z20_3 = R*_s3_psi_dot
        _z21_3 = sin(_s3_theta)
        _z22_3 = cos(_s3_theta)
        _z23_3 = _s3_phi_dot*_z22_3
        _z24_3 = _z21_3*_z22_3
        _z25_3 = (_s3_phi_dot*_s3_phi_dot)*_z1*_z24_3 + _s3_psi_dot*_z2*_z23_3 + _z0*_z21_3
        _z26_3 = _z25_3*_z3 + u_rotor
        _z27_3 = _s3_theta_dot*_z23_3*_z7 + u_wheel
        _z28_3 = (I*_s3_psi_dot*_s3_theta_dot*_z22_3 + _s3_phi_dot*_s3_theta_dot*_z24_3*_z8 + _z21_3*_z27_3)/(_z22_3*_z22_3)
        _k3_x = _z20_3*cos(_s3_phi)
        _k3_y = _z20_3*sin(_s3_phi)
        _k3_theta_dot = _z16*(_z25_3 + _z26_3*_z4)
        _k3_chi_dot = _z26_3*_z6
        _k3_psi_dot = _z10*(_z21_3*_z28_3*_z9 + _z27_3)
        _k3_phi_dot = _z19*_z28_3
        _s4_theta = theta + _h * (0.9777777777777777 * _k1_theta + -3.7333333333333334 * _s2_theta_dot + 3.5555555555555554 * _s3_theta_dot)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_theta_dot = theta_dot + _h * (0.9777777777777777 * _k1_theta_dot + -3.7333333333333334 * _k2_theta_dot + 3.5555555555555554 * _k3_theta_dot)
        _s4_chi_dot = chi_dot + _h * (0.9777777777777777 * _k1_chi_dot + -3.7333333333333334 * _k2_chi_dot + 3.5555555555555554 * _k3_chi_dot)
        _s4_psi_dot = psi_dot + _h * (0.9777777777777777 * _k1_psi_dot + -3.7333333333333334 * _k2_psi_dot + 3.5555555555555554 * _k3_psi_dot)
        _s4_phi_dot = phi_dot + _h * (0.9777777777777777 * _k1_phi_dot + -3.7333333333333334 * _k2_phi_dot + 3.5555555555555554 * _k3_phi_dot)
        _z20_4 = R*_s4_psi_dot
        _z21_4 = sin(_s4_theta)
        _z22_4 = cos(_s4_theta)
        _z23_4 = _s4_phi_dot*_z22_4
        _z24_4 = _z21_4*_z22_4
        _z25_4 = (_s4_phi_dot*_s4_phi_dot)*_z1*_z24_4 + _s4_psi_dot*_z2*_z23_4 + _z0*_z21_4
        _z26_4 = _z25_4*_z3 + u_rotor
        _z27_4 = _s4_theta_dot*_z23_4*_z7 + u_wheel
        _z28_4 = (I*_s4_psi_dot*_s4_theta_dot*_z22_4 + _s4_phi_dot*_s4_theta_dot*_z24_4*_z8 + _z21_4*_z27_4)/(_z22_4*_z22_4)
        _k4_x = _z20_4*cos(_s4_phi)
        _k4_y = _z20_4*sin(_s4_phi)
        _k4_theta_dot = _z16*(_z25_4 + _z26_4*_z4)
        _k4_chi_dot = _z26_4*_z6
        _k4_psi_dot = _z10*(_z21_4*_z28_4*_z9 + _z27_4)
        _k4_phi_dot = _z19*_z28_4
        _s5_theta = theta + _h * (2.9525986892242035 * _k1_theta + -11.595793324188385 * _s2_theta_dot + 9.822892851699436 * _s3_theta_dot + -0.2908093278463649 * _s4_theta_dot)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_theta_dot = theta_dot + _h * (2.9525986892242035 * _k1_theta_dot + -11.595793324188385 * _k2_theta_dot + 9.822892851699436 * _k3_theta_dot + -0.2908093278463649 * _k4_theta_dot)
        _s5_chi_dot = chi_dot + _h * (2.9525986892242035 * _k1_chi_dot + -11.595793324188385 * _k2_chi_dot + 9.822892851699436 * _k3_chi_dot + -0.2908093278463649 * _k4_chi_dot)
        _s5_psi_dot = psi_dot + _h * (2.9525986892242035 * _k1_psi_dot + -11.595793324188385 * _k2_psi_dot + 9.822892851699436 * _k3_psi_dot + -0.2908093278463649 * _k4_psi_dot)
        _s5_phi_dot = phi_dot + _h * (2.9525986892242035 * _k1_phi_dot + -11.595793324188385 * _k2_phi_dot + 9.822892851699436 * _k3_phi_dot + -0.2908093278463649 * _k4_phi_dot)
        _z20_5 = R*_s5_psi_dot
        _z21_5 = sin(_s5_theta)
        _z22_5 = cos(_s5_theta)
        _z23_5 = _s5_phi_dot*_z22_5
        _z24_5 = _z21_5*_z22_5
        _z25_5 = (_s5_phi_dot*_s5_phi_dot)*_z1*_z24_5 + _s5_psi_dot*_z2*_z23_5 + _z0*_z21_5
        _z26_5 = _z25_5*_z3 + u_rotor
        _z27_5 = _s5_theta_dot*_z23_5*_z7 + u_wheel
        _z28_5 = (I*_s5_psi_dot*_s5_theta_dot*_z22_5 + _s5_phi_dot*_s5_theta_dot*_z24_5*_z8 + _z21_5*_z27_5)/(_z22_5*_z22_5)
        _k5_x = _z20_5*cos(_s5_phi)
        _k5_y = _z20_5*sin(_s5_phi)
        _k5_theta_dot = _z16*(_z25_5 + _z26_5*_z4)
        _k5_chi_dot = _z26_5*_z6
        _k5_psi_dot = _z10*(_z21_5*_z28_5*_z9 + _z27_5)
        _k5_phi_dot = _z19*_z28_5
        _s6_theta = theta + _h * (2.8462752525252526 * _k1_theta + -10.757575757575758 * _s2_theta_dot + 8.906422717743473 * _s3_theta_dot + 0.2784090909090909 * _s4_theta_dot + -0.2735313036020583 * _s5_theta_dot)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_theta_dot = theta_dot + _h * (2.8462752525252526 * _k1_theta_dot + -10.757575757575758 * _k2_theta_dot + 8.906422717743473 * _k3_theta_dot + 0.2784090909090909 * _k4_theta_dot + -0.2735313036020583 * _k5_theta_dot)
        _s6_chi_dot = chi_dot + _h * (2.8462752525252526 * _k1_chi_dot + -10.757575757575758 * _k2_chi_dot + 8.906422717743473 * _k3_chi_dot + 0.2784090909090909 * _k4_chi_dot + -0.2735313036020583 * _k5_chi_dot)
        _s6_psi_dot = psi_dot + _h * (2.8462752525252526 * _k1_psi_dot + -10.757575757575758 * _k2_psi_dot + 8.906422717743473 * _k3_psi_dot + 0.2784090909090909 * _k4_psi_dot + -0.2735313036020583 * _k5_psi_dot)
        _s6_phi_dot = phi_dot + _h * (2.8462752525252526 * _k1_phi_dot + -10.757575757575758 * _k2_phi_dot + 8.906422717743473 * _k3_phi_dot + 0.2784090909090909 * _k4_phi_dot + -0.2735313036020583 * _k5_phi_dot)
        _z20_6 = R*_s6_psi_dot
        _z21_6 = sin(_s6_theta)
        _z22_6 = cos(_s6_theta)
        _z23_6 = _s6_phi_dot*_z22_6
        _z24_6 = _z21_6*_z22_6
        _z25_6 = (_s6_phi_dot*_s6_phi_dot)*_z1*_z24_6 + _s6_psi_dot*_z2*_z23_6 + _z0*_z21_6
        _z26_6 = _z25_6*_z3 + u_rotor
        _z27_6 = _s6_theta_dot*_z23_6*_z7 + u_wheel
        _z28_6 = (I*_s6_psi_dot*_s6_theta_dot*_z22_6 + _s6_phi_dot*_s6_theta_dot*_z24_6*_z8 + _z21_6*_z27_6)/(_z22_6*_z22_6)
        _k6_x = _z20_6*cos(_s6_phi)
        _k6_y = _z20_6*sin(_s6_phi)
        _k6_theta_dot = _z16*(_z25_6 + _z26_6*_z4)
        _k6_chi_dot = _z26_6*_z6
        _k6_psi_dot = _z10*(_z21_6*_z28_6*_z9 + _z27_6)
        _k6_phi_dot = _z19*_z28_6
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _s3_theta_dot + 0.6510416666666666 * _s4_theta_dot + -0.322376179245283 * _s5_theta_dot + 0.13095238095238096 * _s6_theta_dot)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_theta_dot = theta_dot + _h * (0.09114583333333333 * _k1_theta_dot + 0.44923629829290207 * _k3_theta_dot + 0.6510416666666666 * _k4_theta_dot + -0.322376179245283 * _k5_theta_dot + 0.13095238095238096 * _k6_theta_dot)
        _new_chi_dot = chi_dot + _h * (0.09114583333333333 * _k1_chi_dot + 0.44923629829290207 * _k3_chi_dot + 0.6510416666666666 * _k4_chi_dot + -0.322376179245283 * _k5_chi_dot + 0.13095238095238096 * _k6_chi_dot)
        _new_psi_dot = psi_dot + _h * (0.09114583333333333 * _k1_psi_dot + 0.44923629829290207 * _k3_psi_dot + 0.6510416666666666 * _k4_psi_dot + -0.322376179245283 * _k5_psi_dot + 0.13095238095238096 * _k6_psi_dot)
        _new_phi_dot = phi_dot + _h * (0.09114583333333333 * _k1_phi_dot + 0.44923629829290207 * _k3_phi_dot + 0.6510416666666666 * _k4_phi_dot + -0.322376179245283 * _k5_phi_dot + 0.13095238095238096 * _k6_phi_dot)
        _z20_7 = R*_new_psi_dot
        _z21_7 = sin(_new_theta)
        _z22_7 = cos(_new_theta)
        _z23_7 = _new_phi_dot*_z22_7
        _z24_7 = _z21_7*_z22_7
        _z25_7 = (_new_phi_dot*_new_phi_dot)*_z1*_z24_7 + _new_psi_dot*_z2*_z23_7 + _z0*_z21_7
        _z26_7 = _z25_7*_z3 + u_rotor
        _z27_7 = _new_theta_dot*_z23_7*_z7 + u_wheel
        _z28_7 = (I*_new_psi_dot*_new_theta_dot*_z22_7 + _new_phi_dot*_new_theta_dot*_z24_7*_z8 + _z21_7*_z27_7)/(_z22_7*_z22_7)
        _k7_x = _z20_7*cos(_new_phi)
        _k7_y = _z20_7*sin(_new_phi)
        _k7_theta_dot = _z16*(_z25_7 + _z26_7*_z4)
        _k7_chi_dot = _z26_7*_z6
        _k7_psi_dot = _z10*(_z21_7*_z28_7*_z9 + _z27_7)
        _k7_phi_dot = _z19*_z28_7
        _new_chi = chi + _h * (0.09114583333333333 * _k1_chi + 0.44923629829290207 * _s3_chi_dot + 0.6510416666666666 * _s4_chi_dot + -0.322376179245283 * _s5_chi_dot + 0.13095238095238096 * _s6_chi_dot)
        _new_psi = psi + _h * (0.09114583333333333 * _k1_psi + 0.44923629829290207 * _s3_psi_dot + 0.6510416666666666 * _s4_psi_dot + -0.322376179245283 * _s5_psi_dot + 0.13095238095238096 * _s6_psi_dot)
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _total = 0.0
        _e_theta = _h * (0.0012326388888888888 * _k1_theta + -0.0042527702905061394 * _s3_theta_dot + 0.03697916666666667 * _s4_theta_dot + -0.05086379716981132 * _s5_theta_dot + 0.0419047619047619 * _s6_theta_dot + -0.025 * _new_theta_dot)
        _scaled = _e_theta / (_atol + _rtol * _max(abs(theta), abs(_new_theta)))
        _total += _scaled * _scaled
        _e_chi = _h * (0.0012326388888888888 * _k1_chi + -0.0042527702905061394 * _s3_chi_dot + 0.03697916666666667 * _s4_chi_dot + -0.05086379716981132 * _s5_chi_dot + 0.0419047619047619 * _s6_chi_dot + -0.025 * _new_chi_dot)
        _scaled = _e_chi / (_atol + _rtol * _max(abs(chi), abs(_new_chi)))
        _total += _scaled * _scaled
        _e_psi = _h * (0.0012326388888888888 * _k1_psi + -0.0042527702905061394 * _s3_psi_dot + 0.03697916666666667 * _s4_psi_dot + -0.05086379716981132 * _s5_psi_dot + 0.0419047619047619 * _s6_psi_dot + -0.025 * _new_psi_dot)
        _scaled = _e_psi / (_atol + _rtol * _max(abs(psi), abs(_new_psi)))
        _total += _scaled * _scaled
        _e_phi = _h * (0.0012326388888888888 * _k1_phi + -0.0042527702905061394 * _s3_phi_dot + 0.03697916666666667 * _s4_phi_dot + -0.05086379716981132 * _s5_phi_dot + 0.0419047619047619 * _s6_phi_dot + -0.025 * _new_phi_dot)
        _scaled = _e_phi / (_atol + _rtol * _max(abs(phi), abs(_new_phi)))
        _total += _scaled * _scaled
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _k3_x + 0.03697916666666667 * _k4_x + -0.05086379716981132 * _k5_x + 0.0419047619047619 * _k6_x + -0.025 * _k7_x)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _k3_y + 0.03697916666666667 * _k4_y + -0.05086379716981132 * _k5_y + 0.0419047619047619 * _k6_y + -0.025 * _k7_y)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_theta_dot = _h * (0.0012326388888888888 * _k1_theta_dot + -0.0042527702905061394 * _k3_theta_dot + 0.03697916666666667 * _k4_theta_dot + -0.05086379716981132 * _k5_theta_dot + 0.0419047619047619 * _k6_theta_dot + -0.025 * _k7_theta_dot)
        _scaled = _e_theta_dot / (_atol + _rtol * _max(abs(theta_dot), abs(_new_theta_dot)))
        _total += _scaled * _scaled
        _e_chi_dot = _h * (0.0012326388888888888 * _k1_chi_dot + -0.0042527702905061394 * _k3_chi_dot + 0.03697916666666667 * _k4_chi_dot + -0.05086379716981132 * _k5_chi_dot + 0.0419047619047619 * _k6_chi_dot + -0.025 * _k7_chi_dot)
        _scaled = _e_chi_dot / (_atol + _rtol * _max(abs(chi_dot), abs(_new_chi_dot)))
        _total += _scaled * _scaled
        _e_psi_dot = _h * (0.0012326388888888888 * _k1_psi_dot + -0.0042527702905061394 * _k3_psi_dot + 0.03697916666666667 * _k4_psi_dot + -0.05086379716981132 * _k5_psi_dot + 0.0419047619047619 * _k6_psi_dot + -0.025 * _k7_psi_dot)
        _scaled = _e_psi_dot / (_atol + _rtol * _max(abs(psi_dot), abs(_new_psi_dot)))
        _total += _scaled * _scaled
        _e_phi_dot = _h * (0.0012326388888888888 * _k1_phi_dot + -0.0042527702905061394 * _k3_phi_dot + 0.03697916666666667 * _k4_phi_dot + -0.05086379716981132 * _k5_phi_dot + 0.0419047619047619 * _k6_phi_dot + -0.025 * _k7_phi_dot)
        _scaled = _e_phi_dot / (_atol + _rtol * _max(abs(phi_dot), abs(_new_phi_dot)))
        _total += _scaled * _scaled
        return (_new_theta, _new_chi, _new_psi, _new_phi, _new_x, _new_y, _new_theta_dot, _new_chi_dot, _new_psi_dot, _new_phi_dot), (_new_theta_dot, _new_chi_dot, _new_psi_dot, _new_phi_dot, _k7_x, _k7_y, _k7_theta_dot, _k7_chi_dot, _k7_psi_dot, _k7_phi_dot), sqrt(_total / 10)
    return dopri5_pair


def kinematic_rk4_step(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    R = radius
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot = _state
        _z0 = R*psi_dot
        _k1_x = _z0*cos(phi)
        _k1_y = _z0*sin(phi)
        _s2_phi = phi + _half * phi_dot
        _k2_x = _z0*cos(_s2_phi)
        _k2_y = _z0*sin(_s2_phi)
        _s4_phi = phi + _dt * phi_dot
        _k4_x = _z0*cos(_s4_phi)
        _k4_y = _z0*sin(_s4_phi)
        return (theta + _sixth * (theta_dot + 2.0 * (theta_dot + theta_dot) + theta_dot),
            chi + _sixth * (chi_dot + 2.0 * (chi_dot + chi_dot) + chi_dot),
            psi + _sixth * (psi_dot + 2.0 * (psi_dot + psi_dot) + psi_dot),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            x + _sixth * (_k1_x + 2.0 * (_k2_x + _k2_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k2_y) + _k4_y),
            theta_dot,
            chi_dot,
            psi_dot,
            phi_dot)
    return kinematic_rk4_step


def energy(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """T + V on the chart."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z6 = (R*R)*m
    _z7 = (1/2)*_z6
    _z8 = (1/2)*I + _z7
    _z9 = (1/2)*C
    _z0 = (1/2)*J - _z8
    _z3 = (1/2)*J + _z7 + _z9
    _z4 = R*g*m
    _z5 = -I - _z6
    def energy(_state):
        theta, _, _, _, _, _, theta_dot, chi_dot, psi_dot, phi_dot = _state
        _z10 = cos(theta)
        return C*chi_dot*theta_dot + _z10*_z4 + _z3*(theta_dot*theta_dot) + _z5*phi_dot*psi_dot*sin(theta) + _z8*(psi_dot*psi_dot) + _z9*(chi_dot*chi_dot) + (phi_dot*phi_dot)*(_z0*(_z10*_z10) + _z8)
    return energy


def dissipation(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z7 = (R*R)*m
    _z8 = I + _z7
    _z9 = -J + _z8
    _z10 = 2*_z7
    _z0 = -_z8
    _z1 = -_z9
    _z3 = R*g*m
    _z5 = I + _z10
    _z6 = -2*I + 2*J - _z10
    def reduced(_state, _inputs):
        theta, _, _, _, _, _, theta_dot, _, psi_dot, phi_dot = _state
        u_wheel, u_rotor = _inputs
        _z11 = sin(theta)
        _z13 = cos(theta)
        _z14 = _z13*phi_dot
        _z15 = _z14*theta_dot
        _z12 = _z0*_z11
        return ((C + J + _z7, C, 0, 0), (C, C, 0, 0), (0, 0, _z8, _z12), (0, 0, _z12, _z1*(_z13*_z13) + _z8)), (_z0*_z14*psi_dot + _z11*_z13*_z9*(phi_dot*phi_dot) + _z11*_z3, u_rotor, _z15*_z5 + u_wheel, I*_z13*psi_dot*theta_dot + _z11*_z15*_z6)
    return reduced


def linearisation(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _z20 = (R*R)*m
    _z21 = I + _z20
    _z22 = -J + _z21
    _z23 = J + _z20
    _z24 = 1/_z23
    _z25 = C*_z24
    _z26 = C + _z23
    _z27 = 2*_z20
    _z28 = 2*I - 2*J + _z27
    _z29 = -_z24
    _z30 = I + _z27
    _z31 = 1/J
    _z32 = _z21*_z31
    _z1 = -_z22
    _z2 = R*g*m
    _z5 = 1/_z26
    _z6 = -_z21
    _z7 = -_z21*_z25
    _z10 = _z21*_z24
    _z12 = -_z28
    _z14 = -_z30
    _z15 = 2*_z32
    _z16 = 1/_z21
    _z17 = I*_z31
    _z19 = 2*_z31
    def linearisation(_state, _inputs):
        theta, _, _, phi, _, _, theta_dot, _, psi_dot, phi_dot = _state
        u_wheel, _ = _inputs
        _z33 = R*sin(phi)
        _z34 = R*cos(phi)
        _z35 = cos(theta)
        _z36 = sin(theta)
        _z37 = _z36*psi_dot
        _z38 = (phi_dot*phi_dot)
        _z39 = (_z35*_z35)
        _z40 = (_z36*_z36)
        _z42 = _z35*phi_dot
        _z43 = _z35*psi_dot
        _z44 = _z36*_z42
        _z46 = phi_dot*theta_dot
        _z47 = 1/_z35
        _z48 = I*_z43
        _z54 = _z40*_z46
        _z56 = 1/_z39
        _z61 = _z35*theta_dot
        _z41 = _z1*_z38*_z40 + _z2*_z35 + _z21*_z37*phi_dot + _z22*_z38*_z39
        _z45 = _z28*_z44 + _z43*_z6
        _z49 = _z12*_z44
        _z50 = _z30*_z42
        _z51 = _z50*theta_dot + u_wheel
        _z52 = _z36*_z51 + _z48*theta_dot + _z49*theta_dot
        _z53 = _z52/(_z35*_z35*_z35)
        _z55 = -I*_z37*theta_dot + _z12*_z39*_z46 + _z14*_z54 + _z28*_z54 + _z35*_z51
        _z57 = _z32*_z56
        _z58 = _z36*_z57
        _z59 = _z36*_z50 + _z48 + _z49
        _z60 = _z17*_z47*theta_dot
        _z62 = _z30*_z61
        _z63 = _z12*_z36*_z61 + _z36*_z62
        _z64 = _z31*_z56
        return _numpy.array([[0, 0, 0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 1], [0, 0, 0, -_z33*psi_dot, 0, 0, 0, 0, _z34, 0], [0, 0, 0, _z34*psi_dot, 0, 0, 0, 0, _z33, 0], [_z5*(_z25*_z41 + _z41), 0, 0, 0, 0, 0, 0, 0, _z5*(_z42*_z6 + _z42*_z7), _z5*(_z25*_z45 + _z45)], [_z29*_z41, 0, 0, 0, 0, 0, 0, 0, _z10*_z42, _z29*_z45], [_z16*(_z14*_z36*_z46 + _z15*_z40*_z53 + _z32*_z47*_z52 + _z55*_z58), 0, 0, 0, 0, 0, _z16*(_z50 + _z58*_z59), 0, _z36*_z60, _z16*(_z58*_z63 + _z62)], [_z19*_z36*_z53 + _z55*_z64, 0, 0, 0, 0, 0, _z59*_z64, 0, _z60, _z63*_z64]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, _z29], [0, _z24*_z26/C], [_z16*(_z40*_z57 + 1), 0], [_z36*_z64, 0]], dtype=_float)
    return linearisation


def configuration(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """(q, q') of the state x (q' = B(q) s)."""
    R = radius
    def configuration(_state):
        theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot = _state
        _z0 = R*psi_dot
        return _numpy.array([theta, chi, psi, phi, x, y], dtype=_float), _numpy.array([theta_dot, chi_dot, psi_dot, phi_dot, _z0*cos(phi), _z0*sin(phi)], dtype=_float)
    return configuration


def state_from(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        theta, chi, psi, phi, x, y = _coordinates
        theta_dot, chi_dot, psi_dot, phi_dot, _, _ = _velocities
        return _numpy.array([theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot], dtype=_float)
    return state_from


def mass_matrix(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    _z4 = R*m
    _z5 = (R*R)*m
    _z6 = I + _z5
    _z0 = -_z4
    _z2 = J - _z6
    def mass_matrix(_coordinates):
        theta, _, _, phi, _, _ = _coordinates
        _z7 = cos(theta)
        _z10 = cos(phi)
        _z12 = sin(theta)
        _z13 = -I*_z12
        _z8 = _z0*sin(phi)
        _z9 = _z7*_z8
        _z11 = _z10*_z4*_z7
        _z14 = _z0*_z10*_z12
        _z15 = _z12*_z8
        return _numpy.array([[C + J + _z5, C, 0, 0, _z9, _z11], [C, C, 0, 0, 0, 0], [0, 0, I, _z13, 0, 0], [0, 0, _z13, _z2*(_z7*_z7) + _z6, _z14, _z15], [_z9, 0, 0, _z14, m, 0], [_z11, 0, 0, _z15, 0, m]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """A(q) of A(q) q' = 0."""
    R = radius
    def constraint_matrix(_coordinates):
        _, _, _, phi, _, _ = _coordinates
        _z0 = cos(phi)
        _z1 = sin(phi)
        return _numpy.array([[0, 0, -R, 0, _z0, _z1], [0, 0, 0, 0, -_z1, _z0]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z4 = R*m
    _z0 = _z4*g
    _z1 = I - J + (R*R)*m
    _z3 = -_z4
    def velocity_force(_coordinates, _velocities):
        theta, _, _, phi, _, _ = _coordinates
        theta_dot, _, psi_dot, phi_dot, x_dot, y_dot = _velocities
        _z5 = sin(theta)
        _z6 = cos(theta)
        _z7 = _z6*phi_dot
        _z8 = _z5*theta_dot
        _z9 = sin(phi)
        _z12 = cos(phi)
        _z13 = _z12*x_dot
        _z14 = _z9*y_dot
        _z16 = _z5*phi_dot
        _z10 = _z4*_z9*x_dot
        _z11 = _z3*_z7
        _z15 = _z12*_z3*y_dot
        _z17 = _z3*_z6*theta_dot
        return _numpy.array([-I*_z7*psi_dot + _z0*_z5 + _z1*_z5*_z6*(phi_dot*phi_dot) + _z10*_z8 + _z11*_z13 + _z11*_z14 + _z15*_z8, 0, 0, _z10*_z16 + _z13*_z17 + _z14*_z17 + _z15*_z16, 0, 0], dtype=_float)
    return velocity_force


def generalised_forces(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_wheel, u_rotor = _inputs
        return _numpy.array([0, u_rotor, u_wheel, 0, 0, 0], dtype=_float)
    return generalised_forces


def dla_velocity(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    _z9 = (R*R)*m
    _z10 = 1/(C + J + _z9)
    _z11 = 1/(-(C*C)*_z10 + C)
    _z12 = I + _z9
    _z13 = 1/_z12
    _z0 = -C*_z10
    _z1 = -C*_z11
    _z4 = J - _z12
    _z5 = -_z12
    _z8 = R*_z13
    def dla_velocity(_coordinates, _momenta):
        theta, _, _, phi, _, _ = _coordinates
        _p_theta, _p_chi, _p_psi, _p_phi, _p_x, _p_y = _momenta
        _z15 = sin(theta)
        _z16 = cos(phi)
        _z17 = sin(phi)
        _z18 = R*_p_x*_z16 + R*_p_y*_z17 + _p_psi
        _z14 = _p_chi + _p_theta*_z0
        _z19 = (_p_phi + _z15*_z18)/(_z12 + (_z15*_z15)*_z5 + _z4*cos(theta)**2)
        _z20 = _z12*_z15*_z19 + _z18
        _z21 = _z20*_z8
        return [_z10*(_p_theta + _z1*_z14), _z11*_z14, _z13*_z20, _z19, _z16*_z21, _z17*_z21]
    return dla_velocity


def dla_start(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity):
    """(q, p = M(q) q') of the state."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    _z6 = (R*R)*m
    _z7 = I + _z6
    _z8 = R*m
    _z0 = C + J + _z6
    _z1 = J - _z7
    _z3 = -_z6
    _z5 = -_z8
    def dla_start(_state):
        theta, chi, psi, phi, x, y, theta_dot, chi_dot, psi_dot, phi_dot = _state
        _z9 = C*chi_dot
        _z10 = sin(theta)
        _z11 = _z10*phi_dot
        _z12 = sin(phi)
        _z14 = cos(phi)
        _z15 = cos(theta)
        _z18 = _z15*theta_dot
        _z13 = _z10*_z3*psi_dot
        _z16 = _z8*psi_dot
        _z17 = _z11*_z5
        return [theta, chi, psi, phi, x, y], [_z0*theta_dot + _z9, C*theta_dot + _z9, -I*_z11 + I*psi_dot, -I*_z10*psi_dot + (_z12*_z12)*_z13 + _z13*(_z14*_z14) + phi_dot*(_z1*(_z15*_z15) + _z7), _z12*_z18*_z5 + _z14*_z16 + _z14*_z17, _z12*_z16 + _z12*_z17 + _z14*_z18*_z8]
    return dla_start


def dla_step(mass, radius, inertia_axle, inertia_diameter, rotor_inertia, gravity, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    C = rotor_inertia
    g = gravity
    _zv9 = (R*R)*m
    _zv10 = 1/(C + J + _zv9)
    _zv11 = 1/(-(C*C)*_zv10 + C)
    _zv12 = I + _zv9
    _zv13 = 1/_zv12
    _zv0 = -C*_zv10
    _zv1 = -C*_zv11
    _zv4 = J - _zv12
    _zv5 = -_zv12
    _zv8 = R*_zv13
    _zr23 = R*m
    _zr24 = (1/(_dt*_dt))
    _zr25 = (R*R)*m
    _zr26 = I + _zr25
    _zr27 = -J + _zr26
    _zr28 = _zr23*_zr24
    _zr29 = 1/_dt
    _zr30 = _zr29*m
    _zr31 = R*_zr30
    _zr32 = I*_zr29
    _zr1 = _zr23*g
    _zr2 = _zr24*_zr27
    _zr3 = -I*_zr24
    _zr6 = -_zr28
    _zr7 = (1/2)*_dt
    _zr8 = -C*_zr29
    _zr9 = -_zr29*(C + J + _zr25)
    _zr11 = -_zr31
    _zr13 = -_zr32
    _zr16 = -_zr27
    _zr18 = -_zr29
    _zr21 = -_zr30
    _zj8 = 1/_dt
    _zj9 = _zj8*m
    _zj10 = R*_zj9
    _zj11 = I*_zj8
    _zj12 = (R*R)*m
    _zj13 = I + _zj12
    _zj14 = -C*_zj8
    _zj27 = -_zj9
    _zj3 = -_zj10
    _zj5 = -J + _zj13
    _zj6 = -_zj13
    _zp20 = R*m
    _zp21 = (1/(_dt*_dt))
    _zp22 = (R*R)*m
    _zp23 = I + _zp22
    _zp24 = -J + _zp23
    _zp25 = _zp20*_zp21
    _zp26 = 1/_dt
    _zp27 = _zp26*m
    _zp28 = R*_zp27
    _zp29 = I*_zp26
    _zp1 = _zp20*g
    _zp2 = _zp21*_zp24
    _zp3 = -I*_zp21
    _zp6 = -_zp25
    _zp7 = (1/2)*_dt
    _zp8 = C*_zp26
    _zp9 = _zp26*(C + J + _zp22)
    _zp11 = -_zp28
    _zp14 = -_zp29
    _zp16 = -_zp24
    def dla_step(_q0, _p0, _inputs):
        _q0_theta, _q0_chi, _q0_psi, _q0_phi, _q0_x, _q0_y = _q0
        _p_theta, _p_chi, _p_psi, _p_phi, _p_x, _p_y = _p0
        u_wheel, u_rotor = _inputs
        _zv15 = sin(_q0_theta)
        _zv16 = cos(_q0_phi)
        _zv17 = sin(_q0_phi)
        _zv18 = R*_p_x*_zv16 + R*_p_y*_zv17 + _p_psi
        _zv14 = _p_chi + _p_theta*_zv0
        _zv19 = (_p_phi + _zv15*_zv18)/(_zv12 + (_zv15*_zv15)*_zv5 + _zv4*cos(_q0_theta)**2)
        _zv20 = _zv12*_zv15*_zv19 + _zv18
        _zv21 = _zv20*_zv8
        _q1_theta = _q0_theta + _dt * (_zv10*(_p_theta + _zv1*_zv14))
        _q1_chi = _q0_chi + _dt * (_zv11*_zv14)
        _q1_psi = _q0_psi + _dt * (_zv13*_zv20)
        _q1_phi = _q0_phi + _dt * (_zv19)
        _q1_x = _q0_x + _dt * (_zv16*_zv21)
        _q1_y = _q0_y + _dt * (_zv17*_zv21)
        _lam0 = 0.0
        _lam1 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_theta), abs(_p_chi), abs(_p_psi), abs(_p_phi), abs(_p_x), abs(_p_y)))
        _zr33 = sin(_q0_phi)
        _zr0 = (1/2)*_q0_theta
        _zr4 = (1/2)*_q0_phi
        _zr12 = _p_chi + _zr7*u_rotor
        _zr15 = _p_psi + _zr7*u_wheel
        _zr20 = -cos(_q0_phi)
        _zr22 = -_zr33
        _zj28 = -cos(_q0_phi)
        _zj29 = sin(_q0_phi)
        _zj0 = (1/2)*_q0_theta
        _zj1 = (1/2)*_q0_phi
        _zp0 = (1/2)*_q0_theta
        _zp4 = (1/2)*_q0_phi
        _zp12 = _zp7*u_rotor
        _zp15 = _zp7*u_wheel
        _factored = False
        for _ in _range(50):
            _zr35 = -_q0_theta + _q1_theta
            _zr36 = -_q0_x + _q1_x
            _zr43 = -_q0_y + _q1_y
            _zr48 = -_q0_psi + _q1_psi
            _zr49 = -_q0_phi + _q1_phi
            _zr34 = _zr8*(-_q0_chi + _q1_chi)
            _zr37 = (1/2)*_q1_phi + _zr4
            _zr38 = sin(_zr37)
            _zr39 = _zr36*_zr38
            _zr40 = (1/2)*_q1_theta + _zr0
            _zr41 = cos(_zr40)
            _zr42 = _zr31*_zr41
            _zr44 = cos(_zr37)
            _zr45 = _zr43*_zr44
            _zr46 = _zr11*_zr41
            _zr47 = sin(_zr40)
            _zr50 = _zr41*_zr49
            _zr51 = _zr35*_zr47
            _zr52 = _zr28*_zr39
            _zr53 = _zr36*_zr44
            _zr54 = _zr50*_zr6
            _zr55 = _zr38*_zr43
            _zr56 = _zr45*_zr6
            _zr57 = _zr32*_zr47
            _zr58 = _zr31*_zr47
            _zr59 = _zr47*_zr49
            _zr60 = _zr35*_zr41*_zr6
            _zr61 = _zr49*_zr58
            _res0 = _p_theta + _zr34 + _zr35*_zr9 + _zr39*_zr42 + _zr45*_zr46 + _zr7*(_zr1*_zr47 + _zr2*_zr41*_zr47*(_zr49*_zr49) + _zr3*_zr48*_zr50 + _zr51*_zr52 + _zr51*_zr56 + _zr53*_zr54 + _zr54*_zr55)
            _res1 = _zr12 + _zr34 + _zr35*_zr8
            _res2 = R*_lam0 + _zr13*_zr48 + _zr15 + _zr49*_zr57
            _res3 = _p_phi + _zr18*_zr49*(_zr16*(_zr41*_zr41) + _zr26) + _zr48*_zr57 + _zr53*_zr58 + _zr55*_zr58 + _zr7*(_zr52*_zr59 + _zr53*_zr60 + _zr55*_zr60 + _zr56*_zr59)
            _res4 = _lam0*_zr20 + _lam1*_zr33 + _p_x + _zr21*_zr36 + _zr35*_zr38*_zr42 + _zr44*_zr61
            _res5 = _lam0*_zr22 + _lam1*_zr20 + _p_y + _zr21*_zr43 + _zr35*_zr44*_zr46 + _zr38*_zr61
            _res6 = -R*_zr48 + _zr53 + _zr55
            _res7 = -_zr39 + _zr43*_zr44
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3), abs(_res4), abs(_res5), abs(_res6), abs(_res7)) < _tolerance:
                break
            if not _factored:
                _zj15 = (1/2)*_q1_theta + _zj0
                _zj16 = cos(_zj15)
                _zj17 = (1/2)*_q1_phi + _zj1
                _zj18 = sin(_zj17)
                _zj19 = _zj10*_zj18
                _zj20 = _zj16*_zj19
                _zj21 = cos(_zj17)
                _zj22 = _zj16*_zj21*_zj3
                _zj23 = sin(_zj15)
                _zj24 = _zj11*_zj23
                _zj25 = _zj10*_zj21*_zj23
                _zj26 = _zj19*_zj23
                _jac0_0 = _zj8*(-C - J - _zj12)
                _jac0_1 = _zj14
                _jac0_4 = _zj20
                _jac0_5 = _zj22
                _jac1_0 = _zj14
                _jac1_1 = _zj14
                _jac2_2 = -_zj11
                _jac2_3 = _zj24
                _jac2_6 = R
                _jac3_2 = _zj24
                _jac3_3 = _zj8*((_zj16*_zj16)*_zj5 + _zj6)
                _jac3_4 = _zj25
                _jac3_5 = _zj26
                _jac4_0 = _zj20
                _jac4_3 = _zj25
                _jac4_4 = _zj27
                _jac4_6 = _zj28
                _jac4_7 = _zj29
                _jac5_0 = _zj22
                _jac5_3 = _zj26
                _jac5_5 = _zj27
                _jac5_6 = -_zj29
                _jac5_7 = _zj28
                _jac6_2 = -R
                _jac6_4 = _zj21
                _jac6_5 = _zj18
                _jac7_4 = -_zj18
                _jac7_5 = _zj21
                _low1_0 = _jac1_0 / _jac0_0
                _jac1_1 = _jac1_1 - _low1_0 * _jac0_1
                _jac1_4 = - _low1_0 * _jac0_4
                _jac1_5 = - _low1_0 * _jac0_5
                _low4_0 = _jac4_0 / _jac0_0
                _jac4_1 = - _low4_0 * _jac0_1
                _jac4_4 = _jac4_4 - _low4_0 * _jac0_4
                _jac4_5 = - _low4_0 * _jac0_5
                _low5_0 = _jac5_0 / _jac0_0
                _jac5_1 = - _low5_0 * _jac0_1
                _jac5_4 = - _low5_0 * _jac0_4
                _jac5_5 = _jac5_5 - _low5_0 * _jac0_5
                _low4_1 = _jac4_1 / _jac1_1
                _jac4_4 = _jac4_4 - _low4_1 * _jac1_4
                _jac4_5 = _jac4_5 - _low4_1 * _jac1_5
                _low5_1 = _jac5_1 / _jac1_1
                _jac5_4 = _jac5_4 - _low5_1 * _jac1_4
                _jac5_5 = _jac5_5 - _low5_1 * _jac1_5
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _jac3_6 = - _low3_2 * _jac2_6
                _low6_2 = _jac6_2 / _jac2_2
                _jac6_3 = - _low6_2 * _jac2_3
                _jac6_6 = - _low6_2 * _jac2_6
                _low4_3 = _jac4_3 / _jac3_3
                _jac4_4 = _jac4_4 - _low4_3 * _jac3_4
                _jac4_5 = _jac4_5 - _low4_3 * _jac3_5
                _jac4_6 = _jac4_6 - _low4_3 * _jac3_6
                _low5_3 = _jac5_3 / _jac3_3
                _jac5_4 = _jac5_4 - _low5_3 * _jac3_4
                _jac5_5 = _jac5_5 - _low5_3 * _jac3_5
                _jac5_6 = _jac5_6 - _low5_3 * _jac3_6
                _low6_3 = _jac6_3 / _jac3_3
                _jac6_4 = _jac6_4 - _low6_3 * _jac3_4
                _jac6_5 = _jac6_5 - _low6_3 * _jac3_5
                _jac6_6 = _jac6_6 - _low6_3 * _jac3_6
                _low5_4 = _jac5_4 / _jac4_4
                _jac5_5 = _jac5_5 - _low5_4 * _jac4_5
                _jac5_6 = _jac5_6 - _low5_4 * _jac4_6
                _jac5_7 = _jac5_7 - _low5_4 * _jac4_7
                _low6_4 = _jac6_4 / _jac4_4
                _jac6_5 = _jac6_5 - _low6_4 * _jac4_5
                _jac6_6 = _jac6_6 - _low6_4 * _jac4_6
                _jac6_7 = - _low6_4 * _jac4_7
                _low7_4 = _jac7_4 / _jac4_4
                _jac7_5 = _jac7_5 - _low7_4 * _jac4_5
                _jac7_6 = - _low7_4 * _jac4_6
                _jac7_7 = - _low7_4 * _jac4_7
                _low6_5 = _jac6_5 / _jac5_5
                _jac6_6 = _jac6_6 - _low6_5 * _jac5_6
                _jac6_7 = _jac6_7 - _low6_5 * _jac5_7
                _low7_5 = _jac7_5 / _jac5_5
                _jac7_6 = _jac7_6 - _low7_5 * _jac5_6
                _jac7_7 = _jac7_7 - _low7_5 * _jac5_7
                _low7_6 = _jac7_6 / _jac6_6
                _jac7_7 = _jac7_7 - _low7_6 * _jac6_7
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor4 = -_res4
            _cor5 = -_res5
            _cor6 = -_res6
            _cor7 = -_res7
            _cor1 -= _low1_0 * _cor0
            _cor4 -= _low4_0 * _cor0
            _cor5 -= _low5_0 * _cor0
            _cor4 -= _low4_1 * _cor1
            _cor5 -= _low5_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor6 -= _low6_2 * _cor2
            _cor4 -= _low4_3 * _cor3
            _cor5 -= _low5_3 * _cor3
            _cor6 -= _low6_3 * _cor3
            _cor5 -= _low5_4 * _cor4
            _cor6 -= _low6_4 * _cor4
            _cor7 -= _low7_4 * _cor4
            _cor6 -= _low6_5 * _cor5
            _cor7 -= _low7_5 * _cor5
            _cor7 -= _low7_6 * _cor6
            _cor7 = _cor7 / _jac7_7
            _cor6 = (_cor6 - _jac6_7 * _cor7) / _jac6_6
            _cor5 = (_cor5 - _jac5_6 * _cor6 - _jac5_7 * _cor7) / _jac5_5
            _cor4 = (_cor4 - _jac4_5 * _cor5 - _jac4_6 * _cor6 - _jac4_7 * _cor7) / _jac4_4
            _cor3 = (_cor3 - _jac3_4 * _cor4 - _jac3_5 * _cor5 - _jac3_6 * _cor6) / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3 - _jac2_6 * _cor6) / _jac2_2
            _cor1 = (_cor1 - _jac1_4 * _cor4 - _jac1_5 * _cor5) / _jac1_1
            _cor0 = (_cor0 - _jac0_1 * _cor1 - _jac0_4 * _cor4 - _jac0_5 * _cor5) / _jac0_0
            _q1_theta += _cor0
            _q1_chi += _cor1
            _q1_psi += _cor2
            _q1_phi += _cor3
            _q1_x += _cor4
            _q1_y += _cor5
            _lam0 += _cor6
            _lam1 += _cor7
        _zp31 = -_q0_theta + _q1_theta
        _zp32 = -_q0_y + _q1_y
        _zp39 = -_q0_x + _q1_x
        _zp44 = -_q0_psi + _q1_psi
        _zp45 = -_q0_phi + _q1_phi
        _zp30 = _zp8*(-_q0_chi + _q1_chi)
        _zp33 = (1/2)*_q1_phi + _zp4
        _zp34 = cos(_zp33)
        _zp35 = _zp32*_zp34
        _zp36 = (1/2)*_q1_theta + _zp0
        _zp37 = cos(_zp36)
        _zp38 = _zp28*_zp37
        _zp40 = _zp11*_zp39
        _zp41 = sin(_zp33)
        _zp42 = _zp37*_zp41
        _zp43 = sin(_zp36)
        _zp46 = _zp37*_zp45
        _zp47 = _zp41*_zp43
        _zp48 = _zp25*_zp39*_zp47
        _zp49 = _zp46*_zp6
        _zp50 = _zp35*_zp43*_zp6
        _zp51 = _zp14*_zp43
        _zp52 = _zp34*_zp43
        _zp53 = _zp11*_zp47
        _zp54 = _zp31*_zp34
        _zp55 = _zp31*_zp42
        return [_q1_theta, _q1_chi, _q1_psi, _q1_phi, _q1_x, _q1_y], [_zp30 + _zp31*_zp9 + _zp35*_zp38 + _zp40*_zp42 + _zp7*(_zp1*_zp43 + _zp2*_zp37*_zp43*(_zp45*_zp45) + _zp3*_zp44*_zp46 + _zp31*_zp48 + _zp31*_zp50 + _zp32*_zp41*_zp49 + _zp34*_zp39*_zp49), _zp12 + _zp30 + _zp31*_zp8, _zp15 + _zp29*_zp44 + _zp45*_zp51, _zp26*_zp45*(_zp16*(_zp37*_zp37) + _zp23) + _zp32*_zp53 + _zp40*_zp52 + _zp44*_zp51 + _zp7*(_zp32*_zp55*_zp6 + _zp37*_zp39*_zp54*_zp6 + _zp45*_zp48 + _zp45*_zp50), _zp11*_zp45*_zp52 + _zp11*_zp55 + _zp27*_zp39, _zp27*_zp32 + _zp38*_zp54 + _zp45*_zp53]
    return dla_step
