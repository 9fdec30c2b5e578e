"""The rigid body with a rotor (Bloch §1.9): (1.9.24)–(1.9.25).

Generated from the declaration 'satellite' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('q_w', 'q_x', 'q_y', 'q_z', 'Omega1', 'Omega2', 'Omega3', 'alpha', 'alpha_dot'),
inputs ('rotor',); each function takes the parameters
('inertia1', 'inertia2', 'inertia3', 'rotor_inertia12', 'rotor_inertia3') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(inertia1, inertia2, inertia3, rotor_inertia12, rotor_inertia3):
    """dx/dt(x, u) of the reduced Hamel (Euler–Poincaré) equations, on floats; the quaternion's rate keeps its norm."""
    I1 = inertia1
    I2 = inertia2
    I3 = inertia3
    J12 = rotor_inertia12
    J3 = rotor_inertia3
    _z6 = 1/(I3 + J3)
    _z7 = 1/(-(J3*J3)*_z6 + J3)
    _z0 = 1/(I1 + J12)
    _z1 = 1/(I2 + J12)
    _z2 = -J3*_z6
    _z3 = -J3*_z7
    def rates(_state, _inputs):
        q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3, _, alpha_dot = _state
        u_rotor, = _inputs
        _z8 = (1/2)*Omega1
        _z9 = (1/2)*q_y
        _z10 = (1/2)*q_z
        _z11 = (1/2)*Omega2
        _z12 = (1/2)*Omega3
        _z13 = I2*Omega2 + J12*Omega2
        _z14 = I3*Omega3 + J3*Omega3 + J3*alpha_dot
        _z15 = I1*Omega1 + J12*Omega1
        _z16 = Omega1*_z13
        _z17 = _z2*(Omega2*_z15 - _z16) + u_rotor
        return (-Omega2*_z9 - Omega3*_z10 - _z8*q_x, -Omega2*_z10 + Omega3*_z9 + _z8*q_w, _z11*q_w - _z12*q_x + _z8*q_z, _z11*q_x + _z12*q_w - _z8*q_y, _z0*(-Omega2*_z14 + Omega3*_z13), _z1*(Omega1*_z14 - Omega3*_z15), _z6*(Omega2*_z15 - _z16 + _z17*_z3), alpha_dot, _z17*_z7)
    return rates


def rates_batch(inertia1, inertia2, inertia3, rotor_inertia12, rotor_inertia3):
    """rates on the rows of an (n, N) state batch."""
    I1 = inertia1
    I2 = inertia2
    I3 = inertia3
    J12 = rotor_inertia12
    J3 = rotor_inertia3
    _z6 = (I3 + J3)**(-1.0)
    _z7 = (-J3**2*_z6 + J3)**(-1.0)
    _z0 = (I1 + J12)**(-1.0)
    _z1 = (I2 + J12)**(-1.0)
    _z2 = -J3*_z6
    _z3 = -J3*_z7
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3, _, alpha_dot = _state
        u_rotor, = _inputs
        _z8 = (1/2)*Omega1
        _z9 = (1/2)*q_y
        _z10 = (1/2)*q_z
        _z11 = (1/2)*Omega2
        _z12 = (1/2)*Omega3
        _z13 = I2*Omega2 + J12*Omega2
        _z14 = I3*Omega3 + J3*Omega3 + J3*alpha_dot
        _z15 = I1*Omega1 + J12*Omega1
        _z16 = Omega1*_z13
        _z17 = _z2*(Omega2*_z15 - _z16) + u_rotor
        return (-Omega2*_z9 - Omega3*_z10 - _z8*q_x, -Omega2*_z10 + Omega3*_z9 + _z8*q_w, _z11*q_w - _z12*q_x + _z8*q_z, _z11*q_x + _z12*q_w - _z8*q_y, _z0*(-Omega2*_z14 + Omega3*_z13), _z1*(Omega1*_z14 - Omega3*_z15), _z6*(Omega2*_z15 - _z16 + _z17*_z3), alpha_dot, _z17*_z7)
    return rates_batch


def rk4_step(inertia1, inertia2, inertia3, rotor_inertia12, rotor_inertia3, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held (the quaternion is not normalised here)."""
    I1 = inertia1
    I2 = inertia2
    I3 = inertia3
    J12 = rotor_inertia12
    J3 = rotor_inertia3
    _z6 = 1/(I3 + J3)
    _z7 = 1/(-(J3*J3)*_z6 + J3)
    _z0 = 1/(I1 + J12)
    _z1 = 1/(I2 + J12)
    _z2 = -J3*_z6
    _z3 = -J3*_z7
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3, alpha, alpha_dot = _state
        u_rotor, = _inputs
        _z8 = (1/2)*Omega1
        _z9 = (1/2)*q_y
        _z10 = (1/2)*q_z
        _z11 = (1/2)*Omega2
        _z12 = (1/2)*Omega3
        _z13 = I2*Omega2 + J12*Omega2
        _z14 = I3*Omega3 + J3*Omega3 + J3*alpha_dot
        _z15 = I1*Omega1 + J12*Omega1
        _z16 = Omega1*_z13
        _z17 = _z2*(Omega2*_z15 - _z16) + u_rotor
        _k1_q_w = -Omega2*_z9 - Omega3*_z10 - _z8*q_x
        _k1_q_x = -Omega2*_z10 + Omega3*_z9 + _z8*q_w
        _k1_q_y = _z11*q_w - _z12*q_x + _z8*q_z
        _k1_q_z = _z11*q_x + _z12*q_w - _z8*q_y
        _k1_Omega1 = _z0*(-Omega2*_z14 + Omega3*_z13)
        _k1_Omega2 = _z1*(Omega1*_z14 - Omega3*_z15)
        _k1_Omega3 = _z6*(Omega2*_z15 - _z16 + _z17*_z3)
        _k1_alpha_dot = _z17*_z7
        _s2_q_w = q_w + _half * _k1_q_w
        _s2_q_x = q_x + _half * _k1_q_x
        _s2_q_y = q_y + _half * _k1_q_y
        _s2_q_z = q_z + _half * _k1_q_z
        _s2_Omega1 = Omega1 + _half * _k1_Omega1
        _s2_Omega2 = Omega2 + _half * _k1_Omega2
        _s2_Omega3 = Omega3 + _half * _k1_Omega3
        _s2_alpha_dot = alpha_dot + _half * _k1_alpha_dot
        _z8_2 = (1/2)*_s2_Omega1
        _z9_2 = (1/2)*_s2_q_y
        _z10_2 = (1/2)*_s2_q_z
        _z11_2 = (1/2)*_s2_Omega2
        _z12_2 = (1/2)*_s2_Omega3
        _z13_2 = I2*_s2_Omega2 + J12*_s2_Omega2
        _z14_2 = I3*_s2_Omega3 + J3*_s2_Omega3 + J3*_s2_alpha_dot
        _z15_2 = I1*_s2_Omega1 + J12*_s2_Omega1
        _z16_2 = _s2_Omega1*_z13_2
        _z17_2 = _z2*(_s2_Omega2*_z15_2 - _z16_2) + u_rotor
        _k2_q_w = -_s2_Omega2*_z9_2 - _s2_Omega3*_z10_2 - _s2_q_x*_z8_2
        _k2_q_x = -_s2_Omega2*_z10_2 + _s2_Omega3*_z9_2 + _s2_q_w*_z8_2
        _k2_q_y = _s2_q_w*_z11_2 - _s2_q_x*_z12_2 + _s2_q_z*_z8_2
        _k2_q_z = _s2_q_w*_z12_2 + _s2_q_x*_z11_2 - _s2_q_y*_z8_2
        _k2_Omega1 = _z0*(-_s2_Omega2*_z14_2 + _s2_Omega3*_z13_2)
        _k2_Omega2 = _z1*(_s2_Omega1*_z14_2 - _s2_Omega3*_z15_2)
        _k2_Omega3 = _z6*(_s2_Omega2*_z15_2 - _z16_2 + _z17_2*_z3)
        _k2_alpha_dot = _z17_2*_z7
        _s3_q_w = q_w + _half * _k2_q_w
        _s3_q_x = q_x + _half * _k2_q_x
        _s3_q_y = q_y + _half * _k2_q_y
        _s3_q_z = q_z + _half * _k2_q_z
        _s3_Omega1 = Omega1 + _half * _k2_Omega1
        _s3_Omega2 = Omega2 + _half * _k2_Omega2
        _s3_Omega3 = Omega3 + _half * _k2_Omega3
        _s3_alpha_dot = alpha_dot + _half * _k2_alpha_dot
        _z8_3 = (1/2)*_s3_Omega1
        _z9_3 = (1/2)*_s3_q_y
        _z10_3 = (1/2)*_s3_q_z
        _z11_3 = (1/2)*_s3_Omega2
        _z12_3 = (1/2)*_s3_Omega3
        _z13_3 = I2*_s3_Omega2 + J12*_s3_Omega2
        _z14_3 = I3*_s3_Omega3 + J3*_s3_Omega3 + J3*_s3_alpha_dot
        _z15_3 = I1*_s3_Omega1 + J12*_s3_Omega1
        _z16_3 = _s3_Omega1*_z13_3
        _z17_3 = _z2*(_s3_Omega2*_z15_3 - _z16_3) + u_rotor
        _k3_q_w = -_s3_Omega2*_z9_3 - _s3_Omega3*_z10_3 - _s3_q_x*_z8_3
        _k3_q_x = -_s3_Omega2*_z10_3 + _s3_Omega3*_z9_3 + _s3_q_w*_z8_3
        _k3_q_y = _s3_q_w*_z11_3 - _s3_q_x*_z12_3 + _s3_q_z*_z8_3
        _k3_q_z = _s3_q_w*_z12_3 + _s3_q_x*_z11_3 - _s3_q_y*_z8_3
        _k3_Omega1 = _z0*(-_s3_Omega2*_z14_3 + _s3_Omega3*_z13_3)
        _k3_Omega2 = _z1*(_s3_Omega1*_z14_3 - _s3_Omega3*_z15_3)
        _k3_Omega3 = _z6*(_s3_Omega2*_z15_3 - _z16_3 + _z17_3*_z3)
        _k3_alpha_dot = _z17_3*_z7
        _s4_q_w = q_w + _dt * _k3_q_w
        _s4_q_x = q_x + _dt * _k3_q_x
        _s4_q_y = q_y + _dt * _k3_q_y
        _s4_q_z = q_z + _dt * _k3_q_z
        _s4_Omega1 = Omega1 + _dt * _k3_Omega1
        _s4_Omega2 = Omega2 + _dt * _k3_Omega2
        _s4_Omega3 = Omega3 + _dt * _k3_Omega3
        _s4_alpha_dot = alpha_dot + _dt * _k3_alpha_dot
        _z8_4 = (1/2)*_s4_Omega1
        _z9_4 = (1/2)*_s4_q_y
        _z10_4 = (1/2)*_s4_q_z
        _z11_4 = (1/2)*_s4_Omega2
        _z12_4 = (1/2)*_s4_Omega3
        _z13_4 = I2*_s4_Omega2 + J12*_s4_Omega2
        _z14_4 = I3*_s4_Omega3 + J3*_s4_Omega3 + J3*_s4_alpha_dot
        _z15_4 = I1*_s4_Omega1 + J12*_s4_Omega1
        _z16_4 = _s4_Omega1*_z13_4
        _z17_4 = _z2*(_s4_Omega2*_z15_4 - _z16_4) + u_rotor
        _k4_q_w = -_s4_Omega2*_z9_4 - _s4_Omega3*_z10_4 - _s4_q_x*_z8_4
        _k4_q_x = -_s4_Omega2*_z10_4 + _s4_Omega3*_z9_4 + _s4_q_w*_z8_4
        _k4_q_y = _s4_q_w*_z11_4 - _s4_q_x*_z12_4 + _s4_q_z*_z8_4
        _k4_q_z = _s4_q_w*_z12_4 + _s4_q_x*_z11_4 - _s4_q_y*_z8_4
        _k4_Omega1 = _z0*(-_s4_Omega2*_z14_4 + _s4_Omega3*_z13_4)
        _k4_Omega2 = _z1*(_s4_Omega1*_z14_4 - _s4_Omega3*_z15_4)
        _k4_Omega3 = _z6*(_s4_Omega2*_z15_4 - _z16_4 + _z17_4*_z3)
        _k4_alpha_dot = _z17_4*_z7
        return (q_w + _sixth * (_k1_q_w + 2.0 * (_k2_q_w + _k3_q_w) + _k4_q_w),
            q_x + _sixth * (_k1_q_x + 2.0 * (_k2_q_x + _k3_q_x) + _k4_q_x),
            q_y + _sixth * (_k1_q_y + 2.0 * (_k2_q_y + _k3_q_y) + _k4_q_y),
            q_z + _sixth * (_k1_q_z + 2.0 * (_k2_q_z + _k3_q_z) + _k4_q_z),
            Omega1 + _sixth * (_k1_Omega1 + 2.0 * (_k2_Omega1 + _k3_Omega1) + _k4_Omega1),
            Omega2 + _sixth * (_k1_Omega2 + 2.0 * (_k2_Omega2 + _k3_Omega2) + _k4_Omega2),
            Omega3 + _sixth * (_k1_Omega3 + 2.0 * (_k2_Omega3 + _k3_Omega3) + _k4_Omega3),
            alpha + _sixth * (alpha_dot + 2.0 * (_s2_alpha_dot + _s3_alpha_dot) + _s4_alpha_dot),
            alpha_dot + _sixth * (_k1_alpha_dot + 2.0 * (_k2_alpha_dot + _k3_alpha_dot) + _k4_alpha_dot))
    return rk4_step


def dopri5_pair(inertia1, inertia2, inertia3, rotor_inertia12, rotor_inertia3, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    I1 = inertia1
    I2 = inertia2
    I3 = inertia3
    J12 = rotor_inertia12
    J3 = rotor_inertia3
    _z6 = 1/(I3 + J3)
    _z7 = 1/(-(J3*J3)*_z6 + J3)
    _z0 = 1/(I1 + J12)
    _z1 = 1/(I2 + J12)
    _z2 = -J3*_z6
    _z3 = -J3*_z7
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3, alpha, alpha_dot = _state
        u_rotor, = _inputs
        _k1_q_w, _k1_q_x, _k1_q_y, _k1_q_z, _k1_Omega1, _k1_Omega2, _k1_Omega3, _k1_alpha, _k1_alpha_dot = _rates
        _s2_q_w = q_w + _h * (0.2 * _k1_q_w)
        _s2_q_x = q_x + _h * (0.2 * _k1_q_x)
        _s2_q_y = q_y + _h * (0.2 * _k1_q_y)
        _s2_q_z = q_z + _h * (0.2 * _k1_q_z)
        _s2_Omega1 = Omega1 + _h * (0.2 * _k1_Omega1)
        _s2_Omega2 = Omega2 + _h * (0.2 * _k1_Omega2)
        _s2_Omega3 = Omega3 + _h * (0.2 * _k1_Omega3)
        _s2_alpha_dot = alpha_dot + _h * (0.2 * _k1_alpha_dot)
        _z8_2 = (1/2)*_s2_Omega1
        _z9_2 = (1/2)*_s2_q_y
        _z10_2 = (1/2)*_s2_q_z
        _z11_2 = (1/2)*_s2_Omega2
        _z12_2 = (1/2)*_s2_Omega3
        _z13_2 = I2*_s2_Omega2 + J12*_s2_Omega2
        _z14_2 = I3*_s2_Omega3 + J3*_s2_Omega3 + J3*_s2_alpha_dot
        _z15_2 = I1*_s2_Omega1 + J12*_s2_Omega1
        _z16_2 = _s2_Omega1*_z13_2
        _z17_2 = _z2*(_s2_Omega2*_z15_2 - _z16_2) + u_rotor
        _k2_q_w = -_s2_Omega2*_z9_2 - _s2_Omega3*_z10_2 - _s2_q_x*_z8_2
        _k2_q_x = -_s2_Omega2*_z10_2 + _s2_Omega3*_z9_2 + _s2_q_w*_z8_2
        _k2_q_y = _s2_q_w*_z11_2 - _s2_q_x*_z12_2 + _s2_q_z*_z8_2
        _k2_q_z = _s2_q_w*_z12_2 + _s2_q_x*_z11_2 - _s2_q_y*_z8_2
        _k2_Omega1 = _z0*(-_s2_Omega2*_z14_2 + _s2_Omega3*_z13_2)
        _k2_Omega2 = _z1*(_s2_Omega1*_z14_2 - _s2_Omega3*_z15_2)
        _k2_Omega3 = _z6*(_s2_Omega2*_z15_2 - _z16_2 + _z17_2*_z3)
        _k2_alpha_dot = _z17_2*_z7
        _s3_q_w = q_w + _h * (0.075 * _k1_q_w + 0.225 * _k2_q_w)
        _s3_q_x = q_x + _h * (0.075 * _k1_q_x + 0.225 * _k2_q_x)
        _s3_q_y = q_y + _h * (0.075 * _k1_q_y + 0.225 * _k2_q_y)
        _s3_q_z = q_z + _h * (0.075 * _k1_q_z + 0.225 * _k2_q_z)
        _s3_Omega1 = Omega1 + _h * (0.075 * _k1_Omega1 + 0.225 * _k2_Omega1)
        _s3_Omega2 = Omega2 + _h * (0.075 * _k1_Omega2 + 0.225 * _k2_Omega2)
        _s3_Omega3 = Omega3 + _h * (0.075 * _k1_Omega3 + 0.225 * _k2_Omega3)
        _s3_alpha_dot = alpha_dot + _h * (0.075 * _k1_alpha_dot + 0.225 * _k2_alpha_dot)
        _z8_3 = (1/2)*_s3_Omega1
        _z9_3 = (1/2)*_s3_q_y
        _z10_3 = (1/2)*_s3_q_z
        _z11_3 = (1/2)*_s3_Omega2
        _z12_3 = (1/2)*_s3_Omega3
        _z13_3 = I2*_s3_Omega2 + J12*_s3_Omega2
        _z14_3 = I3*_s3_Omega3 + J3*_s3_Omega3 + J3*_s3_alpha_dot
        _z15_3 = I1*_s3_Omega1 + J12*_s3_Omega1
        _z16_3 = _s3_Omega1*_z13_3
        _z17_3 = _z2*(_s3_Omega2*_z15_3 - _z16_3) + u_rotor
        _k3_q_w = -_s3_Omega2*_z9_3 - _s3_Omega3*_z10_3 - _s3_q_x*_z8_3
        _k3_q_x = -_s3_Omega2*_z10_3 + _s3_Omega3*_z9_3 + _s3_q_w*_z8_3
        _k3_q_y = _s3_q_w*_z11_3 - _s3_q_x*_z12_3 + _s3_q_z*_z8_3
        _k3_q_z = _s3_q_w*_z12_3 + _s3_q_x*_z11_3 - _s3_q_y*_z8_3
        _k3_Omega1 = _z0*(-_s3_Omega2*_z14_3 + _s3_Omega3*_z13_3)
        _k3_Omega2 = _z1*(_s3_Omega1*_z14_3 - _s3_Omega3*_z15_3)
        _k3_Omega3 = _z6*(_s3_Omega2*_z15_3 - _z16_3 + _z17_3*_z3)
        _k3_alpha_dot = _z17_3*_z7
        _s4_q_w = q_w + _h * (0.9777777777777777 * _k1_q_w + -3.7333333333333334 * _k2_q_w + 3.5555555555555554 * _k3_q_w)
        _s4_q_x = q_x + _h * (0.9777777777777777 * _k1_q_x + -3.7333333333333334 * _k2_q_x + 3.5555555555555554 * _k3_q_x)
        _s4_q_y = q_y + _h * (0.9777777777777777 * _k1_q_y + -3.7333333333333334 * _k2_q_y + 3.5555555555555554 * _k3_q_y)
        _s4_q_z = q_z + _h * (0.9777777777777777 * _k1_q_z + -3.7333333333333334 * _k2_q_z + 3.5555555555555554 * _k3_q_z)
        _s4_Omega1 = Omega1 + _h * (0.9777777777777777 * _k1_Omega1 + -3.7333333333333334 * _k2_Omega1 + 3.5555555555555554 * _k3_Omega1)
        _s4_Omega2 = Omega2 + _h * (0.9777777777777777 * _k1_Omega2 + -3.7333333333333334 * _k2_Omega2 + 3.5555555555555554 * _k3_Omega2)
        _s4_Omega3 = Omega3 + _h * (0.9777777777777777 * _k1_Omega3 + -3.7333333333333334 * _k2_Omega3 + 3.5555555555555554 * _k3_Omega3)
        _s4_alpha_dot = alpha_dot + _h * (0.9777777777777777 * _k1_alpha_dot + -3.7333333333333334 * _k2_alpha_dot + 3.5555555555555554 * _k3_alpha_dot)
        _z8_4 = (1/2)*_s4_Omega1
        _z9_4 = (1/2)*_s4_q_y
        _z10_4 = (1/2)*_s4_q_z
        _z11_4 = (1/2)*_s4_Omega2
        _z12_4 = (1/2)*_s4_Omega3
        _z13_4 = I2*_s4_Omega2 + J12*_s4_Omega2
        _z14_4 = I3*_s4_Omega3 + J3*_s4_Omega3 + J3*_s4_alpha_dot
        _z15_4 = I1*_s4_Omega1 + J12*_s4_Omega1
        _z16_4 = _s4_Omega1*_z13_4
        _z17_4 = _z2*(_s4_Omega2*_z15_4 - _z16_4) + u_rotor
        _k4_q_w = -_s4_Omega2*_z9_4 - _s4_Omega3*_z10_4 - _s4_q_x*_z8_4
        _k4_q_x = -_s4_Omega2*_z10_4 + _s4_Omega3*_z9_4 + _s4_q_w*_z8_4
        _k4_q_y = _s4_q_w*_z11_4 - _s4_q_x*_z12_4 + _s4_q_z*_z8_4
        _k4_q_z = _s4_q_w*_z12_4 + _s4_q_x*_z11_4 - _s4_q_y*_z8_4
        _k4_Omega1 = _z0*(-_s4_Omega2*_z14_4 + _s4_Omega3*_z13_4)
        _k4_Omega2 = _z1*(_s4_Omega1*_z14_4 - _s4_Omega3*_z15_4)
        _k4_Omega3 = _z6*(_s4_Omega2*_z15_4 - _z16_4 + _z17_4*_z3)
        _k4_alpha_dot = _z17_4*_z7
        _s5_q_w = q_w + _h * (2.9525986892242035 * _k1_q_w + -11.595793324188385 * _k2_q_w + 9.822892851699436 * _k3_q_w + -0.2908093278463649 * _k4_q_w)
        _s5_q_x = q_x + _h * (2.9525986892242035 * _k1_q_x + -11.595793324188385 * _k2_q_x + 9.822892851699436 * _k3_q_x + -0.2908093278463649 * _k4_q_x)
        _s5_q_y = q_y + _h * (2.9525986892242035 * _k1_q_y + -11.595793324188385 * _k2_q_y + 9.822892851699436 * _k3_q_y + -0.2908093278463649 * _k4_q_y)
        _s5_q_z = q_z + _h * (2.9525986892242035 * _k1_q_z + -11.595793324188385 * _k2_q_z + 9.822892851699436 * _k3_q_z + -0.2908093278463649 * _k4_q_z)
        _s5_Omega1 = Omega1 + _h * (2.9525986892242035 * _k1_Omega1 + -11.595793324188385 * _k2_Omega1 + 9.822892851699436 * _k3_Omega1 + -0.2908093278463649 * _k4_Omega1)
        _s5_Omega2 = Omega2 + _h * (2.9525986892242035 * _k1_Omega2 + -11.595793324188385 * _k2_Omega2 + 9.822892851699436 * _k3_Omega2 + -0.2908093278463649 * _k4_Omega2)
        _s5_Omega3 = Omega3 + _h * (2.9525986892242035 * _k1_Omega3 + -11.595793324188385 * _k2_Omega3 + 9.822892851699436 * _k3_Omega3 + -0.2908093278463649 * _k4_Omega3)
        _s5_alpha_dot = alpha_dot + _h * (2.9525986892242035 * _k1_alpha_dot + -11.595793324188385 * _k2_alpha_dot + 9.822892851699436 * _k3_alpha_dot + -0.2908093278463649 * _k4_alpha_dot)
        _z8_5 = (1/2)*_s5_Omega1
        _z9_5 = (1/2)*_s5_q_y
        _z10_5 = (1/2)*_s5_q_z
        _z11_5 = (1/2)*_s5_Omega2
        _z12_5 = (1/2)*_s5_Omega3
        _z13_5 = I2*_s5_Omega2 + J12*_s5_Omega2
        _z14_5 = I3*_s5_Omega3 + J3*_s5_Omega3 + J3*_s5_alpha_dot
        _z15_5 = I1*_s5_Omega1 + J12*_s5_Omega1
        _z16_5 = _s5_Omega1*_z13_5
        _z17_5 = _z2*(_s5_Omega2*_z15_5 - _z16_5) + u_rotor
        _k5_q_w = -_s5_Omega2*_z9_5 - _s5_Omega3*_z10_5 - _s5_q_x*_z8_5
        _k5_q_x = -_s5_Omega2*_z10_5 + _s5_Omega3*_z9_5 + _s5_q_w*_z8_5
        _k5_q_y = _s5_q_w*_z11_5 - _s5_q_x*_z12_5 + _s5_q_z*_z8_5
        _k5_q_z = _s5_q_w*_z12_5 + _s5_q_x*_z11_5 - _s5_q_y*_z8_5
        _k5_Omega1 = _z0*(-_s5_Omega2*_z14_5 + _s5_Omega3*_z13_5)
        _k5_Omega2 = _z1*(_s5_Omega1*_z14_5 - _s5_Omega3*_z15_5)
        _k5_Omega3 = _z6*(_s5_Omega2*_z15_5 - _z16_5 + _z17_5*_z3)
        _k5_alpha_dot = _z17_5*_z7
        _s6_q_w = q_w + _h * (2.8462752525252526 * _k1_q_w + -10.757575757575758 * _k2_q_w + 8.906422717743473 * _k3_q_w + 0.2784090909090909 * _k4_q_w + -0.2735313036020583 * _k5_q_w)
        _s6_q_x = q_x + _h * (2.8462752525252526 * _k1_q_x + -10.757575757575758 * _k2_q_x + 8.906422717743473 * _k3_q_x + 0.2784090909090909 * _k4_q_x + -0.2735313036020583 * _k5_q_x)
        _s6_q_y = q_y + _h * (2.8462752525252526 * _k1_q_y + -10.757575757575758 * _k2_q_y + 8.906422717743473 * _k3_q_y + 0.2784090909090909 * _k4_q_y + -0.2735313036020583 * _k5_q_y)
        _s6_q_z = q_z + _h * (2.8462752525252526 * _k1_q_z + -10.757575757575758 * _k2_q_z + 8.906422717743473 * _k3_q_z + 0.2784090909090909 * _k4_q_z + -0.2735313036020583 * _k5_q_z)
        _s6_Omega1 = Omega1 + _h * (2.8462752525252526 * _k1_Omega1 + -10.757575757575758 * _k2_Omega1 + 8.906422717743473 * _k3_Omega1 + 0.2784090909090909 * _k4_Omega1 + -0.2735313036020583 * _k5_Omega1)
        _s6_Omega2 = Omega2 + _h * (2.8462752525252526 * _k1_Omega2 + -10.757575757575758 * _k2_Omega2 + 8.906422717743473 * _k3_Omega2 + 0.2784090909090909 * _k4_Omega2 + -0.2735313036020583 * _k5_Omega2)
        _s6_Omega3 = Omega3 + _h * (2.8462752525252526 * _k1_Omega3 + -10.757575757575758 * _k2_Omega3 + 8.906422717743473 * _k3_Omega3 + 0.2784090909090909 * _k4_Omega3 + -0.2735313036020583 * _k5_Omega3)
        _s6_alpha_dot = alpha_dot + _h * (2.8462752525252526 * _k1_alpha_dot + -10.757575757575758 * _k2_alpha_dot + 8.906422717743473 * _k3_alpha_dot + 0.2784090909090909 * _k4_alpha_dot + -0.2735313036020583 * _k5_alpha_dot)
        _z8_6 = (1/2)*_s6_Omega1
        _z9_6 = (1/2)*_s6_q_y
        _z10_6 = (1/2)*_s6_q_z
        _z11_6 = (1/2)*_s6_Omega2
        _z12_6 = (1/2)*_s6_Omega3
        _z13_6 = I2*_s6_Omega2 + J12*_s6_Omega2
        _z14_6 = I3*_s6_Omega3 + J3*_s6_Omega3 + J3*_s6_alpha_dot
        _z15_6 = I1*_s6_Omega1 + J12*_s6_Omega1
        _z16_6 = _s6_Omega1*_z13_6
        _z17_6 = _z2*(_s6_Omega2*_z15_6 - _z16_6) + u_rotor
        _k6_q_w = -_s6_Omega2*_z9_6 - _s6_Omega3*_z10_6 - _s6_q_x*_z8_6
        _k6_q_x = -_s6_Omega2*_z10_6 + _s6_Omega3*_z9_6 + _s6_q_w*_z8_6
        _k6_q_y = _s6_q_w*_z11_6 - _s6_q_x*_z12_6 + _s6_q_z*_z8_6
        _k6_q_z = _s6_q_w*_z12_6 + _s6_q_x*_z11_6 - _s6_q_y*_z8_6
        _k6_Omega1 = _z0*(-_s6_Omega2*_z14_6 + _s6_Omega3*_z13_6)
        _k6_Omega2 = _z1*(_s6_Omega1*_z14_6 - _s6_Omega3*_z15_6)
        _k6_Omega3 = _z6*(_s6_Omega2*_z15_6 - _z16_6 + _z17_6*_z3)
        _k6_alpha_dot = _z17_6*_z7
        _new_q_w = q_w + _h * (0.09114583333333333 * _k1_q_w + 0.44923629829290207 * _k3_q_w + 0.6510416666666666 * _k4_q_w + -0.322376179245283 * _k5_q_w + 0.13095238095238096 * _k6_q_w)
        _new_q_x = q_x + _h * (0.09114583333333333 * _k1_q_x + 0.44923629829290207 * _k3_q_x + 0.6510416666666666 * _k4_q_x + -0.322376179245283 * _k5_q_x + 0.13095238095238096 * _k6_q_x)
        _new_q_y = q_y + _h * (0.09114583333333333 * _k1_q_y + 0.44923629829290207 * _k3_q_y + 0.6510416666666666 * _k4_q_y + -0.322376179245283 * _k5_q_y + 0.13095238095238096 * _k6_q_y)
        _new_q_z = q_z + _h * (0.09114583333333333 * _k1_q_z + 0.44923629829290207 * _k3_q_z + 0.6510416666666666 * _k4_q_z + -0.322376179245283 * _k5_q_z + 0.13095238095238096 * _k6_q_z)
        _new_Omega1 = Omega1 + _h * (0.09114583333333333 * _k1_Omega1 + 0.44923629829290207 * _k3_Omega1 + 0.6510416666666666 * _k4_Omega1 + -0.322376179245283 * _k5_Omega1 + 0.13095238095238096 * _k6_Omega1)
        _new_Omega2 = Omega2 + _h * (0.09114583333333333 * _k1_Omega2 + 0.44923629829290207 * _k3_Omega2 + 0.6510416666666666 * _k4_Omega2 + -0.322376179245283 * _k5_Omega2 + 0.13095238095238096 * _k6_Omega2)
        _new_Omega3 = Omega3 + _h * (0.09114583333333333 * _k1_Omega3 + 0.44923629829290207 * _k3_Omega3 + 0.6510416666666666 * _k4_Omega3 + -0.322376179245283 * _k5_Omega3 + 0.13095238095238096 * _k6_Omega3)
        _new_alpha_dot = alpha_dot + _h * (0.09114583333333333 * _k1_alpha_dot + 0.44923629829290207 * _k3_alpha_dot + 0.6510416666666666 * _k4_alpha_dot + -0.322376179245283 * _k5_alpha_dot + 0.13095238095238096 * _k6_alpha_dot)
        _z8_7 = (1/2)*_new_Omega1
        _z9_7 = (1/2)*_new_q_y
        _z10_7 = (1/2)*_new_q_z
        _z11_7 = (1/2)*_new_Omega2
        _z12_7 = (1/2)*_new_Omega3
        _z13_7 = I2*_new_Omega2 + J12*_new_Omega2
        _z14_7 = I3*_new_Omega3 + J3*_new_Omega3 + J3*_new_alpha_dot
        _z15_7 = I1*_new_Omega1 + J12*_new_Omega1
        _z16_7 = _new_Omega1*_z13_7
        _z17_7 = _z2*(_new_Omega2*_z15_7 - _z16_7) + u_rotor
        _k7_q_w = -_new_Omega2*_z9_7 - _new_Omega3*_z10_7 - _new_q_x*_z8_7
        _k7_q_x = -_new_Omega2*_z10_7 + _new_Omega3*_z9_7 + _new_q_w*_z8_7
        _k7_q_y = _new_q_w*_z11_7 - _new_q_x*_z12_7 + _new_q_z*_z8_7
        _k7_q_z = _new_q_w*_z12_7 + _new_q_x*_z11_7 - _new_q_y*_z8_7
        _k7_Omega1 = _z0*(-_new_Omega2*_z14_7 + _new_Omega3*_z13_7)
        _k7_Omega2 = _z1*(_new_Omega1*_z14_7 - _new_Omega3*_z15_7)
        _k7_Omega3 = _z6*(_new_Omega2*_z15_7 - _z16_7 + _z17_7*_z3)
        _k7_alpha_dot = _z17_7*_z7
        _new_alpha = alpha + _h * (0.09114583333333333 * _k1_alpha + 0.44923629829290207 * _s3_alpha_dot + 0.6510416666666666 * _s4_alpha_dot + -0.322376179245283 * _s5_alpha_dot + 0.13095238095238096 * _s6_alpha_dot)
        _total = 0.0
        _e_q_w = _h * (0.0012326388888888888 * _k1_q_w + -0.0042527702905061394 * _k3_q_w + 0.03697916666666667 * _k4_q_w + -0.05086379716981132 * _k5_q_w + 0.0419047619047619 * _k6_q_w + -0.025 * _k7_q_w)
        _scaled = _e_q_w / (_atol + _rtol * _max(abs(q_w), abs(_new_q_w)))
        _total += _scaled * _scaled
        _e_q_x = _h * (0.0012326388888888888 * _k1_q_x + -0.0042527702905061394 * _k3_q_x + 0.03697916666666667 * _k4_q_x + -0.05086379716981132 * _k5_q_x + 0.0419047619047619 * _k6_q_x + -0.025 * _k7_q_x)
        _scaled = _e_q_x / (_atol + _rtol * _max(abs(q_x), abs(_new_q_x)))
        _total += _scaled * _scaled
        _e_q_y = _h * (0.0012326388888888888 * _k1_q_y + -0.0042527702905061394 * _k3_q_y + 0.03697916666666667 * _k4_q_y + -0.05086379716981132 * _k5_q_y + 0.0419047619047619 * _k6_q_y + -0.025 * _k7_q_y)
        _scaled = _e_q_y / (_atol + _rtol * _max(abs(q_y), abs(_new_q_y)))
        _total += _scaled * _scaled
        _e_q_z = _h * (0.0012326388888888888 * _k1_q_z + -0.0042527702905061394 * _k3_q_z + 0.03697916666666667 * _k4_q_z + -0.05086379716981132 * _k5_q_z + 0.0419047619047619 * _k6_q_z + -0.025 * _k7_q_z)
        _scaled = _e_q_z / (_atol + _rtol * _max(abs(q_z), abs(_new_q_z)))
        _total += _scaled * _scaled
        _e_Omega1 = _h * (0.0012326388888888888 * _k1_Omega1 + -0.0042527702905061394 * _k3_Omega1 + 0.03697916666666667 * _k4_Omega1 + -0.05086379716981132 * _k5_Omega1 + 0.0419047619047619 * _k6_Omega1 + -0.025 * _k7_Omega1)
        _scaled = _e_Omega1 / (_atol + _rtol * _max(abs(Omega1), abs(_new_Omega1)))
        _total += _scaled * _scaled
        _e_Omega2 = _h * (0.0012326388888888888 * _k1_Omega2 + -0.0042527702905061394 * _k3_Omega2 + 0.03697916666666667 * _k4_Omega2 + -0.05086379716981132 * _k5_Omega2 + 0.0419047619047619 * _k6_Omega2 + -0.025 * _k7_Omega2)
        _scaled = _e_Omega2 / (_atol + _rtol * _max(abs(Omega2), abs(_new_Omega2)))
        _total += _scaled * _scaled
        _e_Omega3 = _h * (0.0012326388888888888 * _k1_Omega3 + -0.0042527702905061394 * _k3_Omega3 + 0.03697916666666667 * _k4_Omega3 + -0.05086379716981132 * _k5_Omega3 + 0.0419047619047619 * _k6_Omega3 + -0.025 * _k7_Omega3)
        _scaled = _e_Omega3 / (_atol + _rtol * _max(abs(Omega3), abs(_new_Omega3)))
        _total += _scaled * _scaled
        _e_alpha = _h * (0.0012326388888888888 * _k1_alpha + -0.0042527702905061394 * _s3_alpha_dot + 0.03697916666666667 * _s4_alpha_dot + -0.05086379716981132 * _s5_alpha_dot + 0.0419047619047619 * _s6_alpha_dot + -0.025 * _new_alpha_dot)
        _scaled = _e_alpha / (_atol + _rtol * _max(abs(alpha), abs(_new_alpha)))
        _total += _scaled * _scaled
        _e_alpha_dot = _h * (0.0012326388888888888 * _k1_alpha_dot + -0.0042527702905061394 * _k3_alpha_dot + 0.03697916666666667 * _k4_alpha_dot + -0.05086379716981132 * _k5_alpha_dot + 0.0419047619047619 * _k6_alpha_dot + -0.025 * _k7_alpha_dot)
        _scaled = _e_alpha_dot / (_atol + _rtol * _max(abs(alpha_dot), abs(_new_alpha_dot)))
        _total += _scaled * _scaled
        return (_new_q_w, _new_q_x, _new_q_y, _new_q_z, _new_Omega1, _new_Omega2, _new_Omega3, _new_alpha, _new_alpha_dot), (_k7_q_w, _k7_q_x, _k7_q_y, _k7_q_z, _k7_Omega1, _k7_Omega2, _k7_Omega3, _new_alpha_dot, _k7_alpha_dot), sqrt(_total / 9)
    return dopri5_pair


def energy(inertia1, inertia2, inertia3, rotor_inertia12, rotor_inertia3):
    """vᵀ ∂L/∂v − L = T₂ − T₀ + V on the chart."""
    I1 = inertia1
    I2 = inertia2
    I3 = inertia3
    J12 = rotor_inertia12
    J3 = rotor_inertia3
    _z0 = -1/2*I1
    _z1 = -1/2*I2
    _z2 = -1/2*I3
    _z3 = -1/2*J12
    _z4 = -1/2*J3
    def energy(_state):
        _, _, _, _, Omega1, Omega2, Omega3, _, alpha_dot = _state
        _z5 = (Omega1*Omega1)
        _z6 = (Omega2*Omega2)
        _z7 = (Omega3*Omega3)
        _z8 = J3*Omega3
        _z9 = J3*alpha_dot + _z8
        return Omega1*(I1*Omega1 + J12*Omega1) + Omega2*(I2*Omega2 + J12*Omega2) + Omega3*(I3*Omega3 + _z9) + _z0*_z5 + _z1*_z6 + _z2*_z7 + _z3*_z5 + _z3*_z6 + _z4*_z7 + _z4*(alpha_dot*alpha_dot) - _z8*alpha_dot + _z9*alpha_dot
    return energy
