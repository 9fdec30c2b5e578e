"""The Toda lattice of 4 particles (Bloch §1.13): (1.13.1).

Generated from the declaration 'toda_4' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x_1', 'x_2', 'x_3', 'x_4', 'y_1', 'y_2', 'y_3', 'y_4'),
inputs (); each function takes the parameters
() and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates():
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    def rates(_state, _inputs):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        _z0 = exp(x_1 - x_2)
        _z1 = exp(x_2 - x_3)
        _z2 = exp(x_3 - x_4)
        return (y_1, y_2, y_3, y_4, -_z0, _z0 - _z1, _z1 - _z2, _z2)
    return rates


def rates_batch():
    """rates on the rows of an (n, N) state batch."""
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        _z0 = _numpy.exp(x_1 - x_2)
        _z1 = _numpy.exp(x_2 - x_3)
        _z2 = _numpy.exp(x_3 - x_4)
        return (y_1, y_2, y_3, y_4, -_z0, _z0 - _z1, _z1 - _z2, _z2)
    return rates_batch


def rk4_step(_dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        _z0 = exp(x_1 - x_2)
        _z1 = exp(x_2 - x_3)
        _z2 = exp(x_3 - x_4)
        _k1_y_1 = -_z0
        _k1_y_2 = _z0 - _z1
        _k1_y_3 = _z1 - _z2
        _s2_x_1 = x_1 + _half * y_1
        _s2_x_2 = x_2 + _half * y_2
        _s2_x_3 = x_3 + _half * y_3
        _s2_x_4 = x_4 + _half * y_4
        _s2_y_1 = y_1 + _half * _k1_y_1
        _s2_y_2 = y_2 + _half * _k1_y_2
        _s2_y_3 = y_3 + _half * _k1_y_3
        _s2_y_4 = y_4 + _half * _z2
        _z0_2 = exp(_s2_x_1 - _s2_x_2)
        _z1_2 = exp(_s2_x_2 - _s2_x_3)
        _z2_2 = exp(_s2_x_3 - _s2_x_4)
        _k2_y_1 = -_z0_2
        _k2_y_2 = _z0_2 - _z1_2
        _k2_y_3 = _z1_2 - _z2_2
        _s3_x_1 = x_1 + _half * _s2_y_1
        _s3_x_2 = x_2 + _half * _s2_y_2
        _s3_x_3 = x_3 + _half * _s2_y_3
        _s3_x_4 = x_4 + _half * _s2_y_4
        _s3_y_1 = y_1 + _half * _k2_y_1
        _s3_y_2 = y_2 + _half * _k2_y_2
        _s3_y_3 = y_3 + _half * _k2_y_3
        _s3_y_4 = y_4 + _half * _z2_2
        _z0_3 = exp(_s3_x_1 - _s3_x_2)
        _z1_3 = exp(_s3_x_2 - _s3_x_3)
        _z2_3 = exp(_s3_x_3 - _s3_x_4)
        _k3_y_1 = -_z0_3
        _k3_y_2 = _z0_3 - _z1_3
        _k3_y_3 = _z1_3 - _z2_3
        _s4_x_1 = x_1 + _dt * _s3_y_1
        _s4_x_2 = x_2 + _dt * _s3_y_2
        _s4_x_3 = x_3 + _dt * _s3_y_3
        _s4_x_4 = x_4 + _dt * _s3_y_4
        _s4_y_1 = y_1 + _dt * _k3_y_1
        _s4_y_2 = y_2 + _dt * _k3_y_2
        _s4_y_3 = y_3 + _dt * _k3_y_3
        _s4_y_4 = y_4 + _dt * _z2_3
        _z0_4 = exp(_s4_x_1 - _s4_x_2)
        _z1_4 = exp(_s4_x_2 - _s4_x_3)
        _z2_4 = exp(_s4_x_3 - _s4_x_4)
        _k4_y_1 = -_z0_4
        _k4_y_2 = _z0_4 - _z1_4
        _k4_y_3 = _z1_4 - _z2_4
        return (x_1 + _sixth * (y_1 + 2.0 * (_s2_y_1 + _s3_y_1) + _s4_y_1),
            x_2 + _sixth * (y_2 + 2.0 * (_s2_y_2 + _s3_y_2) + _s4_y_2),
            x_3 + _sixth * (y_3 + 2.0 * (_s2_y_3 + _s3_y_3) + _s4_y_3),
            x_4 + _sixth * (y_4 + 2.0 * (_s2_y_4 + _s3_y_4) + _s4_y_4),
            y_1 + _sixth * (_k1_y_1 + 2.0 * (_k2_y_1 + _k3_y_1) + _k4_y_1),
            y_2 + _sixth * (_k1_y_2 + 2.0 * (_k2_y_2 + _k3_y_2) + _k4_y_2),
            y_3 + _sixth * (_k1_y_3 + 2.0 * (_k2_y_3 + _k3_y_3) + _k4_y_3),
            y_4 + _sixth * (_z2 + 2.0 * (_z2_2 + _z2_3) + _z2_4))
    return rk4_step


def dopri5_pair(_rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        _k1_x_1, _k1_x_2, _k1_x_3, _k1_x_4, _k1_y_1, _k1_y_2, _k1_y_3, _k1_y_4 = _rates
        _s2_x_1 = x_1 + _h * (0.2 * _k1_x_1)
        _s2_x_2 = x_2 + _h * (0.2 * _k1_x_2)
        _s2_x_3 = x_3 + _h * (0.2 * _k1_x_3)
        _s2_x_4 = x_4 + _h * (0.2 * _k1_x_4)
        _s2_y_1 = y_1 + _h * (0.2 * _k1_y_1)
        _s2_y_2 = y_2 + _h * (0.2 * _k1_y_2)
        _s2_y_3 = y_3 + _h * (0.2 * _k1_y_3)
        _s2_y_4 = y_4 + _h * (0.2 * _k1_y_4)
        _z0_2 = exp(_s2_x_1 - _s2_x_2)
        _z1_2 = exp(_s2_x_2 - _s2_x_3)
        _z2_2 = exp(_s2_x_3 - _s2_x_4)
        _k2_y_1 = -_z0_2
        _k2_y_2 = _z0_2 - _z1_2
        _k2_y_3 = _z1_2 - _z2_2
        _s3_x_1 = x_1 + _h * (0.075 * _k1_x_1 + 0.225 * _s2_y_1)
        _s3_x_2 = x_2 + _h * (0.075 * _k1_x_2 + 0.225 * _s2_y_2)
        _s3_x_3 = x_3 + _h * (0.075 * _k1_x_3 + 0.225 * _s2_y_3)
        _s3_x_4 = x_4 + _h * (0.075 * _k1_x_4 + 0.225 * _s2_y_4)
        _s3_y_1 = y_1 + _h * (0.075 * _k1_y_1 + 0.225 * _k2_y_1)
        _s3_y_2 = y_2 + _h * (0.075 * _k1_y_2 + 0.225 * _k2_y_2)
        _s3_y_3 = y_3 + _h * (0.075 * _k1_y_3 + 0.225 * _k2_y_3)
        _s3_y_4 = y_4 + _h * (0.075 * _k1_y_4 + 0.225 * _z2_2)
        _z0_3 = exp(_s3_x_1 - _s3_x_2)
        _z1_3 = exp(_s3_x_2 - _s3_x_3)
        _z2_3 = exp(_s3_x_3 - _s3_x_4)
        _k3_y_1 = -_z0_3
        _k3_y_2 = _z0_3 - _z1_3
        _k3_y_3 = _z1_3 - _z2_3
        _s4_x_1 = x_1 + _h * (0.9777777777777777 * _k1_x_1 + -3.7333333333333334 * _s2_y_1 + 3.5555555555555554 * _s3_y_1)
        _s4_x_2 = x_2 + _h * (0.9777777777777777 * _k1_x_2 + -3.7333333333333334 * _s2_y_2 + 3.5555555555555554 * _s3_y_2)
        _s4_x_3 = x_3 + _h * (0.9777777777777777 * _k1_x_3 + -3.7333333333333334 * _s2_y_3 + 3.5555555555555554 * _s3_y_3)
        _s4_x_4 = x_4 + _h * (0.9777777777777777 * _k1_x_4 + -3.7333333333333334 * _s2_y_4 + 3.5555555555555554 * _s3_y_4)
        _s4_y_1 = y_1 + _h * (0.9777777777777777 * _k1_y_1 + -3.7333333333333334 * _k2_y_1 + 3.5555555555555554 * _k3_y_1)
        _s4_y_2 = y_2 + _h * (0.9777777777777777 * _k1_y_2 + -3.7333333333333334 * _k2_y_2 + 3.5555555555555554 * _k3_y_2)
        _s4_y_3 = y_3 + _h * (0.9777777777777777 * _k1_y_3 + -3.7333333333333334 * _k2_y_3 + 3.5555555555555554 * _k3_y_3)
        _s4_y_4 = y_4 + _h * (0.9777777777777777 * _k1_y_4 + -3.7333333333333334 * _z2_2 + 3.5555555555555554 * _z2_3)
        _z0_4 = exp(_s4_x_1 - _s4_x_2)
        _z1_4 = exp(_s4_x_2 - _s4_x_3)
        _z2_4 = exp(_s4_x_3 - _s4_x_4)
        _k4_y_1 = -_z0_4
        _k4_y_2 = _z0_4 - _z1_4
        _k4_y_3 = _z1_4 - _z2_4
        _s5_x_1 = x_1 + _h * (2.9525986892242035 * _k1_x_1 + -11.595793324188385 * _s2_y_1 + 9.822892851699436 * _s3_y_1 + -0.2908093278463649 * _s4_y_1)
        _s5_x_2 = x_2 + _h * (2.9525986892242035 * _k1_x_2 + -11.595793324188385 * _s2_y_2 + 9.822892851699436 * _s3_y_2 + -0.2908093278463649 * _s4_y_2)
        _s5_x_3 = x_3 + _h * (2.9525986892242035 * _k1_x_3 + -11.595793324188385 * _s2_y_3 + 9.822892851699436 * _s3_y_3 + -0.2908093278463649 * _s4_y_3)
        _s5_x_4 = x_4 + _h * (2.9525986892242035 * _k1_x_4 + -11.595793324188385 * _s2_y_4 + 9.822892851699436 * _s3_y_4 + -0.2908093278463649 * _s4_y_4)
        _s5_y_1 = y_1 + _h * (2.9525986892242035 * _k1_y_1 + -11.595793324188385 * _k2_y_1 + 9.822892851699436 * _k3_y_1 + -0.2908093278463649 * _k4_y_1)
        _s5_y_2 = y_2 + _h * (2.9525986892242035 * _k1_y_2 + -11.595793324188385 * _k2_y_2 + 9.822892851699436 * _k3_y_2 + -0.2908093278463649 * _k4_y_2)
        _s5_y_3 = y_3 + _h * (2.9525986892242035 * _k1_y_3 + -11.595793324188385 * _k2_y_3 + 9.822892851699436 * _k3_y_3 + -0.2908093278463649 * _k4_y_3)
        _s5_y_4 = y_4 + _h * (2.9525986892242035 * _k1_y_4 + -11.595793324188385 * _z2_2 + 9.822892851699436 * _z2_3 + -0.2908093278463649 * _z2_4)
        _z0_5 = exp(_s5_x_1 - _s5_x_2)
        _z1_5 = exp(_s5_x_2 - _s5_x_3)
        _z2_5 = exp(_s5_x_3 - _s5_x_4)
        _k5_y_1 = -_z0_5
        _k5_y_2 = _z0_5 - _z1_5
        _k5_y_3 = _z1_5 - _z2_5
        _s6_x_1 = x_1 + _h * (2.8462752525252526 * _k1_x_1 + -10.757575757575758 * _s2_y_1 + 8.906422717743473 * _s3_y_1 + 0.2784090909090909 * _s4_y_1 + -0.2735313036020583 * _s5_y_1)
        _s6_x_2 = x_2 + _h * (2.8462752525252526 * _k1_x_2 + -10.757575757575758 * _s2_y_2 + 8.906422717743473 * _s3_y_2 + 0.2784090909090909 * _s4_y_2 + -0.2735313036020583 * _s5_y_2)
        _s6_x_3 = x_3 + _h * (2.8462752525252526 * _k1_x_3 + -10.757575757575758 * _s2_y_3 + 8.906422717743473 * _s3_y_3 + 0.2784090909090909 * _s4_y_3 + -0.2735313036020583 * _s5_y_3)
        _s6_x_4 = x_4 + _h * (2.8462752525252526 * _k1_x_4 + -10.757575757575758 * _s2_y_4 + 8.906422717743473 * _s3_y_4 + 0.2784090909090909 * _s4_y_4 + -0.2735313036020583 * _s5_y_4)
        _s6_y_1 = y_1 + _h * (2.8462752525252526 * _k1_y_1 + -10.757575757575758 * _k2_y_1 + 8.906422717743473 * _k3_y_1 + 0.2784090909090909 * _k4_y_1 + -0.2735313036020583 * _k5_y_1)
        _s6_y_2 = y_2 + _h * (2.8462752525252526 * _k1_y_2 + -10.757575757575758 * _k2_y_2 + 8.906422717743473 * _k3_y_2 + 0.2784090909090909 * _k4_y_2 + -0.2735313036020583 * _k5_y_2)
        _s6_y_3 = y_3 + _h * (2.8462752525252526 * _k1_y_3 + -10.757575757575758 * _k2_y_3 + 8.906422717743473 * _k3_y_3 + 0.2784090909090909 * _k4_y_3 + -0.2735313036020583 * _k5_y_3)
        _s6_y_4 = y_4 + _h * (2.8462752525252526 * _k1_y_4 + -10.757575757575758 * _z2_2 + 8.906422717743473 * _z2_3 + 0.2784090909090909 * _z2_4 + -0.2735313036020583 * _z2_5)
        _z0_6 = exp(_s6_x_1 - _s6_x_2)
        _z1_6 = exp(_s6_x_2 - _s6_x_3)
        _z2_6 = exp(_s6_x_3 - _s6_x_4)
        _k6_y_1 = -_z0_6
        _k6_y_2 = _z0_6 - _z1_6
        _k6_y_3 = _z1_6 - _z2_6
        _new_x_1 = x_1 + _h * (0.09114583333333333 * _k1_x_1 + 0.44923629829290207 * _s3_y_1 + 0.6510416666666666 * _s4_y_1 + -0.322376179245283 * _s5_y_1 + 0.13095238095238096 * _s6_y_1)
        _new_x_2 = x_2 + _h * (0.09114583333333333 * _k1_x_2 + 0.44923629829290207 * _s3_y_2 + 0.6510416666666666 * _s4_y_2 + -0.322376179245283 * _s5_y_2 + 0.13095238095238096 * _s6_y_2)
        _new_x_3 = x_3 + _h * (0.09114583333333333 * _k1_x_3 + 0.44923629829290207 * _s3_y_3 + 0.6510416666666666 * _s4_y_3 + -0.322376179245283 * _s5_y_3 + 0.13095238095238096 * _s6_y_3)
        _new_x_4 = x_4 + _h * (0.09114583333333333 * _k1_x_4 + 0.44923629829290207 * _s3_y_4 + 0.6510416666666666 * _s4_y_4 + -0.322376179245283 * _s5_y_4 + 0.13095238095238096 * _s6_y_4)
        _new_y_1 = y_1 + _h * (0.09114583333333333 * _k1_y_1 + 0.44923629829290207 * _k3_y_1 + 0.6510416666666666 * _k4_y_1 + -0.322376179245283 * _k5_y_1 + 0.13095238095238096 * _k6_y_1)
        _new_y_2 = y_2 + _h * (0.09114583333333333 * _k1_y_2 + 0.44923629829290207 * _k3_y_2 + 0.6510416666666666 * _k4_y_2 + -0.322376179245283 * _k5_y_2 + 0.13095238095238096 * _k6_y_2)
        _new_y_3 = y_3 + _h * (0.09114583333333333 * _k1_y_3 + 0.44923629829290207 * _k3_y_3 + 0.6510416666666666 * _k4_y_3 + -0.322376179245283 * _k5_y_3 + 0.13095238095238096 * _k6_y_3)
        _new_y_4 = y_4 + _h * (0.09114583333333333 * _k1_y_4 + 0.44923629829290207 * _z2_3 + 0.6510416666666666 * _z2_4 + -0.322376179245283 * _z2_5 + 0.13095238095238096 * _z2_6)
        _z0_7 = exp(_new_x_1 - _new_x_2)
        _z1_7 = exp(_new_x_2 - _new_x_3)
        _z2_7 = exp(_new_x_3 - _new_x_4)
        _k7_y_1 = -_z0_7
        _k7_y_2 = _z0_7 - _z1_7
        _k7_y_3 = _z1_7 - _z2_7
        _total = 0.0
        _e_x_1 = _h * (0.0012326388888888888 * _k1_x_1 + -0.0042527702905061394 * _s3_y_1 + 0.03697916666666667 * _s4_y_1 + -0.05086379716981132 * _s5_y_1 + 0.0419047619047619 * _s6_y_1 + -0.025 * _new_y_1)
        _scaled = _e_x_1 / (_atol + _rtol * _max(abs(x_1), abs(_new_x_1)))
        _total += _scaled * _scaled
        _e_x_2 = _h * (0.0012326388888888888 * _k1_x_2 + -0.0042527702905061394 * _s3_y_2 + 0.03697916666666667 * _s4_y_2 + -0.05086379716981132 * _s5_y_2 + 0.0419047619047619 * _s6_y_2 + -0.025 * _new_y_2)
        _scaled = _e_x_2 / (_atol + _rtol * _max(abs(x_2), abs(_new_x_2)))
        _total += _scaled * _scaled
        _e_x_3 = _h * (0.0012326388888888888 * _k1_x_3 + -0.0042527702905061394 * _s3_y_3 + 0.03697916666666667 * _s4_y_3 + -0.05086379716981132 * _s5_y_3 + 0.0419047619047619 * _s6_y_3 + -0.025 * _new_y_3)
        _scaled = _e_x_3 / (_atol + _rtol * _max(abs(x_3), abs(_new_x_3)))
        _total += _scaled * _scaled
        _e_x_4 = _h * (0.0012326388888888888 * _k1_x_4 + -0.0042527702905061394 * _s3_y_4 + 0.03697916666666667 * _s4_y_4 + -0.05086379716981132 * _s5_y_4 + 0.0419047619047619 * _s6_y_4 + -0.025 * _new_y_4)
        _scaled = _e_x_4 / (_atol + _rtol * _max(abs(x_4), abs(_new_x_4)))
        _total += _scaled * _scaled
        _e_y_1 = _h * (0.0012326388888888888 * _k1_y_1 + -0.0042527702905061394 * _k3_y_1 + 0.03697916666666667 * _k4_y_1 + -0.05086379716981132 * _k5_y_1 + 0.0419047619047619 * _k6_y_1 + -0.025 * _k7_y_1)
        _scaled = _e_y_1 / (_atol + _rtol * _max(abs(y_1), abs(_new_y_1)))
        _total += _scaled * _scaled
        _e_y_2 = _h * (0.0012326388888888888 * _k1_y_2 + -0.0042527702905061394 * _k3_y_2 + 0.03697916666666667 * _k4_y_2 + -0.05086379716981132 * _k5_y_2 + 0.0419047619047619 * _k6_y_2 + -0.025 * _k7_y_2)
        _scaled = _e_y_2 / (_atol + _rtol * _max(abs(y_2), abs(_new_y_2)))
        _total += _scaled * _scaled
        _e_y_3 = _h * (0.0012326388888888888 * _k1_y_3 + -0.0042527702905061394 * _k3_y_3 + 0.03697916666666667 * _k4_y_3 + -0.05086379716981132 * _k5_y_3 + 0.0419047619047619 * _k6_y_3 + -0.025 * _k7_y_3)
        _scaled = _e_y_3 / (_atol + _rtol * _max(abs(y_3), abs(_new_y_3)))
        _total += _scaled * _scaled
        _e_y_4 = _h * (0.0012326388888888888 * _k1_y_4 + -0.0042527702905061394 * _z2_3 + 0.03697916666666667 * _z2_4 + -0.05086379716981132 * _z2_5 + 0.0419047619047619 * _z2_6 + -0.025 * _z2_7)
        _scaled = _e_y_4 / (_atol + _rtol * _max(abs(y_4), abs(_new_y_4)))
        _total += _scaled * _scaled
        return (_new_x_1, _new_x_2, _new_x_3, _new_x_4, _new_y_1, _new_y_2, _new_y_3, _new_y_4), (_new_y_1, _new_y_2, _new_y_3, _new_y_4, _k7_y_1, _k7_y_2, _k7_y_3, _z2_7), sqrt(_total / 8)
    return dopri5_pair


def kinematic_rk4_step(_dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        return (x_1 + _sixth * (y_1 + 2.0 * (y_1 + y_1) + y_1),
            x_2 + _sixth * (y_2 + 2.0 * (y_2 + y_2) + y_2),
            x_3 + _sixth * (y_3 + 2.0 * (y_3 + y_3) + y_3),
            x_4 + _sixth * (y_4 + 2.0 * (y_4 + y_4) + y_4),
            y_1,
            y_2,
            y_3,
            y_4)
    return kinematic_rk4_step


def energy():
    """T + V on the chart."""
    def energy(_state):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        return (1/2)*(y_1*y_1) + (1/2)*(y_2*y_2) + (1/2)*(y_3*y_3) + (1/2)*(y_4*y_4) + exp(x_1 - x_2) + exp(x_2 - x_3) + exp(x_3 - x_4)
    return energy


def dissipation():
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced():
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    def reduced(_state, _inputs):
        x_1, x_2, x_3, x_4, _, _, _, _ = _state
        _z0 = exp(x_1 - x_2)
        _z1 = exp(x_2 - x_3)
        _z2 = exp(x_3 - x_4)
        return ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)), (-_z0, _z0 - _z1, _z1 - _z2, _z2)
    return reduced


def linearisation():
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    def linearisation(_state, _inputs):
        x_1, x_2, x_3, x_4, _, _, _, _ = _state
        _z0 = exp(x_1 - x_2)
        _z1 = exp(x_2 - x_3)
        _z2 = exp(x_3 - x_4)
        return _numpy.array([[0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 1], [-_z0, _z0, 0, 0, 0, 0, 0, 0], [_z0, -_z0 - _z1, _z1, 0, 0, 0, 0, 0], [0, _z1, -_z1 - _z2, _z2, 0, 0, 0, 0], [0, 0, _z2, -_z2, 0, 0, 0, 0]], dtype=_float), _numpy.array([[], [], [], [], [], [], [], []], dtype=_float)
    return linearisation


def configuration():
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        return _numpy.array([x_1, x_2, x_3, x_4], dtype=_float), _numpy.array([y_1, y_2, y_3, y_4], dtype=_float)
    return configuration


def state_from():
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x_1, x_2, x_3, x_4 = _coordinates
        x_1_dot, x_2_dot, x_3_dot, x_4_dot = _velocities
        return _numpy.array([x_1, x_2, x_3, x_4, x_1_dot, x_2_dot, x_3_dot, x_4_dot], dtype=_float)
    return state_from


def mass_matrix():
    """M(q) = ∂²T/∂q'²."""
    def mass_matrix(_coordinates):
        return _numpy.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=_float)
    return mass_matrix


def constraint_matrix():
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        return _numpy.zeros((0, 4))
    return constraint_matrix


def velocity_force():
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    def velocity_force(_coordinates, _velocities):
        x_1, x_2, x_3, x_4 = _coordinates
        _z0 = exp(x_1 - x_2)
        _z1 = exp(x_2 - x_3)
        _z2 = exp(x_3 - x_4)
        return _numpy.array([-_z0, _z0 - _z1, _z1 - _z2, _z2], dtype=_float)
    return velocity_force


def generalised_forces():
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        return _numpy.array([0, 0, 0, 0], dtype=_float)
    return generalised_forces


def dla_velocity():
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    def dla_velocity(_coordinates, _momenta):
        _p_x_1, _p_x_2, _p_x_3, _p_x_4 = _momenta
        return [_p_x_1, _p_x_2, _p_x_3, _p_x_4]
    return dla_velocity


def dla_start():
    """(q, p = M(q) q') of the state."""
    def dla_start(_state):
        x_1, x_2, x_3, x_4, y_1, y_2, y_3, y_4 = _state
        return [x_1, x_2, x_3, x_4], [y_1, y_2, y_3, y_4]
    return dla_start


def dla_step(_dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    _zr7 = (1/2)*_dt
    _zr0 = -1/_dt
    _zr2 = -_zr7
    _zj0 = -1/_dt
    _zp7 = (1/2)*_dt
    _zp0 = 1/_dt
    _zp2 = -_zp7
    def dla_step(_q0, _p0, _inputs):
        _q0_x_1, _q0_x_2, _q0_x_3, _q0_x_4 = _q0
        _p_x_1, _p_x_2, _p_x_3, _p_x_4 = _p0
        _q1_x_1 = _q0_x_1 + _dt * (_p_x_1)
        _q1_x_2 = _q0_x_2 + _dt * (_p_x_2)
        _q1_x_3 = _q0_x_3 + _dt * (_p_x_3)
        _q1_x_4 = _q0_x_4 + _dt * (_p_x_4)
        _tolerance = 1e-13 * (1 + _max(abs(_p_x_1), abs(_p_x_2), abs(_p_x_3), abs(_p_x_4)))
        _zr6 = (1/2)*_q0_x_2
        _zr8 = (1/2)*_q0_x_3
        _zr1 = (1/2)*_q0_x_1 - _zr6
        _zr3 = _zr6 - _zr8
        _zr5 = -1/2*_q0_x_4 + _zr8
        _zp6 = (1/2)*_q0_x_2
        _zp8 = (1/2)*_q0_x_3
        _zp1 = (1/2)*_q0_x_1 - _zp6
        _zp3 = _zp6 - _zp8
        _zp5 = -1/2*_q0_x_4 + _zp8
        _factored = False
        for _ in _range(50):
            _zr9 = (1/2)*_q1_x_2
            _zr11 = (1/2)*_q1_x_3
            _zr10 = exp((1/2)*_q1_x_1 + _zr1 - _zr9)
            _zr12 = exp(-_zr11 + _zr3 + _zr9)
            _zr13 = exp(-1/2*_q1_x_4 + _zr11 + _zr5)
            _res0 = _p_x_1 + _zr0*(-_q0_x_1 + _q1_x_1) + _zr10*_zr2
            _res1 = _p_x_2 + _zr0*(-_q0_x_2 + _q1_x_2) + _zr7*(_zr10 - _zr12)
            _res2 = _p_x_3 + _zr0*(-_q0_x_3 + _q1_x_3) + _zr7*(_zr12 - _zr13)
            _res3 = _p_x_4 + _zr0*(-_q0_x_4 + _q1_x_4) + _zr13*_zr7
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3)) < _tolerance:
                break
            if not _factored:
                _jac0_0 = _zj0
                _jac1_1 = _zj0
                _jac2_2 = _zj0
                _jac3_3 = _zj0
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor3 = _cor3 / _jac3_3
            _cor2 = _cor2 / _jac2_2
            _cor1 = _cor1 / _jac1_1
            _cor0 = _cor0 / _jac0_0
            _q1_x_1 += _cor0
            _q1_x_2 += _cor1
            _q1_x_3 += _cor2
            _q1_x_4 += _cor3
        _zp9 = (1/2)*_q1_x_2
        _zp11 = (1/2)*_q1_x_3
        _zp10 = exp((1/2)*_q1_x_1 + _zp1 - _zp9)
        _zp12 = exp(-_zp11 + _zp3 + _zp9)
        _zp13 = exp(-1/2*_q1_x_4 + _zp11 + _zp5)
        return [_q1_x_1, _q1_x_2, _q1_x_3, _q1_x_4], [_zp0*(-_q0_x_1 + _q1_x_1) + _zp10*_zp2, _zp0*(-_q0_x_2 + _q1_x_2) + _zp7*(_zp10 - _zp12), _zp0*(-_q0_x_3 + _q1_x_3) + _zp7*(_zp12 - _zp13), _zp0*(-_q0_x_4 + _q1_x_4) + _zp13*_zp7]
    return dla_step
