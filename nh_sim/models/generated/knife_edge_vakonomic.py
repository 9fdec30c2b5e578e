"""The knife edge on an inclined plane (Bloch §1.6): (1.6.1)–(1.6.2): the variational nonholonomic (vakonomic) equations.

Generated from the declaration 'knife_edge' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate` (nh_sim.mechanics.vakonomic): the
Euler–Lagrange equations of L_C = L - lambda A_1 q' (1.3.8). Do not edit:
test/test_vakonomic.py regenerates it and fails on any difference.

State ('x', 'y', 'phi', 'x_dot', 'y_dot', 'phi_dot', 'lambda'),
inputs ('blade_force', 'yaw_torque'); each function takes the parameters
('mass', 'inertia', 'slope', 'gravity') and returns a closure.
"""

# flake8: noqa
from math import cos, sin, sqrt, tan, exp  # noqa: F401

import numpy  # noqa: F401


def rates(mass, inertia, slope, gravity):
    """dx/dt(x, u) of the variational equations, on floats."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z4 = g*m*sin(alpha)
    _z1 = 1/m
    _z2 = 1/J
    _z3 = -_z4
    def rates(_state, _inputs):
        _, _, phi, x_dot, y_dot, phi_dot, multiplier0 = _state
        u_blade_force, u_yaw_torque = _inputs
        _z5 = cos(phi)
        _z6 = multiplier0*phi_dot
        _z7 = (_z5*_z5)
        _z8 = sin(phi)
        _z9 = _z5*_z8
        _z10 = phi_dot*x_dot
        _z11 = _z7*m
        _z12 = phi_dot*y_dot
        _z13 = _z12*m
        _z14 = _z5*x_dot
        return (x_dot, y_dot, phi_dot, _z1*(-_z10*_z9*m + _z12*(_z11 - m) + _z4*_z7 + _z5*_z6 + _z5*u_blade_force), _z1*(_z10*_z11 + _z13*_z9 + _z4*_z9 + _z6*_z8 + _z8*u_blade_force), _z2*(-_z14*multiplier0 - _z8*multiplier0*y_dot + u_yaw_torque), -_z13*_z8 - _z14*m*phi_dot + _z3*_z8)
    return rates


def rk4_step(mass, inertia, slope, gravity, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z4 = g*m*sin(alpha)
    _z1 = 1/m
    _z2 = 1/J
    _z3 = -_z4
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, phi, x_dot, y_dot, phi_dot, multiplier0 = _state
        u_blade_force, u_yaw_torque = _inputs
        _z5 = cos(phi)
        _z6 = multiplier0*phi_dot
        _z7 = (_z5*_z5)
        _z8 = sin(phi)
        _z9 = _z5*_z8
        _z10 = phi_dot*x_dot
        _z11 = _z7*m
        _z12 = phi_dot*y_dot
        _z13 = _z12*m
        _z14 = _z5*x_dot
        _k1_x_dot = _z1*(-_z10*_z9*m + _z12*(_z11 - m) + _z4*_z7 + _z5*_z6 + _z5*u_blade_force)
        _k1_y_dot = _z1*(_z10*_z11 + _z13*_z9 + _z4*_z9 + _z6*_z8 + _z8*u_blade_force)
        _k1_phi_dot = _z2*(-_z14*multiplier0 - _z8*multiplier0*y_dot + u_yaw_torque)
        _k1_multiplier0 = -_z13*_z8 - _z14*m*phi_dot + _z3*_z8
        _s2_phi = phi + _half * phi_dot
        _s2_x_dot = x_dot + _half * _k1_x_dot
        _s2_y_dot = y_dot + _half * _k1_y_dot
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _s2_multiplier0 = multiplier0 + _half * _k1_multiplier0
        _z5_2 = cos(_s2_phi)
        _z6_2 = _s2_multiplier0*_s2_phi_dot
        _z7_2 = (_z5_2*_z5_2)
        _z8_2 = sin(_s2_phi)
        _z9_2 = _z5_2*_z8_2
        _z10_2 = _s2_phi_dot*_s2_x_dot
        _z11_2 = _z7_2*m
        _z12_2 = _s2_phi_dot*_s2_y_dot
        _z13_2 = _z12_2*m
        _z14_2 = _s2_x_dot*_z5_2
        _k2_x_dot = _z1*(-_z10_2*_z9_2*m + _z12_2*(_z11_2 - m) + _z4*_z7_2 + _z5_2*_z6_2 + _z5_2*u_blade_force)
        _k2_y_dot = _z1*(_z10_2*_z11_2 + _z13_2*_z9_2 + _z4*_z9_2 + _z6_2*_z8_2 + _z8_2*u_blade_force)
        _k2_phi_dot = _z2*(-_s2_multiplier0*_s2_y_dot*_z8_2 - _s2_multiplier0*_z14_2 + u_yaw_torque)
        _k2_multiplier0 = -_s2_phi_dot*_z14_2*m - _z13_2*_z8_2 + _z3*_z8_2
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_x_dot = x_dot + _half * _k2_x_dot
        _s3_y_dot = y_dot + _half * _k2_y_dot
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _s3_multiplier0 = multiplier0 + _half * _k2_multiplier0
        _z5_3 = cos(_s3_phi)
        _z6_3 = _s3_multiplier0*_s3_phi_dot
        _z7_3 = (_z5_3*_z5_3)
        _z8_3 = sin(_s3_phi)
        _z9_3 = _z5_3*_z8_3
        _z10_3 = _s3_phi_dot*_s3_x_dot
        _z11_3 = _z7_3*m
        _z12_3 = _s3_phi_dot*_s3_y_dot
        _z13_3 = _z12_3*m
        _z14_3 = _s3_x_dot*_z5_3
        _k3_x_dot = _z1*(-_z10_3*_z9_3*m + _z12_3*(_z11_3 - m) + _z4*_z7_3 + _z5_3*_z6_3 + _z5_3*u_blade_force)
        _k3_y_dot = _z1*(_z10_3*_z11_3 + _z13_3*_z9_3 + _z4*_z9_3 + _z6_3*_z8_3 + _z8_3*u_blade_force)
        _k3_phi_dot = _z2*(-_s3_multiplier0*_s3_y_dot*_z8_3 - _s3_multiplier0*_z14_3 + u_yaw_torque)
        _k3_multiplier0 = -_s3_phi_dot*_z14_3*m - _z13_3*_z8_3 + _z3*_z8_3
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_x_dot = x_dot + _dt * _k3_x_dot
        _s4_y_dot = y_dot + _dt * _k3_y_dot
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _s4_multiplier0 = multiplier0 + _dt * _k3_multiplier0
        _z5_4 = cos(_s4_phi)
        _z6_4 = _s4_multiplier0*_s4_phi_dot
        _z7_4 = (_z5_4*_z5_4)
        _z8_4 = sin(_s4_phi)
        _z9_4 = _z5_4*_z8_4
        _z10_4 = _s4_phi_dot*_s4_x_dot
        _z11_4 = _z7_4*m
        _z12_4 = _s4_phi_dot*_s4_y_dot
        _z13_4 = _z12_4*m
        _z14_4 = _s4_x_dot*_z5_4
        _k4_x_dot = _z1*(-_z10_4*_z9_4*m + _z12_4*(_z11_4 - m) + _z4*_z7_4 + _z5_4*_z6_4 + _z5_4*u_blade_force)
        _k4_y_dot = _z1*(_z10_4*_z11_4 + _z13_4*_z9_4 + _z4*_z9_4 + _z6_4*_z8_4 + _z8_4*u_blade_force)
        _k4_phi_dot = _z2*(-_s4_multiplier0*_s4_y_dot*_z8_4 - _s4_multiplier0*_z14_4 + u_yaw_torque)
        _k4_multiplier0 = -_s4_phi_dot*_z14_4*m - _z13_4*_z8_4 + _z3*_z8_4
        return (x + _sixth * (x_dot + 2.0 * (_s2_x_dot + _s3_x_dot) + _s4_x_dot),
            y + _sixth * (y_dot + 2.0 * (_s2_y_dot + _s3_y_dot) + _s4_y_dot),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            x_dot + _sixth * (_k1_x_dot + 2.0 * (_k2_x_dot + _k3_x_dot) + _k4_x_dot),
            y_dot + _sixth * (_k1_y_dot + 2.0 * (_k2_y_dot + _k3_y_dot) + _k4_y_dot),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot),
            multiplier0 + _sixth * (_k1_multiplier0 + 2.0 * (_k2_multiplier0 + _k3_multiplier0) + _k4_multiplier0))
    return rk4_step


def energy(mass, inertia, slope, gravity):
    """T + V at (q, q')."""
    m = mass
    J = inertia
    alpha = slope
    g = gravity
    _z0 = (1/2)*J
    _z1 = (1/2)*m
    _z2 = -g*m*sin(alpha)
    def energy(_state):
        x, _, _, x_dot, y_dot, phi_dot, _ = _state
        return _z0*(phi_dot*phi_dot) + _z1*(x_dot*x_dot) + _z1*(y_dot*y_dot) + _z2*x
    return energy


def residuals(mass, inertia, slope, gravity):
    """A(q) q', one value per constraint (0 on the motion)."""
    def residuals(_state):
        _, _, phi, x_dot, y_dot, _, _ = _state
        return (x_dot*sin(phi) - y_dot*cos(phi),)
    return residuals
