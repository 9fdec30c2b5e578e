"""The falling rolling disk (Bloch §1.5).

Generated from the declaration 'falling_disk' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'theta', 'phi', 'psi', 'theta_dot', 'phi_dot', 'psi_dot'),
inputs ('steer', 'wheel'); each function takes the parameters
('mass', 'radius', 'inertia_axle', 'inertia_diameter', 'gravity') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, radius, inertia_axle, inertia_diameter, gravity):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z11 = (R*R)*m
    _z12 = I + _z11
    _z13 = -J + _z12
    _z14 = 2*_z11
    _z15 = 1/J
    _z0 = R*g*m
    _z2 = -_z12
    _z3 = 1/(J + _z11)
    _z4 = -_z13
    _z6 = I + _z14
    _z7 = -2*I + 2*J - _z14
    _z9 = -_z15
    _z10 = -_z15/_z12
    def rates(_state, _inputs):
        _, _, theta, phi, _, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _z16 = R*psi_dot
        _z17 = sin(theta)
        _z18 = cos(theta)
        _z19 = _z18*psi_dot
        _z20 = _z17*_z18
        _z21 = (_z18*_z18)
        _z23 = phi_dot*theta_dot
        _z22 = 1/(_z12 + _z21*_z4)
        _z24 = I*_z19*theta_dot + _z20*_z23*_z7 + u_steer
        _z25 = (_z12*_z17*_z22*_z24 + _z18*_z23*_z6 + u_wheel)*(I*_z21 - J*_z21 + _z11*_z21 + _z2)/_z21
        return (_z16*cos(phi), _z16*sin(phi), theta_dot, phi_dot, psi_dot, _z3*(_z0*_z17 + _z13*_z20*(phi_dot*phi_dot) + _z19*_z2*phi_dot), _z22*(_z17*_z25*_z9 + _z24), _z10*_z25)
    return rates


def rates_batch(mass, radius, inertia_axle, inertia_diameter, gravity):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z11 = R**2*m
    _z12 = I + _z11
    _z13 = -J + _z12
    _z14 = 2*_z11
    _z15 = J**(-1.0)
    _z0 = R*g*m
    _z2 = -_z12
    _z3 = (J + _z11)**(-1.0)
    _z4 = -_z13
    _z6 = I + _z14
    _z7 = -2*I + 2*J - _z14
    _z9 = -_z15
    _z10 = -_z15/_z12
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, theta, phi, _, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _z16 = R*psi_dot
        _z17 = _numpy.sin(theta)
        _z18 = _numpy.cos(theta)
        _z19 = _z18*psi_dot
        _z20 = _z17*_z18
        _z21 = _z18**2
        _z23 = phi_dot*theta_dot
        _z22 = (_z12 + _z21*_z4)**(-1.0)
        _z24 = I*_z19*theta_dot + _z20*_z23*_z7 + u_steer
        _z25 = (_z12*_z17*_z22*_z24 + _z18*_z23*_z6 + u_wheel)*(I*_z21 - J*_z21 + _z11*_z21 + _z2)/_z21
        return (_z16*_numpy.cos(phi), _z16*_numpy.sin(phi), theta_dot, phi_dot, psi_dot, _z3*(_z0*_z17 + _z13*_z20*phi_dot**2 + _z19*_z2*phi_dot), _z22*(_z17*_z25*_z9 + _z24), _z10*_z25)
    return rates_batch


def rk4_step(mass, radius, inertia_axle, inertia_diameter, gravity, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z11 = (R*R)*m
    _z12 = I + _z11
    _z13 = -J + _z12
    _z14 = 2*_z11
    _z15 = 1/J
    _z0 = R*g*m
    _z2 = -_z12
    _z3 = 1/(J + _z11)
    _z4 = -_z13
    _z6 = I + _z14
    _z7 = -2*I + 2*J - _z14
    _z9 = -_z15
    _z10 = -_z15/_z12
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _z16 = R*psi_dot
        _z17 = sin(theta)
        _z18 = cos(theta)
        _z19 = _z18*psi_dot
        _z20 = _z17*_z18
        _z21 = (_z18*_z18)
        _z23 = phi_dot*theta_dot
        _z22 = 1/(_z12 + _z21*_z4)
        _z24 = I*_z19*theta_dot + _z20*_z23*_z7 + u_steer
        _z25 = (_z12*_z17*_z22*_z24 + _z18*_z23*_z6 + u_wheel)*(I*_z21 - J*_z21 + _z11*_z21 + _z2)/_z21
        _k1_x = _z16*cos(phi)
        _k1_y = _z16*sin(phi)
        _k1_theta_dot = _z3*(_z0*_z17 + _z13*_z20*(phi_dot*phi_dot) + _z19*_z2*phi_dot)
        _k1_phi_dot = _z22*(_z17*_z25*_z9 + _z24)
        _k1_psi_dot = _z10*_z25
        _s2_theta = theta + _half * theta_dot
        _s2_phi = phi + _half * phi_dot
        _s2_theta_dot = theta_dot + _half * _k1_theta_dot
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _s2_psi_dot = psi_dot + _half * _k1_psi_dot
        _z16_2 = R*_s2_psi_dot
        _z17_2 = sin(_s2_theta)
        _z18_2 = cos(_s2_theta)
        _z19_2 = _s2_psi_dot*_z18_2
        _z20_2 = _z17_2*_z18_2
        _z21_2 = (_z18_2*_z18_2)
        _z23_2 = _s2_phi_dot*_s2_theta_dot
        _z22_2 = 1/(_z12 + _z21_2*_z4)
        _z24_2 = I*_s2_theta_dot*_z19_2 + _z20_2*_z23_2*_z7 + u_steer
        _z25_2 = (_z12*_z17_2*_z22_2*_z24_2 + _z18_2*_z23_2*_z6 + u_wheel)*(I*_z21_2 - J*_z21_2 + _z11*_z21_2 + _z2)/_z21_2
        _k2_x = _z16_2*cos(_s2_phi)
        _k2_y = _z16_2*sin(_s2_phi)
        _k2_theta_dot = _z3*((_s2_phi_dot*_s2_phi_dot)*_z13*_z20_2 + _s2_phi_dot*_z19_2*_z2 + _z0*_z17_2)
        _k2_phi_dot = _z22_2*(_z17_2*_z25_2*_z9 + _z24_2)
        _k2_psi_dot = _z10*_z25_2
        _s3_theta = theta + _half * _s2_theta_dot
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_theta_dot = theta_dot + _half * _k2_theta_dot
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _s3_psi_dot = psi_dot + _half * _k2_psi_dot
        _z16_3 = R*_s3_psi_dot
        _z17_3 = sin(_s3_theta)
        _z18_3 = cos(_s3_theta)
        _z19_3 = _s3_psi_dot*_z18_3
        _z20_3 = _z17_3*_z18_3
        _z21_3 = (_z18_3*_z18_3)
        _z23_3 = _s3_phi_dot*_s3_theta_dot
        _z22_3 = 1/(_z12 + _z21_3*_z4)
        _z24_3 = I*_s3_theta_dot*_z19_3 + _z20_3*_z23_3*_z7 + u_steer
        _z25_3 = (_z12*_z17_3*_z22_3*_z24_3 + _z18_3*_z23_3*_z6 + u_wheel)*(I*_z21_3 - J*_z21_3 + _z11*_z21_3 + _z2)/_z21_3
        _k3_x = _z16_3*cos(_s3_phi)
        _k3_y = _z16_3*sin(_s3_phi)
        _k3_theta_dot = _z3*((_s3_phi_dot*_s3_phi_dot)*_z13*_z20_3 + _s3_phi_dot*_z19_3*_z2 + _z0*_z17_3)
        _k3_phi_dot = _z22_3*(_z17_3*_z25_3*_z9 + _z24_3)
        _k3_psi_dot = _z10*_z25_3
        _s4_theta = theta + _dt * _s3_theta_dot
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_theta_dot = theta_dot + _dt * _k3_theta_dot
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _s4_psi_dot = psi_dot + _dt * _k3_psi_dot
        _z16_4 = R*_s4_psi_dot
        _z17_4 = sin(_s4_theta)
        _z18_4 = cos(_s4_theta)
        _z19_4 = _s4_psi_dot*_z18_4
        _z20_4 = _z17_4*_z18_4
        _z21_4 = (_z18_4*_z18_4)
        _z23_4 = _s4_phi_dot*_s4_theta_dot
        _z22_4 = 1/(_z12 + _z21_4*_z4)
        _z24_4 = I*_s4_theta_dot*_z19_4 + _z20_4*_z23_4*_z7 + u_steer
        _z25_4 = (_z12*_z17_4*_z22_4*_z24_4 + _z18_4*_z23_4*_z6 + u_wheel)*(I*_z21_4 - J*_z21_4 + _z11*_z21_4 + _z2)/_z21_4
        _k4_x = _z16_4*cos(_s4_phi)
        _k4_y = _z16_4*sin(_s4_phi)
        _k4_theta_dot = _z3*((_s4_phi_dot*_s4_phi_dot)*_z13*_z20_4 + _s4_phi_dot*_z19_4*_z2 + _z0*_z17_4)
        _k4_phi_dot = _z22_4*(_z17_4*_z25_4*_z9 + _z24_4)
        _k4_psi_dot = _z10*_z25_4
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (theta_dot + 2.0 * (_s2_theta_dot + _s3_theta_dot) + _s4_theta_dot),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            psi + _sixth * (psi_dot + 2.0 * (_s2_psi_dot + _s3_psi_dot) + _s4_psi_dot),
            theta_dot + _sixth * (_k1_theta_dot + 2.0 * (_k2_theta_dot + _k3_theta_dot) + _k4_theta_dot),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot),
            psi_dot + _sixth * (_k1_psi_dot + 2.0 * (_k2_psi_dot + _k3_psi_dot) + _k4_psi_dot))
    return rk4_step


def dopri5_pair(mass, radius, inertia_axle, inertia_diameter, gravity, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z11 = (R*R)*m
    _z12 = I + _z11
    _z13 = -J + _z12
    _z14 = 2*_z11
    _z15 = 1/J
    _z0 = R*g*m
    _z2 = -_z12
    _z3 = 1/(J + _z11)
    _z4 = -_z13
    _z6 = I + _z14
    _z7 = -2*I + 2*J - _z14
    _z9 = -_z15
    _z10 = -_z15/_z12
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _k1_x, _k1_y, _k1_theta, _k1_phi, _k1_psi, _k1_theta_dot, _k1_phi_dot, _k1_psi_dot = _rates
        _s2_theta = theta + _h * (0.2 * _k1_theta)
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_theta_dot = theta_dot + _h * (0.2 * _k1_theta_dot)
        _s2_phi_dot = phi_dot + _h * (0.2 * _k1_phi_dot)
        _s2_psi_dot = psi_dot + _h * (0.2 * _k1_psi_dot)
        _z16_2 = R*_s2_psi_dot
        _z17_2 = sin(_s2_theta)
        _z18_2 = cos(_s2_theta)
        _z19_2 = _s2_psi_dot*_z18_2
        _z20_2 = _z17_2*_z18_2
        _z21_2 = (_z18_2*_z18_2)
        _z23_2 = _s2_phi_dot*_s2_theta_dot
        _z22_2 = 1/(_z12 + _z21_2*_z4)
        _z24_2 = I*_s2_theta_dot*_z19_2 + _z20_2*_z23_2*_z7 + u_steer
        _z25_2 = (_z12*_z17_2*_z22_2*_z24_2 + _z18_2*_z23_2*_z6 + u_wheel)*(I*_z21_2 - J*_z21_2 + _z11*_z21_2 + _z2)/_z21_2
        _k2_x = _z16_2*cos(_s2_phi)
        _k2_y = _z16_2*sin(_s2_phi)
        _k2_theta_dot = _z3*((_s2_phi_dot*_s2_phi_dot)*_z13*_z20_2 + _s2_phi_dot*_z19_2*_z2 + _z0*_z17_2)
        _k2_phi_dot = _z22_2*(_z17_2*_z25_2*_z9 + _z24_2)
        _k2_psi_dot = _z10*_z25_2
        _s3_theta = theta + _h * (0.075 * _k1_theta + 0.225 * _s2_theta_dot)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_theta_dot = theta_dot + _h * (0.075 * _k1_theta_dot + 0.225 * _k2_theta_dot)
        _s3_phi_dot = phi_dot + _h * (0.075 * _k1_phi_dot + 0.225 * _k2_phi_dot)
        _s3_psi_dot = psi_dot + _h * (0.075 * _k1_psi_dot + 0.225 * _k2_psi_dot)
        _z16_3 = R*_s3_psi_dot
        _z17_3 = sin(_s3_theta)
        _z18_3 = cos(_s3_theta)
        _z19_3 = _s3_psi_dot*_z18_3
        _z20_3 = _z17_3*_z18_3
        _z21_3 = (_z18_3*_z18_3)
        _z23_3 = _s3_phi_dot*_s3_theta_dot
        _z22_3 = 1/(_z12 + _z21_3*_z4)
        _z24_3 = I*_s3_theta_dot*_z19_3 + _z20_3*_z23_3*_z7 + u_steer
        _z25_3 = (_z12*_z17_3*_z22_3*_z24_3 + _z18_3*_z23_3*_z6 + u_wheel)*(I*_z21_3 - J*_z21_3 + _z11*_z21_3 + _z2)/_z21_3
        _k3_x = _z16_3*cos(_s3_phi)
        _k3_y = _z16_3*sin(_s3_phi)
        _k3_theta_dot = _z3*((_s3_phi_dot*_s3_phi_dot)*_z13*_z20_3 + _s3_phi_dot*_z19_3*_z2 + _z0*_z17_3)
        _k3_phi_dot = _z22_3*(_z17_3*_z25_3*_z9 + _z24_3)
        _k3_psi_dot = _z10*_z25_3
        _s4_theta = theta + _h * (0.9777777777777777 * _k1_theta + -3.7333333333333334 * _s2_theta_dot + 3.5555555555555554 * _s3_theta_dot)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_theta_dot = theta_dot + _h * (0.9777777777777777 * _k1_theta_dot + -3.7333333333333334 * _k2_theta_dot + 3.5555555555555554 * _k3_theta_dot)
        _s4_phi_dot = phi_dot + _h * (0.9777777777777777 * _k1_phi_dot + -3.7333333333333334 * _k2_phi_dot + 3.5555555555555554 * _k3_phi_dot)
        _s4_psi_dot = psi_dot + _h * (0.9777777777777777 * _k1_psi_dot + -3.7333333333333334 * _k2_psi_dot + 3.5555555555555554 * _k3_psi_dot)
        _z16_4 = R*_s4_psi_dot
        _z17_4 = sin(_s4_theta)
        _z18_4 = cos(_s4_theta)
        _z19_4 = _s4_psi_dot*_z18_4
        _z20_4 = _z17_4*_z18_4
        _z21_4 = (_z18_4*_z18_4)
        _z23_4 = _s4_phi_dot*_s4_theta_dot
        _z22_4 = 1/(_z12 + _z21_4*_z4)
        _z24_4 = I*_s4_theta_dot*_z19_4 + _z20_4*_z23_4*_z7 + u_steer
        _z25_4 = (_z12*_z17_4*_z22_4*_z24_4 + _z18_4*_z23_4*_z6 + u_wheel)*(I*_z21_4 - J*_z21_4 + _z11*_z21_4 + _z2)/_z21_4
        _k4_x = _z16_4*cos(_s4_phi)
        _k4_y = _z16_4*sin(_s4_phi)
        _k4_theta_dot = _z3*((_s4_phi_dot*_s4_phi_dot)*_z13*_z20_4 + _s4_phi_dot*_z19_4*_z2 + _z0*_z17_4)
        _k4_phi_dot = _z22_4*(_z17_4*_z25_4*_z9 + _z24_4)
        _k4_psi_dot = _z10*_z25_4
        _s5_theta = theta + _h * (2.9525986892242035 * _k1_theta + -11.595793324188385 * _s2_theta_dot + 9.822892851699436 * _s3_theta_dot + -0.2908093278463649 * _s4_theta_dot)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_theta_dot = theta_dot + _h * (2.9525986892242035 * _k1_theta_dot + -11.595793324188385 * _k2_theta_dot + 9.822892851699436 * _k3_theta_dot + -0.2908093278463649 * _k4_theta_dot)
        _s5_phi_dot = phi_dot + _h * (2.9525986892242035 * _k1_phi_dot + -11.595793324188385 * _k2_phi_dot + 9.822892851699436 * _k3_phi_dot + -0.2908093278463649 * _k4_phi_dot)
        _s5_psi_dot = psi_dot + _h * (2.9525986892242035 * _k1_psi_dot + -11.595793324188385 * _k2_psi_dot + 9.822892851699436 * _k3_psi_dot + -0.2908093278463649 * _k4_psi_dot)
        _z16_5 = R*_s5_psi_dot
        _z17_5 = sin(_s5_theta)
        _z18_5 = cos(_s5_theta)
        _z19_5 = _s5_psi_dot*_z18_5
        _z20_5 = _z17_5*_z18_5
        _z21_5 = (_z18_5*_z18_5)
        _z23_5 = _s5_phi_dot*_s5_theta_dot
        _z22_5 = 1/(_z12 + _z21_5*_z4)
        _z24_5 = I*_s5_theta_dot*_z19_5 + _z20_5*_z23_5*_z7 + u_steer
        _z25_5 = (_z12*_z17_5*_z22_5*_z24_5 + _z18_5*_z23_5*_z6 + u_wheel)*(I*_z21_5 - J*_z21_5 + _z11*_z21_5 + _z2)/_z21_5
        _k5_x = _z16_5*cos(_s5_phi)
        _k5_y = _z16_5*sin(_s5_phi)
        _k5_theta_dot = _z3*((_s5_phi_dot*_s5_phi_dot)*_z13*_z20_5 + _s5_phi_dot*_z19_5*_z2 + _z0*_z17_5)
        _k5_phi_dot = _z22_5*(_z17_5*_z25_5*_z9 + _z24_5)
        _k5_psi_dot = _z10*_z25_5
        _s6_theta = theta + _h * (2.8462752525252526 * _k1_theta + -10.757575757575758 * _s2_theta_dot + 8.906422717743473 * _s3_theta_dot + 0.2784090909090909 * _s4_theta_dot + -0.2735313036020583 * _s5_theta_dot)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_theta_dot = theta_dot + _h * (2.8462752525252526 * _k1_theta_dot + -10.757575757575758 * _k2_theta_dot + 8.906422717743473 * _k3_theta_dot + 0.2784090909090909 * _k4_theta_dot + -0.2735313036020583 * _k5_theta_dot)
        _s6_phi_dot = phi_dot + _h * (2.8462752525252526 * _k1_phi_dot + -10.757575757575758 * _k2_phi_dot + 8.906422717743473 * _k3_phi_dot + 0.2784090909090909 * _k4_phi_dot + -0.2735313036020583 * _k5_phi_dot)
        _s6_psi_dot = psi_dot + _h * (2.8462752525252526 * _k1_psi_dot + -10.757575757575758 * _k2_psi_dot + 8.906422717743473 * _k3_psi_dot + 0.2784090909090909 * _k4_psi_dot + -0.2735313036020583 * _k5_psi_dot)
        _z16_6 = R*_s6_psi_dot
        _z17_6 = sin(_s6_theta)
        _z18_6 = cos(_s6_theta)
        _z19_6 = _s6_psi_dot*_z18_6
        _z20_6 = _z17_6*_z18_6
        _z21_6 = (_z18_6*_z18_6)
        _z23_6 = _s6_phi_dot*_s6_theta_dot
        _z22_6 = 1/(_z12 + _z21_6*_z4)
        _z24_6 = I*_s6_theta_dot*_z19_6 + _z20_6*_z23_6*_z7 + u_steer
        _z25_6 = (_z12*_z17_6*_z22_6*_z24_6 + _z18_6*_z23_6*_z6 + u_wheel)*(I*_z21_6 - J*_z21_6 + _z11*_z21_6 + _z2)/_z21_6
        _k6_x = _z16_6*cos(_s6_phi)
        _k6_y = _z16_6*sin(_s6_phi)
        _k6_theta_dot = _z3*((_s6_phi_dot*_s6_phi_dot)*_z13*_z20_6 + _s6_phi_dot*_z19_6*_z2 + _z0*_z17_6)
        _k6_phi_dot = _z22_6*(_z17_6*_z25_6*_z9 + _z24_6)
        _k6_psi_dot = _z10*_z25_6
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _s3_theta_dot + 0.6510416666666666 * _s4_theta_dot + -0.322376179245283 * _s5_theta_dot + 0.13095238095238096 * _s6_theta_dot)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_theta_dot = theta_dot + _h * (0.09114583333333333 * _k1_theta_dot + 0.44923629829290207 * _k3_theta_dot + 0.6510416666666666 * _k4_theta_dot + -0.322376179245283 * _k5_theta_dot + 0.13095238095238096 * _k6_theta_dot)
        _new_phi_dot = phi_dot + _h * (0.09114583333333333 * _k1_phi_dot + 0.44923629829290207 * _k3_phi_dot + 0.6510416666666666 * _k4_phi_dot + -0.322376179245283 * _k5_phi_dot + 0.13095238095238096 * _k6_phi_dot)
        _new_psi_dot = psi_dot + _h * (0.09114583333333333 * _k1_psi_dot + 0.44923629829290207 * _k3_psi_dot + 0.6510416666666666 * _k4_psi_dot + -0.322376179245283 * _k5_psi_dot + 0.13095238095238096 * _k6_psi_dot)
        _z16_7 = R*_new_psi_dot
        _z17_7 = sin(_new_theta)
        _z18_7 = cos(_new_theta)
        _z19_7 = _new_psi_dot*_z18_7
        _z20_7 = _z17_7*_z18_7
        _z21_7 = (_z18_7*_z18_7)
        _z23_7 = _new_phi_dot*_new_theta_dot
        _z22_7 = 1/(_z12 + _z21_7*_z4)
        _z24_7 = I*_new_theta_dot*_z19_7 + _z20_7*_z23_7*_z7 + u_steer
        _z25_7 = (_z12*_z17_7*_z22_7*_z24_7 + _z18_7*_z23_7*_z6 + u_wheel)*(I*_z21_7 - J*_z21_7 + _z11*_z21_7 + _z2)/_z21_7
        _k7_x = _z16_7*cos(_new_phi)
        _k7_y = _z16_7*sin(_new_phi)
        _k7_theta_dot = _z3*((_new_phi_dot*_new_phi_dot)*_z13*_z20_7 + _new_phi_dot*_z19_7*_z2 + _z0*_z17_7)
        _k7_phi_dot = _z22_7*(_z17_7*_z25_7*_z9 + _z24_7)
        _k7_psi_dot = _z10*_z25_7
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _new_psi = psi + _h * (0.09114583333333333 * _k1_psi + 0.44923629829290207 * _s3_psi_dot + 0.6510416666666666 * _s4_psi_dot + -0.322376179245283 * _s5_psi_dot + 0.13095238095238096 * _s6_psi_dot)
        _total = 0.0
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _k3_x + 0.03697916666666667 * _k4_x + -0.05086379716981132 * _k5_x + 0.0419047619047619 * _k6_x + -0.025 * _k7_x)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _k3_y + 0.03697916666666667 * _k4_y + -0.05086379716981132 * _k5_y + 0.0419047619047619 * _k6_y + -0.025 * _k7_y)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_theta = _h * (0.0012326388888888888 * _k1_theta + -0.0042527702905061394 * _s3_theta_dot + 0.03697916666666667 * _s4_theta_dot + -0.05086379716981132 * _s5_theta_dot + 0.0419047619047619 * _s6_theta_dot + -0.025 * _new_theta_dot)
        _scaled = _e_theta / (_atol + _rtol * _max(abs(theta), abs(_new_theta)))
        _total += _scaled * _scaled
        _e_phi = _h * (0.0012326388888888888 * _k1_phi + -0.0042527702905061394 * _s3_phi_dot + 0.03697916666666667 * _s4_phi_dot + -0.05086379716981132 * _s5_phi_dot + 0.0419047619047619 * _s6_phi_dot + -0.025 * _new_phi_dot)
        _scaled = _e_phi / (_atol + _rtol * _max(abs(phi), abs(_new_phi)))
        _total += _scaled * _scaled
        _e_psi = _h * (0.0012326388888888888 * _k1_psi + -0.0042527702905061394 * _s3_psi_dot + 0.03697916666666667 * _s4_psi_dot + -0.05086379716981132 * _s5_psi_dot + 0.0419047619047619 * _s6_psi_dot + -0.025 * _new_psi_dot)
        _scaled = _e_psi / (_atol + _rtol * _max(abs(psi), abs(_new_psi)))
        _total += _scaled * _scaled
        _e_theta_dot = _h * (0.0012326388888888888 * _k1_theta_dot + -0.0042527702905061394 * _k3_theta_dot + 0.03697916666666667 * _k4_theta_dot + -0.05086379716981132 * _k5_theta_dot + 0.0419047619047619 * _k6_theta_dot + -0.025 * _k7_theta_dot)
        _scaled = _e_theta_dot / (_atol + _rtol * _max(abs(theta_dot), abs(_new_theta_dot)))
        _total += _scaled * _scaled
        _e_phi_dot = _h * (0.0012326388888888888 * _k1_phi_dot + -0.0042527702905061394 * _k3_phi_dot + 0.03697916666666667 * _k4_phi_dot + -0.05086379716981132 * _k5_phi_dot + 0.0419047619047619 * _k6_phi_dot + -0.025 * _k7_phi_dot)
        _scaled = _e_phi_dot / (_atol + _rtol * _max(abs(phi_dot), abs(_new_phi_dot)))
        _total += _scaled * _scaled
        _e_psi_dot = _h * (0.0012326388888888888 * _k1_psi_dot + -0.0042527702905061394 * _k3_psi_dot + 0.03697916666666667 * _k4_psi_dot + -0.05086379716981132 * _k5_psi_dot + 0.0419047619047619 * _k6_psi_dot + -0.025 * _k7_psi_dot)
        _scaled = _e_psi_dot / (_atol + _rtol * _max(abs(psi_dot), abs(_new_psi_dot)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_theta, _new_phi, _new_psi, _new_theta_dot, _new_phi_dot, _new_psi_dot), (_k7_x, _k7_y, _new_theta_dot, _new_phi_dot, _new_psi_dot, _k7_theta_dot, _k7_phi_dot, _k7_psi_dot), sqrt(_total / 8)
    return dopri5_pair


def kinematic_rk4_step(mass, radius, inertia_axle, inertia_diameter, gravity, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    R = radius
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot = _state
        _z0 = R*psi_dot
        _k1_x = _z0*cos(phi)
        _k1_y = _z0*sin(phi)
        _s2_phi = phi + _half * phi_dot
        _k2_x = _z0*cos(_s2_phi)
        _k2_y = _z0*sin(_s2_phi)
        _s4_phi = phi + _dt * phi_dot
        _k4_x = _z0*cos(_s4_phi)
        _k4_y = _z0*sin(_s4_phi)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k2_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k2_y) + _k4_y),
            theta + _sixth * (theta_dot + 2.0 * (theta_dot + theta_dot) + theta_dot),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            psi + _sixth * (psi_dot + 2.0 * (psi_dot + psi_dot) + psi_dot),
            theta_dot,
            phi_dot,
            psi_dot)
    return kinematic_rk4_step


def energy(mass, radius, inertia_axle, inertia_diameter, gravity):
    """T + V on the chart."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z5 = (R*R)*m
    _z6 = (1/2)*_z5
    _z7 = (1/2)*I + _z6
    _z0 = (1/2)*J - _z7
    _z2 = (1/2)*J + _z6
    _z3 = R*g*m
    _z4 = -I - _z5
    def energy(_state):
        _, _, theta, _, _, theta_dot, phi_dot, psi_dot = _state
        _z8 = cos(theta)
        return _z2*(theta_dot*theta_dot) + _z3*_z8 + _z4*phi_dot*psi_dot*sin(theta) + _z7*(psi_dot*psi_dot) + (phi_dot*phi_dot)*(_z0*(_z8*_z8) + _z7)
    return energy


def dissipation(mass, radius, inertia_axle, inertia_diameter, gravity):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(mass, radius, inertia_axle, inertia_diameter, gravity):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z7 = (R*R)*m
    _z8 = I + _z7
    _z9 = -J + _z8
    _z10 = 2*_z7
    _z0 = -_z9
    _z2 = -_z8
    _z3 = R*g*m
    _z5 = -2*I + 2*J - _z10
    _z6 = I + _z10
    def reduced(_state, _inputs):
        _, _, theta, _, _, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _z11 = cos(theta)
        _z12 = sin(theta)
        _z14 = _z11*psi_dot
        _z15 = _z11*_z12
        _z16 = phi_dot*theta_dot
        _z13 = _z12*_z2
        return ((J + _z7, 0, 0), (0, _z0*(_z11*_z11) + _z8, _z13), (0, _z13, _z8)), (_z12*_z3 + _z14*_z2*phi_dot + _z15*_z9*(phi_dot*phi_dot), I*_z14*theta_dot + _z15*_z16*_z5 + u_steer, _z11*_z16*_z6 + u_wheel)
    return reduced


def linearisation(mass, radius, inertia_axle, inertia_diameter, gravity):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _z24 = (R*R)*m
    _z25 = I + _z24
    _z26 = -J + _z25
    _z27 = -_z26
    _z28 = 1/(J + _z24)
    _z29 = 2*I
    _z30 = 2*J
    _z31 = 2*_z24
    _z32 = _z29 - _z30 + _z31
    _z33 = I + _z31
    _z34 = 1/J
    _z35 = 2*_z25
    _z36 = 2*_z34
    _z37 = I*_z34
    _z38 = 1/_z25
    _z2 = R*g*m
    _z5 = -_z25
    _z7 = -_z25*_z28
    _z9 = -_z32
    _z11 = -_z34
    _z12 = -_z29
    _z14 = -_z31
    _z15 = -_z33
    _z16 = _z27*_z35
    _z17 = -_z36
    _z18 = -_z26*_z35
    _z19 = -_z25*_z37
    _z20 = -_z34*_z38
    _z21 = -_z36*_z38
    _z22 = -_z37
    _z23 = -_z25*_z34
    def linearisation(_state, _inputs):
        _, _, theta, phi, _, theta_dot, phi_dot, psi_dot = _state
        u_steer, u_wheel = _inputs
        _z39 = R*sin(phi)
        _z40 = R*cos(phi)
        _z41 = cos(theta)
        _z42 = sin(theta)
        _z44 = (phi_dot*phi_dot)
        _z45 = (_z41*_z41)
        _z46 = (_z42*_z42)
        _z47 = _z41*psi_dot
        _z48 = _z41*phi_dot
        _z49 = _z42*_z48
        _z55 = I*_z47
        _z61 = 1/_z45
        _z62 = _z42*_z61
        _z64 = _z41*_z42
        _z68 = phi_dot*theta_dot
        _z69 = _z42*theta_dot
        _z78 = _z41*theta_dot
        _z43 = _z25*_z42
        _z50 = _z25 + _z27*_z45
        _z51 = (1/(_z50*_z50))
        _z52 = I*_z45 - J*_z45 + _z24*_z45 + _z5
        _z53 = _z33*_z48
        _z54 = 1/_z50
        _z56 = _z49*_z9
        _z57 = _z55*theta_dot + _z56*theta_dot + u_steer
        _z58 = _z54*_z57
        _z59 = _z43*_z58 + _z53*theta_dot + u_wheel
        _z60 = _z11*_z59
        _z63 = _z60*_z62
        _z65 = _z64*_z9
        _z66 = _z52/_z41
        _z67 = _z12*_z64 + _z14*_z64 + _z30*_z64
        _z70 = -I*_z69*psi_dot + _z32*_z46*_z68 + _z45*_z68*_z9
        _z71 = _z43*_z54
        _z72 = _z15*_z42*_z68 + _z16*_z41*_z46*_z51*_z57 + _z25*_z41*_z58 + _z70*_z71
        _z73 = _z11*_z52*_z62
        _z74 = _z46*_z52
        _z75 = _z59/(_z41*_z41*_z41)
        _z76 = _z55 + _z56
        _z77 = _z53 + _z71*_z76
        _z79 = _z46*_z54
        _z80 = _z18*_z78*_z79 + _z33*_z78
        _z81 = _z20*_z61
        _z82 = _z52*_z81
        _z83 = _z54*_z73
        return _numpy.array([[0, 0, 0, -_z39*psi_dot, 0, 0, 0, _z40], [0, 0, 0, _z40*psi_dot, 0, 0, 0, _z39], [0, 0, 0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 1], [0, 0, _z28*(_z2*_z41 + _z26*_z44*_z45 + _z27*_z44*_z46 + _z43*phi_dot*psi_dot), 0, 0, 0, _z28*(_z32*_z49 + _z47*_z5), _z48*_z7], [0, 0, _z51*_z65*(_z52*_z63 + _z57) + _z54*(_z17*_z74*_z75 + _z60*_z66 + _z63*_z67 + _z70 + _z72*_z73), 0, 0, _z54*(_z73*_z77 + _z76), _z54*(_z65*theta_dot + _z73*_z80), _z54*(I*_z78 + _z19*_z66*_z79*theta_dot)], [0, 0, _z21*_z42*_z52*_z75 + _z59*_z67*_z81 + _z72*_z82, 0, 0, _z77*_z82, _z80*_z82, _z22*_z54*_z66*_z69]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [_z54*(_z23*_z54*_z61*_z74 + 1), _z83], [_z83, _z82]], dtype=_float)
    return linearisation


def configuration(mass, radius, inertia_axle, inertia_diameter, gravity):
    """(q, q') of the state x (q' = B(q) s)."""
    R = radius
    def configuration(_state):
        x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot = _state
        _z0 = R*psi_dot
        return _numpy.array([x, y, theta, phi, psi], dtype=_float), _numpy.array([_z0*cos(phi), _z0*sin(phi), theta_dot, phi_dot, psi_dot], dtype=_float)
    return configuration


def state_from(mass, radius, inertia_axle, inertia_diameter, gravity):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, theta, phi, psi = _coordinates
        _, _, theta_dot, phi_dot, psi_dot = _velocities
        return _numpy.array([x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot], dtype=_float)
    return state_from


def mass_matrix(mass, radius, inertia_axle, inertia_diameter, gravity):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z4 = R*m
    _z5 = (R*R)*m
    _z6 = I + _z5
    _z0 = -_z4
    _z2 = J - _z6
    def mass_matrix(_coordinates):
        _, _, theta, phi, _ = _coordinates
        _z7 = cos(theta)
        _z10 = sin(theta)
        _z11 = cos(phi)
        _z15 = -I*_z10
        _z8 = _z0*sin(phi)
        _z9 = _z7*_z8
        _z12 = _z0*_z10*_z11
        _z13 = _z11*_z4*_z7
        _z14 = _z10*_z8
        return _numpy.array([[m, 0, _z9, _z12, 0], [0, m, _z13, _z14, 0], [_z9, _z13, J + _z5, 0, 0], [_z12, _z14, 0, _z2*(_z7*_z7) + _z6, _z15], [0, 0, 0, _z15, I]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, radius, inertia_axle, inertia_diameter, gravity):
    """A(q) of A(q) q' = 0."""
    R = radius
    def constraint_matrix(_coordinates):
        _, _, _, phi, _ = _coordinates
        _z0 = cos(phi)
        _z1 = sin(phi)
        return _numpy.array([[_z0, _z1, 0, 0, -R], [-_z1, _z0, 0, 0, 0]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, radius, inertia_axle, inertia_diameter, gravity):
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
        _, _, theta, phi, _ = _coordinates
        x_dot, y_dot, theta_dot, phi_dot, psi_dot = _velocities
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
        return _numpy.array([0, 0, -I*_z7*psi_dot + _z0*_z5 + _z1*_z5*_z6*(phi_dot*phi_dot) + _z10*_z8 + _z11*_z13 + _z11*_z14 + _z15*_z8, _z10*_z16 + _z13*_z17 + _z14*_z17 + _z15*_z16, 0], dtype=_float)
    return velocity_force


def generalised_forces(mass, radius, inertia_axle, inertia_diameter, gravity):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_steer, u_wheel = _inputs
        return _numpy.array([0, 0, 0, u_steer, u_wheel], dtype=_float)
    return generalised_forces


def dla_velocity(mass, radius, inertia_axle, inertia_diameter, gravity):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z4 = (R*R)*m
    _z5 = I + _z4
    _z0 = J - _z5
    _z2 = -(_z5*_z5)
    _z3 = 1/(J + _z4)
    def dla_velocity(_coordinates, _momenta):
        _, _, theta, phi, _ = _coordinates
        _p_x, _p_y, _p_theta, _p_phi, _p_psi = _momenta
        _z6 = sin(theta)
        _z8 = R*cos(phi)
        _z9 = R*sin(phi)
        _z7 = 1/(_z0*cos(theta)**2 + _z5)
        _z10 = _z5*_z6
        _z11 = (_p_phi*_z10*_z7 + _p_psi + _p_x*_z8 + _p_y*_z9)/(_z2*(_z6*_z6)*_z7 + _z5)
        return [_z11*_z8, _z11*_z9, _p_theta*_z3, _z7*(_p_phi + _z10*_z11), _z11]
    return dla_velocity


def dla_start(mass, radius, inertia_axle, inertia_diameter, gravity):
    """(q, p = M(q) q') of the state."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z6 = R*m
    _z7 = (R*R)*m
    _z8 = I + _z7
    _z1 = -_z6
    _z2 = J + _z7
    _z3 = J - _z8
    _z5 = -_z7
    def dla_start(_state):
        x, y, theta, phi, psi, theta_dot, phi_dot, psi_dot = _state
        _z9 = cos(phi)
        _z11 = sin(theta)
        _z12 = _z11*phi_dot
        _z14 = sin(phi)
        _z15 = cos(theta)
        _z16 = _z15*theta_dot
        _z10 = _z6*psi_dot
        _z13 = _z1*_z12
        _z17 = _z11*_z5*psi_dot
        return [x, y, theta, phi, psi], [_z1*_z14*_z16 + _z10*_z9 + _z13*_z9, _z10*_z14 + _z13*_z14 + _z16*_z6*_z9, _z2*theta_dot, -I*_z11*psi_dot + (_z14*_z14)*_z17 + _z17*(_z9*_z9) + phi_dot*((_z15*_z15)*_z3 + _z8), -I*_z12 + I*psi_dot]
    return dla_start


def dla_step(mass, radius, inertia_axle, inertia_diameter, gravity, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    g = gravity
    _zv4 = (R*R)*m
    _zv5 = I + _zv4
    _zv0 = J - _zv5
    _zv2 = -(_zv5*_zv5)
    _zv3 = 1/(J + _zv4)
    _zr22 = 1/_dt
    _zr23 = _zr22*m
    _zr24 = R*_zr23
    _zr25 = R*m
    _zr26 = (1/(_dt*_dt))
    _zr27 = (R*R)*m
    _zr28 = I + _zr27
    _zr29 = -J + _zr28
    _zr30 = _zr25*_zr26
    _zr31 = I*_zr22
    _zr2 = -_zr23
    _zr7 = -_zr24
    _zr8 = _zr25*g
    _zr9 = _zr26*_zr29
    _zr10 = -I*_zr26
    _zr12 = -_zr30
    _zr13 = (1/2)*_dt
    _zr14 = -_zr22*(J + _zr27)
    _zr15 = -_zr29
    _zr17 = -_zr22
    _zr19 = -_zr31
    _zj8 = 1/_dt
    _zj9 = _zj8*m
    _zj10 = R*_zj9
    _zj11 = (R*R)*m
    _zj12 = I + _zj11
    _zj13 = I*_zj8
    _zj14 = -_zj9
    _zj3 = -_zj10
    _zj4 = -J + _zj12
    _zj5 = -_zj12
    _zp18 = 1/_dt
    _zp19 = _zp18*m
    _zp20 = R*_zp19
    _zp21 = R*m
    _zp22 = (1/(_dt*_dt))
    _zp23 = (R*R)*m
    _zp24 = I + _zp23
    _zp25 = -J + _zp24
    _zp26 = _zp21*_zp22
    _zp27 = I*_zp18
    _zp3 = -_zp20
    _zp5 = _zp21*g
    _zp6 = _zp22*_zp25
    _zp7 = -I*_zp22
    _zp9 = -_zp26
    _zp10 = (1/2)*_dt
    _zp11 = _zp18*(J + _zp23)
    _zp12 = -_zp25
    _zp15 = -_zp27
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_theta, _q0_phi, _q0_psi = _q0
        _p_x, _p_y, _p_theta, _p_phi, _p_psi = _p0
        u_steer, u_wheel = _inputs
        _zv6 = sin(_q0_theta)
        _zv8 = R*cos(_q0_phi)
        _zv9 = R*sin(_q0_phi)
        _zv7 = 1/(_zv0*cos(_q0_theta)**2 + _zv5)
        _zv10 = _zv5*_zv6
        _zv11 = (_p_phi*_zv10*_zv7 + _p_psi + _p_x*_zv8 + _p_y*_zv9)/(_zv2*(_zv6*_zv6)*_zv7 + _zv5)
        _q1_x = _q0_x + _dt * (_zv11*_zv8)
        _q1_y = _q0_y + _dt * (_zv11*_zv9)
        _q1_theta = _q0_theta + _dt * (_p_theta*_zv3)
        _q1_phi = _q0_phi + _dt * (_zv7*(_p_phi + _zv10*_zv11))
        _q1_psi = _q0_psi + _dt * (_zv11)
        _lam0 = 0.0
        _lam1 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_theta), abs(_p_phi), abs(_p_psi)))
        _zr21 = sin(_q0_phi)
        _zr1 = -cos(_q0_phi)
        _zr3 = (1/2)*_q0_phi
        _zr4 = (1/2)*_q0_theta
        _zr6 = -_zr21
        _zr20 = _p_psi + _zr13*u_wheel
        _zj24 = -cos(_q0_phi)
        _zj25 = sin(_q0_phi)
        _zj0 = (1/2)*_q0_theta
        _zj1 = (1/2)*_q0_phi
        _zp1 = (1/2)*_q0_phi
        _zp2 = (1/2)*_q0_theta
        _zp17 = _zp10*u_wheel
        _factored = False
        for _ in _range(50):
            _zr32 = -_q0_x + _q1_x
            _zr35 = -_q0_phi + _q1_phi
            _zr41 = -_q0_theta + _q1_theta
            _zr44 = -_q0_y + _q1_y
            _zr47 = -_q0_psi + _q1_psi
            _zr33 = (1/2)*_q1_phi + _zr3
            _zr34 = cos(_zr33)
            _zr36 = (1/2)*_q1_theta + _zr4
            _zr37 = sin(_zr36)
            _zr38 = _zr24*_zr37
            _zr39 = _zr35*_zr38
            _zr40 = sin(_zr33)
            _zr42 = cos(_zr36)
            _zr43 = _zr41*_zr42
            _zr45 = _zr32*_zr40
            _zr46 = _zr34*_zr44
            _zr48 = _zr35*_zr42
            _zr49 = _zr37*_zr41
            _zr50 = _zr30*_zr45
            _zr51 = _zr32*_zr34
            _zr52 = _zr12*_zr48
            _zr53 = _zr40*_zr44
            _zr54 = _zr12*_zr46
            _zr55 = _zr31*_zr37
            _zr56 = _zr35*_zr37
            _zr57 = _zr12*_zr43
            _res0 = _lam0*_zr1 + _lam1*_zr21 + _p_x + _zr2*_zr32 + _zr24*_zr40*_zr43 + _zr34*_zr39
            _res1 = _lam0*_zr6 + _lam1*_zr1 + _p_y + _zr2*_zr44 + _zr34*_zr43*_zr7 + _zr39*_zr40
            _res2 = _p_theta + _zr13*(_zr10*_zr47*_zr48 + (_zr35*_zr35)*_zr37*_zr42*_zr9 + _zr37*_zr8 + _zr49*_zr50 + _zr49*_zr54 + _zr51*_zr52 + _zr52*_zr53) + _zr14*_zr41 + _zr24*_zr42*_zr45 + _zr42*_zr46*_zr7
            _res3 = _p_phi + _zr13*(_zr50*_zr56 + _zr51*_zr57 + _zr53*_zr57 + _zr54*_zr56 + u_steer) + _zr17*_zr35*(_zr15*(_zr42*_zr42) + _zr28) + _zr38*_zr51 + _zr38*_zr53 + _zr47*_zr55
            _res4 = R*_lam0 + _zr19*_zr47 + _zr20 + _zr35*_zr55
            _res5 = -R*_zr47 + _zr51 + _zr53
            _res6 = _zr34*_zr44 - _zr45
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3), abs(_res4), abs(_res5), abs(_res6)) < _tolerance:
                break
            if not _factored:
                _zj15 = (1/2)*_q1_theta + _zj0
                _zj16 = cos(_zj15)
                _zj17 = (1/2)*_q1_phi + _zj1
                _zj18 = sin(_zj17)
                _zj19 = _zj10*_zj18
                _zj20 = _zj16*_zj19
                _zj21 = sin(_zj15)
                _zj22 = cos(_zj17)
                _zj23 = _zj10*_zj21*_zj22
                _zj26 = _zj16*_zj22*_zj3
                _zj27 = _zj19*_zj21
                _zj28 = _zj13*_zj21
                _jac0_0 = _zj14
                _jac0_2 = _zj20
                _jac0_3 = _zj23
                _jac0_5 = _zj24
                _jac0_6 = _zj25
                _jac1_1 = _zj14
                _jac1_2 = _zj26
                _jac1_3 = _zj27
                _jac1_5 = -_zj25
                _jac1_6 = _zj24
                _jac2_0 = _zj20
                _jac2_1 = _zj26
                _jac2_2 = _zj8*(-J - _zj11)
                _jac3_0 = _zj23
                _jac3_1 = _zj27
                _jac3_3 = _zj8*((_zj16*_zj16)*_zj4 + _zj5)
                _jac3_4 = _zj28
                _jac4_3 = _zj28
                _jac4_4 = -_zj13
                _jac4_5 = R
                _jac5_0 = _zj22
                _jac5_1 = _zj18
                _jac5_4 = -R
                _jac6_0 = -_zj18
                _jac6_1 = _zj22
                _low2_0 = _jac2_0 / _jac0_0
                _jac2_2 = _jac2_2 - _low2_0 * _jac0_2
                _jac2_3 = - _low2_0 * _jac0_3
                _jac2_5 = - _low2_0 * _jac0_5
                _jac2_6 = - _low2_0 * _jac0_6
                _low3_0 = _jac3_0 / _jac0_0
                _jac3_2 = - _low3_0 * _jac0_2
                _jac3_3 = _jac3_3 - _low3_0 * _jac0_3
                _jac3_5 = - _low3_0 * _jac0_5
                _jac3_6 = - _low3_0 * _jac0_6
                _low5_0 = _jac5_0 / _jac0_0
                _jac5_2 = - _low5_0 * _jac0_2
                _jac5_3 = - _low5_0 * _jac0_3
                _jac5_5 = - _low5_0 * _jac0_5
                _jac5_6 = - _low5_0 * _jac0_6
                _low6_0 = _jac6_0 / _jac0_0
                _jac6_2 = - _low6_0 * _jac0_2
                _jac6_3 = - _low6_0 * _jac0_3
                _jac6_5 = - _low6_0 * _jac0_5
                _jac6_6 = - _low6_0 * _jac0_6
                _low2_1 = _jac2_1 / _jac1_1
                _jac2_2 = _jac2_2 - _low2_1 * _jac1_2
                _jac2_3 = _jac2_3 - _low2_1 * _jac1_3
                _jac2_5 = _jac2_5 - _low2_1 * _jac1_5
                _jac2_6 = _jac2_6 - _low2_1 * _jac1_6
                _low3_1 = _jac3_1 / _jac1_1
                _jac3_2 = _jac3_2 - _low3_1 * _jac1_2
                _jac3_3 = _jac3_3 - _low3_1 * _jac1_3
                _jac3_5 = _jac3_5 - _low3_1 * _jac1_5
                _jac3_6 = _jac3_6 - _low3_1 * _jac1_6
                _low5_1 = _jac5_1 / _jac1_1
                _jac5_2 = _jac5_2 - _low5_1 * _jac1_2
                _jac5_3 = _jac5_3 - _low5_1 * _jac1_3
                _jac5_5 = _jac5_5 - _low5_1 * _jac1_5
                _jac5_6 = _jac5_6 - _low5_1 * _jac1_6
                _low6_1 = _jac6_1 / _jac1_1
                _jac6_2 = _jac6_2 - _low6_1 * _jac1_2
                _jac6_3 = _jac6_3 - _low6_1 * _jac1_3
                _jac6_5 = _jac6_5 - _low6_1 * _jac1_5
                _jac6_6 = _jac6_6 - _low6_1 * _jac1_6
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _jac3_5 = _jac3_5 - _low3_2 * _jac2_5
                _jac3_6 = _jac3_6 - _low3_2 * _jac2_6
                _low5_2 = _jac5_2 / _jac2_2
                _jac5_3 = _jac5_3 - _low5_2 * _jac2_3
                _jac5_5 = _jac5_5 - _low5_2 * _jac2_5
                _jac5_6 = _jac5_6 - _low5_2 * _jac2_6
                _low6_2 = _jac6_2 / _jac2_2
                _jac6_3 = _jac6_3 - _low6_2 * _jac2_3
                _jac6_5 = _jac6_5 - _low6_2 * _jac2_5
                _jac6_6 = _jac6_6 - _low6_2 * _jac2_6
                _low4_3 = _jac4_3 / _jac3_3
                _jac4_4 = _jac4_4 - _low4_3 * _jac3_4
                _jac4_5 = _jac4_5 - _low4_3 * _jac3_5
                _jac4_6 = - _low4_3 * _jac3_6
                _low5_3 = _jac5_3 / _jac3_3
                _jac5_4 = _jac5_4 - _low5_3 * _jac3_4
                _jac5_5 = _jac5_5 - _low5_3 * _jac3_5
                _jac5_6 = _jac5_6 - _low5_3 * _jac3_6
                _low6_3 = _jac6_3 / _jac3_3
                _jac6_4 = - _low6_3 * _jac3_4
                _jac6_5 = _jac6_5 - _low6_3 * _jac3_5
                _jac6_6 = _jac6_6 - _low6_3 * _jac3_6
                _low5_4 = _jac5_4 / _jac4_4
                _jac5_5 = _jac5_5 - _low5_4 * _jac4_5
                _jac5_6 = _jac5_6 - _low5_4 * _jac4_6
                _low6_4 = _jac6_4 / _jac4_4
                _jac6_5 = _jac6_5 - _low6_4 * _jac4_5
                _jac6_6 = _jac6_6 - _low6_4 * _jac4_6
                _low6_5 = _jac6_5 / _jac5_5
                _jac6_6 = _jac6_6 - _low6_5 * _jac5_6
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor4 = -_res4
            _cor5 = -_res5
            _cor6 = -_res6
            _cor2 -= _low2_0 * _cor0
            _cor3 -= _low3_0 * _cor0
            _cor5 -= _low5_0 * _cor0
            _cor6 -= _low6_0 * _cor0
            _cor2 -= _low2_1 * _cor1
            _cor3 -= _low3_1 * _cor1
            _cor5 -= _low5_1 * _cor1
            _cor6 -= _low6_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor5 -= _low5_2 * _cor2
            _cor6 -= _low6_2 * _cor2
            _cor4 -= _low4_3 * _cor3
            _cor5 -= _low5_3 * _cor3
            _cor6 -= _low6_3 * _cor3
            _cor5 -= _low5_4 * _cor4
            _cor6 -= _low6_4 * _cor4
            _cor6 -= _low6_5 * _cor5
            _cor6 = _cor6 / _jac6_6
            _cor5 = (_cor5 - _jac5_6 * _cor6) / _jac5_5
            _cor4 = (_cor4 - _jac4_5 * _cor5 - _jac4_6 * _cor6) / _jac4_4
            _cor3 = (_cor3 - _jac3_4 * _cor4 - _jac3_5 * _cor5 - _jac3_6 * _cor6) / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3 - _jac2_5 * _cor5 - _jac2_6 * _cor6) / _jac2_2
            _cor1 = (_cor1 - _jac1_2 * _cor2 - _jac1_3 * _cor3 - _jac1_5 * _cor5 - _jac1_6 * _cor6) / _jac1_1
            _cor0 = (_cor0 - _jac0_2 * _cor2 - _jac0_3 * _cor3 - _jac0_5 * _cor5 - _jac0_6 * _cor6) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_theta += _cor2
            _q1_phi += _cor3
            _q1_psi += _cor4
            _lam0 += _cor5
            _lam1 += _cor6
        _zp28 = -_q0_x + _q1_x
        _zp32 = -_q0_phi + _q1_phi
        _zp36 = -_q0_theta + _q1_theta
        _zp41 = -_q0_y + _q1_y
        _zp45 = -_q0_psi + _q1_psi
        _zp29 = (1/2)*_q1_theta + _zp2
        _zp30 = sin(_zp29)
        _zp31 = _zp3*_zp30
        _zp33 = (1/2)*_q1_phi + _zp1
        _zp34 = cos(_zp33)
        _zp35 = _zp32*_zp34
        _zp37 = cos(_zp29)
        _zp38 = _zp36*_zp37
        _zp39 = sin(_zp33)
        _zp40 = _zp3*_zp39
        _zp42 = _zp31*_zp39
        _zp43 = _zp20*_zp34
        _zp44 = _zp28*_zp37
        _zp46 = _zp32*_zp37
        _zp47 = _zp30*_zp36
        _zp48 = _zp26*_zp28*_zp39
        _zp49 = _zp35*_zp9
        _zp50 = _zp41*_zp9
        _zp51 = _zp39*_zp50
        _zp52 = _zp15*_zp30
        _zp53 = _zp28*_zp34
        return [_q1_x, _q1_y, _q1_theta, _q1_phi, _q1_psi], [_zp19*_zp28 + _zp31*_zp35 + _zp38*_zp40, _zp19*_zp41 + _zp32*_zp42 + _zp38*_zp43, _zp10*(_zp30*(_zp32*_zp32)*_zp37*_zp6 + _zp30*_zp5 + _zp34*_zp47*_zp50 + _zp44*_zp49 + _zp45*_zp46*_zp7 + _zp46*_zp51 + _zp47*_zp48) + _zp11*_zp36 + _zp37*_zp41*_zp43 + _zp40*_zp44, _zp10*(_zp30*_zp32*_zp48 + _zp30*_zp41*_zp49 + _zp38*_zp51 + _zp38*_zp53*_zp9 + u_steer) + _zp18*_zp32*(_zp12*(_zp37*_zp37) + _zp24) + _zp31*_zp53 + _zp41*_zp42 + _zp45*_zp52, _zp17 + _zp27*_zp45 + _zp32*_zp52]
    return dla_step
