"""The vertical rolling disk (Bloch §1.4): (1.4.1)–(1.4.5).

Generated from the declaration 'vertical_disk' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'phi', 'theta', 'phi_dot', 'theta_dot'),
inputs ('steer', 'wheel'); each function takes the parameters
('mass', 'radius', 'inertia_axle', 'inertia_diameter') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, radius, inertia_axle, inertia_diameter):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = 1/J
    _z1 = 1/(I + (R*R)*m)
    def rates(_state, _inputs):
        _, _, phi, _, phi_dot, theta_dot = _state
        u_steer, u_wheel = _inputs
        _z2 = R*theta_dot
        return (_z2*cos(phi), _z2*sin(phi), phi_dot, theta_dot, _z0*u_steer, _z1*u_wheel)
    return rates


def rates_batch(mass, radius, inertia_axle, inertia_diameter):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = J**(-1.0)
    _z1 = (I + R**2*m)**(-1.0)
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, phi, _, phi_dot, theta_dot = _state
        u_steer, u_wheel = _inputs
        _z2 = R*theta_dot
        return (_z2*_numpy.cos(phi), _z2*_numpy.sin(phi), phi_dot, theta_dot, _z0*u_steer, _z1*u_wheel)
    return rates_batch


def rk4_step(mass, radius, inertia_axle, inertia_diameter, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = 1/J
    _z1 = 1/(I + (R*R)*m)
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, phi, theta, phi_dot, theta_dot = _state
        u_steer, u_wheel = _inputs
        _k_phi_dot = _z0*u_steer
        _k_theta_dot = _z1*u_wheel
        _z2 = R*theta_dot
        _k1_x = _z2*cos(phi)
        _k1_y = _z2*sin(phi)
        _s2_phi = phi + _half * phi_dot
        _s2_phi_dot = phi_dot + _half * _k_phi_dot
        _s2_theta_dot = theta_dot + _half * _k_theta_dot
        _z2_2 = R*_s2_theta_dot
        _k2_x = _z2_2*cos(_s2_phi)
        _k2_y = _z2_2*sin(_s2_phi)
        _s3_phi = phi + _half * _s2_phi_dot
        _k3_x = _z2_2*cos(_s3_phi)
        _k3_y = _z2_2*sin(_s3_phi)
        _s4_phi = phi + _dt * _s2_phi_dot
        _s4_phi_dot = phi_dot + _dt * _k_phi_dot
        _s4_theta_dot = theta_dot + _dt * _k_theta_dot
        _z2_4 = R*_s4_theta_dot
        _k4_x = _z2_4*cos(_s4_phi)
        _k4_y = _z2_4*sin(_s4_phi)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s2_phi_dot) + _s4_phi_dot),
            theta + _sixth * (theta_dot + 2.0 * (_s2_theta_dot + _s2_theta_dot) + _s4_theta_dot),
            phi_dot + _dt * _k_phi_dot,
            theta_dot + _dt * _k_theta_dot)
    return rk4_step


def dopri5_pair(mass, radius, inertia_axle, inertia_diameter, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = 1/J
    _z1 = 1/(I + (R*R)*m)
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, phi, theta, phi_dot, theta_dot = _state
        u_steer, u_wheel = _inputs
        _k1_x, _k1_y, _k1_phi, _k1_theta, _, _ = _rates
        _k_phi_dot = _z0*u_steer
        _k_theta_dot = _z1*u_wheel
        _s2_phi = phi + _h * (0.2 * _k1_phi)
        _s2_phi_dot = phi_dot + 0.2 * _h * _k_phi_dot
        _s2_theta_dot = theta_dot + 0.2 * _h * _k_theta_dot
        _z2_2 = R*_s2_theta_dot
        _k2_x = _z2_2*cos(_s2_phi)
        _k2_y = _z2_2*sin(_s2_phi)
        _s3_phi = phi + _h * (0.075 * _k1_phi + 0.225 * _s2_phi_dot)
        _s3_phi_dot = phi_dot + 0.3 * _h * _k_phi_dot
        _s3_theta_dot = theta_dot + 0.3 * _h * _k_theta_dot
        _z2_3 = R*_s3_theta_dot
        _k3_x = _z2_3*cos(_s3_phi)
        _k3_y = _z2_3*sin(_s3_phi)
        _s4_phi = phi + _h * (0.9777777777777777 * _k1_phi + -3.7333333333333334 * _s2_phi_dot + 3.5555555555555554 * _s3_phi_dot)
        _s4_phi_dot = phi_dot + 0.8 * _h * _k_phi_dot
        _s4_theta_dot = theta_dot + 0.8 * _h * _k_theta_dot
        _z2_4 = R*_s4_theta_dot
        _k4_x = _z2_4*cos(_s4_phi)
        _k4_y = _z2_4*sin(_s4_phi)
        _s5_phi = phi + _h * (2.9525986892242035 * _k1_phi + -11.595793324188385 * _s2_phi_dot + 9.822892851699436 * _s3_phi_dot + -0.2908093278463649 * _s4_phi_dot)
        _s5_phi_dot = phi_dot + 0.8888888888888888 * _h * _k_phi_dot
        _s5_theta_dot = theta_dot + 0.8888888888888888 * _h * _k_theta_dot
        _z2_5 = R*_s5_theta_dot
        _k5_x = _z2_5*cos(_s5_phi)
        _k5_y = _z2_5*sin(_s5_phi)
        _s6_phi = phi + _h * (2.8462752525252526 * _k1_phi + -10.757575757575758 * _s2_phi_dot + 8.906422717743473 * _s3_phi_dot + 0.2784090909090909 * _s4_phi_dot + -0.2735313036020583 * _s5_phi_dot)
        _s6_phi_dot = phi_dot + 1.0 * _h * _k_phi_dot
        _s6_theta_dot = theta_dot + 1.0 * _h * _k_theta_dot
        _z2_6 = R*_s6_theta_dot
        _k6_x = _z2_6*cos(_s6_phi)
        _k6_y = _z2_6*sin(_s6_phi)
        _new_phi = phi + _h * (0.09114583333333333 * _k1_phi + 0.44923629829290207 * _s3_phi_dot + 0.6510416666666666 * _s4_phi_dot + -0.322376179245283 * _s5_phi_dot + 0.13095238095238096 * _s6_phi_dot)
        _new_phi_dot = phi_dot + 1.0 * _h * _k_phi_dot
        _new_theta_dot = theta_dot + 1.0 * _h * _k_theta_dot
        _z2_7 = R*_new_theta_dot
        _k7_x = _z2_7*cos(_new_phi)
        _k7_y = _z2_7*sin(_new_phi)
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _s3_theta_dot + 0.6510416666666666 * _s4_theta_dot + -0.322376179245283 * _s5_theta_dot + 0.13095238095238096 * _s6_theta_dot)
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
        _e_theta = _h * (0.0012326388888888888 * _k1_theta + -0.0042527702905061394 * _s3_theta_dot + 0.03697916666666667 * _s4_theta_dot + -0.05086379716981132 * _s5_theta_dot + 0.0419047619047619 * _s6_theta_dot + -0.025 * _new_theta_dot)
        _scaled = _e_theta / (_atol + _rtol * _max(abs(theta), abs(_new_theta)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_phi, _new_theta, _new_phi_dot, _new_theta_dot), (_k7_x, _k7_y, _new_phi_dot, _new_theta_dot, _k_phi_dot, _k_theta_dot), sqrt(_total / 6)
    return dopri5_pair


def kinematic_rk4_step(mass, radius, inertia_axle, inertia_diameter, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    R = radius
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, phi, theta, phi_dot, theta_dot = _state
        _z0 = R*theta_dot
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
            phi + _sixth * (phi_dot + 2.0 * (phi_dot + phi_dot) + phi_dot),
            theta + _sixth * (theta_dot + 2.0 * (theta_dot + theta_dot) + theta_dot),
            phi_dot,
            theta_dot)
    return kinematic_rk4_step


def energy(mass, radius, inertia_axle, inertia_diameter):
    """T + V on the chart."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = (1/2)*J
    _z1 = (1/2)*I + (1/2)*(R*R)*m
    def energy(_state):
        _, _, _, _, phi_dot, theta_dot = _state
        return _z0*(phi_dot*phi_dot) + _z1*(theta_dot*theta_dot)
    return energy


def dissipation(mass, radius, inertia_axle, inertia_diameter):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(mass, radius, inertia_axle, inertia_diameter):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    def reduced(_state, _inputs):
        u_steer, u_wheel = _inputs
        return ((J, 0), (0, I + (R*R)*m)), (u_steer, u_wheel)
    return reduced


def linearisation(mass, radius, inertia_axle, inertia_diameter):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    def linearisation(_state, _inputs):
        _, _, phi, _, _, theta_dot = _state
        _z0 = R*sin(phi)
        _z1 = R*cos(phi)
        return _numpy.array([[0, 0, -_z0*theta_dot, 0, 0, _z1], [0, 0, _z1*theta_dot, 0, 0, _z0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [0, 0], [1/J, 0], [0, 1/(I + (R*R)*m)]], dtype=_float)
    return linearisation


def configuration(mass, radius, inertia_axle, inertia_diameter):
    """(q, q') of the state x (q' = B(q) s)."""
    R = radius
    def configuration(_state):
        x, y, phi, theta, phi_dot, theta_dot = _state
        _z0 = R*theta_dot
        return _numpy.array([x, y, phi, theta], dtype=_float), _numpy.array([_z0*cos(phi), _z0*sin(phi), phi_dot, theta_dot], dtype=_float)
    return configuration


def state_from(mass, radius, inertia_axle, inertia_diameter):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, phi, theta = _coordinates
        _, _, phi_dot, theta_dot = _velocities
        return _numpy.array([x, y, phi, theta, phi_dot, theta_dot], dtype=_float)
    return state_from


def mass_matrix(mass, radius, inertia_axle, inertia_diameter):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    I = inertia_axle
    J = inertia_diameter
    def mass_matrix(_coordinates):
        return _numpy.array([[m, 0, 0, 0], [0, m, 0, 0], [0, 0, J, 0], [0, 0, 0, I]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, radius, inertia_axle, inertia_diameter):
    """A(q) of A(q) q' = 0."""
    R = radius
    def constraint_matrix(_coordinates):
        _, _, phi, _ = _coordinates
        return _numpy.array([[1, 0, 0, -R*cos(phi)], [0, 1, 0, -R*sin(phi)]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, radius, inertia_axle, inertia_diameter):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    def velocity_force(_coordinates, _velocities):
        return _numpy.array([0, 0, 0, 0], dtype=_float)
    return velocity_force


def generalised_forces(mass, radius, inertia_axle, inertia_diameter):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        u_steer, u_wheel = _inputs
        return _numpy.array([0, 0, u_steer, u_wheel], dtype=_float)
    return generalised_forces


def dla_velocity(mass, radius, inertia_axle, inertia_diameter):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z3 = 1/(I + (R*R)*m)
    _z0 = R*_z3
    _z1 = 1/J
    def dla_velocity(_coordinates, _momenta):
        _, _, phi, _ = _coordinates
        _p_x, _p_y, _p_phi, _p_theta = _momenta
        _z4 = cos(phi)
        _z5 = sin(phi)
        _z6 = R*_p_x*_z4 + R*_p_y*_z5 + _p_theta
        _z7 = _z0*_z6
        return [_z4*_z7, _z5*_z7, _p_phi*_z1, _z3*_z6]
    return dla_velocity


def dla_start(mass, radius, inertia_axle, inertia_diameter):
    """(q, p = M(q) q') of the state."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z0 = R*m
    def dla_start(_state):
        x, y, phi, theta, phi_dot, theta_dot = _state
        _z1 = _z0*theta_dot
        return [x, y, phi, theta], [_z1*cos(phi), _z1*sin(phi), J*phi_dot, I*theta_dot]
    return dla_start


def dla_step(mass, radius, inertia_axle, inertia_diameter, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _zv3 = 1/(I + (R*R)*m)
    _zv0 = R*_zv3
    _zv1 = 1/J
    _zr9 = 1/_dt
    _zr0 = -_zr9*m
    _zr1 = (1/2)*_dt
    _zr2 = -J*_zr9
    _zr6 = -I*_zr9
    _zj1 = 1/_dt
    _zj2 = -_zj1*m
    _zp6 = 1/_dt
    _zp0 = _zp6*m
    _zp1 = (1/2)*_dt
    _zp2 = J*_zp6
    _zp4 = I*_zp6
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_phi, _q0_theta = _q0
        _p_x, _p_y, _p_phi, _p_theta = _p0
        u_steer, u_wheel = _inputs
        _zv4 = cos(_q0_phi)
        _zv5 = sin(_q0_phi)
        _zv6 = R*_p_x*_zv4 + R*_p_y*_zv5 + _p_theta
        _zv7 = _zv0*_zv6
        _q1_x = _q0_x + _dt * (_zv4*_zv7)
        _q1_y = _q0_y + _dt * (_zv5*_zv7)
        _q1_phi = _q0_phi + _dt * (_p_phi*_zv1)
        _q1_theta = _q0_theta + _dt * (_zv3*_zv6)
        _lam0 = 0.0
        _lam1 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_phi), abs(_p_theta)))
        _zr3 = _p_phi + _zr1*u_steer
        _zr4 = R*cos(_q0_phi)
        _zr5 = R*sin(_q0_phi)
        _zr7 = _p_theta + _zr1*u_wheel
        _zr8 = (1/2)*_q0_phi
        _zj0 = (1/2)*_q0_phi
        _zp3 = _zp1*u_steer
        _zp5 = _zp1*u_wheel
        _factored = False
        for _ in _range(50):
            _zr10 = _q0_x - _q1_x
            _zr11 = _q0_y - _q1_y
            _zr12 = -_q0_theta + _q1_theta
            _zr14 = R*_zr12
            _zr13 = (1/2)*_q1_phi + _zr8
            _res0 = -_lam0 + _p_x - _zr0*_zr10
            _res1 = -_lam1 + _p_y - _zr0*_zr11
            _res2 = _zr2*(-_q0_phi + _q1_phi) + _zr3
            _res3 = _lam0*_zr4 + _lam1*_zr5 + _zr12*_zr6 + _zr7
            _res4 = -_zr10 - _zr14*cos(_zr13)
            _res5 = -_zr11 - _zr14*sin(_zr13)
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3), abs(_res4), abs(_res5)) < _tolerance:
                break
            if not _factored:
                _zj3 = (1/2)*_q1_phi + _zj0
                _jac0_0 = _zj2
                _jac0_4 = -1
                _jac1_1 = _zj2
                _jac1_5 = -1
                _jac2_2 = -J*_zj1
                _jac3_3 = -I*_zj1
                _jac3_4 = R*cos(_q0_phi)
                _jac3_5 = R*sin(_q0_phi)
                _jac4_0 = 1
                _jac4_3 = -R*cos(_zj3)
                _jac5_1 = 1
                _jac5_3 = -R*sin(_zj3)
                _low4_0 = _jac4_0 / _jac0_0
                _jac4_4 = - _low4_0 * _jac0_4
                _low5_1 = _jac5_1 / _jac1_1
                _jac5_5 = - _low5_1 * _jac1_5
                _low4_3 = _jac4_3 / _jac3_3
                _jac4_4 = _jac4_4 - _low4_3 * _jac3_4
                _jac4_5 = - _low4_3 * _jac3_5
                _low5_3 = _jac5_3 / _jac3_3
                _jac5_4 = - _low5_3 * _jac3_4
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
            _cor5 -= _low5_1 * _cor1
            _cor4 -= _low4_3 * _cor3
            _cor5 -= _low5_3 * _cor3
            _cor5 -= _low5_4 * _cor4
            _cor5 = _cor5 / _jac5_5
            _cor4 = (_cor4 - _jac4_5 * _cor5) / _jac4_4
            _cor3 = (_cor3 - _jac3_4 * _cor4 - _jac3_5 * _cor5) / _jac3_3
            _cor2 = _cor2 / _jac2_2
            _cor1 = (_cor1 - _jac1_5 * _cor5) / _jac1_1
            _cor0 = (_cor0 - _jac0_4 * _cor4) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_phi += _cor2
            _q1_theta += _cor3
            _lam0 += _cor4
            _lam1 += _cor5
        return [_q1_x, _q1_y, _q1_phi, _q1_theta], [_zp0*(-_q0_x + _q1_x), _zp0*(-_q0_y + _q1_y), _zp2*(-_q0_phi + _q1_phi) + _zp3, _zp4*(-_q0_theta + _q1_theta) + _zp5]
    return dla_step
