"""The Chaplygin sleigh (Bloch §1.7): (1.7.4)–(1.7.7).

Generated from the declaration 'sleigh' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_declared.py
regenerates it and fails on any difference.

State ('x', 'y', 'theta', 'v', 'omega'),
inputs ('blade_force', 'yaw_torque'); each function takes the parameters
('mass', 'inertia', 'blade_offset') and returns a closure.
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from math import copysign as _copysign  # noqa: F401
from builtins import float as _float, max as _max, range as _range  # noqa

import numpy as _numpy  # noqa: F401


def rates(mass, inertia, blade_offset):
    """dx/dt(x, u) of the reduced Lagrange–d'Alembert equations, on floats."""
    m = mass
    I = inertia
    a = blade_offset
    _z4 = a*m
    _z1 = 1/m
    _z2 = -_z4
    _z3 = 1/(I + (a*a)*m)
    def rates(_state, _inputs):
        _, _, theta, v, omega = _state
        u_blade_force, u_yaw_torque = _inputs
        return (v*cos(theta), v*sin(theta), omega, _z1*(_z4*(omega*omega) + u_blade_force), _z3*(_z2*omega*v + u_yaw_torque))
    return rates


def rates_batch(mass, inertia, blade_offset):
    """rates on the rows of an (n, N) state batch."""
    m = mass
    I = inertia
    a = blade_offset
    _z4 = a*m
    _z1 = m**(-1.0)
    _z2 = -_z4
    _z3 = (I + a**2*m)**(-1.0)
    def rates_batch(_state, _inputs):
        _zero = _numpy.zeros(_numpy.shape(_state[0]))
        _, _, theta, v, omega = _state
        u_blade_force, u_yaw_torque = _inputs
        return (v*_numpy.cos(theta), v*_numpy.sin(theta), omega, _z1*(_z4*omega**2 + u_blade_force), _z3*(_z2*omega*v + u_yaw_torque))
    return rates_batch


def rk4_step(mass, inertia, blade_offset, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    I = inertia
    a = blade_offset
    _z4 = a*m
    _z1 = 1/m
    _z2 = -_z4
    _z3 = 1/(I + (a*a)*m)
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, theta, v, omega = _state
        u_blade_force, u_yaw_torque = _inputs
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _k1_v = _z1*(_z4*(omega*omega) + u_blade_force)
        _k1_omega = _z3*(_z2*omega*v + u_yaw_torque)
        _s2_theta = theta + _half * omega
        _s2_v = v + _half * _k1_v
        _s2_omega = omega + _half * _k1_omega
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_v = _z1*((_s2_omega*_s2_omega)*_z4 + u_blade_force)
        _k2_omega = _z3*(_s2_omega*_s2_v*_z2 + u_yaw_torque)
        _s3_theta = theta + _half * _s2_omega
        _s3_v = v + _half * _k2_v
        _s3_omega = omega + _half * _k2_omega
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_v = _z1*((_s3_omega*_s3_omega)*_z4 + u_blade_force)
        _k3_omega = _z3*(_s3_omega*_s3_v*_z2 + u_yaw_torque)
        _s4_theta = theta + _dt * _s3_omega
        _s4_v = v + _dt * _k3_v
        _s4_omega = omega + _dt * _k3_omega
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_v = _z1*((_s4_omega*_s4_omega)*_z4 + u_blade_force)
        _k4_omega = _z3*(_s4_omega*_s4_v*_z2 + u_yaw_torque)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k3_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k3_y) + _k4_y),
            theta + _sixth * (omega + 2.0 * (_s2_omega + _s3_omega) + _s4_omega),
            v + _sixth * (_k1_v + 2.0 * (_k2_v + _k3_v) + _k4_v),
            omega + _sixth * (_k1_omega + 2.0 * (_k2_omega + _k3_omega) + _k4_omega))
    return rk4_step


def dopri5_pair(mass, inertia, blade_offset, _rtol, _atol):
    """dopri5_pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one Dormand–Prince 5(4) step of h."""
    m = mass
    I = inertia
    a = blade_offset
    _z4 = a*m
    _z1 = 1/m
    _z2 = -_z4
    _z3 = 1/(I + (a*a)*m)
    def dopri5_pair(_t, _state, _inputs, _h, _rates):
        x, y, theta, v, omega = _state
        u_blade_force, u_yaw_torque = _inputs
        _k1_x, _k1_y, _k1_theta, _k1_v, _k1_omega = _rates
        _s2_theta = theta + _h * (0.2 * _k1_theta)
        _s2_v = v + _h * (0.2 * _k1_v)
        _s2_omega = omega + _h * (0.2 * _k1_omega)
        _k2_x = _s2_v*cos(_s2_theta)
        _k2_y = _s2_v*sin(_s2_theta)
        _k2_v = _z1*((_s2_omega*_s2_omega)*_z4 + u_blade_force)
        _k2_omega = _z3*(_s2_omega*_s2_v*_z2 + u_yaw_torque)
        _s3_theta = theta + _h * (0.075 * _k1_theta + 0.225 * _s2_omega)
        _s3_v = v + _h * (0.075 * _k1_v + 0.225 * _k2_v)
        _s3_omega = omega + _h * (0.075 * _k1_omega + 0.225 * _k2_omega)
        _k3_x = _s3_v*cos(_s3_theta)
        _k3_y = _s3_v*sin(_s3_theta)
        _k3_v = _z1*((_s3_omega*_s3_omega)*_z4 + u_blade_force)
        _k3_omega = _z3*(_s3_omega*_s3_v*_z2 + u_yaw_torque)
        _s4_theta = theta + _h * (0.9777777777777777 * _k1_theta + -3.7333333333333334 * _s2_omega + 3.5555555555555554 * _s3_omega)
        _s4_v = v + _h * (0.9777777777777777 * _k1_v + -3.7333333333333334 * _k2_v + 3.5555555555555554 * _k3_v)
        _s4_omega = omega + _h * (0.9777777777777777 * _k1_omega + -3.7333333333333334 * _k2_omega + 3.5555555555555554 * _k3_omega)
        _k4_x = _s4_v*cos(_s4_theta)
        _k4_y = _s4_v*sin(_s4_theta)
        _k4_v = _z1*((_s4_omega*_s4_omega)*_z4 + u_blade_force)
        _k4_omega = _z3*(_s4_omega*_s4_v*_z2 + u_yaw_torque)
        _s5_theta = theta + _h * (2.9525986892242035 * _k1_theta + -11.595793324188385 * _s2_omega + 9.822892851699436 * _s3_omega + -0.2908093278463649 * _s4_omega)
        _s5_v = v + _h * (2.9525986892242035 * _k1_v + -11.595793324188385 * _k2_v + 9.822892851699436 * _k3_v + -0.2908093278463649 * _k4_v)
        _s5_omega = omega + _h * (2.9525986892242035 * _k1_omega + -11.595793324188385 * _k2_omega + 9.822892851699436 * _k3_omega + -0.2908093278463649 * _k4_omega)
        _k5_x = _s5_v*cos(_s5_theta)
        _k5_y = _s5_v*sin(_s5_theta)
        _k5_v = _z1*((_s5_omega*_s5_omega)*_z4 + u_blade_force)
        _k5_omega = _z3*(_s5_omega*_s5_v*_z2 + u_yaw_torque)
        _s6_theta = theta + _h * (2.8462752525252526 * _k1_theta + -10.757575757575758 * _s2_omega + 8.906422717743473 * _s3_omega + 0.2784090909090909 * _s4_omega + -0.2735313036020583 * _s5_omega)
        _s6_v = v + _h * (2.8462752525252526 * _k1_v + -10.757575757575758 * _k2_v + 8.906422717743473 * _k3_v + 0.2784090909090909 * _k4_v + -0.2735313036020583 * _k5_v)
        _s6_omega = omega + _h * (2.8462752525252526 * _k1_omega + -10.757575757575758 * _k2_omega + 8.906422717743473 * _k3_omega + 0.2784090909090909 * _k4_omega + -0.2735313036020583 * _k5_omega)
        _k6_x = _s6_v*cos(_s6_theta)
        _k6_y = _s6_v*sin(_s6_theta)
        _k6_v = _z1*((_s6_omega*_s6_omega)*_z4 + u_blade_force)
        _k6_omega = _z3*(_s6_omega*_s6_v*_z2 + u_yaw_torque)
        _new_theta = theta + _h * (0.09114583333333333 * _k1_theta + 0.44923629829290207 * _s3_omega + 0.6510416666666666 * _s4_omega + -0.322376179245283 * _s5_omega + 0.13095238095238096 * _s6_omega)
        _new_v = v + _h * (0.09114583333333333 * _k1_v + 0.44923629829290207 * _k3_v + 0.6510416666666666 * _k4_v + -0.322376179245283 * _k5_v + 0.13095238095238096 * _k6_v)
        _new_omega = omega + _h * (0.09114583333333333 * _k1_omega + 0.44923629829290207 * _k3_omega + 0.6510416666666666 * _k4_omega + -0.322376179245283 * _k5_omega + 0.13095238095238096 * _k6_omega)
        _k7_x = _new_v*cos(_new_theta)
        _k7_y = _new_v*sin(_new_theta)
        _k7_v = _z1*((_new_omega*_new_omega)*_z4 + u_blade_force)
        _k7_omega = _z3*(_new_omega*_new_v*_z2 + u_yaw_torque)
        _new_x = x + _h * (0.09114583333333333 * _k1_x + 0.44923629829290207 * _k3_x + 0.6510416666666666 * _k4_x + -0.322376179245283 * _k5_x + 0.13095238095238096 * _k6_x)
        _new_y = y + _h * (0.09114583333333333 * _k1_y + 0.44923629829290207 * _k3_y + 0.6510416666666666 * _k4_y + -0.322376179245283 * _k5_y + 0.13095238095238096 * _k6_y)
        _total = 0.0
        _e_x = _h * (0.0012326388888888888 * _k1_x + -0.0042527702905061394 * _k3_x + 0.03697916666666667 * _k4_x + -0.05086379716981132 * _k5_x + 0.0419047619047619 * _k6_x + -0.025 * _k7_x)
        _scaled = _e_x / (_atol + _rtol * _max(abs(x), abs(_new_x)))
        _total += _scaled * _scaled
        _e_y = _h * (0.0012326388888888888 * _k1_y + -0.0042527702905061394 * _k3_y + 0.03697916666666667 * _k4_y + -0.05086379716981132 * _k5_y + 0.0419047619047619 * _k6_y + -0.025 * _k7_y)
        _scaled = _e_y / (_atol + _rtol * _max(abs(y), abs(_new_y)))
        _total += _scaled * _scaled
        _e_theta = _h * (0.0012326388888888888 * _k1_theta + -0.0042527702905061394 * _s3_omega + 0.03697916666666667 * _s4_omega + -0.05086379716981132 * _s5_omega + 0.0419047619047619 * _s6_omega + -0.025 * _new_omega)
        _scaled = _e_theta / (_atol + _rtol * _max(abs(theta), abs(_new_theta)))
        _total += _scaled * _scaled
        _e_v = _h * (0.0012326388888888888 * _k1_v + -0.0042527702905061394 * _k3_v + 0.03697916666666667 * _k4_v + -0.05086379716981132 * _k5_v + 0.0419047619047619 * _k6_v + -0.025 * _k7_v)
        _scaled = _e_v / (_atol + _rtol * _max(abs(v), abs(_new_v)))
        _total += _scaled * _scaled
        _e_omega = _h * (0.0012326388888888888 * _k1_omega + -0.0042527702905061394 * _k3_omega + 0.03697916666666667 * _k4_omega + -0.05086379716981132 * _k5_omega + 0.0419047619047619 * _k6_omega + -0.025 * _k7_omega)
        _scaled = _e_omega / (_atol + _rtol * _max(abs(omega), abs(_new_omega)))
        _total += _scaled * _scaled
        return (_new_x, _new_y, _new_theta, _new_v, _new_omega), (_k7_x, _k7_y, _new_omega, _k7_v, _k7_omega), sqrt(_total / 5)
    return dopri5_pair


def kinematic_rk4_step(mass, inertia, blade_offset, _dt):
    """One RK4 step of q' = B(q) s with the speeds s held (the kinematic motion)."""
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def kinematic_rk4_step(t, _state, _inputs):
        x, y, theta, v, omega = _state
        _k1_x = v*cos(theta)
        _k1_y = v*sin(theta)
        _s2_theta = theta + _half * omega
        _k2_x = v*cos(_s2_theta)
        _k2_y = v*sin(_s2_theta)
        _s4_theta = theta + _dt * omega
        _k4_x = v*cos(_s4_theta)
        _k4_y = v*sin(_s4_theta)
        return (x + _sixth * (_k1_x + 2.0 * (_k2_x + _k2_x) + _k4_x),
            y + _sixth * (_k1_y + 2.0 * (_k2_y + _k2_y) + _k4_y),
            theta + _sixth * (omega + 2.0 * (omega + omega) + omega),
            v,
            omega)
    return kinematic_rk4_step


def energy(mass, inertia, blade_offset):
    """T + V on the chart."""
    m = mass
    I = inertia
    a = blade_offset
    _z2 = (1/2)*m
    _z1 = (1/2)*I + _z2*(a*a)
    def energy(_state):
        _, _, _, v, omega = _state
        return _z1*(omega*omega) + _z2*(v*v)
    return energy


def dissipation(mass, inertia, blade_offset):
    """The power the dissipation takes, q'·∂R/∂q'."""
    def dissipation(_state):
        return 0
    return dissipation


def reduced(mass, inertia, blade_offset):
    """(Mr, b) of Mr(q) s' = b(q, s, u), Mr row by row."""
    m = mass
    I = inertia
    a = blade_offset
    _z2 = a*m
    _z1 = -_z2
    def reduced(_state, _inputs):
        _, _, _, v, omega = _state
        u_blade_force, u_yaw_torque = _inputs
        return ((m, 0), (0, I + (a*a)*m)), (_z2*(omega*omega) + u_blade_force, _z1*omega*v + u_yaw_torque)
    return reduced


def linearisation(mass, inertia, blade_offset):
    """(∂f/∂x, ∂f/∂u) of the rates at (x, u)."""
    m = mass
    I = inertia
    a = blade_offset
    _z2 = 1/(I + (a*a)*m)
    _z0 = 2*a
    _z1 = -_z2*a*m
    def linearisation(_state, _inputs):
        _, _, theta, v, omega = _state
        _z3 = sin(theta)
        _z4 = cos(theta)
        return _numpy.array([[0, 0, -_z3*v, _z4, 0], [0, 0, _z4*v, _z3, 0], [0, 0, 0, 0, 1], [0, 0, 0, 0, _z0*omega], [0, 0, 0, _z1*omega, _z1*v]], dtype=_float), _numpy.array([[0, 0], [0, 0], [0, 0], [1/m, 0], [0, _z2]], dtype=_float)
    return linearisation


def configuration(mass, inertia, blade_offset):
    """(q, q') of the state x (q' = B(q) s)."""
    def configuration(_state):
        x, y, theta, v, omega = _state
        return _numpy.array([x, y, theta], dtype=_float), _numpy.array([v*cos(theta), v*sin(theta), omega], dtype=_float)
    return configuration


def state_from(mass, inertia, blade_offset):
    """The state (q, s = S(q) q') of (q, q')."""
    def state_from(_coordinates, _velocities):
        x, y, theta = _coordinates
        x_dot, y_dot, theta_dot = _velocities
        return _numpy.array([x, y, theta, x_dot*cos(theta) + y_dot*sin(theta), theta_dot], dtype=_float)
    return state_from


def mass_matrix(mass, inertia, blade_offset):
    """M(q) = ∂²T/∂q'²."""
    m = mass
    I = inertia
    a = blade_offset
    _z2 = a*m
    _z0 = -_z2
    def mass_matrix(_coordinates):
        _, _, theta = _coordinates
        _z3 = _z0*sin(theta)
        _z4 = _z2*cos(theta)
        return _numpy.array([[m, 0, _z3], [0, m, _z4], [_z3, _z4, I + (a*a)*m]], dtype=_float)
    return mass_matrix


def constraint_matrix(mass, inertia, blade_offset):
    """A(q) of A(q) q' = 0."""
    def constraint_matrix(_coordinates):
        _, _, theta = _coordinates
        return _numpy.array([[-sin(theta), cos(theta), 0]], dtype=_float)
    return constraint_matrix


def velocity_force(mass, inertia, blade_offset):
    """∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V."""
    m = mass
    a = blade_offset
    _z0 = -a*m
    def velocity_force(_coordinates, _velocities):
        _, _, theta = _coordinates
        x_dot, y_dot, theta_dot = _velocities
        _z1 = _z0*theta_dot
        return _numpy.array([0, 0, _z1*x_dot*cos(theta) + _z1*y_dot*sin(theta)], dtype=_float)
    return velocity_force


def generalised_forces(mass, inertia, blade_offset):
    """Q(q, u) = Σ u_i ∂w_i/∂q'."""
    def generalised_forces(_coordinates, _inputs):
        _, _, theta = _coordinates
        u_blade_force, u_yaw_torque = _inputs
        return _numpy.array([u_blade_force*cos(theta), u_blade_force*sin(theta), u_yaw_torque], dtype=_float)
    return generalised_forces


def dla_velocity(mass, inertia, blade_offset):
    """q' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on the constraints."""
    m = mass
    I = inertia
    a = blade_offset
    _z0 = 1/m
    _z1 = 1/(I + (a*a)*m)
    def dla_velocity(_coordinates, _momenta):
        _, _, theta = _coordinates
        _p_x, _p_y, _p_theta = _momenta
        _z2 = cos(theta)
        _z3 = sin(theta)
        _z4 = _z0*(_p_x*_z2 + _p_y*_z3)
        return [_z2*_z4, _z3*_z4, _p_theta*_z1]
    return dla_velocity


def dla_start(mass, inertia, blade_offset):
    """(q, p = M(q) q') of the state."""
    m = mass
    I = inertia
    a = blade_offset
    _z3 = a*m
    _z0 = -_z3
    _z2 = I + (a*a)*m
    def dla_start(_state):
        x, y, theta, v, omega = _state
        _z4 = sin(theta)
        _z5 = cos(theta)
        _z6 = m*v
        return [x, y, theta], [_z0*_z4*omega + _z5*_z6, _z3*_z5*omega + _z4*_z6, _z2*omega]
    return dla_start


def dla_step(mass, inertia, blade_offset, _dt):
    """step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""
    m = mass
    I = inertia
    a = blade_offset
    _zv0 = 1/m
    _zv1 = 1/(I + (a*a)*m)
    _zr10 = (1/2)*_dt
    _zr11 = 1/_dt
    _zr12 = _zr11*m
    _zr13 = _zr12*a
    _zr3 = -_zr12
    _zr6 = -_zr13
    _zr7 = -a*m/(_dt*_dt)
    _zr9 = -_zr11*(I + (a*a)*m)
    _zj3 = 1/_dt
    _zj4 = _zj3*m
    _zj5 = _zj4*a
    _zj6 = -_zj4
    _zj2 = -_zj5
    _zp8 = 1/_dt
    _zp9 = _zp8*m
    _zp10 = (1/2)*_dt
    _zp11 = _zp9*a
    _zp3 = -_zp11
    _zp5 = -a*m/(_dt*_dt)
    _zp7 = _zp8*(I + (a*a)*m)
    def dla_step(_q0, _p0, _inputs):
        _q0_x, _q0_y, _q0_theta = _q0
        _p_x, _p_y, _p_theta = _p0
        u_blade_force, u_yaw_torque = _inputs
        _zv2 = cos(_q0_theta)
        _zv3 = sin(_q0_theta)
        _zv4 = _zv0*(_p_x*_zv2 + _p_y*_zv3)
        _q1_x = _q0_x + _dt * (_zv2*_zv4)
        _q1_y = _q0_y + _dt * (_zv3*_zv4)
        _q1_theta = _q0_theta + _dt * (_p_theta*_zv1)
        _lam0 = 0.0
        _tolerance = 1e-13 * (1 + _max(abs(_p_x), abs(_p_y), abs(_p_theta)))
        _zr0 = sin(_q0_theta)
        _zr1 = (1/2)*_q0_theta
        _zr2 = _zr10*u_blade_force
        _zr5 = -cos(_q0_theta)
        _zj0 = (1/2)*_q0_theta
        _zp1 = (1/2)*_q0_theta
        _zp2 = _zp10*u_blade_force
        _factored = False
        for _ in _range(50):
            _zr14 = -_q0_x + _q1_x
            _zr18 = -_q0_theta + _q1_theta
            _zr20 = -_q0_y + _q1_y
            _zr15 = (1/2)*_q1_theta + _zr1
            _zr16 = cos(_zr15)
            _zr17 = sin(_zr15)
            _zr19 = _zr17*_zr18
            _zr21 = _zr16*_zr18
            _zr22 = _zr14*_zr17
            _res0 = _lam0*_zr0 + _p_x + _zr13*_zr19 + _zr14*_zr3 + _zr16*_zr2
            _res1 = _lam0*_zr5 + _p_y + _zr17*_zr2 + _zr20*_zr3 + _zr21*_zr6
            _res2 = _p_theta + _zr10*(_zr14*_zr21*_zr7 + _zr19*_zr20*_zr7 + u_yaw_torque) + _zr13*_zr22 + _zr16*_zr20*_zr6 + _zr18*_zr9
            _res3 = _zr16*_zr20 - _zr22
            if _max(abs(_res0), abs(_res1), abs(_res2), abs(_res3)) < _tolerance:
                break
            if not _factored:
                _zj7 = (1/2)*_q1_theta + _zj0
                _zj8 = sin(_zj7)
                _zj9 = _zj5*_zj8
                _zj10 = cos(_zj7)
                _zj11 = _zj10*_zj2
                _jac0_0 = _zj6
                _jac0_2 = _zj9
                _jac0_3 = sin(_q0_theta)
                _jac1_1 = _zj6
                _jac1_2 = _zj11
                _jac1_3 = -cos(_q0_theta)
                _jac2_0 = _zj9
                _jac2_1 = _zj11
                _jac2_2 = _zj3*(-I - (a*a)*m)
                _jac3_0 = -_zj8
                _jac3_1 = _zj10
                _low2_0 = _jac2_0 / _jac0_0
                _jac2_2 = _jac2_2 - _low2_0 * _jac0_2
                _jac2_3 = - _low2_0 * _jac0_3
                _low3_0 = _jac3_0 / _jac0_0
                _jac3_2 = - _low3_0 * _jac0_2
                _jac3_3 = - _low3_0 * _jac0_3
                _low2_1 = _jac2_1 / _jac1_1
                _jac2_2 = _jac2_2 - _low2_1 * _jac1_2
                _jac2_3 = _jac2_3 - _low2_1 * _jac1_3
                _low3_1 = _jac3_1 / _jac1_1
                _jac3_2 = _jac3_2 - _low3_1 * _jac1_2
                _jac3_3 = _jac3_3 - _low3_1 * _jac1_3
                _low3_2 = _jac3_2 / _jac2_2
                _jac3_3 = _jac3_3 - _low3_2 * _jac2_3
                _factored = True
            _cor0 = -_res0
            _cor1 = -_res1
            _cor2 = -_res2
            _cor3 = -_res3
            _cor2 -= _low2_0 * _cor0
            _cor3 -= _low3_0 * _cor0
            _cor2 -= _low2_1 * _cor1
            _cor3 -= _low3_1 * _cor1
            _cor3 -= _low3_2 * _cor2
            _cor3 = _cor3 / _jac3_3
            _cor2 = (_cor2 - _jac2_3 * _cor3) / _jac2_2
            _cor1 = (_cor1 - _jac1_2 * _cor2 - _jac1_3 * _cor3) / _jac1_1
            _cor0 = (_cor0 - _jac0_2 * _cor2 - _jac0_3 * _cor3) / _jac0_0
            _q1_x += _cor0
            _q1_y += _cor1
            _q1_theta += _cor2
            _lam0 += _cor3
        _zp12 = -_q0_x + _q1_x
        _zp15 = -_q0_theta + _q1_theta
        _zp18 = -_q0_y + _q1_y
        _zp13 = (1/2)*_q1_theta + _zp1
        _zp14 = cos(_zp13)
        _zp16 = sin(_zp13)
        _zp17 = _zp16*_zp3
        _zp19 = _zp11*_zp14
        _zp20 = _zp15*_zp5
        return [_q1_x, _q1_y, _q1_theta], [_zp12*_zp9 + _zp14*_zp2 + _zp15*_zp17, _zp15*_zp19 + _zp16*_zp2 + _zp18*_zp9, _zp10*(_zp12*_zp14*_zp20 + _zp16*_zp18*_zp20 + u_yaw_torque) + _zp12*_zp17 + _zp15*_zp7 + _zp18*_zp19]
    return dla_step
