"""The dynamic Heisenberg system (Bloch §1.8): (1.8.1)–(1.8.3).

Generated from the declaration 'heisenberg' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'z', 'x_dot', 'y_dot'),
inputs ('u1', 'u2'); each function takes the parameters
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
        x, y, _, x_dot, y_dot = _state
        u_u1, u_u2 = _inputs
        _z0 = (y*y) + 1
        _z1 = 1/_z0
        _z2 = x*y
        _z3 = _z0*(_z1*_z2*u_u1 + u_u2)/(_z0 + (x*x))
        return (x_dot, y_dot, -x*y_dot + x_dot*y, _z1*(_z2*_z3 + u_u1), _z3)
    return rates


def rates_batch():
    """rates on the rows of an (n, N) state batch."""
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        x, y, _, x_dot, y_dot = _state
        u_u1, u_u2 = _inputs
        _z0 = y**2 + 1
        _z1 = _z0**(-1.0)
        _z2 = x*y
        _z3 = _z0*(_z1*_z2*u_u1 + u_u2)/(_z0 + x**2)
        return (x_dot, y_dot, -x*y_dot + x_dot*y, _z1*(_z2*_z3 + u_u1), _z3)
    return rates_batch


def rk4_step(_dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, z, x_dot, y_dot = _state
        u_u1, u_u2 = _inputs
        _z0 = (y*y) + 1
        _z1 = 1/_z0
        _z2 = x*y
        _z3 = _z0*(_z1*_z2*u_u1 + u_u2)/(_z0 + (x*x))
        _k1_z = -x*y_dot + x_dot*y
        _k1_x_dot = _z1*(_z2*_z3 + u_u1)
        _s2_x = x + _half * x_dot
        _s2_y = y + _half * y_dot
        _s2_x_dot = x_dot + _half * _k1_x_dot
        _s2_y_dot = y_dot + _half * _z3
        _z0_2 = (_s2_y*_s2_y) + 1
        _z1_2 = 1/_z0_2
        _z2_2 = _s2_x*_s2_y
        _z3_2 = _z0_2*(_z1_2*_z2_2*u_u1 + u_u2)/((_s2_x*_s2_x) + _z0_2)
        _k2_z = -_s2_x*_s2_y_dot + _s2_x_dot*_s2_y
        _k2_x_dot = _z1_2*(_z2_2*_z3_2 + u_u1)
        _s3_x = x + _half * _s2_x_dot
        _s3_y = y + _half * _s2_y_dot
        _s3_x_dot = x_dot + _half * _k2_x_dot
        _s3_y_dot = y_dot + _half * _z3_2
        _z0_3 = (_s3_y*_s3_y) + 1
        _z1_3 = 1/_z0_3
        _z2_3 = _s3_x*_s3_y
        _z3_3 = _z0_3*(_z1_3*_z2_3*u_u1 + u_u2)/((_s3_x*_s3_x) + _z0_3)
        _k3_z = -_s3_x*_s3_y_dot + _s3_x_dot*_s3_y
        _k3_x_dot = _z1_3*(_z2_3*_z3_3 + u_u1)
        _s4_x = x + _dt * _s3_x_dot
        _s4_y = y + _dt * _s3_y_dot
        _s4_x_dot = x_dot + _dt * _k3_x_dot
        _s4_y_dot = y_dot + _dt * _z3_3
        _z0_4 = (_s4_y*_s4_y) + 1
        _z1_4 = 1/_z0_4
        _z2_4 = _s4_x*_s4_y
        _z3_4 = _z0_4*(_z1_4*_z2_4*u_u1 + u_u2)/((_s4_x*_s4_x) + _z0_4)
        _k4_z = -_s4_x*_s4_y_dot + _s4_x_dot*_s4_y
        _k4_x_dot = _z1_4*(_z2_4*_z3_4 + u_u1)
        return (x + _sixth * (x_dot + 2.0 * (_s2_x_dot + _s3_x_dot) + _s4_x_dot),
            y + _sixth * (y_dot + 2.0 * (_s2_y_dot + _s3_y_dot) + _s4_y_dot),
            z + _sixth * (_k1_z + 2.0 * (_k2_z + _k3_z) + _k4_z),
            x_dot + _sixth * (_k1_x_dot + 2.0 * (_k2_x_dot + _k3_x_dot) + _k4_x_dot),
            y_dot + _sixth * (_z3 + 2.0 * (_z3_2 + _z3_3) + _z3_4))
    return rk4_step


def dopri5_pair(_rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, z, x_dot, y_dot = _state
        u_u1, u_u2 = _inputs
        _k1_x, _k1_y, _k1_z, _k1_x_dot, _k1_y_dot = _rates
        _s2_x = x + _h * (0.2 * _k1_x)
        _s2_y = y + _h * (0.2 * _k1_y)
        _s2_x_dot = x_dot + _h * (0.2 * _k1_x_dot)
        _s2_y_dot = y_dot + _h * (0.2 * _k1_y_dot)
        _z0_2 = (_s2_y*_s2_y) + 1
        _z1_2 = 1/_z0_2
        _z2_2 = _s2_x*_s2_y
        _z3_2 = _z0_2*(_z1_2*_z2_2*u_u1 + u_u2)/((_s2_x*_s2_x) + _z0_2)
        _k2_z = -_s2_x*_s2_y_dot + _s2_x_dot*_s2_y
        _k2_x_dot = _z1_2*(_z2_2*_z3_2 + u_u1)
        _s3_x = x + _h * (0.075 * _k1_x + 0.225 * _s2_x_dot)
        _s3_y = y + _h * (0.075 * _k1_y + 0.225 * _s2_y_dot)
        _s3_x_dot = x_dot + _h * (0.075 * _k1_x_dot + 0.225 * _k2_x_dot)
        _s3_y_dot = y_dot + _h * (0.075 * _k1_y_dot + 0.225 * _z3_2)
        _z0_3 = (_s3_y*_s3_y) + 1
        _z1_3 = 1/_z0_3
        _z2_3 = _s3_x*_s3_y
        _z3_3 = _z0_3*(_z1_3*_z2_3*u_u1 + u_u2)/((_s3_x*_s3_x) + _z0_3)
        _k3_z = -_s3_x*_s3_y_dot + _s3_x_dot*_s3_y
        _k3_x_dot = _z1_3*(_z2_3*_z3_3 + u_u1)
        _s4_x = x + _h * (0.9777777777777777 * _k1_x + -3.7333333333333334 * _s2_x_dot + 3.5555555555555554 * _s3_x_dot)
        _s4_y = y + _h * (0.9777777777777777 * _k1_y + -3.7333333333333334 * _s2_y_dot + 3.5555555555555554 * _s3_y_dot)
        _s4_x_dot = x_dot + _h * (0.9777777777777777 * _k1_x_dot + -3.7333333333333334 * _k2_x_dot + 3.5555555555555554 * _k3_x_dot)
        _s4_y_dot = y_dot + _h * (0.9777777777777777 * _k1_y_dot + -3.7333333333333334 * _z3_2 + 3.5555555555555554 * _z3_3)
        _z0_4 = (_s4_y*_s4_y) + 1
        _z1_4 = 1/_z0_4
        _z2_4 = _s4_x*_s4_y
        _z3_4 = _z0_4*(_z1_4*_z2_4*u_u1 + u_u2)/((_s4_x*_s4_x) + _z0_4)
        _k4_z = -_s4_x*_s4_y_dot + _s4_x_dot*_s4_y
        _k4_x_dot = _z1_4*(_z2_4*_z3_4 + u_u1)
        _s5_x = x + _h * (2.9525986892242035 * _k1_x + -11.595793324188385 * _s2_x_dot + 9.822892851699436 * _s3_x_dot + -0.2908093278463649 * _s4_x_dot)
        _s5_y = y + _h * (2.9525986892242035 * _k1_y + -11.595793324188385 * _s2_y_dot + 9.822892851699436 * _s3_y_dot + -0.2908093278463649 * _s4_y_dot)
        _s5_x_dot = x_dot + _h * (2.9525986892242035 * _k1_x_dot + -11.595793324188385 * _k2_x_dot + 9.822892851699436 * _k3_x_dot + -0.2908093278463649 * _k4_x_dot)
        _s5_y_dot = y_dot + _h * (2.9525986892242035 * _k1_y_dot + -11.595793324188385 * _z3_2 + 9.822892851699436 * _z3_3 + -0.2908093278463649 * _z3_4)
        _z0_5 = (_s5_y*_s5_y) + 1
        _z1_5 = 1/_z0_5
        _z2_5 = _s5_x*_s5_y
        _z3_5 = _z0_5*(_z1_5*_z2_5*u_u1 + u_u2)/((_s5_x*_s5_x) + _z0_5)
        _k5_z = -_s5_x*_s5_y_dot + _s5_x_dot*_s5_y
        _k5_x_dot = _z1_5*(_z2_5*_z3_5 + u_u1)
        _s6_x = x + _h * (2.8462752525252526 * _k1_x + -10.757575757575758 * _s2_x_dot + 8.906422717743473 * _s3_x_dot + 0.2784090909090909 * _s4_x_dot + -0.2735313036020583 * _s5_x_dot)
        _s6_y = y + _h * (2.8462752525252526 * _k1_y + -10.757575757575758 * _s2_y_dot + 8.906422717743473 * _s3_y_dot + 0.2784090909090909 * _s4_y_dot + -0.2735313036020583 * _s5_y_dot)
        _s6_x_dot = x_dot + _h * (2.8462752525252526 * _k1_x_dot + -10.757575757575758 * _k2_x_dot + 8.906422717743473 * _k3_x_dot + 0.2784090909090909 * _k4_x_dot + -0.2735313036020583 * _k5_x_dot)
        _s6_y_dot = y_dot + _h * (2.8462752525252526 * _k1_y_dot + -10.757575757575758 * _z3_2 + 8.906422717743473 * _z3_3 + 0.2784090909090909 * _z3_4 + -0.2735313036020583 * _z3_5)
        _z0_6 = (_s6_y*_s6_y) + 1
        _z1_6 = 1/_z0_6
        _z2_6 = _s6_x*_s6_y
        _z3_6 = _z0_6*(_z1_6*_z2_6*u_u1 + u_u2)/((_s6_x*_s6_x) + _z0_6)
        _k6_z = -_s6_x*_s6_y_dot + _s6_x_dot*_s6_y
        _k6_x_dot = _z1_6*(_z2_6*_z3_6 + u_u1)
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _s3_x_dot + 0.6510416666666666 * _s4_x_dot + -0.322376179245283 * _s5_x_dot + 0.13095238095238096 * _s6_x_dot)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _s3_y_dot + 0.6510416666666666 * _s4_y_dot + -0.322376179245283 * _s5_y_dot + 0.13095238095238096 * _s6_y_dot)
        _new_x_dot = x_dot + _h * (0.09114583333333333 * _k1_x_dot + 0.44923629829290207 * _k3_x_dot + 0.6510416666666666 * _k4_x_dot + -0.322376179245283 * _k5_x_dot + 0.13095238095238096 * _k6_x_dot)
        _new_y_dot = y_dot + _h * (0.09114583333333333 * _k1_y_dot + 0.44923629829290207 * _z3_3 + 0.6510416666666666 * _z3_4 + -0.322376179245283 * _z3_5 + 0.13095238095238096 * _z3_6)
        _z0_7 = (_new_y*_new_y) + 1
        _z1_7 = 1/_z0_7
        _z2_7 = _new_x*_new_y
        _z3_7 = _z0_7*(_z1_7*_z2_7*u_u1 + u_u2)/((_new_x*_new_x) + _z0_7)
        _k7_z = -_new_x*_new_y_dot + _new_x_dot*_new_y
        _k7_x_dot = _z1_7*(_z2_7*_z3_7 + u_u1)
        _new_z = z + _h * (0.09114583333333333 * _k1_z + 0.44923629829290207 * _k3_z + 0.6510416666666666 * _k4_z + -0.322376179245283 * _k5_z + 0.13095238095238096 * _k6_z)
        _total = 0.0
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _s3_x_dot + 0.03697916666666667 * _s4_x_dot + -0.05086379716981132 * _s5_x_dot + 0.0419047619047619 * _s6_x_dot + -0.025 * _new_x_dot)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _s3_y_dot + 0.03697916666666667 * _s4_y_dot + -0.05086379716981132 * _s5_y_dot + 0.0419047619047619 * _s6_y_dot + -0.025 * _new_y_dot)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_z = _h * (0.0012326388888888888 * _k1_z + -0.0042527702905061394 * _k3_z + 0.03697916666666667 * _k4_z + -0.05086379716981132 * _k5_z + 0.0419047619047619 * _k6_z + -0.025 * _k7_z)
        _scaled = _e_z / (_atol + _rtol * _max(abs(z), abs(_new_z)))
        _total += _scaled * _scaled
        _e_x_dot = _h * (0.0012326388888888888 * _k1_x_dot + -0.0042527702905061394 * _k3_x_dot + 0.03697916666666667 * _k4_x_dot + -0.05086379716981132 * _k5_x_dot + 0.0419047619047619 * _k6_x_dot + -0.025 * _k7_x_dot)
        _scaled = _e_x_dot / (_atol + _rtol * _max(abs(x_dot), abs(_new_x_dot)))
        _total += _scaled * _scaled
        _e_y_dot = _h * (0.0012326388888888888 * _k1_y_dot + -0.0042527702905061394 * _z3_3 + 0.03697916666666667 * _z3_4 + -0.05086379716981132 * _z3_5 + 0.0419047619047619 * _z3_6 + -0.025 * _z3_7)
        _scaled = _e_y_dot / (_atol + _rtol * _max(abs(y_dot), abs(_new_y_dot)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_z, _new_x_dot, _new_y_dot), (_new_x_dot, _new_y_dot, _k7_z, _k7_x_dot, _z3_7), sqrt(_total / 5)
    return dopri5_pair


def kinematic_rk4_step(_dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, z, x_dot, y_dot = _state
        _k1_z = -x*y_dot + x_dot*y
        _s2_x = x + _half * x_dot
        _s2_y = y + _half * y_dot
        _k2_z = -_s2_x*y_dot + _s2_y*x_dot
        _s4_x = x + _dt * x_dot
        _s4_y = y + _dt * y_dot
        _k4_z = -_s4_x*y_dot + _s4_y*x_dot
        return (x + _sixth * (x_dot + 2.0 * (x_dot + x_dot) + x_dot),
            y + _sixth * (y_dot + 2.0 * (y_dot + y_dot) + y_dot),
            z + _sixth * (_k1_z + 2.0 * (_k2_z + _k2_z) + _k4_z),
            x_dot,
            y_dot)
    return kinematic_rk4_step


def energy():
    """T + V on the chart."""
    def energy(_state):
        x, y, _, x_dot, y_dot = _state
        return -x*x_dot*y*y_dot + (1/2)*(x_dot*x_dot)*((y*y) + 1) + (1/2)*(y_dot*y_dot)*((x*x) + 1)
    return energy


def dissipation():
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced():
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    def reduced(_state, _inputs):
        x, y, _, _, _ = _state
        u_u1, u_u2 = _inputs
        _z0 = -x*y
        return (((y*y) + 1, _z0), (_z0, (x*x) + 1)), (u_u1, u_u2)
    return reduced


def linearisation():
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    def linearisation(_state, _inputs):
        x, y, _, x_dot, y_dot = _state
        u_u1, u_u2 = _inputs
        _z0 = (y*y)
        _z1 = _z0 + 1
        _z2 = 1/_z1
        _z3 = u_u1*x
        _z4 = (x*x)
        _z5 = _z1 + _z4
        _z6 = 1/_z5
        _z7 = _z0*_z6
        _z8 = _z2*_z3*y + u_u2
        _z9 = _z1*_z6
        _z10 = _z8*_z9
        _z11 = _z10*y
        _z12 = 2*_z8
        _z13 = _z1/(_z5*_z5)
        _z14 = _z12*_z13*y
        _z15 = 2/(_z1*_z1)
        _z16 = _z12*x
        _z17 = _z13*_z16
        _z18 = _z9*(-_z0*_z15*_z3 + _z2*u_u1*x)
        _z19 = _z6*y
        _z20 = _z19*x
        return _numpy.array([[0, 0, 0, 1, 0], [0, 0, 0, 0, 1], [-y_dot, x_dot, 0, y, -x], [_z2*(_z11 - _z14*_z4 + _z3*_z7), -_z15*y*(_z11*x + u_u1) + _z2*(-_z0*_z17 + _z10*x + _z16*_z7 + _z18*x*y), 0, 0, 0], [-_z17 + _z19*u_u1, _z12*_z19 - _z14 + _z18, 0, 0, 0]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [_z2*(_z4*_z7 + 1), _z20], [_z20, _z9]], dtype=_float)
    return linearisation


def configuration():
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        x, y, z, x_dot, y_dot = _state
        return _numpy.array([x, y, z], dtype=_float), _numpy.array([x_dot, y_dot, -x*y_dot + x_dot*y], dtype=_float)
    return configuration


def state_from():
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, z = _coordinates
        x_dot, y_dot, _ = _velocities
        return _numpy.array([x, y, z, x_dot, y_dot], dtype=_float)
    return state_from


def mass_matrix():
    """M(q) = ∂²T/∂q'²."""
    def mass_matrix(_coordinates):
        return _numpy.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=_float)
    return mass_matrix


def constraint_matrix():
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        x, y, _ = _coordinates
        return _numpy.array([[-y, x, 1]], dtype=_float)
    return constraint_matrix


def velocity_force():
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    def velocity_force(_coordinates, _velocities):
        return _numpy.array([0, 0, 0], dtype=_float)
    return velocity_force


def generalised_forces():
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_u1, u_u2 = _inputs
        return _numpy.array([u_u1, u_u2, 0], dtype=_float)
    return generalised_forces


def dla_velocity():
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    def dla_velocity(_coordinates, _momenta):
        x, y, _ = _coordinates
        _p_x, _p_y, _p_z = _momenta
        _z0 = (y*y)
        _z1 = 1/(_z0 + 1)
        _z2 = _p_x + _p_z*y
        _z3 = (x*x)
        _z4 = (_p_y - _p_z*x + _z1*_z2*x*y)/(-_z0*_z1*_z3 + _z3 + 1)
        _z5 = _z4*x
        _z6 = _z2 + _z5*y
        return [_z1*_z6, _z4, _z1*_z6*y - _z5]
    return dla_velocity


def dla_start():
    """(q, p = M(q) q') of the state."""
    def dla_start(_state):
        x, y, z, x_dot, y_dot = _state
        return [x, y, z], [x_dot, y_dot, -x*y_dot + x_dot*y]
    return dla_start


def dla_step(_dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    _zr0 = (1/2)*_dt
    _zr1 = -1/_dt
    _zj2 = -1/_dt
    _zp0 = 1/_dt
    _zp1 = (1/2)*_dt
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_z = _q0
        _p_x, _p_y, _p_z = _p0
        u_u1, u_u2 = _inputs
        _zv0 = (_q0_y*_q0_y)
        _zv1 = 1/(_zv0 + 1)
        _zv2 = _p_x + _p_z*_q0_y
        _zv3 = (_q0_x*_q0_x)
        _zv4 = (_p_y - _p_z*_q0_x + _q0_x*_q0_y*_zv1*_zv2)/(-_zv0*_zv1*_zv3 + _zv3 + 1)
        _zv5 = _q0_x*_zv4
        _zv6 = _q0_y*_zv5 + _zv2
        _q1_x = _q0_x + _dt * (_zv1*_zv6)
        _q1_y = _q0_y + _dt * (_zv4)
        _q1_z = _q0_z + _dt * (_q0_y*_zv1*_zv6 - _zv5)
        _lam0 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_z)))
        _zr2 = _p_x + _zr0*u_u1
        _zr3 = _p_y + _zr0*u_u2
        _zr4 = -1/2*_q0_y
        _zr5 = (1/2)*_q0_x
        _zj0 = -1/2*_q0_y
        _zj1 = (1/2)*_q0_x
        _zp2 = _zp1*u_u1
        _zp3 = _zp1*u_u2
        _factored = False
        for _ in _range(50):
            _zr6 = -_q0_x + _q1_x
            _zr7 = -_q0_y + _q1_y
            _res0 = _lam0*_q0_y + _zr1*_zr6 + _zr2
            _res1 = -_lam0*_q0_x + _zr1*_zr7 + _zr3
            _res2 = -_lam0 + _p_z + _zr1*(-_q0_z + _q1_z)
            _res3 = -_q0_z + _q1_z + _zr6*(-1/2*_q1_y + _zr4) + _zr7*((1/2)*_q1_x + _zr5)
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3)) < _tolerance:
                break
            if not _factored:
                _jac0_0 = _zj2
                _jac0_3 = _q0_y
                _jac1_1 = _zj2
                _jac1_3 = -_q0_x
                _jac2_2 = _zj2
                _jac2_3 = -1
                _jac3_0 = -1/2*_q1_y + _zj0
                _jac3_1 = (1/2)*_q1_x + _zj1
                _jac3_2 = 1
                _low3_0 = _jac3_0 / _jac0_0
                _jac3_3 = - _low3_0 * _jac0_3
                _low3_1 = _jac3_1 / _jac1_1
                _jac3_3 = _jac3_3 - _low3_1 * _jac1_3
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor3 -= _low3_0 * _cor0
            _cor3 -= _low3_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor3 = _cor3 / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3) / _jac2_2
            _cor1 = (_cor1 - _jac1_3 * _cor3) / _jac1_1
            _cor0 = (_cor0 - _jac0_3 * _cor3) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_z += _cor2
            _lam0 += _cor3
        return [_q1_x, _q1_y, _q1_z], [_zp0*(-_q0_x + _q1_x) + _zp2, _zp0*(-_q0_y + _q1_y) + _zp3, _zp0*(-_q0_z + _q1_z)]
    return dla_step
