"""The knife edge on an inclined plane (Bloch §1.6): (1.6.1)–(1.6.2).

Generated from the declaration 'knife_edge' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'phi', 'v', 'phi_dot'),
inputs ('blade_force', 'yaw_torque'); each function takes the parameters
('mass', 'inertia', 'slope', 'gravity') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, inertia, slope, gravity):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = g*m*sin(alpha)
    _z1 = 1/m
    _z2 = 1/J
    def rates(_state, _inputs):
        _, _, phi, v, phi_dot = _state
        u_blade_force, u_yaw_torque = _inputs
        _z3 = cos(phi)
        return (_z3*v, v*sin(phi), phi_dot, _z1*(_z0*_z3 + u_blade_force), _z2*u_yaw_torque)
    return rates


def rates_batch(mass, inertia, slope, gravity):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = g*m*_numpy.sin(alpha)
    _z1 = m**(-1.0)
    _z2 = J**(-1.0)
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, phi, v, phi_dot = _state
        u_blade_force, u_yaw_torque = _inputs
        _z3 = _numpy.cos(phi)
        return (_z3*v, v*_numpy.sin(phi), phi_dot, _z1*(_z0*_z3 + u_blade_force), _z2*u_yaw_torque)
    return rates_batch


def rk4_step(mass, inertia, slope, gravity, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = g*m*sin(alpha)
    _z1 = 1/m
    _z2 = 1/J
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, phi, v, phi_dot = _state
        u_blade_force, u_yaw_torque = _inputs
        _k_phi_dot = _z2*u_yaw_torque
        _z3 = cos(phi)
        _k1_x = _z3*v
        _k1_y = v*sin(phi)
        _k1_v = _z1*(_z0*_z3 + u_blade_force)
        _s2_phi = phi + _half * phi_dot
        _s2_v = v + _half * _k1_v
        _s2_phi_dot = phi_dot + _half * _k_phi_dot
        _z3_2 = cos(_s2_phi)
        _k2_x = _s2_v*_z3_2
        _k2_y = _s2_v*sin(_s2_phi)
        _k2_v = _z1*(_z0*_z3_2 + u_blade_force)
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_v = v + _half * _k2_v
        _z3_3 = cos(_s3_phi)
        _k3_x = _s3_v*_z3_3
        _k3_y = _s3_v*sin(_s3_phi)
        _k3_v = _z1*(_z0*_z3_3 + u_blade_force)
        _s4_phi = phi + _dt * _s2_phi_dot
        _s4_v = v + _dt * _k3_v
        _s4_phi_dot = phi_dot + _dt * _k_phi_dot
        _z3_4 = cos(_s4_phi)
        _k4_x = _s4_v*_z3_4
        _k4_y = _s4_v*sin(_s4_phi)
        _k4_v = _z1*(_z0*_z3_4 + u_blade_force)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s2_phi_dot) + _s4_phi_dot),
            v + _sixth * (_k1_v + 2.0 * (_k2_v + _k3_v) + _k4_v),
            phi_dot + _dt * _k_phi_dot)
    return rk4_step


def dopri5_pair(mass, inertia, slope, gravity, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = g*m*sin(alpha)
    _z1 = 1/m
    _z2 = 1/J
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, phi, v, phi_dot = _state
        u_blade_force, u_yaw_torque = _inputs
        _k1_x, _k1_y, _k1_phi, _k1_v, _ = _rates
        _k_phi_dot = _z2*u_yaw_torque
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_v = v + _h * (0.2 * _k1_v)
        _s2_phi_dot = phi_dot + 0.2 * _h * _k_phi_dot
        _z3_2 = cos(_s2_phi)
        _k2_x = _s2_v*_z3_2
        _k2_y = _s2_v*sin(_s2_phi)
        _k2_v = _z1*(_z0*_z3_2 + u_blade_force)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_v = v + _h * (0.075 * _k1_v + 0.225 * _k2_v)
        _s3_phi_dot = phi_dot + 0.3 * _h * _k_phi_dot
        _z3_3 = cos(_s3_phi)
        _k3_x = _s3_v*_z3_3
        _k3_y = _s3_v*sin(_s3_phi)
        _k3_v = _z1*(_z0*_z3_3 + u_blade_force)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_v = v + _h * (0.9777777777777777 * _k1_v + -3.7333333333333334 * _k2_v + 3.5555555555555554 * _k3_v)
        _s4_phi_dot = phi_dot + 0.8 * _h * _k_phi_dot
        _z3_4 = cos(_s4_phi)
        _k4_x = _s4_v*_z3_4
        _k4_y = _s4_v*sin(_s4_phi)
        _k4_v = _z1*(_z0*_z3_4 + u_blade_force)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_v = v + _h * (2.9525986892242035 * _k1_v + -11.595793324188385 * _k2_v + 9.822892851699436 * _k3_v + -0.2908093278463649 * _k4_v)
        _s5_phi_dot = phi_dot + 0.8888888888888888 * _h * _k_phi_dot
        _z3_5 = cos(_s5_phi)
        _k5_x = _s5_v*_z3_5
        _k5_y = _s5_v*sin(_s5_phi)
        _k5_v = _z1*(_z0*_z3_5 + u_blade_force)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_v = v + _h * (2.8462752525252526 * _k1_v + -10.757575757575758 * _k2_v + 8.906422717743473 * _k3_v + 0.2784090909090909 * _k4_v + -0.2735313036020583 * _k5_v)
        _s6_phi_dot = phi_dot + 1.0 * _h * _k_phi_dot
        _z3_6 = cos(_s6_phi)
        _k6_x = _s6_v*_z3_6
        _k6_y = _s6_v*sin(_s6_phi)
        _k6_v = _z1*(_z0*_z3_6 + u_blade_force)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_v = v + _h * (0.09114583333333333 * _k1_v + 0.44923629829290207 * _k3_v + 0.6510416666666666 * _k4_v + -0.322376179245283 * _k5_v + 0.13095238095238096 * _k6_v)
        _new_phi_dot = phi_dot + 1.0 * _h * _k_phi_dot
        _z3_7 = cos(_new_phi)
        _k7_x = _new_v*_z3_7
        _k7_y = _new_v*sin(_new_phi)
        _k7_v = _z1*(_z0*_z3_7 + u_blade_force)
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _total = 0.0
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _k3_x + 0.03697916666666667 * _k4_x + -0.05086379716981132 * _k5_x + 0.0419047619047619 * _k6_x + -0.025 * _k7_x)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _k3_y + 0.03697916666666667 * _k4_y + -0.05086379716981132 * _k5_y + 0.0419047619047619 * _k6_y + -0.025 * _k7_y)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_phi = _h * (0.0012326388888888888 * _k1_phi + -0.0042527702905061394 * _s3_phi_dot + 0.03697916666666667 * _s4_phi_dot + -0.05086379716981132 * _s5_phi_dot + 0.0419047619047619 * _s6_phi_dot + -0.025 * _new_phi_dot)
        _scaled = _e_phi / (_atol + _rtol * _max(abs(phi), abs(_new_phi)))
        _total += _scaled * _scaled
        _e_v = _h * (0.0012326388888888888 * _k1_v + -0.0042527702905061394 * _k3_v + 0.03697916666666667 * _k4_v + -0.05086379716981132 * _k5_v + 0.0419047619047619 * _k6_v + -0.025 * _k7_v)
        _scaled = _e_v / (_atol + _rtol * _max(abs(v), abs(_new_v)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_phi, _new_v, _new_phi_dot), (_k7_x, _k7_y, _new_phi_dot, _k7_v, _k_phi_dot), sqrt(_total / 5)
    return dopri5_pair


def kinematic_rk4_step(mass, inertia, slope, gravity, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, phi, v, phi_dot = _state
        _k1_x = v*cos(phi)
        _k1_y = v*sin(phi)
        _s2_phi = phi + _half * phi_dot
        _k2_x = v*cos(_s2_phi)
        _k2_y = v*sin(_s2_phi)
        _s4_phi = phi + _dt * phi_dot
        _k4_x = v*cos(_s4_phi)
        _k4_y = v*sin(_s4_phi)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k2_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k2_y) + _k4_y),
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            v,
            phi_dot)
    return kinematic_rk4_step


def energy(mass, inertia, slope, gravity):
    """T + V on the chart."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = (1/2)*J
    _z1 = (1/2)*m
    _z2 = -g*m*sin(alpha)
    def energy(_state):
        x, _, _, v, phi_dot = _state
        return _z0*(phi_dot*phi_dot) + _z1*(v*v) + _z2*x
    return energy


def dissipation(mass, inertia, slope, gravity):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(mass, inertia, slope, gravity):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = g*m*sin(alpha)
    def reduced(_state, _inputs):
        _, _, phi, _, _ = _state
        u_blade_force, u_yaw_torque = _inputs
        return ((m, 0), (0, J)), (_z0*cos(phi) + u_blade_force, u_yaw_torque)
    return reduced


def linearisation(mass, inertia, slope, gravity):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = -g*sin(alpha)
    def linearisation(_state, _inputs):
        _, _, phi, v, _ = _state
        _z1 = sin(phi)
        _z2 = cos(phi)
        return _numpy.array([[0, 0, -_z1*v, _z2, 0], [0, 0, _z2*v, _z1, 0], [0, 0, 0, 0, 1], [0, 0, _z0*_z1, 0, 0], [0, 0, 0, 0, 0]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [1/m, 0], [0, 1/J]], dtype=_float)
    return linearisation


def configuration(mass, inertia, slope, gravity):
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        x, y, phi, v, phi_dot = _state
        return _numpy.array([x, y, phi], dtype=_float), _numpy.array([v*cos(phi), v*sin(phi), phi_dot], dtype=_float)
    return configuration


def state_from(mass, inertia, slope, gravity):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, phi = _coordinates
        x_dot, y_dot, phi_dot = _velocities
        return _numpy.array([x, y, phi, x_dot*cos(phi) + y_dot*sin(phi), phi_dot], dtype=_float)
    return state_from


def mass_matrix(mass, inertia, slope, gravity):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    J = inertia
    def mass_matrix(_coordinates):
        return _numpy.array([[m, 0, 0], [0, m, 0], [0, 0, J]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, inertia, slope, gravity):
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        _, _, phi = _coordinates
        return _numpy.array([[sin(phi), -cos(phi), 0]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, inertia, slope, gravity):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    m = mass
    alpha = slope
    g = gravity
    def velocity_force(_coordinates, _velocities):
        return _numpy.array([g*m*sin(alpha), 0, 0], dtype=_float)
    return velocity_force


def generalised_forces(mass, inertia, slope, gravity):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        _, _, phi = _coordinates
        u_blade_force, u_yaw_torque = _inputs
        return _numpy.array([u_blade_force*cos(phi), u_blade_force*sin(phi), u_yaw_torque], dtype=_float)
    return generalised_forces


def dla_velocity(mass, inertia, slope, gravity):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    J = inertia
    _z0 = 1/m
    _z1 = 1/J
    def dla_velocity(_coordinates, _momenta):
        _, _, phi = _coordinates
        _p_x, _p_y, _p_phi = _momenta
        _z2 = cos(phi)
        _z3 = sin(phi)
        _z4 = _z0*(_p_x*_z2 + _p_y*_z3)
        return [_z2*_z4, _z3*_z4, _p_phi*_z1]
    return dla_velocity


def dla_start(mass, inertia, slope, gravity):
    """(q, p = M(q) q') of the state."""
    m = mass
    J = inertia
    def dla_start(_state):
        x, y, phi, v, phi_dot = _state
        _z0 = m*v
        return [x, y, phi], [_z0*cos(phi), _z0*sin(phi), J*phi_dot]
    return dla_start


def dla_step(mass, inertia, slope, gravity, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _zv0 = 1/m
    _zv1 = 1/J
    _zr9 = (1/2)*_dt
    _zr10 = 1/_dt
    _zr1 = g*m*sin(alpha)
    _zr4 = -_zr10*m
    _zr7 = -J*_zr10
    _zj1 = 1/_dt
    _zj2 = -_zj1*m
    _zp7 = (1/2)*_dt
    _zp8 = 1/_dt
    _zp1 = g*m*sin(alpha)
    _zp3 = _zp8*m
    _zp5 = J*_zp8
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_phi = _q0
        _p_x, _p_y, _p_phi = _p0
        u_blade_force, u_yaw_torque = _inputs
        _zv2 = cos(_q0_phi)
        _zv3 = sin(_q0_phi)
        _zv4 = _zv0*(_p_x*_zv2 + _p_y*_zv3)
        _q1_x = _q0_x + _dt * (_zv2*_zv4)
        _q1_y = _q0_y + _dt * (_zv3*_zv4)
        _q1_phi = _q0_phi + _dt * (_p_phi*_zv1)
        _lam0 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_phi)))
        _zr0 = (1/2)*_q0_phi
        _zr3 = -sin(_q0_phi)
        _zr5 = cos(_q0_phi)
        _zr6 = _zr9*u_blade_force
        _zr8 = _p_phi + _zr9*u_yaw_torque
        _zj0 = (1/2)*_q0_phi
        _zp0 = (1/2)*_q0_phi
        _zp4 = _zp7*u_blade_force
        _zp6 = _zp7*u_yaw_torque
        _factored = False
        for _ in _range(50):
            _zr11 = -_q0_x + _q1_x
            _zr14 = -_q0_y + _q1_y
            _zr12 = (1/2)*_q1_phi + _zr0
            _zr13 = cos(_zr12)
            _zr15 = sin(_zr12)
            _res0 = _lam0*_zr3 + _p_x + _zr11*_zr4 + _zr9*(_zr1 + _zr13*u_blade_force)
            _res1 = _lam0*_zr5 + _p_y + _zr14*_zr4 + _zr15*_zr6
            _res2 = _zr7*(-_q0_phi + _q1_phi) + _zr8
            _res3 = _zr11*_zr15 - _zr13*_zr14
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3)) < _tolerance:
                break
            if not _factored:
                _zj3 = (1/2)*_q1_phi + _zj0
                _jac0_0 = _zj2
                _jac0_3 = -sin(_q0_phi)
                _jac1_1 = _zj2
                _jac1_3 = cos(_q0_phi)
                _jac2_2 = -J*_zj1
                _jac3_0 = sin(_zj3)
                _jac3_1 = -cos(_zj3)
                _low3_0 = _jac3_0 / _jac0_0
                _jac3_3 = - _low3_0 * _jac0_3
                _low3_1 = _jac3_1 / _jac1_1
                _jac3_3 = _jac3_3 - _low3_1 * _jac1_3
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor3 -= _low3_0 * _cor0
            _cor3 -= _low3_1 * _cor1
            _cor3 = _cor3 / _jac3_3
            _cor2 = _cor2 / _jac2_2
            _cor1 = (_cor1 - _jac1_3 * _cor3) / _jac1_1
            _cor0 = (_cor0 - _jac0_3 * _cor3) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_phi += _cor2
            _lam0 += _cor3
        _zp9 = (1/2)*_q1_phi + _zp0
        return [_q1_x, _q1_y, _q1_phi], [_zp3*(-_q0_x + _q1_x) + _zp7*(_zp1 + u_blade_force*cos(_zp9)), _zp3*(-_q0_y + _q1_y) + _zp4*sin(_zp9), _zp5*(-_q0_phi + _q1_phi) + _zp6]
    return dla_step
