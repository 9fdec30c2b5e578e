"""The car (bicycle model): both axles roll without slipping, rear-wheel drive.

Generated from the declaration 'car' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'theta', 'phi', 'v', 'phi_dot'),
inputs ('drive', 'steering'); each function takes the parameters
('wheelbase', 'mass', 'yaw_inertia', 'com_offset', 'steering_inertia') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z10 = 1/l
    _z11 = (l*l)
    _z12 = -_z11*m
    _z13 = (b*b)*m
    _z14 = I + _z13
    _z15 = J + _z14
    _z1 = -_z12 - _z15
    _z4 = -_z15
    _z5 = _z12 + _z14
    _z6 = -_z14
    _z9 = _z10/J
    def rates(_state, _inputs):
        _, _, theta, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _z16 = sin(phi)
        _z17 = cos(phi)
        _z18 = (_z17*_z17*_z17)
        _z20 = (_z17*_z17)
        _z21 = phi_dot*v
        _z19 = 1/(_z1*_z18 + _z15*_z17)
        _z22 = _z11*_z18*u_drive + _z16*_z21*_z4
        _z23 = (-J*_z16*_z17*_z19*_z22 - J*_z21 + _z20*l*u_steering)*(I*_z20 + J*_z20 + _z12*_z20 + _z13*_z20 + _z4)/(_z20*_z5 + _z6)
        return (v*cos(theta), v*sin(theta), _z10*_z16*v/_z17, phi_dot, _z19*(-_z16*_z23 + _z22), _z23*_z9/_z20)
    return rates


def rates_batch(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """rates on the rows of an (n, N) state batch."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z10 = l**(-1.0)
    _z11 = l**2
    _z12 = -_z11*m
    _z13 = b**2*m
    _z14 = I + _z13
    _z15 = J + _z14
    _z1 = -_z12 - _z15
    _z4 = -_z15
    _z5 = _z12 + _z14
    _z6 = -_z14
    _z9 = _z10/J
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, theta, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _z16 = _numpy.sin(phi)
        _z17 = _numpy.cos(phi)
        _z18 = _z17**3
        _z20 = _z17**2
        _z21 = phi_dot*v
        _z19 = (_z1*_z18 + _z15*_z17)**(-1.0)
        _z22 = _z11*_z18*u_drive + _z16*_z21*_z4
        _z23 = (-J*_z16*_z17*_z19*_z22 - J*_z21 + _z20*l*u_steering)*(I*_z20 + J*_z20 + _z12*_z20 + _z13*_z20 + _z4)/(_z20*_z5 + _z6)
        return (v*_numpy.cos(theta), v*_numpy.sin(theta), _z10*_z16*v/_z17, phi_dot, _z19*(-_z16*_z23 + _z22), _z23*_z9/_z20)
    return rates_batch


def rk4_step(wheelbase, mass, yaw_inertia, com_offset, steering_inertia, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z11 = 1/l
    _z12 = (l*l)
    _z13 = -_z12*m
    _z14 = (b*b)*m
    _z15 = I + _z14
    _z16 = J + _z15
    _z1 = -_z13 - _z16
    _z4 = -_z16
    _z5 = _z13 + _z15
    _z6 = -_z15
    _z10 = _z11/J
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, theta, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _z3 = _z12*u_drive
        _z7 = l*u_steering
        _z17 = sin(phi)
        _z18 = cos(phi)
        _z19 = (_z18*_z18*_z18)
        _z21 = (_z18*_z18)
        _z22 = phi_dot*v
        _z20 = 1/(_z1*_z19 + _z16*_z18)
        _z23 = _z17*_z22*_z4 + _z19*_z3
        _z24 = (-J*_z17*_z18*_z20*_z23 - J*_z22 + _z21*_z7)*(I*_z21 + J*_z21 + _z13*_z21 + _z14*_z21 + _z4)/(_z21*_z5 + _z6)
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _k1_theta = _z11*_z17*v/_z18
        _k1_v = _z20*(-_z17*_z24 + _z23)
        _k1_phi_dot = _z10*_z24/_z21
        _s2_theta = theta + _half * _k1_theta
        _s2_phi = phi + _half * phi_dot
        _s2_v = v + _half * _k1_v
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _z17_2 = sin(_s2_phi)
        _z18_2 = cos(_s2_phi)
        _z19_2 = (_z18_2*_z18_2*_z18_2)
        _z21_2 = (_z18_2*_z18_2)
        _z22_2 = _s2_phi_dot*_s2_v
        _z20_2 = 1/(_z1*_z19_2 + _z16*_z18_2)
        _z23_2 = _z17_2*_z22_2*_z4 + _z19_2*_z3
        _z24_2 = (-J*_z17_2*_z18_2*_z20_2*_z23_2 - J*_z22_2 + _z21_2*_z7)*(I*_z21_2 + J*_z21_2 + _z13*_z21_2 + _z14*_z21_2 + _z4)/(_z21_2*_z5 + _z6)
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_theta = _s2_v*_z11*_z17_2/_z18_2
        _k2_v = _z20_2*(-_z17_2*_z24_2 + _z23_2)
        _k2_phi_dot = _z10*_z24_2/_z21_2
        _s3_theta = theta + _half * _k2_theta
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_v = v + _half * _k2_v
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _z17_3 = sin(_s3_phi)
        _z18_3 = cos(_s3_phi)
        _z19_3 = (_z18_3*_z18_3*_z18_3)
        _z21_3 = (_z18_3*_z18_3)
        _z22_3 = _s3_phi_dot*_s3_v
        _z20_3 = 1/(_z1*_z19_3 + _z16*_z18_3)
        _z23_3 = _z17_3*_z22_3*_z4 + _z19_3*_z3
        _z24_3 = (-J*_z17_3*_z18_3*_z20_3*_z23_3 - J*_z22_3 + _z21_3*_z7)*(I*_z21_3 + J*_z21_3 + _z13*_z21_3 + _z14*_z21_3 + _z4)/(_z21_3*_z5 + _z6)
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_theta = _s3_v*_z11*_z17_3/_z18_3
        _k3_v = _z20_3*(-_z17_3*_z24_3 + _z23_3)
        _k3_phi_dot = _z10*_z24_3/_z21_3
        _s4_theta = theta + _dt * _k3_theta
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_v = v + _dt * _k3_v
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _z17_4 = sin(_s4_phi)
        _z18_4 = cos(_s4_phi)
        _z19_4 = (_z18_4*_z18_4*_z18_4)
        _z21_4 = (_z18_4*_z18_4)
        _z22_4 = _s4_phi_dot*_s4_v
        _z20_4 = 1/(_z1*_z19_4 + _z16*_z18_4)
        _z23_4 = _z17_4*_z22_4*_z4 + _z19_4*_z3
        _z24_4 = (-J*_z17_4*_z18_4*_z20_4*_z23_4 - J*_z22_4 + _z21_4*_z7)*(I*_z21_4 + J*_z21_4 + _z13*_z21_4 + _z14*_z21_4 + _z4)/(_z21_4*_z5 + _z6)
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_theta = _s4_v*_z11*_z17_4/_z18_4
        _k4_v = _z20_4*(-_z17_4*_z24_4 + _z23_4)
        _k4_phi_dot = _z10*_z24_4/_z21_4
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (_k1_theta + 2.0 * (_k2_theta + _k3_theta) + _k4_theta),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            v + _sixth * (_k1_v + 2.0 * (_k2_v + _k3_v) + _k4_v),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot))
    return rk4_step


def dopri5_pair(wheelbase, mass, yaw_inertia, com_offset, steering_inertia, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z11 = 1/l
    _z12 = (l*l)
    _z13 = -_z12*m
    _z14 = (b*b)*m
    _z15 = I + _z14
    _z16 = J + _z15
    _z1 = -_z13 - _z16
    _z4 = -_z16
    _z5 = _z13 + _z15
    _z6 = -_z15
    _z10 = _z11/J
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, theta, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _k1_x, _k1_y, _k1_theta, _k1_phi, _k1_v, _k1_phi_dot = _rates
        _z3 = _z12*u_drive
        _z7 = l*u_steering
        _s2_theta = theta + _h * (0.2 * _k1_theta)
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_v = v + _h * (0.2 * _k1_v)
        _s2_phi_dot = phi_dot + _h * (0.2 * _k1_phi_dot)
        _z17_2 = sin(_s2_phi)
        _z18_2 = cos(_s2_phi)
        _z19_2 = (_z18_2*_z18_2*_z18_2)
        _z21_2 = (_z18_2*_z18_2)
        _z22_2 = _s2_phi_dot*_s2_v
        _z20_2 = 1/(_z1*_z19_2 + _z16*_z18_2)
        _z23_2 = _z17_2*_z22_2*_z4 + _z19_2*_z3
        _z24_2 = (-J*_z17_2*_z18_2*_z20_2*_z23_2 - J*_z22_2 + _z21_2*_z7)*(I*_z21_2 + J*_z21_2 + _z13*_z21_2 + _z14*_z21_2 + _z4)/(_z21_2*_z5 + _z6)
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_theta = _s2_v*_z11*_z17_2/_z18_2
        _k2_v = _z20_2*(-_z17_2*_z24_2 + _z23_2)
        _k2_phi_dot = _z10*_z24_2/_z21_2
        _s3_theta = theta + _h * (0.075 * _k1_theta + 0.225 * _k2_theta)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_v = v + _h * (0.075 * _k1_v + 0.225 * _k2_v)
        _s3_phi_dot = phi_dot + _h * (0.075 * _k1_phi_dot + 0.225 * _k2_phi_dot)
        _z17_3 = sin(_s3_phi)
        _z18_3 = cos(_s3_phi)
        _z19_3 = (_z18_3*_z18_3*_z18_3)
        _z21_3 = (_z18_3*_z18_3)
        _z22_3 = _s3_phi_dot*_s3_v
        _z20_3 = 1/(_z1*_z19_3 + _z16*_z18_3)
        _z23_3 = _z17_3*_z22_3*_z4 + _z19_3*_z3
        _z24_3 = (-J*_z17_3*_z18_3*_z20_3*_z23_3 - J*_z22_3 + _z21_3*_z7)*(I*_z21_3 + J*_z21_3 + _z13*_z21_3 + _z14*_z21_3 + _z4)/(_z21_3*_z5 + _z6)
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_theta = _s3_v*_z11*_z17_3/_z18_3
        _k3_v = _z20_3*(-_z17_3*_z24_3 + _z23_3)
        _k3_phi_dot = _z10*_z24_3/_z21_3
        _s4_theta = theta + _h * (0.9777777777777777 * _k1_theta + -3.7333333333333334 * _k2_theta + 3.5555555555555554 * _k3_theta)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_v = v + _h * (0.9777777777777777 * _k1_v + -3.7333333333333334 * _k2_v + 3.5555555555555554 * _k3_v)
        _s4_phi_dot = phi_dot + _h * (0.9777777777777777 * _k1_phi_dot + -3.7333333333333334 * _k2_phi_dot + 3.5555555555555554 * _k3_phi_dot)
        _z17_4 = sin(_s4_phi)
        _z18_4 = cos(_s4_phi)
        _z19_4 = (_z18_4*_z18_4*_z18_4)
        _z21_4 = (_z18_4*_z18_4)
        _z22_4 = _s4_phi_dot*_s4_v
        _z20_4 = 1/(_z1*_z19_4 + _z16*_z18_4)
        _z23_4 = _z17_4*_z22_4*_z4 + _z19_4*_z3
        _z24_4 = (-J*_z17_4*_z18_4*_z20_4*_z23_4 - J*_z22_4 + _z21_4*_z7)*(I*_z21_4 + J*_z21_4 + _z13*_z21_4 + _z14*_z21_4 + _z4)/(_z21_4*_z5 + _z6)
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_theta = _s4_v*_z11*_z17_4/_z18_4
        _k4_v = _z20_4*(-_z17_4*_z24_4 + _z23_4)
        _k4_phi_dot = _z10*_z24_4/_z21_4
        _s5_theta = theta + _h * (2.9525986892242035 * _k1_theta + -11.595793324188385 * _k2_theta + 9.822892851699436 * _k3_theta + -0.2908093278463649 * _k4_theta)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_v = v + _h * (2.9525986892242035 * _k1_v + -11.595793324188385 * _k2_v + 9.822892851699436 * _k3_v + -0.2908093278463649 * _k4_v)
        _s5_phi_dot = phi_dot + _h * (2.9525986892242035 * _k1_phi_dot + -11.595793324188385 * _k2_phi_dot + 9.822892851699436 * _k3_phi_dot + -0.2908093278463649 * _k4_phi_dot)
        _z17_5 = sin(_s5_phi)
        _z18_5 = cos(_s5_phi)
        _z19_5 = (_z18_5*_z18_5*_z18_5)
        _z21_5 = (_z18_5*_z18_5)
        _z22_5 = _s5_phi_dot*_s5_v
        _z20_5 = 1/(_z1*_z19_5 + _z16*_z18_5)
        _z23_5 = _z17_5*_z22_5*_z4 + _z19_5*_z3
        _z24_5 = (-J*_z17_5*_z18_5*_z20_5*_z23_5 - J*_z22_5 + _z21_5*_z7)*(I*_z21_5 + J*_z21_5 + _z13*_z21_5 + _z14*_z21_5 + _z4)/(_z21_5*_z5 + _z6)
        _k5_x = _s5_v*cos(_s5_theta)
        _k5_y = _s5_v*sin(_s5_theta)
        _k5_theta = _s5_v*_z11*_z17_5/_z18_5
        _k5_v = _z20_5*(-_z17_5*_z24_5 + _z23_5)
        _k5_phi_dot = _z10*_z24_5/_z21_5
        _s6_theta = theta + _h * (2.8462752525252526 * _k1_theta + -10.757575757575758 * _k2_theta + 8.906422717743473 * _k3_theta + 0.2784090909090909 * _k4_theta + -0.2735313036020583 * _k5_theta)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_v = v + _h * (2.8462752525252526 * _k1_v + -10.757575757575758 * _k2_v + 8.906422717743473 * _k3_v + 0.2784090909090909 * _k4_v + -0.2735313036020583 * _k5_v)
        _s6_phi_dot = phi_dot + _h * (2.8462752525252526 * _k1_phi_dot + -10.757575757575758 * _k2_phi_dot + 8.906422717743473 * _k3_phi_dot + 0.2784090909090909 * _k4_phi_dot + -0.2735313036020583 * _k5_phi_dot)
        _z17_6 = sin(_s6_phi)
        _z18_6 = cos(_s6_phi)
        _z19_6 = (_z18_6*_z18_6*_z18_6)
        _z21_6 = (_z18_6*_z18_6)
        _z22_6 = _s6_phi_dot*_s6_v
        _z20_6 = 1/(_z1*_z19_6 + _z16*_z18_6)
        _z23_6 = _z17_6*_z22_6*_z4 + _z19_6*_z3
        _z24_6 = (-J*_z17_6*_z18_6*_z20_6*_z23_6 - J*_z22_6 + _z21_6*_z7)*(I*_z21_6 + J*_z21_6 + _z13*_z21_6 + _z14*_z21_6 + _z4)/(_z21_6*_z5 + _z6)
        _k6_x = _s6_v*cos(_s6_theta)
        _k6_y = _s6_v*sin(_s6_theta)
        _k6_theta = _s6_v*_z11*_z17_6/_z18_6
        _k6_v = _z20_6*(-_z17_6*_z24_6 + _z23_6)
        _k6_phi_dot = _z10*_z24_6/_z21_6
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _k3_theta + 0.6510416666666666 * _k4_theta + -0.322376179245283 * _k5_theta + 0.13095238095238096 * _k6_theta)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_v = v + _h * (0.09114583333333333 * _k1_v + 0.44923629829290207 * _k3_v + 0.6510416666666666 * _k4_v + -0.322376179245283 * _k5_v + 0.13095238095238096 * _k6_v)
        _new_phi_dot = phi_dot + _h * (0.09114583333333333 * _k1_phi_dot + 0.44923629829290207 * _k3_phi_dot + 0.6510416666666666 * _k4_phi_dot + -0.322376179245283 * _k5_phi_dot + 0.13095238095238096 * _k6_phi_dot)
        _z17_7 = sin(_new_phi)
        _z18_7 = cos(_new_phi)
        _z19_7 = (_z18_7*_z18_7*_z18_7)
        _z21_7 = (_z18_7*_z18_7)
        _z22_7 = _new_phi_dot*_new_v
        _z20_7 = 1/(_z1*_z19_7 + _z16*_z18_7)
        _z23_7 = _z17_7*_z22_7*_z4 + _z19_7*_z3
        _z24_7 = (-J*_z17_7*_z18_7*_z20_7*_z23_7 - J*_z22_7 + _z21_7*_z7)*(I*_z21_7 + J*_z21_7 + _z13*_z21_7 + _z14*_z21_7 + _z4)/(_z21_7*_z5 + _z6)
        _k7_x = _new_v*cos(_new_theta)
        _k7_y = _new_v*sin(_new_theta)
        _k7_theta = _new_v*_z11*_z17_7/_z18_7
        _k7_v = _z20_7*(-_z17_7*_z24_7 + _z23_7)
        _k7_phi_dot = _z10*_z24_7/_z21_7
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _total = 0.0
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _k3_x + 0.03697916666666667 * _k4_x + -0.05086379716981132 * _k5_x + 0.0419047619047619 * _k6_x + -0.025 * _k7_x)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _k3_y + 0.03697916666666667 * _k4_y + -0.05086379716981132 * _k5_y + 0.0419047619047619 * _k6_y + -0.025 * _k7_y)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_theta = _h * (0.0012326388888888888 * _k1_theta + -0.0042527702905061394 * _k3_theta + 0.03697916666666667 * _k4_theta + -0.05086379716981132 * _k5_theta + 0.0419047619047619 * _k6_theta + -0.025 * _k7_theta)
        _scaled = _e_theta / (_atol + _rtol * _max(abs(theta), abs(_new_theta)))
        _total += _scaled * _scaled
        _e_phi = _h * (0.0012326388888888888 * _k1_phi + -0.0042527702905061394 * _s3_phi_dot + 0.03697916666666667 * _s4_phi_dot + -0.05086379716981132 * _s5_phi_dot + 0.0419047619047619 * _s6_phi_dot + -0.025 * _new_phi_dot)
        _scaled = _e_phi / (_atol + _rtol * _max(abs(phi), abs(_new_phi)))
        _total += _scaled * _scaled
        _e_v = _h * (0.0012326388888888888 * _k1_v + -0.0042527702905061394 * _k3_v + 0.03697916666666667 * _k4_v + -0.05086379716981132 * _k5_v + 0.0419047619047619 * _k6_v + -0.025 * _k7_v)
        _scaled = _e_v / (_atol + _rtol * _max(abs(v), abs(_new_v)))
        _total += _scaled * _scaled
        _e_phi_dot = _h * (0.0012326388888888888 * _k1_phi_dot + -0.0042527702905061394 * _k3_phi_dot + 0.03697916666666667 * _k4_phi_dot + -0.05086379716981132 * _k5_phi_dot + 0.0419047619047619 * _k6_phi_dot + -0.025 * _k7_phi_dot)
        _scaled = _e_phi_dot / (_atol + _rtol * _max(abs(phi_dot), abs(_new_phi_dot)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_theta, _new_phi, _new_v, _new_phi_dot), (_k7_x, _k7_y, _k7_theta, _new_phi_dot, _k7_v, _k7_phi_dot), sqrt(_total / 6)
    return dopri5_pair


def kinematic_rk4_step(wheelbase, mass, yaw_inertia, com_offset, steering_inertia, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    l = wheelbase
    _z0 = 1/l
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, theta, phi, v, phi_dot = _state
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _k1_theta = _z0*v*sin(phi)/cos(phi)
        _s2_theta = theta + _half * _k1_theta
        _s2_phi = phi + _half * phi_dot
        _k2_x = v*cos(_s2_theta)
        _k2_y = v*sin(_s2_theta)
        _k2_theta = _z0*v*sin(_s2_phi)/cos(_s2_phi)
        _s3_theta = theta + _half * _k2_theta
        _k3_x = v*cos(_s3_theta)
        _k3_y = v*sin(_s3_theta)
        _s4_theta = theta + _dt * _k2_theta
        _s4_phi = phi + _dt * phi_dot
        _k4_x = v*cos(_s4_theta)
        _k4_y = v*sin(_s4_theta)
        _k4_theta = _z0*v*sin(_s4_phi)/cos(_s4_phi)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (_k1_theta + 2.0 * (_k2_theta + _k2_theta) + _k4_theta),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            v,
            phi_dot)
    return kinematic_rk4_step


def energy(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """T + V on the chart."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z5 = (l*l)
    _z6 = I + J + (b*b)*m
    _z0 = _z5*m - _z6
    _z2 = J*_z5
    _z3 = 2*J*l
    _z4 = (1/2)/_z5
    def energy(_state):
        _, _, _, phi, v, phi_dot = _state
        _z7 = cos(phi)
        _z8 = (_z7*_z7)
        return _z4*(_z2*_z8*(phi_dot*phi_dot) + _z3*_z7*phi_dot*v*sin(phi) + (v*v)*(_z0*_z8 + _z6))/_z8
    return energy


def dissipation(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z7 = (l*l)
    _z8 = I + J + (b*b)*m
    _z9 = 1/l
    _z0 = _z7*m - _z8
    _z2 = 1/_z7
    _z3 = J*_z9
    _z5 = -_z8
    def reduced(_state, _inputs):
        _, _, _, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _z10 = cos(phi)
        _z11 = (_z10*_z10)
        _z12 = 1/_z11
        _z13 = sin(phi)
        _z15 = (_z10*_z10*_z10)
        _z16 = phi_dot*v
        _z14 = _z13*_z3/_z10
        return ((_z12*_z2*(_z0*_z11 + _z8), _z14), (_z14, J)), (_z2*(_z13*_z16*_z5 + _z15*_z7*u_drive)/_z15, _z12*_z9*(-J*_z16 + _z11*l*u_steering))
    return reduced


def linearisation(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z23 = 1/l
    _z24 = (l*l)
    _z25 = _z24*m
    _z26 = -_z25
    _z27 = (b*b)*m
    _z28 = I + _z27
    _z29 = J + _z28
    _z30 = _z26 + _z28
    _z31 = 2*I
    _z32 = 2*_z27
    _z33 = 1/J
    _z34 = _z23*_z33
    _z35 = 2*_z34
    _z1 = -_z26 - _z29
    _z3 = -_z29
    _z5 = -_z28
    _z7 = -_z31
    _z8 = -2*J
    _z9 = -_z32
    _z10 = 2*_z25
    _z13 = -2*l
    _z14 = -3*_z24
    _z15 = -3*I - 3*J + 3*_z24*m - 3*_z27
    _z16 = 2*_z24*m - _z31 - _z32
    _z17 = J*_z29
    _z20 = _z30*_z35
    _z21 = J*_z24
    def linearisation(_state, _inputs):
        _, _, theta, phi, v, phi_dot = _state
        u_drive, u_steering = _inputs
        _z36 = sin(theta)
        _z37 = cos(theta)
        _z39 = cos(phi)
        _z40 = (_z39*_z39)
        _z41 = 1/_z40
        _z42 = sin(phi)
        _z43 = (_z42*_z42)
        _z44 = _z42/_z39
        _z47 = J*_z40
        _z50 = J*phi_dot
        _z51 = _z39*_z42
        _z52 = (_z39*_z39*_z39)
        _z63 = _z40*_z42
        _z68 = J*_z51
        _z38 = _z23*v
        _z45 = _z30*_z40 + _z5
        _z46 = 1/_z45
        _z48 = I*_z40 + _z26*_z40 + _z27*_z40 + _z3 + _z47
        _z49 = _z46*_z48
        _z53 = _z1*_z52 + _z29*_z39
        _z54 = 1/_z53
        _z55 = _z3*_z42
        _z56 = _z55*phi_dot
        _z57 = _z24*_z52
        _z58 = _z56*v + _z57*u_drive
        _z59 = _z54*_z58
        _z60 = -J*_z51*_z59 + _z40*l*u_steering - _z50*v
        _z61 = _z42*_z60
        _z62 = _z49*_z61
        _z64 = (_z15*_z63 + _z29*_z42)/(_z53*_z53)
        _z65 = _z46*(_z10*_z51 + _z51*_z7 + _z51*_z8 + _z51*_z9)
        _z66 = _z39*_z60
        _z67 = _z14*_z63*u_drive + _z3*_z39*phi_dot*v
        _z69 = J*_z43*_z54*_z58 + _z13*_z39*_z42*u_steering - _z47*_z59 - _z54*_z67*_z68 - _z58*_z64*_z68
        _z70 = _z42*_z49
        _z71 = _z48/(_z45*_z45)
        _z72 = _z17*_z39*_z43*_z54*phi_dot - _z50
        _z73 = -J*v + _z17*_z39*_z43*_z54*v
        _z74 = _z34*_z41
        _z75 = _z49*_z74
        _z76 = -_z40*_z54*_z70*l
        return _numpy.array([[0, 0, -_z36*v, 0, _z37, 0], [0, 0, _z37*v, 0, _z36, 0], [0, 0, 0, _z38*_z41*_z43 + _z38, _z23*_z44, 0], [0, 0, 0, 0, 0, 1], [0, 0, 0, _z54*(_z16*_z43*_z66*_z71 - _z49*_z66 - _z61*_z65 + _z67 - _z69*_z70) + _z64*(_z58 - _z62), _z54*(_z56 - _z70*_z72), _z54*(_z55*v - _z70*_z73)], [0, 0, 0, _z20*_z44*_z60*_z71 + _z35*_z62/_z52 + _z60*_z65*_z74 + _z69*_z75, _z72*_z75, _z73*_z75]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [0, 0], [_z54*(_z21*(_z39*_z39*_z39*_z39)*_z43*_z49*_z54 + _z57), _z76], [_z76, _z33*_z49]], dtype=_float)
    return linearisation


def configuration(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """(q, q') of the state x (q' = B(q) s)."""
    l = wheelbase
    _z0 = 1/l
    def configuration(_state):
        x, y, theta, phi, v, phi_dot = _state
        return _numpy.array([x, y, theta, phi], dtype=_float), _numpy.array([v*cos(theta), v*sin(theta), _z0*v*sin(phi)/cos(phi), phi_dot], dtype=_float)
    return configuration


def state_from(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, theta, phi = _coordinates
        x_dot, y_dot, _, phi_dot = _velocities
        return _numpy.array([x, y, theta, phi, x_dot*cos(theta) + y_dot*sin(theta), phi_dot], dtype=_float)
    return state_from


def mass_matrix(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z2 = b*m
    _z0 = -_z2
    def mass_matrix(_coordinates):
        _, _, theta, _ = _coordinates
        _z3 = _z0*sin(theta)
        _z4 = _z2*cos(theta)
        return _numpy.array([[m, 0, _z3, 0], [0, m, _z4, 0], [_z3, _z4, I + J + (b*b)*m, J], [0, 0, J, J]], dtype=_float)
    return mass_matrix


def constraint_matrix(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """A(q) of A(q) q' = 0."""
    l = wheelbase
    def constraint_matrix(_coordinates):
        _, _, theta, phi = _coordinates
        _z0 = sin(theta)
        _z1 = cos(theta)
        _z2 = sin(phi)
        _z3 = cos(phi)
        return _numpy.array([[-_z0, _z1, 0, 0], [-_z0*_z3 - _z1*_z2, -_z0*_z2 + _z1*_z3, _z3*l, 0]], dtype=_float)
    return constraint_matrix


def velocity_force(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    m = mass
    b = com_offset
    _z0 = -b*m
    def velocity_force(_coordinates, _velocities):
        _, _, theta, _ = _coordinates
        x_dot, y_dot, theta_dot, _ = _velocities
        _z1 = _z0*theta_dot
        return _numpy.array([0, 0, _z1*x_dot*cos(theta) + _z1*y_dot*sin(theta), 0], dtype=_float)
    return velocity_force


def generalised_forces(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        _, _, theta, _ = _coordinates
        u_drive, u_steering = _inputs
        return _numpy.array([u_drive*cos(theta), u_drive*sin(theta), 0, u_steering], dtype=_float)
    return generalised_forces


def dla_velocity(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z7 = (l*l)
    _z8 = I + J + (b*b)*m
    _z9 = 1/l
    _z0 = _z7*m - _z8
    _z3 = -(J*J)
    _z4 = -J*l
    _z5 = -J*_z9
    def dla_velocity(_coordinates, _momenta):
        _, _, theta, phi = _coordinates
        _p_x, _p_y, _p_theta, _p_phi = _momenta
        _z10 = cos(theta)
        _z11 = cos(phi)
        _z12 = (_z11*_z11)
        _z14 = sin(phi)
        _z15 = sin(theta)
        _z16 = _z14/_z11
        _z13 = 1/(_z0*_z12 + _z8)
        _z17 = _p_theta*_z16*_z9 + _p_x*_z10 + _p_y*_z15
        _z18 = _z11*_z13*_z14
        _z19 = (_p_phi + _z17*_z18*_z4)/(J + _z13*(_z14*_z14)*_z3)
        _z20 = _z16*_z19*_z5 + _z17
        _z21 = _z12*_z13*_z20*_z7
        return [_z10*_z21, _z15*_z21, _z18*_z20*l, _z19]
    return dla_velocity


def dla_start(wheelbase, mass, yaw_inertia, com_offset, steering_inertia):
    """(q, p = M(q) q') of the state."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _z4 = 1/l
    _z5 = _z4*b*m
    _z0 = -_z5
    _z2 = _z4*(I + J + (b*b)*m)
    _z3 = J*_z4
    def dla_start(_state):
        x, y, theta, phi, v, phi_dot = _state
        _z6 = cos(theta)
        _z7 = m*v
        _z8 = sin(theta)
        _z9 = v*sin(phi)/cos(phi)
        _z10 = J*phi_dot
        return [x, y, theta, phi], [_z0*_z8*_z9 + _z6*_z7, _z5*_z6*_z9 + _z7*_z8, _z10 + _z2*_z9, _z10 + _z3*_z9]
    return dla_start


def dla_step(wheelbase, mass, yaw_inertia, com_offset, steering_inertia, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    l = wheelbase
    m = mass
    I = yaw_inertia
    b = com_offset
    J = steering_inertia
    _zv7 = (l*l)
    _zv8 = I + J + (b*b)*m
    _zv9 = 1/l
    _zv0 = _zv7*m - _zv8
    _zv3 = -(J*J)
    _zv4 = -J*l
    _zv5 = -J*_zv9
    _zr20 = (1/2)*_dt
    _zr21 = 1/_dt
    _zr22 = _zr21*m
    _zr23 = _zr22*b
    _zr4 = -_zr22
    _zr8 = -_zr23
    _zr9 = -b*m/(_dt*_dt)
    _zr12 = -J*_zr21
    _zr13 = -_zr21*(I + J + (b*b)*m)
    _zj4 = 1/_dt
    _zj5 = _zj4*m
    _zj6 = _zj5*b
    _zj7 = -_zj5
    _zj17 = -J*_zj4
    _zj2 = -_zj6
    _zp10 = 1/_dt
    _zp11 = _zp10*m
    _zp12 = (1/2)*_dt
    _zp13 = _zp11*b
    _zp3 = -_zp13
    _zp5 = -b*m/(_dt*_dt)
    _zp7 = J*_zp10
    _zp8 = _zp10*(I + J + (b*b)*m)
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_theta, _q0_phi = _q0
        _p_x, _p_y, _p_theta, _p_phi = _p0
        u_drive, u_steering = _inputs
        _zv10 = cos(_q0_theta)
        _zv11 = cos(_q0_phi)
        _zv12 = (_zv11*_zv11)
        _zv14 = sin(_q0_phi)
        _zv15 = sin(_q0_theta)
        _zv16 = _zv14/_zv11
        _zv13 = 1/(_zv0*_zv12 + _zv8)
        _zv17 = _p_theta*_zv16*_zv9 + _p_x*_zv10 + _p_y*_zv15
        _zv18 = _zv11*_zv13*_zv14
        _zv19 = (_p_phi + _zv17*_zv18*_zv4)/(J + _zv13*(_zv14*_zv14)*_zv3)
        _zv20 = _zv16*_zv19*_zv5 + _zv17
        _zv21 = _zv12*_zv13*_zv20*_zv7
        _q1_x = _q0_x + _dt * (_zv10*_zv21)
        _q1_y = _q0_y + _dt * (_zv15*_zv21)
        _q1_theta = _q0_theta + _dt * (_zv18*_zv20*l)
        _q1_phi = _q0_phi + _dt * (_zv19)
        _lam0 = 0.0
        _lam1 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_theta), abs(_p_phi)))
        _zr16 = sin(_q0_theta)
        _zr17 = sin(_q0_phi)
        _zr18 = cos(_q0_theta)
        _zr19 = cos(_q0_phi)
        _zr1 = _zr16*_zr19 + _zr17*_zr18
        _zr2 = (1/2)*_q0_theta
        _zr3 = _zr20*u_drive
        _zr6 = -_zr18
        _zr7 = _zr16*_zr17 - _zr18*_zr19
        _zr11 = -_zr19*l
        _zr14 = _p_phi + _zr20*u_steering
        _zr15 = (1/2)*_q0_phi
        _zj11 = sin(_q0_theta)
        _zj12 = sin(_q0_phi)
        _zj13 = cos(_q0_theta)
        _zj14 = cos(_q0_phi)
        _zj0 = (1/2)*_q0_theta
        _zj3 = (1/2)*_q0_phi
        _zp1 = (1/2)*_q0_theta
        _zp2 = _zp12*u_drive
        _zp9 = _zp12*u_steering
        _factored = False
        for _ in _range(50):
            _zr24 = -_q0_x + _q1_x
            _zr28 = -_q0_theta + _q1_theta
            _zr30 = -_q0_y + _q1_y
            _zr25 = (1/2)*_q1_theta + _zr2
            _zr26 = cos(_zr25)
            _zr27 = sin(_zr25)
            _zr29 = _zr27*_zr28
            _zr31 = _zr26*_zr28
            _zr32 = _zr12*(-_q0_phi + _q1_phi)
            _zr33 = _zr24*_zr27
            _zr34 = (1/2)*_q1_phi + _zr15
            _zr35 = cos(_zr34)
            _zr36 = sin(_zr34)
            _res0 = _lam0*_zr16 + _lam1*_zr1 + _p_x + _zr23*_zr29 + _zr24*_zr4 + _zr26*_zr3
            _res1 = _lam0*_zr6 + _lam1*_zr7 + _p_y + _zr27*_zr3 + _zr30*_zr4 + _zr31*_zr8
            _res2 = _lam1*_zr11 + _p_theta + _zr13*_zr28 + _zr20*(_zr24*_zr31*_zr9 + _zr29*_zr30*_zr9) + _zr23*_zr33 + _zr26*_zr30*_zr8 + _zr32
            _res3 = _zr12*_zr28 + _zr14 + _zr32
            _res4 = _zr26*_zr30 - _zr33
            _res5 = _zr24*(-_zr26*_zr36 - _zr27*_zr35) + _zr28*_zr35*l + _zr30*(_zr26*_zr35 - _zr27*_zr36)
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3), abs(_res4), abs(_res5)) < _tolerance:
                break
            if not _factored:
                _zj8 = (1/2)*_q1_theta + _zj0
                _zj9 = sin(_zj8)
                _zj10 = _zj6*_zj9
                _zj15 = cos(_zj8)
                _zj16 = _zj15*_zj2
                _zj18 = (1/2)*_q1_phi + _zj3
                _zj19 = sin(_zj18)
                _zj20 = cos(_zj18)
                _jac0_0 = _zj7
                _jac0_2 = _zj10
                _jac0_4 = _zj11
                _jac0_5 = _zj11*_zj14 + _zj12*_zj13
                _jac1_1 = _zj7
                _jac1_2 = _zj16
                _jac1_4 = -_zj13
                _jac1_5 = _zj11*_zj12 - _zj13*_zj14
                _jac2_0 = _zj10
                _jac2_1 = _zj16
                _jac2_2 = _zj4*(-I - J - (b*b)*m)
                _jac2_3 = _zj17
                _jac2_5 = -_zj14*l
                _jac3_2 = _zj17
                _jac3_3 = _zj17
                _jac4_0 = -_zj9
                _jac4_1 = _zj15
                _jac5_0 = -_zj15*_zj19 - _zj20*_zj9
                _jac5_1 = _zj15*_zj20 - _zj19*_zj9
                _jac5_2 = _zj20*l
                _low2_0 = _jac2_0 / _jac0_0
                _jac2_2 = _jac2_2 - _low2_0 * _jac0_2
                _jac2_4 = - _low2_0 * _jac0_4
                _jac2_5 = _jac2_5 - _low2_0 * _jac0_5
                _low4_0 = _jac4_0 / _jac0_0
                _jac4_2 = - _low4_0 * _jac0_2
                _jac4_4 = - _low4_0 * _jac0_4
                _jac4_5 = - _low4_0 * _jac0_5
                _low5_0 = _jac5_0 / _jac0_0
                _jac5_2 = _jac5_2 - _low5_0 * _jac0_2
                _jac5_4 = - _low5_0 * _jac0_4
                _jac5_5 = - _low5_0 * _jac0_5
                _low2_1 = _jac2_1 / _jac1_1
                _jac2_2 = _jac2_2 - _low2_1 * _jac1_2
                _jac2_4 = _jac2_4 - _low2_1 * _jac1_4
                _jac2_5 = _jac2_5 - _low2_1 * _jac1_5
                _low4_1 = _jac4_1 / _jac1_1
                _jac4_2 = _jac4_2 - _low4_1 * _jac1_2
                _jac4_4 = _jac4_4 - _low4_1 * _jac1_4
                _jac4_5 = _jac4_5 - _low4_1 * _jac1_5
                _low5_1 = _jac5_1 / _jac1_1
                _jac5_2 = _jac5_2 - _low5_1 * _jac1_2
                _jac5_4 = _jac5_4 - _low5_1 * _jac1_4
                _jac5_5 = _jac5_5 - _low5_1 * _jac1_5
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _jac3_4 = - _low3_2 * _jac2_4
                _jac3_5 = - _low3_2 * _jac2_5
                _low4_2 = _jac4_2 / _jac2_2
                _jac4_3 = - _low4_2 * _jac2_3
                _jac4_4 = _jac4_4 - _low4_2 * _jac2_4
                _jac4_5 = _jac4_5 - _low4_2 * _jac2_5
                _low5_2 = _jac5_2 / _jac2_2
                _jac5_3 = - _low5_2 * _jac2_3
                _jac5_4 = _jac5_4 - _low5_2 * _jac2_4
                _jac5_5 = _jac5_5 - _low5_2 * _jac2_5
                _low4_3 = _jac4_3 / _jac3_3
                _jac4_4 = _jac4_4 - _low4_3 * _jac3_4
                _jac4_5 = _jac4_5 - _low4_3 * _jac3_5
                _low5_3 = _jac5_3 / _jac3_3
                _jac5_4 = _jac5_4 - _low5_3 * _jac3_4
                _jac5_5 = _jac5_5 - _low5_3 * _jac3_5
                _low5_4 = _jac5_4 / _jac4_4
                _jac5_5 = _jac5_5 - _low5_4 * _jac4_5
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor4 = -_res4
            _cor5 = -_res5
            _cor2 -= _low2_0 * _cor0
            _cor4 -= _low4_0 * _cor0
            _cor5 -= _low5_0 * _cor0
            _cor2 -= _low2_1 * _cor1
            _cor4 -= _low4_1 * _cor1
            _cor5 -= _low5_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor4 -= _low4_2 * _cor2
            _cor5 -= _low5_2 * _cor2
            _cor4 -= _low4_3 * _cor3
            _cor5 -= _low5_3 * _cor3
            _cor5 -= _low5_4 * _cor4
            _cor5 = _cor5 / _jac5_5
            _cor4 = (_cor4 - _jac4_5 * _cor5) / _jac4_4
            _cor3 = (_cor3 - _jac3_4 * _cor4 - _jac3_5 * _cor5) / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3 - _jac2_4 * _cor4 - _jac2_5 * _cor5) / _jac2_2
            _cor1 = (_cor1 - _jac1_2 * _cor2 - _jac1_4 * _cor4 - _jac1_5 * _cor5) / _jac1_1
            _cor0 = (_cor0 - _jac0_2 * _cor2 - _jac0_4 * _cor4 - _jac0_5 * _cor5) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_theta += _cor2
            _q1_phi += _cor3
            _lam0 += _cor4
            _lam1 += _cor5
        _zp14 = -_q0_x + _q1_x
        _zp17 = -_q0_theta + _q1_theta
        _zp20 = -_q0_y + _q1_y
        _zp15 = (1/2)*_q1_theta + _zp1
        _zp16 = cos(_zp15)
        _zp18 = sin(_zp15)
        _zp19 = _zp18*_zp3
        _zp21 = _zp13*_zp16
        _zp22 = _zp7*(-_q0_phi + _q1_phi)
        _zp23 = _zp17*_zp5
        return [_q1_x, _q1_y, _q1_theta, _q1_phi], [_zp11*_zp14 + _zp16*_zp2 + _zp17*_zp19, _zp11*_zp20 + _zp17*_zp21 + _zp18*_zp2, _zp12*(_zp14*_zp16*_zp23 + _zp18*_zp20*_zp23) + _zp14*_zp19 + _zp17*_zp8 + _zp20*_zp21 + _zp22, _zp17*_zp7 + _zp22 + _zp9]
    return dla_step
