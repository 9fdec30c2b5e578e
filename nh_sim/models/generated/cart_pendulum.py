"""The inverted pendulum on a cart (Bloch §1.9): (1.9.20)–(1.9.23).

Generated from the declaration 'cart_pendulum' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('s', 'phi', 's_dot', 'phi_dot'),
inputs ('cart',); each function takes the parameters
('cart_mass', 'pendulum_mass', 'length', 'gravity') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(cart_mass, pendulum_mass, length, gravity):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z7 = l*m
    _z8 = M + m
    _z9 = 1/_z8
    _z1 = -_z8
    _z2 = _z7*g
    _z3 = -_z7*_z9
    _z4 = _z8/l
    _z6 = -_z8/((l*l)*m)
    def rates(_state, _inputs):
        _, phi, s_dot, phi_dot = _state
        u_cart, = _inputs
        _z10 = cos(phi)
        _z11 = sin(phi)
        _z12 = _z11*_z7*(phi_dot*phi_dot) + u_cart
        _z13 = (_z10*_z12*_z3 + _z11*_z2)/(_z1 + (_z10*_z10)*m)
        return (s_dot, phi_dot, _z9*(_z10*_z13*_z4 + _z12), _z13*_z6)
    return rates


def rates_batch(cart_mass, pendulum_mass, length, gravity):
    """rates on the rows of an (n, N) state batch."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z7 = l*m
    _z8 = M + m
    _z9 = _z8**(-1.0)
    _z1 = -_z8
    _z2 = _z7*g
    _z3 = -_z7*_z9
    _z4 = _z8/l
    _z6 = -_z8/(l**2*m)
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, phi, s_dot, phi_dot = _state
        u_cart, = _inputs
        _z10 = _numpy.cos(phi)
        _z11 = _numpy.sin(phi)
        _z12 = _z11*_z7*phi_dot**2 + u_cart
        _z13 = (_z10*_z12*_z3 + _z11*_z2)/(_z1 + _z10**2*m)
        return (s_dot, phi_dot, _z9*(_z10*_z13*_z4 + _z12), _z13*_z6)
    return rates_batch


def rk4_step(cart_mass, pendulum_mass, length, gravity, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z7 = l*m
    _z8 = M + m
    _z9 = 1/_z8
    _z1 = -_z8
    _z2 = _z7*g
    _z3 = -_z7*_z9
    _z4 = _z8/l
    _z6 = -_z8/((l*l)*m)
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        s, phi, s_dot, phi_dot = _state
        u_cart, = _inputs
        _z10 = cos(phi)
        _z11 = sin(phi)
        _z12 = _z11*_z7*(phi_dot*phi_dot) + u_cart
        _z13 = (_z10*_z12*_z3 + _z11*_z2)/(_z1 + (_z10*_z10)*m)
        _k1_s_dot = _z9*(_z10*_z13*_z4 + _z12)
        _k1_phi_dot = _z13*_z6
        _s2_phi = phi + _half * phi_dot
        _s2_s_dot = s_dot + _half * _k1_s_dot
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _z10_2 = cos(_s2_phi)
        _z11_2 = sin(_s2_phi)
        _z12_2 = (_s2_phi_dot*_s2_phi_dot)*_z11_2*_z7 + u_cart
        _z13_2 = (_z10_2*_z12_2*_z3 + _z11_2*_z2)/(_z1 + (_z10_2*_z10_2)*m)
        _k2_s_dot = _z9*(_z10_2*_z13_2*_z4 + _z12_2)
        _k2_phi_dot = _z13_2*_z6
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_s_dot = s_dot + _half * _k2_s_dot
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _z10_3 = cos(_s3_phi)
        _z11_3 = sin(_s3_phi)
        _z12_3 = (_s3_phi_dot*_s3_phi_dot)*_z11_3*_z7 + u_cart
        _z13_3 = (_z10_3*_z12_3*_z3 + _z11_3*_z2)/(_z1 + (_z10_3*_z10_3)*m)
        _k3_s_dot = _z9*(_z10_3*_z13_3*_z4 + _z12_3)
        _k3_phi_dot = _z13_3*_z6
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_s_dot = s_dot + _dt * _k3_s_dot
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _z10_4 = cos(_s4_phi)
        _z11_4 = sin(_s4_phi)
        _z12_4 = (_s4_phi_dot*_s4_phi_dot)*_z11_4*_z7 + u_cart
        _z13_4 = (_z10_4*_z12_4*_z3 + _z11_4*_z2)/(_z1 + (_z10_4*_z10_4)*m)
        _k4_s_dot = _z9*(_z10_4*_z13_4*_z4 + _z12_4)
        _k4_phi_dot = _z13_4*_z6
        return (s + _sixth * (s_dot + 2.0 * (_s2_s_dot + _s3_s_dot) + _s4_s_dot),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            s_dot + _sixth * (_k1_s_dot + 2.0 * (_k2_s_dot + _k3_s_dot) + _k4_s_dot),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot))
    return rk4_step


def dopri5_pair(cart_mass, pendulum_mass, length, gravity, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z7 = l*m
    _z8 = M + m
    _z9 = 1/_z8
    _z1 = -_z8
    _z2 = _z7*g
    _z3 = -_z7*_z9
    _z4 = _z8/l
    _z6 = -_z8/((l*l)*m)
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        s, phi, s_dot, phi_dot = _state
        u_cart, = _inputs
        _k1_s, _k1_phi, _k1_s_dot, _k1_phi_dot = _rates
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_s_dot = s_dot + _h * (0.2 * _k1_s_dot)
        _s2_phi_dot = phi_dot + _h * (0.2 * _k1_phi_dot)
        _z10_2 = cos(_s2_phi)
        _z11_2 = sin(_s2_phi)
        _z12_2 = (_s2_phi_dot*_s2_phi_dot)*_z11_2*_z7 + u_cart
        _z13_2 = (_z10_2*_z12_2*_z3 + _z11_2*_z2)/(_z1 + (_z10_2*_z10_2)*m)
        _k2_s_dot = _z9*(_z10_2*_z13_2*_z4 + _z12_2)
        _k2_phi_dot = _z13_2*_z6
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_s_dot = s_dot + _h * (0.075 * _k1_s_dot + 0.225 * _k2_s_dot)
        _s3_phi_dot = phi_dot + _h * (0.075 * _k1_phi_dot + 0.225 * _k2_phi_dot)
        _z10_3 = cos(_s3_phi)
        _z11_3 = sin(_s3_phi)
        _z12_3 = (_s3_phi_dot*_s3_phi_dot)*_z11_3*_z7 + u_cart
        _z13_3 = (_z10_3*_z12_3*_z3 + _z11_3*_z2)/(_z1 + (_z10_3*_z10_3)*m)
        _k3_s_dot = _z9*(_z10_3*_z13_3*_z4 + _z12_3)
        _k3_phi_dot = _z13_3*_z6
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_s_dot = s_dot + _h * (0.9777777777777777 * _k1_s_dot + -3.7333333333333334 * _k2_s_dot + 3.5555555555555554 * _k3_s_dot)
        _s4_phi_dot = phi_dot + _h * (0.9777777777777777 * _k1_phi_dot + -3.7333333333333334 * _k2_phi_dot + 3.5555555555555554 * _k3_phi_dot)
        _z10_4 = cos(_s4_phi)
        _z11_4 = sin(_s4_phi)
        _z12_4 = (_s4_phi_dot*_s4_phi_dot)*_z11_4*_z7 + u_cart
        _z13_4 = (_z10_4*_z12_4*_z3 + _z11_4*_z2)/(_z1 + (_z10_4*_z10_4)*m)
        _k4_s_dot = _z9*(_z10_4*_z13_4*_z4 + _z12_4)
        _k4_phi_dot = _z13_4*_z6
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_s_dot = s_dot + _h * (2.9525986892242035 * _k1_s_dot + -11.595793324188385 * _k2_s_dot + 9.822892851699436 * _k3_s_dot + -0.2908093278463649 * _k4_s_dot)
        _s5_phi_dot = phi_dot + _h * (2.9525986892242035 * _k1_phi_dot + -11.595793324188385 * _k2_phi_dot + 9.822892851699436 * _k3_phi_dot + -0.2908093278463649 * _k4_phi_dot)
        _z10_5 = cos(_s5_phi)
        _z11_5 = sin(_s5_phi)
        _z12_5 = (_s5_phi_dot*_s5_phi_dot)*_z11_5*_z7 + u_cart
        _z13_5 = (_z10_5*_z12_5*_z3 + _z11_5*_z2)/(_z1 + (_z10_5*_z10_5)*m)
        _k5_s_dot = _z9*(_z10_5*_z13_5*_z4 + _z12_5)
        _k5_phi_dot = _z13_5*_z6
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_s_dot = s_dot + _h * (2.8462752525252526 * _k1_s_dot + -10.757575757575758 * _k2_s_dot + 8.906422717743473 * _k3_s_dot + 0.2784090909090909 * _k4_s_dot + -0.2735313036020583 * _k5_s_dot)
        _s6_phi_dot = phi_dot + _h * (2.8462752525252526 * _k1_phi_dot + -10.757575757575758 * _k2_phi_dot + 8.906422717743473 * _k3_phi_dot + 0.2784090909090909 * _k4_phi_dot + -0.2735313036020583 * _k5_phi_dot)
        _z10_6 = cos(_s6_phi)
        _z11_6 = sin(_s6_phi)
        _z12_6 = (_s6_phi_dot*_s6_phi_dot)*_z11_6*_z7 + u_cart
        _z13_6 = (_z10_6*_z12_6*_z3 + _z11_6*_z2)/(_z1 + (_z10_6*_z10_6)*m)
        _k6_s_dot = _z9*(_z10_6*_z13_6*_z4 + _z12_6)
        _k6_phi_dot = _z13_6*_z6
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_s_dot = s_dot + _h * (0.09114583333333333 * _k1_s_dot + 0.44923629829290207 * _k3_s_dot + 0.6510416666666666 * _k4_s_dot + -0.322376179245283 * _k5_s_dot + 0.13095238095238096 * _k6_s_dot)
        _new_phi_dot = phi_dot + _h * (0.09114583333333333 * _k1_phi_dot + 0.44923629829290207 * _k3_phi_dot + 0.6510416666666666 * _k4_phi_dot + -0.322376179245283 * _k5_phi_dot + 0.13095238095238096 * _k6_phi_dot)
        _z10_7 = cos(_new_phi)
        _z11_7 = sin(_new_phi)
        _z12_7 = (_new_phi_dot*_new_phi_dot)*_z11_7*_z7 + u_cart
        _z13_7 = (_z10_7*_z12_7*_z3 + _z11_7*_z2)/(_z1 + (_z10_7*_z10_7)*m)
        _k7_s_dot = _z9*(_z10_7*_z13_7*_z4 + _z12_7)
        _k7_phi_dot = _z13_7*_z6
        _new_s = s + _h * (0.09114583333333333 * _k1_s + 0.44923629829290207 * _s3_s_dot + 0.6510416666666666 * _s4_s_dot + -0.322376179245283 * _s5_s_dot + 0.13095238095238096 * _s6_s_dot)
        _total = 0.0
        _e_s = _h * (0.0012326388888888888 * _k1_s + -0.0042527702905061394 * _s3_s_dot + 0.03697916666666667 * _s4_s_dot + -0.05086379716981132 * _s5_s_dot + 0.0419047619047619 * _s6_s_dot + -0.025 * _new_s_dot)
        _scaled = _e_s / (_atol + _rtol * _max(abs(s), abs(_new_s)))
        _total += _scaled * _scaled
        _e_phi = _h * (0.0012326388888888888 * _k1_phi + -0.0042527702905061394 * _s3_phi_dot + 0.03697916666666667 * _s4_phi_dot + -0.05086379716981132 * _s5_phi_dot + 0.0419047619047619 * _s6_phi_dot + -0.025 * _new_phi_dot)
        _scaled = _e_phi / (_atol + _rtol * _max(abs(phi), abs(_new_phi)))
        _total += _scaled * _scaled
        _e_s_dot = _h * (0.0012326388888888888 * _k1_s_dot + -0.0042527702905061394 * _k3_s_dot + 0.03697916666666667 * _k4_s_dot + -0.05086379716981132 * _k5_s_dot + 0.0419047619047619 * _k6_s_dot + -0.025 * _k7_s_dot)
        _scaled = _e_s_dot / (_atol + _rtol * _max(abs(s_dot), abs(_new_s_dot)))
        _total += _scaled * _scaled
        _e_phi_dot = _h * (0.0012326388888888888 * _k1_phi_dot + -0.0042527702905061394 * _k3_phi_dot + 0.03697916666666667 * _k4_phi_dot + -0.05086379716981132 * _k5_phi_dot + 0.0419047619047619 * _k6_phi_dot + -0.025 * _k7_phi_dot)
        _scaled = _e_phi_dot / (_atol + _rtol * _max(abs(phi_dot), abs(_new_phi_dot)))
        _total += _scaled * _scaled
        return (_new_s, _new_phi, _new_s_dot, _new_phi_dot), (_new_s_dot, _new_phi_dot, _k7_s_dot, _k7_phi_dot), sqrt(_total / 4)
    return dopri5_pair


def kinematic_rk4_step(cart_mass, pendulum_mass, length, gravity, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        s, phi, s_dot, phi_dot = _state
        return (s + _sixth * (s_dot + 2.0 * (s_dot + s_dot) + s_dot),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            s_dot,
            phi_dot)
    return kinematic_rk4_step


def energy(cart_mass, pendulum_mass, length, gravity):
    """T + V on the chart."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z4 = (1/2)*m
    _z5 = l*m
    _z0 = (1/2)*M + _z4
    _z1 = _z4*(l*l)
    _z2 = _z5*g
    def energy(_state):
        _, phi, s_dot, phi_dot = _state
        _z6 = cos(phi)
        return _z0*(s_dot*s_dot) + _z1*(phi_dot*phi_dot) + _z2*_z6 + _z5*_z6*phi_dot*s_dot
    return energy


def dissipation(cart_mass, pendulum_mass, length, gravity):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(cart_mass, pendulum_mass, length, gravity):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z2 = l*m
    _z1 = _z2*g
    def reduced(_state, _inputs):
        _, phi, _, phi_dot = _state
        u_cart, = _inputs
        _z4 = sin(phi)
        _z3 = _z2*cos(phi)
        return ((M + m, _z3), (_z3, (l*l)*m)), (_z2*_z4*(phi_dot*phi_dot) + u_cart, _z1*_z4)
    return reduced


def linearisation(cart_mass, pendulum_mass, length, gravity):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _z16 = l*m
    _z17 = M + m
    _z18 = 1/_z17
    _z19 = _z16*_z18
    _z20 = (l*l)
    _z21 = (m*m)
    _z22 = 1/l
    _z23 = _z17*_z22
    _z24 = 2*m
    _z25 = _z17/_z20
    _z1 = -_z17
    _z2 = _z16*g
    _z4 = -_z18*_z20*_z21
    _z6 = -_z19
    _z7 = -_z23
    _z8 = _z23*_z24
    _z10 = 2*_z16
    _z11 = -2*_z21*l
    _z12 = -_z25/m
    _z13 = -2*_z25
    def linearisation(_state, _inputs):
        _, phi, _, phi_dot = _state
        u_cart, = _inputs
        _z26 = cos(phi)
        _z27 = (phi_dot*phi_dot)
        _z29 = (_z26*_z26)
        _z30 = _z29*m
        _z33 = sin(phi)
        _z38 = _z33*phi_dot
        _z28 = _z16*_z27
        _z31 = _z1 + _z30
        _z32 = 1/_z31
        _z34 = _z28*_z33 + u_cart
        _z35 = _z33*(_z2*_z33 + _z26*_z34*_z6)
        _z36 = _z35/(_z31*_z31)
        _z37 = _z32*(_z19*_z33*_z34 + _z2*_z26 + _z27*_z29*_z4)
        _z39 = _z26*_z32
        return _numpy.array([[0, 0, 1, 0], [0, 0, 0, 1], [0, _z18*(_z23*_z26*_z37 + _z26*_z28 + _z29*_z36*_z8 + _z32*_z35*_z7), 0, _z18*(_z10*_z38 + _z11*_z29*_z32*_z38)], [0, _z12*_z37 + _z13*_z26*_z36, 0, _z24*_z38*_z39]], dtype=_float), _numpy.array([[0], [0], [_z18*(-_z30*_z32 + 1)], [_z22*_z39]], dtype=_float)
    return linearisation


def configuration(cart_mass, pendulum_mass, length, gravity):
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        s, phi, s_dot, phi_dot = _state
        return _numpy.array([s, phi], dtype=_float), _numpy.array([s_dot, phi_dot], dtype=_float)
    return configuration


def state_from(cart_mass, pendulum_mass, length, gravity):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        s, phi = _coordinates
        s_dot, phi_dot = _velocities
        return _numpy.array([s, phi, s_dot, phi_dot], dtype=_float)
    return state_from


def mass_matrix(cart_mass, pendulum_mass, length, gravity):
    """M(q) = ∂²T/∂q'²."""
    M = cart_mass
    m = pendulum_mass
    l = length
    _z0 = l*m
    def mass_matrix(_coordinates):
        _, phi = _coordinates
        _z1 = _z0*cos(phi)
        return _numpy.array([[M + m, _z1], [_z1, (l*l)*m]], dtype=_float)
    return mass_matrix


def constraint_matrix(cart_mass, pendulum_mass, length, gravity):
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        return _numpy.zeros((0, 2))
    return constraint_matrix


def velocity_force(cart_mass, pendulum_mass, length, gravity):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    m = pendulum_mass
    l = length
    g = gravity
    _z2 = l*m
    _z0 = _z2*g
    _z1 = -_z2
    def velocity_force(_coordinates, _velocities):
        _, phi = _coordinates
        s_dot, phi_dot = _velocities
        _z3 = sin(phi)
        return _numpy.array([0, _z0*_z3 + _z1*_z3*phi_dot*s_dot], dtype=_float)
    return velocity_force


def generalised_forces(cart_mass, pendulum_mass, length, gravity):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_cart, = _inputs
        return _numpy.array([u_cart, 0], dtype=_float)
    return generalised_forces


def dla_velocity(cart_mass, pendulum_mass, length, gravity):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    M = cart_mass
    m = pendulum_mass
    l = length
    _z5 = (l*l)
    _z6 = 1/(M + m)
    _z7 = l*m
    _z0 = -_z5*_z6*(m*m)
    _z1 = _z5*m
    _z2 = -_z6*_z7
    _z3 = -_z7
    def dla_velocity(_coordinates, _momenta):
        _, phi = _coordinates
        _p_s, _p_phi = _momenta
        _z8 = cos(phi)
        _z9 = (_p_phi + _p_s*_z2*_z8)/(_z0*(_z8*_z8) + _z1)
        return [_z6*(_p_s + _z3*_z8*_z9), _z9]
    return dla_velocity


def dla_start(cart_mass, pendulum_mass, length, gravity):
    """(q, p = M(q) q') of the state."""
    M = cart_mass
    m = pendulum_mass
    l = length
    _z0 = M + m
    _z1 = l*m
    _z2 = (l*l)*m
    def dla_start(_state):
        s, phi, s_dot, phi_dot = _state
        _z3 = _z1*cos(phi)
        return [s, phi], [_z0*s_dot + _z3*phi_dot, _z2*phi_dot + _z3*s_dot]
    return dla_start


def dla_step(cart_mass, pendulum_mass, length, gravity, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    M = cart_mass
    m = pendulum_mass
    l = length
    g = gravity
    _zv5 = (l*l)
    _zv6 = 1/(M + m)
    _zv7 = l*m
    _zv0 = -_zv5*_zv6*(m*m)
    _zv1 = _zv5*m
    _zv2 = -_zv6*_zv7
    _zv3 = -_zv7
    _zr8 = 1/_dt
    _zr9 = l*m
    _zr0 = (1/2)*_dt
    _zr1 = -_zr8*(M + m)
    _zr3 = -_zr8*_zr9
    _zr5 = _zr9*g
    _zr6 = -_zr9/(_dt*_dt)
    _zr7 = -_zr8*(l*l)*m
    _zj2 = 1/_dt
    _zj3 = _zj2*m
    _zj1 = -_zj3*l
    _zp8 = 1/_dt
    _zp9 = l*m
    _zp0 = (1/2)*_dt
    _zp1 = _zp8*(M + m)
    _zp3 = _zp8*_zp9
    _zp5 = _zp9*g
    _zp6 = -_zp9/(_dt*_dt)
    _zp7 = _zp8*(l*l)*m
    def dla_step(_q0, _p0, _inputs):
        _q0_s, _q0_phi = _q0
        _p_s, _p_phi = _p0
        u_cart, = _inputs
        _zv8 = cos(_q0_phi)
        _zv9 = (_p_phi + _p_s*_zv2*_zv8)/(_zv0*(_zv8*_zv8) + _zv1)
        _q1_s = _q0_s + _dt * (_zv6*(_p_s + _zv3*_zv8*_zv9))
        _q1_phi = _q0_phi + _dt * (_zv9)
        _tolerance = 1e-13 * (1 + _max(abs(_p_s), abs(_p_phi)))
        _zr2 = (1/2)*_q0_phi
        _zr4 = _p_s + _zr0*u_cart
        _zj0 = (1/2)*_q0_phi
        _zp2 = (1/2)*_q0_phi
        _zp4 = _zp0*u_cart
        _factored = False
        for _ in _range(50):
            _zr10 = -_q0_s + _q1_s
            _zr11 = -_q0_phi + _q1_phi
            _zr12 = (1/2)*_q1_phi + _zr2
            _zr13 = _zr3*cos(_zr12)
            _zr14 = sin(_zr12)
            _res0 = _zr1*_zr10 + _zr11*_zr13 + _zr4
            _res1 = _p_phi + _zr0*(_zr10*_zr11*_zr14*_zr6 + _zr14*_zr5) + _zr10*_zr13 + _zr11*_zr7
            if _max(abs(_res0), abs(_res1)) < _tolerance:
                break
            if not _factored:
                _zj4 = _zj1*cos((1/2)*_q1_phi + _zj0)
                _jac0_0 = _zj2*(-M - m)
                _jac0_1 = _zj4
                _jac1_0 = _zj4
                _jac1_1 = -_zj3*(l*l)
                _low1_0 = _jac1_0 / _jac0_0
                _jac1_1 = _jac1_1 - _low1_0 * _jac0_1
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor1 -= _low1_0 * _cor0
            _cor1 = _cor1 / _jac1_1
            _cor0 = (_cor0 - _jac0_1 * _cor1) / _jac0_0
            _q1_s += _cor0
            _q1_phi += _cor1
        _zp10 = -_q0_s + _q1_s
        _zp11 = -_q0_phi + _q1_phi
        _zp12 = (1/2)*_q1_phi + _zp2
        _zp13 = _zp3*cos(_zp12)
        _zp14 = sin(_zp12)
        return [_q1_s, _q1_phi], [_zp1*_zp10 + _zp11*_zp13 + _zp4, _zp0*(_zp10*_zp11*_zp14*_zp6 + _zp14*_zp5) + _zp10*_zp13 + _zp11*_zp7]
    return dla_step
