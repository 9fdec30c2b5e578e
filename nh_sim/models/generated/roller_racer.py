"""The roller racer (Bloch §1.11), with viscous wheel drag.

Generated from the declaration 'roller_racer' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'theta', 'phi', 'v', 'phi_dot'),
inputs ('handlebar',); each function takes the parameters
('mass', 'inertia_body1', 'inertia_body2', 'd1', 'd2', 'wheel_damping') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z15 = (d1*d1)
    _z16 = -_z15*m
    _z17 = I1 + I2
    _z18 = d1*d2
    _z19 = (d2*d2)
    _z20 = _z19*m
    _z0 = -_z16 - _z17
    _z1 = 2*_z18*m
    _z2 = _z17 + _z20
    _z3 = _z15 + _z19
    _z4 = 4*_z18
    _z5 = -_z17
    _z6 = -_z17*_z18
    _z7 = I2*(-I1 - _z16)
    _z8 = I1*(I2 + _z20)
    _z9 = I2*d1
    _z10 = -I1*d2
    _z11 = _z18*b
    _z13 = _z15*_z19*b
    _z14 = _z15*m
    def rates(_state, _inputs):
        _, _, theta, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _z21 = cos(phi)
        _z22 = _z21*d1 + d2
        _z23 = 1/_z22
        _z24 = sin(phi)
        _z25 = (_z21*_z21)
        _z30 = (_z22*_z22*_z22)
        _z31 = (phi_dot*phi_dot)
        _z32 = _z21*d2 + d1
        _z33 = _z32*phi_dot
        _z34 = _z24*v
        _z36 = (_z21 - 1)*(_z21 + 1)
        _z26 = _z1*_z21 + _z2
        _z27 = 1/(_z0*_z25 + _z26)
        _z28 = _z10 + _z21*_z9
        _z29 = _z24*_z28
        _z35 = _z11*_z22
        _z37 = -_z22*b*v*(_z21*_z4 + _z25*_z3 + _z3) + _z24*_z33*_z35 + _z31*_z36*_z6 + _z33*_z34*_z5
        _z38 = (-I1*_z25 - I2*_z25 + _z14*_z25 + _z26)*(_z13*_z22*_z36*phi_dot + _z18*_z29*_z31 - _z27*_z29*_z37 - _z28*_z33*v + _z30*u_handlebar + _z32*_z34*_z35)/(_z25*_z7 + _z8)
        return (v*cos(theta), v*sin(theta), _z23*(_z24*v - d2*phi_dot), phi_dot, _z23*_z27*(_z37 - _z29*_z38/(_z22*_z22)), _z38/_z30)
    return rates


def rates_batch(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z15 = d1**2
    _z16 = -_z15*m
    _z17 = I1 + I2
    _z18 = d1*d2
    _z19 = d2**2
    _z20 = _z19*m
    _z0 = -_z16 - _z17
    _z1 = 2*_z18*m
    _z2 = _z17 + _z20
    _z3 = _z15 + _z19
    _z4 = 4*_z18
    _z5 = -_z17
    _z6 = -_z17*_z18
    _z7 = I2*(-I1 - _z16)
    _z8 = I1*(I2 + _z20)
    _z9 = I2*d1
    _z10 = -I1*d2
    _z11 = _z18*b
    _z13 = _z15*_z19*b
    _z14 = _z15*m
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, theta, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _z21 = _numpy.cos(phi)
        _z22 = _z21*d1 + d2
        _z23 = _z22**(-1.0)
        _z24 = _numpy.sin(phi)
        _z25 = _z21**2
        _z30 = _z22**3
        _z31 = phi_dot**2
        _z32 = _z21*d2 + d1
        _z33 = _z32*phi_dot
        _z34 = _z24*v
        _z36 = (_z21 - 1)*(_z21 + 1)
        _z26 = _z1*_z21 + _z2
        _z27 = (_z0*_z25 + _z26)**(-1.0)
        _z28 = _z10 + _z21*_z9
        _z29 = _z24*_z28
        _z35 = _z11*_z22
        _z37 = -_z22*b*v*(_z21*_z4 + _z25*_z3 + _z3) + _z24*_z33*_z35 + _z31*_z36*_z6 + _z33*_z34*_z5
        _z38 = (-I1*_z25 - I2*_z25 + _z14*_z25 + _z26)*(_z13*_z22*_z36*phi_dot + _z18*_z29*_z31 - _z27*_z29*_z37 - _z28*_z33*v + _z30*u_handlebar + _z32*_z34*_z35)/(_z25*_z7 + _z8)
        return (v*_numpy.cos(theta), v*_numpy.sin(theta), _z23*(_z24*v - d2*phi_dot), phi_dot, _z23*_z27*(_z37 - _z29*_z38/_z22**2), _z38/_z30)
    return rates_batch


def rk4_step(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z15 = (d1*d1)
    _z16 = -_z15*m
    _z17 = I1 + I2
    _z18 = d1*d2
    _z19 = (d2*d2)
    _z20 = _z19*m
    _z0 = -_z16 - _z17
    _z1 = 2*_z18*m
    _z2 = _z17 + _z20
    _z3 = _z15 + _z19
    _z4 = 4*_z18
    _z5 = -_z17
    _z6 = -_z17*_z18
    _z7 = I2*(-I1 - _z16)
    _z8 = I1*(I2 + _z20)
    _z9 = I2*d1
    _z10 = -I1*d2
    _z11 = _z18*b
    _z13 = _z15*_z19*b
    _z14 = _z15*m
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, theta, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _z21 = cos(phi)
        _z22 = _z21*d1 + d2
        _z23 = 1/_z22
        _z24 = sin(phi)
        _z25 = (_z21*_z21)
        _z30 = (_z22*_z22*_z22)
        _z31 = (phi_dot*phi_dot)
        _z32 = _z21*d2 + d1
        _z33 = _z32*phi_dot
        _z34 = _z24*v
        _z36 = (_z21 - 1)*(_z21 + 1)
        _z26 = _z1*_z21 + _z2
        _z27 = 1/(_z0*_z25 + _z26)
        _z28 = _z10 + _z21*_z9
        _z29 = _z24*_z28
        _z35 = _z11*_z22
        _z37 = -_z22*b*v*(_z21*_z4 + _z25*_z3 + _z3) + _z24*_z33*_z35 + _z31*_z36*_z6 + _z33*_z34*_z5
        _z38 = (-I1*_z25 - I2*_z25 + _z14*_z25 + _z26)*(_z13*_z22*_z36*phi_dot + _z18*_z29*_z31 - _z27*_z29*_z37 - _z28*_z33*v + _z30*u_handlebar + _z32*_z34*_z35)/(_z25*_z7 + _z8)
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _k1_theta = _z23*(_z24*v - d2*phi_dot)
        _k1_v = _z23*_z27*(_z37 - _z29*_z38/(_z22*_z22))
        _k1_phi_dot = _z38/_z30
        _s2_theta = theta + _half * _k1_theta
        _s2_phi = phi + _half * phi_dot
        _s2_v = v + _half * _k1_v
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _z21_2 = cos(_s2_phi)
        _z22_2 = _z21_2*d1 + d2
        _z23_2 = 1/_z22_2
        _z24_2 = sin(_s2_phi)
        _z25_2 = (_z21_2*_z21_2)
        _z30_2 = (_z22_2*_z22_2*_z22_2)
        _z31_2 = (_s2_phi_dot*_s2_phi_dot)
        _z32_2 = _z21_2*d2 + d1
        _z33_2 = _s2_phi_dot*_z32_2
        _z34_2 = _s2_v*_z24_2
        _z36_2 = (_z21_2 - 1)*(_z21_2 + 1)
        _z26_2 = _z1*_z21_2 + _z2
        _z27_2 = 1/(_z0*_z25_2 + _z26_2)
        _z28_2 = _z10 + _z21_2*_z9
        _z29_2 = _z24_2*_z28_2
        _z35_2 = _z11*_z22_2
        _z37_2 = -_s2_v*_z22_2*b*(_z21_2*_z4 + _z25_2*_z3 + _z3) + _z24_2*_z33_2*_z35_2 + _z31_2*_z36_2*_z6 + _z33_2*_z34_2*_z5
        _z38_2 = (-I1*_z25_2 - I2*_z25_2 + _z14*_z25_2 + _z26_2)*(_s2_phi_dot*_z13*_z22_2*_z36_2 - _s2_v*_z28_2*_z33_2 + _z18*_z29_2*_z31_2 - _z27_2*_z29_2*_z37_2 + _z30_2*u_handlebar + _z32_2*_z34_2*_z35_2)/(_z25_2*_z7 + _z8)
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_theta = _z23_2*(-_s2_phi_dot*d2 + _s2_v*_z24_2)
        _k2_v = _z23_2*_z27_2*(_z37_2 - _z29_2*_z38_2/(_z22_2*_z22_2))
        _k2_phi_dot = _z38_2/_z30_2
        _s3_theta = theta + _half * _k2_theta
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_v = v + _half * _k2_v
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _z21_3 = cos(_s3_phi)
        _z22_3 = _z21_3*d1 + d2
        _z23_3 = 1/_z22_3
        _z24_3 = sin(_s3_phi)
        _z25_3 = (_z21_3*_z21_3)
        _z30_3 = (_z22_3*_z22_3*_z22_3)
        _z31_3 = (_s3_phi_dot*_s3_phi_dot)
        _z32_3 = _z21_3*d2 + d1
        _z33_3 = _s3_phi_dot*_z32_3
        _z34_3 = _s3_v*_z24_3
        _z36_3 = (_z21_3 - 1)*(_z21_3 + 1)
        _z26_3 = _z1*_z21_3 + _z2
        _z27_3 = 1/(_z0*_z25_3 + _z26_3)
        _z28_3 = _z10 + _z21_3*_z9
        _z29_3 = _z24_3*_z28_3
        _z35_3 = _z11*_z22_3
        _z37_3 = -_s3_v*_z22_3*b*(_z21_3*_z4 + _z25_3*_z3 + _z3) + _z24_3*_z33_3*_z35_3 + _z31_3*_z36_3*_z6 + _z33_3*_z34_3*_z5
        _z38_3 = (-I1*_z25_3 - I2*_z25_3 + _z14*_z25_3 + _z26_3)*(_s3_phi_dot*_z13*_z22_3*_z36_3 - _s3_v*_z28_3*_z33_3 + _z18*_z29_3*_z31_3 - _z27_3*_z29_3*_z37_3 + _z30_3*u_handlebar + _z32_3*_z34_3*_z35_3)/(_z25_3*_z7 + _z8)
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_theta = _z23_3*(-_s3_phi_dot*d2 + _s3_v*_z24_3)
        _k3_v = _z23_3*_z27_3*(_z37_3 - _z29_3*_z38_3/(_z22_3*_z22_3))
        _k3_phi_dot = _z38_3/_z30_3
        _s4_theta = theta + _dt * _k3_theta
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_v = v + _dt * _k3_v
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _z21_4 = cos(_s4_phi)
        _z22_4 = _z21_4*d1 + d2
        _z23_4 = 1/_z22_4
        _z24_4 = sin(_s4_phi)
        _z25_4 = (_z21_4*_z21_4)
        _z30_4 = (_z22_4*_z22_4*_z22_4)
        _z31_4 = (_s4_phi_dot*_s4_phi_dot)
        _z32_4 = _z21_4*d2 + d1
        _z33_4 = _s4_phi_dot*_z32_4
        _z34_4 = _s4_v*_z24_4
        _z36_4 = (_z21_4 - 1)*(_z21_4 + 1)
        _z26_4 = _z1*_z21_4 + _z2
        _z27_4 = 1/(_z0*_z25_4 + _z26_4)
        _z28_4 = _z10 + _z21_4*_z9
        _z29_4 = _z24_4*_z28_4
        _z35_4 = _z11*_z22_4
        _z37_4 = -_s4_v*_z22_4*b*(_z21_4*_z4 + _z25_4*_z3 + _z3) + _z24_4*_z33_4*_z35_4 + _z31_4*_z36_4*_z6 + _z33_4*_z34_4*_z5
        _z38_4 = (-I1*_z25_4 - I2*_z25_4 + _z14*_z25_4 + _z26_4)*(_s4_phi_dot*_z13*_z22_4*_z36_4 - _s4_v*_z28_4*_z33_4 + _z18*_z29_4*_z31_4 - _z27_4*_z29_4*_z37_4 + _z30_4*u_handlebar + _z32_4*_z34_4*_z35_4)/(_z25_4*_z7 + _z8)
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_theta = _z23_4*(-_s4_phi_dot*d2 + _s4_v*_z24_4)
        _k4_v = _z23_4*_z27_4*(_z37_4 - _z29_4*_z38_4/(_z22_4*_z22_4))
        _k4_phi_dot = _z38_4/_z30_4
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (_k1_theta + 2.0 * (_k2_theta + _k3_theta) + _k4_theta),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            v + _sixth * (_k1_v + 2.0 * (_k2_v + _k3_v) + _k4_v),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot))
    return rk4_step


def dopri5_pair(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z15 = (d1*d1)
    _z16 = -_z15*m
    _z17 = I1 + I2
    _z18 = d1*d2
    _z19 = (d2*d2)
    _z20 = _z19*m
    _z0 = -_z16 - _z17
    _z1 = 2*_z18*m
    _z2 = _z17 + _z20
    _z3 = _z15 + _z19
    _z4 = 4*_z18
    _z5 = -_z17
    _z6 = -_z17*_z18
    _z7 = I2*(-I1 - _z16)
    _z8 = I1*(I2 + _z20)
    _z9 = I2*d1
    _z10 = -I1*d2
    _z11 = _z18*b
    _z13 = _z15*_z19*b
    _z14 = _z15*m
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, theta, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _k1_x, _k1_y, _k1_theta, _k1_phi, _k1_v, _k1_phi_dot = _rates
        _s2_theta = theta + _h * (0.2 * _k1_theta)
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_v = v + _h * (0.2 * _k1_v)
        _s2_phi_dot = phi_dot + _h * (0.2 * _k1_phi_dot)
        _z21_2 = cos(_s2_phi)
        _z22_2 = _z21_2*d1 + d2
        _z23_2 = 1/_z22_2
        _z24_2 = sin(_s2_phi)
        _z25_2 = (_z21_2*_z21_2)
        _z30_2 = (_z22_2*_z22_2*_z22_2)
        _z31_2 = (_s2_phi_dot*_s2_phi_dot)
        _z32_2 = _z21_2*d2 + d1
        _z33_2 = _s2_phi_dot*_z32_2
        _z34_2 = _s2_v*_z24_2
        _z36_2 = (_z21_2 - 1)*(_z21_2 + 1)
        _z26_2 = _z1*_z21_2 + _z2
        _z27_2 = 1/(_z0*_z25_2 + _z26_2)
        _z28_2 = _z10 + _z21_2*_z9
        _z29_2 = _z24_2*_z28_2
        _z35_2 = _z11*_z22_2
        _z37_2 = -_s2_v*_z22_2*b*(_z21_2*_z4 + _z25_2*_z3 + _z3) + _z24_2*_z33_2*_z35_2 + _z31_2*_z36_2*_z6 + _z33_2*_z34_2*_z5
        _z38_2 = (-I1*_z25_2 - I2*_z25_2 + _z14*_z25_2 + _z26_2)*(_s2_phi_dot*_z13*_z22_2*_z36_2 - _s2_v*_z28_2*_z33_2 + _z18*_z29_2*_z31_2 - _z27_2*_z29_2*_z37_2 + _z30_2*u_handlebar + _z32_2*_z34_2*_z35_2)/(_z25_2*_z7 + _z8)
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_theta = _z23_2*(-_s2_phi_dot*d2 + _s2_v*_z24_2)
        _k2_v = _z23_2*_z27_2*(_z37_2 - _z29_2*_z38_2/(_z22_2*_z22_2))
        _k2_phi_dot = _z38_2/_z30_2
        _s3_theta = theta + _h * (0.075 * _k1_theta + 0.225 * _k2_theta)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_v = v + _h * (0.075 * _k1_v + 0.225 * _k2_v)
        _s3_phi_dot = phi_dot + _h * (0.075 * _k1_phi_dot + 0.225 * _k2_phi_dot)
        _z21_3 = cos(_s3_phi)
        _z22_3 = _z21_3*d1 + d2
        _z23_3 = 1/_z22_3
        _z24_3 = sin(_s3_phi)
        _z25_3 = (_z21_3*_z21_3)
        _z30_3 = (_z22_3*_z22_3*_z22_3)
        _z31_3 = (_s3_phi_dot*_s3_phi_dot)
        _z32_3 = _z21_3*d2 + d1
        _z33_3 = _s3_phi_dot*_z32_3
        _z34_3 = _s3_v*_z24_3
        _z36_3 = (_z21_3 - 1)*(_z21_3 + 1)
        _z26_3 = _z1*_z21_3 + _z2
        _z27_3 = 1/(_z0*_z25_3 + _z26_3)
        _z28_3 = _z10 + _z21_3*_z9
        _z29_3 = _z24_3*_z28_3
        _z35_3 = _z11*_z22_3
        _z37_3 = -_s3_v*_z22_3*b*(_z21_3*_z4 + _z25_3*_z3 + _z3) + _z24_3*_z33_3*_z35_3 + _z31_3*_z36_3*_z6 + _z33_3*_z34_3*_z5
        _z38_3 = (-I1*_z25_3 - I2*_z25_3 + _z14*_z25_3 + _z26_3)*(_s3_phi_dot*_z13*_z22_3*_z36_3 - _s3_v*_z28_3*_z33_3 + _z18*_z29_3*_z31_3 - _z27_3*_z29_3*_z37_3 + _z30_3*u_handlebar + _z32_3*_z34_3*_z35_3)/(_z25_3*_z7 + _z8)
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_theta = _z23_3*(-_s3_phi_dot*d2 + _s3_v*_z24_3)
        _k3_v = _z23_3*_z27_3*(_z37_3 - _z29_3*_z38_3/(_z22_3*_z22_3))
        _k3_phi_dot = _z38_3/_z30_3
        _s4_theta = theta + _h * (0.9777777777777777 * _k1_theta + -3.7333333333333334 * _k2_theta + 3.5555555555555554 * _k3_theta)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_v = v + _h * (0.9777777777777777 * _k1_v + -3.7333333333333334 * _k2_v + 3.5555555555555554 * _k3_v)
        _s4_phi_dot = phi_dot + _h * (0.9777777777777777 * _k1_phi_dot + -3.7333333333333334 * _k2_phi_dot + 3.5555555555555554 * _k3_phi_dot)
        _z21_4 = cos(_s4_phi)
        _z22_4 = _z21_4*d1 + d2
        _z23_4 = 1/_z22_4
        _z24_4 = sin(_s4_phi)
        _z25_4 = (_z21_4*_z21_4)
        _z30_4 = (_z22_4*_z22_4*_z22_4)
        _z31_4 = (_s4_phi_dot*_s4_phi_dot)
        _z32_4 = _z21_4*d2 + d1
        _z33_4 = _s4_phi_dot*_z32_4
        _z34_4 = _s4_v*_z24_4
        _z36_4 = (_z21_4 - 1)*(_z21_4 + 1)
        _z26_4 = _z1*_z21_4 + _z2
        _z27_4 = 1/(_z0*_z25_4 + _z26_4)
        _z28_4 = _z10 + _z21_4*_z9
        _z29_4 = _z24_4*_z28_4
        _z35_4 = _z11*_z22_4
        _z37_4 = -_s4_v*_z22_4*b*(_z21_4*_z4 + _z25_4*_z3 + _z3) + _z24_4*_z33_4*_z35_4 + _z31_4*_z36_4*_z6 + _z33_4*_z34_4*_z5
        _z38_4 = (-I1*_z25_4 - I2*_z25_4 + _z14*_z25_4 + _z26_4)*(_s4_phi_dot*_z13*_z22_4*_z36_4 - _s4_v*_z28_4*_z33_4 + _z18*_z29_4*_z31_4 - _z27_4*_z29_4*_z37_4 + _z30_4*u_handlebar + _z32_4*_z34_4*_z35_4)/(_z25_4*_z7 + _z8)
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_theta = _z23_4*(-_s4_phi_dot*d2 + _s4_v*_z24_4)
        _k4_v = _z23_4*_z27_4*(_z37_4 - _z29_4*_z38_4/(_z22_4*_z22_4))
        _k4_phi_dot = _z38_4/_z30_4
        _s5_theta = theta + _h * (2.9525986892242035 * _k1_theta + -11.595793324188385 * _k2_theta + 9.822892851699436 * _k3_theta + -0.2908093278463649 * _k4_theta)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_v = v + _h * (2.9525986892242035 * _k1_v + -11.595793324188385 * _k2_v + 9.822892851699436 * _k3_v + -0.2908093278463649 * _k4_v)
        _s5_phi_dot = phi_dot + _h * (2.9525986892242035 * _k1_phi_dot + -11.595793324188385 * _k2_phi_dot + 9.822892851699436 * _k3_phi_dot + -0.2908093278463649 * _k4_phi_dot)
        _z21_5 = cos(_s5_phi)
        _z22_5 = _z21_5*d1 + d2
        _z23_5 = 1/_z22_5
        _z24_5 = sin(_s5_phi)
        _z25_5 = (_z21_5*_z21_5)
        _z30_5 = (_z22_5*_z22_5*_z22_5)
        _z31_5 = (_s5_phi_dot*_s5_phi_dot)
        _z32_5 = _z21_5*d2 + d1
        _z33_5 = _s5_phi_dot*_z32_5
        _z34_5 = _s5_v*_z24_5
        _z36_5 = (_z21_5 - 1)*(_z21_5 + 1)
        _z26_5 = _z1*_z21_5 + _z2
        _z27_5 = 1/(_z0*_z25_5 + _z26_5)
        _z28_5 = _z10 + _z21_5*_z9
        _z29_5 = _z24_5*_z28_5
        _z35_5 = _z11*_z22_5
        _z37_5 = -_s5_v*_z22_5*b*(_z21_5*_z4 + _z25_5*_z3 + _z3) + _z24_5*_z33_5*_z35_5 + _z31_5*_z36_5*_z6 + _z33_5*_z34_5*_z5
        _z38_5 = (-I1*_z25_5 - I2*_z25_5 + _z14*_z25_5 + _z26_5)*(_s5_phi_dot*_z13*_z22_5*_z36_5 - _s5_v*_z28_5*_z33_5 + _z18*_z29_5*_z31_5 - _z27_5*_z29_5*_z37_5 + _z30_5*u_handlebar + _z32_5*_z34_5*_z35_5)/(_z25_5*_z7 + _z8)
        _k5_x = _s5_v*cos(_s5_theta)
        _k5_y = _s5_v*sin(_s5_theta)
        _k5_theta = _z23_5*(-_s5_phi_dot*d2 + _s5_v*_z24_5)
        _k5_v = _z23_5*_z27_5*(_z37_5 - _z29_5*_z38_5/(_z22_5*_z22_5))
        _k5_phi_dot = _z38_5/_z30_5
        _s6_theta = theta + _h * (2.8462752525252526 * _k1_theta + -10.757575757575758 * _k2_theta + 8.906422717743473 * _k3_theta + 0.2784090909090909 * _k4_theta + -0.2735313036020583 * _k5_theta)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_v = v + _h * (2.8462752525252526 * _k1_v + -10.757575757575758 * _k2_v + 8.906422717743473 * _k3_v + 0.2784090909090909 * _k4_v + -0.2735313036020583 * _k5_v)
        _s6_phi_dot = phi_dot + _h * (2.8462752525252526 * _k1_phi_dot + -10.757575757575758 * _k2_phi_dot + 8.906422717743473 * _k3_phi_dot + 0.2784090909090909 * _k4_phi_dot + -0.2735313036020583 * _k5_phi_dot)
        _z21_6 = cos(_s6_phi)
        _z22_6 = _z21_6*d1 + d2
        _z23_6 = 1/_z22_6
        _z24_6 = sin(_s6_phi)
        _z25_6 = (_z21_6*_z21_6)
        _z30_6 = (_z22_6*_z22_6*_z22_6)
        _z31_6 = (_s6_phi_dot*_s6_phi_dot)
        _z32_6 = _z21_6*d2 + d1
        _z33_6 = _s6_phi_dot*_z32_6
        _z34_6 = _s6_v*_z24_6
        _z36_6 = (_z21_6 - 1)*(_z21_6 + 1)
        _z26_6 = _z1*_z21_6 + _z2
        _z27_6 = 1/(_z0*_z25_6 + _z26_6)
        _z28_6 = _z10 + _z21_6*_z9
        _z29_6 = _z24_6*_z28_6
        _z35_6 = _z11*_z22_6
        _z37_6 = -_s6_v*_z22_6*b*(_z21_6*_z4 + _z25_6*_z3 + _z3) + _z24_6*_z33_6*_z35_6 + _z31_6*_z36_6*_z6 + _z33_6*_z34_6*_z5
        _z38_6 = (-I1*_z25_6 - I2*_z25_6 + _z14*_z25_6 + _z26_6)*(_s6_phi_dot*_z13*_z22_6*_z36_6 - _s6_v*_z28_6*_z33_6 + _z18*_z29_6*_z31_6 - _z27_6*_z29_6*_z37_6 + _z30_6*u_handlebar + _z32_6*_z34_6*_z35_6)/(_z25_6*_z7 + _z8)
        _k6_x = _s6_v*cos(_s6_theta)
        _k6_y = _s6_v*sin(_s6_theta)
        _k6_theta = _z23_6*(-_s6_phi_dot*d2 + _s6_v*_z24_6)
        _k6_v = _z23_6*_z27_6*(_z37_6 - _z29_6*_z38_6/(_z22_6*_z22_6))
        _k6_phi_dot = _z38_6/_z30_6
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _k3_theta + 0.6510416666666666 * _k4_theta + -0.322376179245283 * _k5_theta + 0.13095238095238096 * _k6_theta)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_v = v + _h * (0.09114583333333333 * _k1_v + 0.44923629829290207 * _k3_v + 0.6510416666666666 * _k4_v + -0.322376179245283 * _k5_v + 0.13095238095238096 * _k6_v)
        _new_phi_dot = phi_dot + _h * (0.09114583333333333 * _k1_phi_dot + 0.44923629829290207 * _k3_phi_dot + 0.6510416666666666 * _k4_phi_dot + -0.322376179245283 * _k5_phi_dot + 0.13095238095238096 * _k6_phi_dot)
        _z21_7 = cos(_new_phi)
        _z22_7 = _z21_7*d1 + d2
        _z23_7 = 1/_z22_7
        _z24_7 = sin(_new_phi)
        _z25_7 = (_z21_7*_z21_7)
        _z30_7 = (_z22_7*_z22_7*_z22_7)
        _z31_7 = (_new_phi_dot*_new_phi_dot)
        _z32_7 = _z21_7*d2 + d1
        _z33_7 = _new_phi_dot*_z32_7
        _z34_7 = _new_v*_z24_7
        _z36_7 = (_z21_7 - 1)*(_z21_7 + 1)
        _z26_7 = _z1*_z21_7 + _z2
        _z27_7 = 1/(_z0*_z25_7 + _z26_7)
        _z28_7 = _z10 + _z21_7*_z9
        _z29_7 = _z24_7*_z28_7
        _z35_7 = _z11*_z22_7
        _z37_7 = -_new_v*_z22_7*b*(_z21_7*_z4 + _z25_7*_z3 + _z3) + _z24_7*_z33_7*_z35_7 + _z31_7*_z36_7*_z6 + _z33_7*_z34_7*_z5
        _z38_7 = (-I1*_z25_7 - I2*_z25_7 + _z14*_z25_7 + _z26_7)*(_new_phi_dot*_z13*_z22_7*_z36_7 - _new_v*_z28_7*_z33_7 + _z18*_z29_7*_z31_7 - _z27_7*_z29_7*_z37_7 + _z30_7*u_handlebar + _z32_7*_z34_7*_z35_7)/(_z25_7*_z7 + _z8)
        _k7_x = _new_v*cos(_new_theta)
        _k7_y = _new_v*sin(_new_theta)
        _k7_theta = _z23_7*(-_new_phi_dot*d2 + _new_v*_z24_7)
        _k7_v = _z23_7*_z27_7*(_z37_7 - _z29_7*_z38_7/(_z22_7*_z22_7))
        _k7_phi_dot = _z38_7/_z30_7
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


def kinematic_rk4_step(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, theta, phi, v, phi_dot = _state
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _k1_theta = (-d2*phi_dot + v*sin(phi))/(d1*cos(phi) + d2)
        _s2_theta = theta + _half * _k1_theta
        _s2_phi = phi + _half * phi_dot
        _k2_x = v*cos(_s2_theta)
        _k2_y = v*sin(_s2_theta)
        _k2_theta = (-d2*phi_dot + v*sin(_s2_phi))/(d1*cos(_s2_phi) + d2)
        _s3_theta = theta + _half * _k2_theta
        _k3_x = v*cos(_s3_theta)
        _k3_y = v*sin(_s3_theta)
        _s4_theta = theta + _dt * _k2_theta
        _s4_phi = phi + _dt * phi_dot
        _k4_x = v*cos(_s4_theta)
        _k4_y = v*sin(_s4_theta)
        _k4_theta = (-d2*phi_dot + v*sin(_s4_phi))/(d1*cos(_s4_phi) + d2)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (_k1_theta + 2.0 * (_k2_theta + _k2_theta) + _k4_theta),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            v,
            phi_dot)
    return kinematic_rk4_step


def energy(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """T + V on the chart."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    _z7 = (d1*d1)
    _z8 = (d2*d2)
    _z9 = I1 + I2
    _z0 = I2*_z7
    _z1 = I1*_z8
    _z2 = _z7*m - _z9
    _z3 = 2*d1*d2*m
    _z4 = _z8*m + _z9
    _z5 = I2*d1
    _z6 = -I1*d2
    def energy(_state):
        _, _, _, phi, v, phi_dot = _state
        _z10 = cos(phi)
        _z11 = (_z10*_z10)
        return (1/2)*((phi_dot*phi_dot)*(_z0*_z11 + _z1) + 2*phi_dot*v*(_z10*_z5 + _z6)*sin(phi) + (v*v)*(_z10*_z3 + _z11*_z2 + _z4))/(_z10*d1 + d2)**2
    return energy


def dissipation(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """The power the dissipation takes, q'·∂R/∂q'."""
    b = wheel_damping
    _z4 = (d1*d1)
    _z5 = (d2*d2)
    _z6 = d1*d2
    _z0 = _z4 + _z5
    _z1 = 4*_z6
    _z2 = -_z4*_z5*b
    _z3 = -2*_z6*b
    def dissipation(_state):
        _, _, _, phi, v, phi_dot = _state
        _z7 = cos(phi)
        return (_z2*(phi_dot*phi_dot)*(_z7 - 1)*(_z7 + 1) + _z3*phi_dot*v*(_z7*d2 + d1)*sin(phi) + b*(v*v)*(_z0*(_z7*_z7) + _z0 + _z1*_z7))/(_z7*d1 + d2)**2
    return dissipation


def reduced(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z14 = (d1*d1)
    _z15 = I1 + I2
    _z16 = d1*d2
    _z17 = (d2*d2)
    _z0 = _z14*m - _z15
    _z1 = 2*_z16*m
    _z2 = _z15 + _z17*m
    _z3 = I2*d1
    _z4 = -I1*d2
    _z5 = I2*_z14
    _z6 = I1*_z17
    _z7 = _z14 + _z17
    _z8 = 4*_z16
    _z9 = -_z15
    _z10 = -_z15*_z16
    _z11 = _z16*b
    _z13 = _z14*_z17*b
    def reduced(_state, _inputs):
        _, _, _, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _z18 = cos(phi)
        _z19 = _z18*d1 + d2
        _z20 = (1/(_z19*_z19))
        _z21 = (_z18*_z18)
        _z23 = sin(phi)
        _z26 = (_z19*_z19*_z19)
        _z27 = 1/_z26
        _z28 = _z18*d2 + d1
        _z29 = _z28*phi_dot
        _z30 = _z29*v
        _z31 = (phi_dot*phi_dot)
        _z32 = (_z18 - 1)*(_z18 + 1)
        _z34 = _z19*v
        _z22 = _z18*_z3 + _z4
        _z24 = _z22*_z23
        _z25 = _z20*_z24
        _z33 = _z11*_z23
        return ((_z20*(_z0*_z21 + _z1*_z18 + _z2), _z25), (_z25, _z20*(_z21*_z5 + _z6))), (_z27*(_z10*_z31*_z32 + _z19*_z29*_z33 + _z23*_z30*_z9 - _z34*b*(_z18*_z8 + _z21*_z7 + _z7)), _z27*(_z13*_z19*_z32*phi_dot + _z16*_z24*_z31 - _z22*_z30 + _z26*u_handlebar + _z28*_z33*_z34))
    return reduced


def linearisation(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _z37 = (d1*d1)
    _z38 = -_z37*m
    _z39 = I1 + I2
    _z40 = d1*d2
    _z41 = 2*_z40
    _z42 = _z41*m
    _z43 = (d2*d2)
    _z44 = _z43*m
    _z45 = 4*_z40
    _z46 = b*d1
    _z47 = _z39*d2
    _z48 = _z47*d1
    _z49 = _z37*b
    _z50 = I2*(-I1 - _z38)
    _z51 = 2*I1
    _z52 = 2*I2
    _z53 = _z37*m
    _z54 = -2*_z53
    _z55 = _z43*_z49
    _z56 = 3*d1
    _z57 = 2*d1
    _z58 = 2*_z50
    _z0 = -_z38 - _z39
    _z2 = _z39 + _z44
    _z3 = -_z45
    _z4 = -2*_z37 - 2*_z43
    _z5 = _z37 + _z43
    _z9 = -_z39
    _z11 = -_z43*_z46
    _z12 = -_z49*d2
    _z14 = I1*(I2 + _z44)
    _z15 = I2*d1
    _z16 = -I1*d2
    _z19 = -_z42
    _z21 = -_z48
    _z22 = _z46*d2
    _z26 = -_z56
    _z27 = -I2*_z37*d2
    _z28 = -_z51 - _z52 - _z54
    _z29 = -_z55
    _z30 = -_z43*b*(d1*d1*d1)
    _z31 = -_z57
    _z32 = -_z58
    _z33 = -_z47*_z57
    def linearisation(_state, _inputs):
        _, _, theta, phi, v, phi_dot = _state
        u_handlebar, = _inputs
        _z59 = sin(theta)
        _z60 = cos(theta)
        _z61 = cos(phi)
        _z62 = _z61*d1 + d2
        _z63 = 1/_z62
        _z64 = _z61*v
        _z65 = d2*phi_dot
        _z66 = sin(phi)
        _z67 = (_z62*_z62)
        _z68 = 1/_z67
        _z69 = _z66*_z68
        _z70 = _z69*d1
        _z71 = (_z61*_z61)
        _z75 = (_z62*_z62*_z62)
        _z76 = (phi_dot*phi_dot)
        _z77 = _z66*_z76
        _z80 = _z61*d2 + d1
        _z84 = _z66*v
        _z85 = _z80*_z84
        _z86 = _z61 + 1
        _z87 = _z61 - 1
        _z88 = _z86*_z87
        _z89 = _z88*phi_dot
        _z92 = _z66*_z80
        _z95 = _z62*b
        _z108 = _z61*_z66
        _z110 = (_z66*_z66)
        _z116 = _z110*v
        _z120 = _z110*phi_dot
        _z126 = 1/_z75
        _z72 = _z2 + _z42*_z61
        _z73 = _z0*_z71 + _z72
        _z74 = 1/_z73
        _z78 = _z15*_z61 + _z16
        _z79 = _z40*_z78
        _z81 = _z78*_z80
        _z82 = _z81*phi_dot
        _z83 = _z22*_z62
        _z90 = _z55*_z62
        _z91 = _z9*phi_dot
        _z93 = _z83*_z92
        _z94 = _z45*_z61 + _z5*_z71 + _z5
        _z96 = _z94*_z95
        _z97 = _z21*_z76*_z88 + _z85*_z91 + _z93*phi_dot - _z96*v
        _z98 = _z74*_z97
        _z99 = _z66*_z78
        _z100 = _z75*u_handlebar + _z77*_z79 - _z82*v + _z83*_z85 + _z89*_z90 - _z98*_z99
        _z101 = _z14 + _z50*_z71
        _z102 = 1/_z101
        _z103 = -I1*_z71 - I2*_z71 + _z53*_z71 + _z72
        _z104 = _z102*_z103
        _z105 = _z100*_z104
        _z106 = _z69*_z78
        _z107 = -_z105*_z106 + _z97
        _z109 = (_z108*_z28 + _z42*_z66)/(_z73*_z73)
        _z111 = _z110*_z15
        _z112 = _z105*_z68
        _z113 = _z102*(_z108*_z51 + _z108*_z52 + _z108*_z54 + _z19*_z66)
        _z114 = _z61*_z78
        _z115 = _z11*_z62
        _z117 = _z12*_z80
        _z118 = _z29*_z62*_z66*phi_dot
        _z119 = _z80*_z83
        _z121 = _z48*_z77
        _z122 = _z115*_z120 + _z117*_z120 + _z119*_z61*phi_dot + _z120*_z47*v + _z121*_z86 + _z121*_z87 + _z46*_z84*_z94 + _z64*_z80*_z91 - _z95*v*(_z108*_z4 + _z3*_z66)
        _z123 = _z74*_z99
        _z124 = -_z109*_z97*_z99 + _z110*_z27*_z76 + _z111*_z98 - _z114*_z98 + _z115*_z116 + _z116*_z117 + _z118*_z86 + _z118*_z87 + _z119*_z64 - _z122*_z123 + _z15*_z85*phi_dot + _z26*_z66*_z67*u_handlebar + _z30*_z66*_z89 + _z61*_z76*_z79 + _z65*_z78*_z84
        _z125 = _z104*_z106
        _z127 = _z100*_z126
        _z128 = _z103/(_z101*_z101)
        _z129 = _z63*_z74
        _z130 = -_z123*(_z91*_z92 - _z96) + _z22*_z62*_z66*_z80 - _z82
        _z131 = _z33*_z89 + _z85*_z9 + _z93
        _z132 = -_z123*_z131 + _z41*_z99*phi_dot - _z81*v + _z88*_z90
        _z133 = _z104*_z126
        return _numpy.array([[0, 0, -_z59*v, 0, _z60, 0], [0, 0, _z60*v, 0, _z59, 0], [0, 0, 0, _z63*_z64 + _z70*(-_z65 + _z66*v), _z63*_z66, -_z63*d2], [0, 0, 0, 0, 0, 1], [0, 0, 0, _z107*_z109*_z63 + _z107*_z70*_z74 + _z129*(-_z100*_z106*_z113 + _z100*_z110*_z114*_z128*_z32*_z68 + _z104*_z110*_z127*_z31*_z78 + _z111*_z112 - _z112*_z114 + _z122 - _z124*_z125), _z129*(-_z125*_z130 + _z66*_z80*_z9*phi_dot - _z96), _z129*(-_z125*_z132 + _z131)], [0, 0, 0, _z105*_z56*_z66/(_z62*_z62*_z62*_z62) + _z108*_z127*_z128*_z58 + _z113*_z127 + _z124*_z133, _z130*_z133, _z132*_z133]], dtype=_float), _numpy.array([[0], [0], [0], [0], [-_z104*_z123], [_z104]], dtype=_float)
    return linearisation


def configuration(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        x, y, theta, phi, v, phi_dot = _state
        return _numpy.array([x, y, theta, phi], dtype=_float), _numpy.array([v*cos(theta), v*sin(theta), (-d2*phi_dot + v*sin(phi))/(d1*cos(phi) + d2), phi_dot], dtype=_float)
    return configuration


def state_from(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, theta, phi = _coordinates
        x_dot, y_dot, _, phi_dot = _velocities
        return _numpy.array([x, y, theta, phi, x_dot*cos(theta) + y_dot*sin(theta), phi_dot], dtype=_float)
    return state_from


def mass_matrix(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    def mass_matrix(_coordinates):
        return _numpy.array([[m, 0, 0, 0], [0, m, 0, 0], [0, 0, I1 + I2, I2], [0, 0, I2, I2]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        _, _, theta, phi = _coordinates
        _z0 = sin(theta)
        _z1 = cos(theta)
        _z2 = sin(phi)
        _z3 = cos(phi)
        return _numpy.array([[-_z0, _z1, 0, 0], [-_z0*_z3 - _z1*_z2, -_z0*_z2 + _z1*_z3, _z3*d1 + d2, d2]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    def velocity_force(_coordinates, _velocities):
        return _numpy.array([0, 0, 0, 0], dtype=_float)
    return velocity_force


def generalised_forces(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_handlebar, = _inputs
        return _numpy.array([0, 0, 0, u_handlebar], dtype=_float)
    return generalised_forces


def dla_velocity(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    _z7 = (d1*d1)
    _z8 = I1 + I2
    _z9 = (d2*d2)
    _z0 = _z7*m - _z8
    _z1 = 2*d1*d2*m
    _z2 = _z8 + _z9*m
    _z3 = I2*_z7
    _z4 = I1*_z9
    _z5 = I2*d1
    _z6 = -I1*d2
    def dla_velocity(_coordinates, _momenta):
        _, _, theta, phi = _coordinates
        _p_x, _p_y, _p_theta, _p_phi = _momenta
        _z10 = cos(theta)
        _z11 = cos(phi)
        _z12 = (_z11*_z11)
        _z14 = _z11*d1 + d2
        _z15 = (_z14*_z14)
        _z16 = 1/_z15
        _z17 = sin(phi)
        _z19 = 1/_z14
        _z20 = _p_theta*_z19
        _z21 = sin(theta)
        _z22 = _p_x*_z10 + _p_y*_z21 + _z17*_z20
        _z13 = 1/(_z0*_z12 + _z1*_z11 + _z2)
        _z18 = _z11*_z5 + _z6
        _z23 = (_p_phi - _z13*_z17*_z18*_z22 - _z20*d2)/(-_z13*_z16*(_z17*_z17)*(_z18*_z18) + _z16*(_z12*_z3 + _z4))
        _z24 = -_z16*_z17*_z18*_z23 + _z22
        _z25 = _z13*_z15*_z24
        return [_z10*_z25, _z21*_z25, _z13*_z14*_z17*_z24 - _z19*_z23*d2, _z23]
    return dla_velocity


def dla_start(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping):
    """(q, p = M(q) q') of the state."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    _z0 = I1 + I2
    def dla_start(_state):
        x, y, theta, phi, v, phi_dot = _state
        _z1 = m*v
        _z2 = I2*phi_dot
        _z3 = (-d2*phi_dot + v*sin(phi))/(d1*cos(phi) + d2)
        return [x, y, theta, phi], [_z1*cos(theta), _z1*sin(theta), _z0*_z3 + _z2, I2*_z3 + _z2]
    return dla_start


def dla_step(mass, inertia_body1, inertia_body2, d1, d2, wheel_damping, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    I1 = inertia_body1
    I2 = inertia_body2
    b = wheel_damping
    _zv7 = (d1*d1)
    _zv8 = I1 + I2
    _zv9 = (d2*d2)
    _zv0 = _zv7*m - _zv8
    _zv1 = 2*d1*d2*m
    _zv2 = _zv8 + _zv9*m
    _zv3 = I2*_zv7
    _zv4 = I1*_zv9
    _zv5 = I2*d1
    _zv6 = -I1*d2
    _zr18 = 1/_dt
    _zr19 = _zr18*b
    _zr20 = _zr19*d1
    _zr3 = -_zr19
    _zr4 = -_zr20
    _zr5 = (1/2)*_dt
    _zr7 = -_zr18*m
    _zr12 = _zr19*(d1*d1)
    _zr14 = -I2*_zr18
    _zr15 = -_zr18*(I1 + I2)
    _zj2 = 1/_dt
    _zj3 = -_zj2*m
    _zj8 = -I2*_zj2
    _zp12 = 1/_dt
    _zp13 = _zp12*b
    _zp14 = _zp13*d1
    _zp2 = -_zp13
    _zp3 = -_zp14
    _zp4 = (1/2)*_dt
    _zp5 = _zp12*m
    _zp8 = _zp13*(d1*d1)
    _zp9 = I2*_zp12
    _zp10 = _zp12*(I1 + I2)
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_theta, _q0_phi = _q0
        _p_x, _p_y, _p_theta, _p_phi = _p0
        u_handlebar, = _inputs
        _zv10 = cos(_q0_theta)
        _zv11 = cos(_q0_phi)
        _zv12 = (_zv11*_zv11)
        _zv14 = _zv11*d1 + d2
        _zv15 = (_zv14*_zv14)
        _zv16 = 1/_zv15
        _zv17 = sin(_q0_phi)
        _zv19 = 1/_zv14
        _zv20 = _p_theta*_zv19
        _zv21 = sin(_q0_theta)
        _zv22 = _p_x*_zv10 + _p_y*_zv21 + _zv17*_zv20
        _zv13 = 1/(_zv0*_zv12 + _zv1*_zv11 + _zv2)
        _zv18 = _zv11*_zv5 + _zv6
        _zv23 = (_p_phi - _zv13*_zv17*_zv18*_zv22 - _zv20*d2)/(-_zv13*_zv16*(_zv17*_zv17)*(_zv18*_zv18) + _zv16*(_zv12*_zv3 + _zv4))
        _zv24 = -_zv16*_zv17*_zv18*_zv23 + _zv22
        _zv25 = _zv13*_zv15*_zv24
        _q1_x = _q0_x + _dt * (_zv10*_zv25)
        _q1_y = _q0_y + _dt * (_zv21*_zv25)
        _q1_theta = _q0_theta + _dt * (_zv13*_zv14*_zv17*_zv24 - _zv19*_zv23*d2)
        _q1_phi = _q0_phi + _dt * (_zv23)
        _lam0 = 0.0
        _lam1 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_theta), abs(_p_phi)))
        _zr17 = sin(_q0_theta)
        _zr21 = sin(_q0_phi)
        _zr22 = cos(_q0_theta)
        _zr23 = cos(_q0_phi)
        _zr1 = (1/2)*_q0_phi
        _zr2 = (1/2)*_q0_theta
        _zr6 = _zr17*_zr23 + _zr21*_zr22
        _zr10 = -_zr22
        _zr11 = _zr17*_zr21 - _zr22*_zr23
        _zr13 = -_zr23*d1 - d2
        _zr16 = _p_phi + _zr5*u_handlebar
        _zj4 = sin(_q0_theta)
        _zj5 = sin(_q0_phi)
        _zj6 = cos(_q0_theta)
        _zj7 = cos(_q0_phi)
        _zj0 = (1/2)*_q0_theta
        _zj1 = (1/2)*_q0_phi
        _zp0 = (1/2)*_q0_phi
        _zp1 = (1/2)*_q0_theta
        _zp11 = _zp4*u_handlebar
        _factored = False
        for _ in _range(50):
            _zr24 = -_q0_x + _q1_x
            _zr25 = -_q0_theta + _q1_theta
            _zr35 = -_q0_y + _q1_y
            _zr43 = -_q0_phi + _q1_phi
            _zr26 = (1/2)*_q1_theta + _zr2
            _zr27 = sin(_zr26)
            _zr28 = (1/2)*_q1_phi + _zr1
            _zr29 = cos(_zr28)
            _zr30 = (_zr29*_zr29)
            _zr31 = sin(_zr28)
            _zr32 = cos(_zr26)
            _zr33 = _zr31*_zr32
            _zr34 = _zr4*(_zr27*_zr30 - _zr27 + _zr29*_zr33)
            _zr36 = (_zr32*_zr32)
            _zr37 = _zr27*_zr29
            _zr38 = 2*_zr37
            _zr39 = _zr29*(2*_zr31*_zr36 - _zr31 + _zr32*_zr38)
            _zr40 = -2*_zr30*_zr36 + _zr30 + _zr33*_zr38
            _zr41 = _zr24*_zr3
            _zr42 = _zr20*(_zr30*_zr32 - _zr31*_zr37 - _zr32)
            _zr44 = _zr14*_zr43
            _res0 = _lam0*_zr17 + _lam1*_zr6 + _p_x + _zr24*_zr7 + _zr5*(_zr25*_zr34 + _zr3*_zr35*_zr39 + _zr41*(1 - _zr40))
            _res1 = _lam0*_zr10 + _lam1*_zr11 + _p_y + _zr35*_zr7 + _zr5*(_zr19*_zr35*(-_zr40 - 1) + _zr25*_zr42 + _zr39*_zr41)
            _res2 = _lam1*_zr13 + _p_theta + _zr15*_zr25 + _zr44 + _zr5*(_zr12*_zr25*(_zr29 - 1)*(_zr29 + 1) + _zr24*_zr34 + _zr35*_zr42)
            _res3 = -_lam1*d2 + _zr14*_zr25 + _zr16 + _zr44
            _res4 = -_zr24*_zr27 + _zr32*_zr35
            _res5 = _zr24*(-_zr33 - _zr37) + _zr25*(_zr29*d1 + d2) + _zr35*(-_zr27*_zr31 + _zr29*_zr32) + _zr43*d2
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3), abs(_res4), abs(_res5)) < _tolerance:
                break
            if not _factored:
                _zj9 = (1/2)*_q1_theta + _zj0
                _zj10 = sin(_zj9)
                _zj11 = cos(_zj9)
                _zj12 = (1/2)*_q1_phi + _zj1
                _zj13 = sin(_zj12)
                _zj14 = cos(_zj12)
                _jac0_0 = _zj3
                _jac0_4 = _zj4
                _jac0_5 = _zj4*_zj7 + _zj5*_zj6
                _jac1_1 = _zj3
                _jac1_4 = -_zj6
                _jac1_5 = _zj4*_zj5 - _zj6*_zj7
                _jac2_2 = _zj2*(-I1 - I2)
                _jac2_3 = _zj8
                _jac2_5 = -_zj7*d1 - d2
                _jac3_2 = _zj8
                _jac3_3 = _zj8
                _jac3_5 = -d2
                _jac4_0 = -_zj10
                _jac4_1 = _zj11
                _jac5_0 = -_zj10*_zj14 - _zj11*_zj13
                _jac5_1 = -_zj10*_zj13 + _zj11*_zj14
                _jac5_2 = _zj14*d1 + d2
                _jac5_3 = d2
                _low4_0 = _jac4_0 / _jac0_0
                _jac4_4 = - _low4_0 * _jac0_4
                _jac4_5 = - _low4_0 * _jac0_5
                _low5_0 = _jac5_0 / _jac0_0
                _jac5_4 = - _low5_0 * _jac0_4
                _jac5_5 = - _low5_0 * _jac0_5
                _low4_1 = _jac4_1 / _jac1_1
                _jac4_4 = _jac4_4 - _low4_1 * _jac1_4
                _jac4_5 = _jac4_5 - _low4_1 * _jac1_5
                _low5_1 = _jac5_1 / _jac1_1
                _jac5_4 = _jac5_4 - _low5_1 * _jac1_4
                _jac5_5 = _jac5_5 - _low5_1 * _jac1_5
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _jac3_5 = _jac3_5 - _low3_2 * _jac2_5
                _low5_2 = _jac5_2 / _jac2_2
                _jac5_3 = _jac5_3 - _low5_2 * _jac2_3
                _jac5_5 = _jac5_5 - _low5_2 * _jac2_5
                _low5_3 = _jac5_3 / _jac3_3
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
            _cor4 -= _low4_0 * _cor0
            _cor5 -= _low5_0 * _cor0
            _cor4 -= _low4_1 * _cor1
            _cor5 -= _low5_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor5 -= _low5_2 * _cor2
            _cor5 -= _low5_3 * _cor3
            _cor5 -= _low5_4 * _cor4
            _cor5 = _cor5 / _jac5_5
            _cor4 = (_cor4 - _jac4_5 * _cor5) / _jac4_4
            _cor3 = (_cor3 - _jac3_5 * _cor5) / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3 - _jac2_5 * _cor5) / _jac2_2
            _cor1 = (_cor1 - _jac1_4 * _cor4 - _jac1_5 * _cor5) / _jac1_1
            _cor0 = (_cor0 - _jac0_4 * _cor4 - _jac0_5 * _cor5) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_theta += _cor2
            _q1_phi += _cor3
            _lam0 += _cor4
            _lam1 += _cor5
        _zp15 = -_q0_x + _q1_x
        _zp16 = -_q0_theta + _q1_theta
        _zp27 = -_q0_y + _q1_y
        _zp17 = (1/2)*_q1_theta + _zp1
        _zp18 = sin(_zp17)
        _zp19 = (1/2)*_q1_phi + _zp0
        _zp20 = cos(_zp19)
        _zp21 = (_zp20*_zp20)
        _zp22 = cos(_zp17)
        _zp23 = sin(_zp19)
        _zp24 = _zp20*_zp23
        _zp25 = _zp22*_zp24
        _zp26 = _zp3*(_zp18*_zp21 - _zp18 + _zp25)
        _zp28 = (_zp22*_zp22)
        _zp29 = 2*_zp18
        _zp30 = _zp20*(_zp20*_zp22*_zp29 + 2*_zp23*_zp28 - _zp23)
        _zp31 = -2*_zp21*_zp28 + _zp21 + _zp25*_zp29
        _zp32 = _zp15*_zp2
        _zp33 = _zp14*(-_zp18*_zp24 + _zp21*_zp22 - _zp22)
        _zp34 = _zp9*(-_q0_phi + _q1_phi)
        return [_q1_x, _q1_y, _q1_theta, _q1_phi], [_zp15*_zp5 + _zp4*(_zp16*_zp26 + _zp2*_zp27*_zp30 + _zp32*(1 - _zp31)), _zp27*_zp5 + _zp4*(_zp13*_zp27*(-_zp31 - 1) + _zp16*_zp33 + _zp30*_zp32), _zp10*_zp16 + _zp34 + _zp4*(_zp15*_zp26 + _zp16*_zp8*(_zp20 - 1)*(_zp20 + 1) + _zp27*_zp33), _zp11 + _zp16*_zp9 + _zp34]
    return dla_step
