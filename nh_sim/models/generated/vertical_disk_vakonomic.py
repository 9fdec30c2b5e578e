"""The vertical rolling disk (Bloch §1.4): (1.4.1)–(1.4.5): the variational nonholonomic (vakonomic) equations.

Generated from the declaration 'vertical_disk' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate` (nh_sim.mechanics.vakonomic): the
Euler–Lagrange equations of L_C = L + mu_1 A_1 q', + mu_2 A_2 q' (1.3.8). Do not edit:
test/test_vakonomic.py regenerates it and fails on any difference.

State ('x', 'y', 'phi', 'theta', 'x_dot', 'y_dot', 'phi_dot', 'theta_dot', 'mu_1', 'mu_2'),
inputs ('steer', 'wheel'); each function takes the parameters
('mass', 'radius', 'inertia_axle', 'inertia_diameter') and returns a closure.
"""

# flake8: noqa
from math import cos, sin, sqrt, tan, exp  # noqa: F401

import numpy  # noqa: F401


def rates(mass, radius, inertia_axle, inertia_diameter):
    """dx/dt(x, u) of the variational equations, on floats."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z16 = (R*R)
    _z17 = _z16*m
    _z18 = I + _z17
    _z19 = R*_z18
    _z20 = 1/_z18
    _z21 = I*R
    _z22 = I*_z17
    _z23 = _z19*m
    _z1 = -_z19
    _z2 = -_z16
    _z5 = 1/J
    _z7 = -_z21
    _z8 = _z20/I
    _z9 = -_z21*m
    _z10 = -_z22
    _z11 = I*_z23
    _z13 = -R*m
    _z14 = -_z23
    _z15 = -_z17
    def rates(_state, _inputs):
        _, _, phi, _, x_dot, y_dot, phi_dot, theta_dot, multiplier0, multiplier1 = _state
        u_steer, u_wheel = _inputs
        _z24 = cos(phi)
        _z25 = R*u_wheel
        _z26 = sin(phi)
        _z27 = phi_dot*theta_dot
        _z28 = _z26*_z27
        _z29 = multiplier1*phi_dot
        _z30 = (_z24*_z24)*_z29
        _z31 = _z26*multiplier0
        _z32 = _z31*phi_dot
        _z33 = _z24*_z32
        _z34 = _z24*_z27
        _z35 = _z24*_z29
        _z36 = _z26*_z35
        _z37 = multiplier0*phi_dot*(_z24 - 1)*(_z24 + 1)
        _z38 = R*theta_dot
        return (x_dot, y_dot, phi_dot, theta_dot, _z20*(_z1*_z28 + _z16*_z30 + _z2*_z33 + _z24*_z25), _z20*(_z16*_z36 + _z16*_z37 + _z19*_z34 + _z25*_z26), _z5*(-_z24*_z38*multiplier1 + _z31*_z38 + u_steer), _z8*(I*u_wheel + _z21*_z35 + _z32*_z7), _z8*(_z10*_z30 + _z11*_z28 + _z22*_z33 + _z24*_z9*u_wheel), _z20*(_z13*_z26*u_wheel + _z14*_z34 + _z15*_z36 + _z15*_z37))
    return rates


def rk4_step(mass, radius, inertia_axle, inertia_diameter, _dt):
    """step(t, state, inputs) -> the state after one RK4 step of dt, the inputs held."""
    m = mass
    R = radius
    I = inertia_axle
    J = inertia_diameter
    _z19 = (R*R)
    _z20 = _z19*m
    _z21 = I + _z20
    _z22 = R*_z21
    _z23 = 1/_z21
    _z24 = I*R
    _z26 = I*_z20
    _z27 = _z22*m
    _z2 = -_z22
    _z3 = -_z19
    _z6 = 1/J
    _z8 = -_z24
    _z10 = _z23/I
    _z12 = -_z26
    _z13 = I*_z27
    _z16 = -_z27
    _z17 = -_z20
    _half = 0.5 * _dt
    _sixth = _dt / 6.0
    def rk4_step(t, _state, _inputs):
        x, y, phi, theta, x_dot, y_dot, phi_dot, theta_dot, multiplier0, multiplier1 = _state
        u_steer, u_wheel = _inputs
        _z18 = R*u_wheel
        _z25 = _z18*m
        _z9 = I*u_wheel
        _z11 = -I*_z25
        _z15 = -_z25
        _z28 = cos(phi)
        _z29 = sin(phi)
        _z30 = phi_dot*theta_dot
        _z31 = _z29*_z30
        _z32 = multiplier1*phi_dot
        _z33 = (_z28*_z28)*_z32
        _z34 = _z29*multiplier0
        _z35 = _z34*phi_dot
        _z36 = _z28*_z35
        _z37 = _z28*_z30
        _z38 = _z28*_z32
        _z39 = _z29*_z38
        _z40 = multiplier0*phi_dot*(_z28 - 1)*(_z28 + 1)
        _z41 = R*theta_dot
        _k1_x_dot = _z23*(_z18*_z28 + _z19*_z33 + _z2*_z31 + _z3*_z36)
        _k1_y_dot = _z23*(_z18*_z29 + _z19*_z39 + _z19*_z40 + _z22*_z37)
        _k1_phi_dot = _z6*(-_z28*_z41*multiplier1 + _z34*_z41 + u_steer)
        _k1_theta_dot = _z10*(_z24*_z38 + _z35*_z8 + _z9)
        _k1_multiplier0 = _z10*(_z11*_z28 + _z12*_z33 + _z13*_z31 + _z26*_z36)
        _k1_multiplier1 = _z23*(_z15*_z29 + _z16*_z37 + _z17*_z39 + _z17*_z40)
        _s2_phi = phi + _half * phi_dot
        _s2_x_dot = x_dot + _half * _k1_x_dot
        _s2_y_dot = y_dot + _half * _k1_y_dot
        _s2_phi_dot = phi_dot + _half * _k1_phi_dot
        _s2_theta_dot = theta_dot + _half * _k1_theta_dot
        _s2_multiplier0 = multiplier0 + _half * _k1_multiplier0
        _s2_multiplier1 = multiplier1 + _half * _k1_multiplier1
        _z28_2 = cos(_s2_phi)
        _z29_2 = sin(_s2_phi)
        _z30_2 = _s2_phi_dot*_s2_theta_dot
        _z31_2 = _z29_2*_z30_2
        _z32_2 = _s2_multiplier1*_s2_phi_dot
        _z33_2 = (_z28_2*_z28_2)*_z32_2
        _z34_2 = _s2_multiplier0*_z29_2
        _z35_2 = _s2_phi_dot*_z34_2
        _z36_2 = _z28_2*_z35_2
        _z37_2 = _z28_2*_z30_2
        _z38_2 = _z28_2*_z32_2
        _z39_2 = _z29_2*_z38_2
        _z40_2 = _s2_multiplier0*_s2_phi_dot*(_z28_2 - 1)*(_z28_2 + 1)
        _z41_2 = R*_s2_theta_dot
        _k2_x_dot = _z23*(_z18*_z28_2 + _z19*_z33_2 + _z2*_z31_2 + _z3*_z36_2)
        _k2_y_dot = _z23*(_z18*_z29_2 + _z19*_z39_2 + _z19*_z40_2 + _z22*_z37_2)
        _k2_phi_dot = _z6*(-_s2_multiplier1*_z28_2*_z41_2 + _z34_2*_z41_2 + u_steer)
        _k2_theta_dot = _z10*(_z24*_z38_2 + _z35_2*_z8 + _z9)
        _k2_multiplier0 = _z10*(_z11*_z28_2 + _z12*_z33_2 + _z13*_z31_2 + _z26*_z36_2)
        _k2_multiplier1 = _z23*(_z15*_z29_2 + _z16*_z37_2 + _z17*_z39_2 + _z17*_z40_2)
        _s3_phi = phi + _half * _s2_phi_dot
        _s3_x_dot = x_dot + _half * _k2_x_dot
        _s3_y_dot = y_dot + _half * _k2_y_dot
        _s3_phi_dot = phi_dot + _half * _k2_phi_dot
        _s3_theta_dot = theta_dot + _half * _k2_theta_dot
        _s3_multiplier0 = multiplier0 + _half * _k2_multiplier0
        _s3_multiplier1 = multiplier1 + _half * _k2_multiplier1
        _z28_3 = cos(_s3_phi)
        _z29_3 = sin(_s3_phi)
        _z30_3 = _s3_phi_dot*_s3_theta_dot
        _z31_3 = _z29_3*_z30_3
        _z32_3 = _s3_multiplier1*_s3_phi_dot
        _z33_3 = (_z28_3*_z28_3)*_z32_3
        _z34_3 = _s3_multiplier0*_z29_3
        _z35_3 = _s3_phi_dot*_z34_3
        _z36_3 = _z28_3*_z35_3
        _z37_3 = _z28_3*_z30_3
        _z38_3 = _z28_3*_z32_3
        _z39_3 = _z29_3*_z38_3
        _z40_3 = _s3_multiplier0*_s3_phi_dot*(_z28_3 - 1)*(_z28_3 + 1)
        _z41_3 = R*_s3_theta_dot
        _k3_x_dot = _z23*(_z18*_z28_3 + _z19*_z33_3 + _z2*_z31_3 + _z3*_z36_3)
        _k3_y_dot = _z23*(_z18*_z29_3 + _z19*_z39_3 + _z19*_z40_3 + _z22*_z37_3)
        _k3_phi_dot = _z6*(-_s3_multiplier1*_z28_3*_z41_3 + _z34_3*_z41_3 + u_steer)
        _k3_theta_dot = _z10*(_z24*_z38_3 + _z35_3*_z8 + _z9)
        _k3_multiplier0 = _z10*(_z11*_z28_3 + _z12*_z33_3 + _z13*_z31_3 + _z26*_z36_3)
        _k3_multiplier1 = _z23*(_z15*_z29_3 + _z16*_z37_3 + _z17*_z39_3 + _z17*_z40_3)
        _s4_phi = phi + _dt * _s3_phi_dot
        _s4_x_dot = x_dot + _dt * _k3_x_dot
        _s4_y_dot = y_dot + _dt * _k3_y_dot
        _s4_phi_dot = phi_dot + _dt * _k3_phi_dot
        _s4_theta_dot = theta_dot + _dt * _k3_theta_dot
        _s4_multiplier0 = multiplier0 + _dt * _k3_multiplier0
        _s4_multiplier1 = multiplier1 + _dt * _k3_multiplier1
        _z28_4 = cos(_s4_phi)
        _z29_4 = sin(_s4_phi)
        _z30_4 = _s4_phi_dot*_s4_theta_dot
        _z31_4 = _z29_4*_z30_4
        _z32_4 = _s4_multiplier1*_s4_phi_dot
        _z33_4 = (_z28_4*_z28_4)*_z32_4
        _z34_4 = _s4_multiplier0*_z29_4
        _z35_4 = _s4_phi_dot*_z34_4
        _z36_4 = _z28_4*_z35_4
        _z37_4 = _z28_4*_z30_4
        _z38_4 = _z28_4*_z32_4
        _z39_4 = _z29_4*_z38_4
        _z40_4 = _s4_multiplier0*_s4_phi_dot*(_z28_4 - 1)*(_z28_4 + 1)
        _z41_4 = R*_s4_theta_dot
        _k4_x_dot = _z23*(_z18*_z28_4 + _z19*_z33_4 + _z2*_z31_4 + _z3*_z36_4)
        _k4_y_dot = _z23*(_z18*_z29_4 + _z19*_z39_4 + _z19*_z40_4 + _z22*_z37_4)
        _k4_phi_dot = _z6*(-_s4_multiplier1*_z28_4*_z41_4 + _z34_4*_z41_4 + u_steer)
        _k4_theta_dot = _z10*(_z24*_z38_4 + _z35_4*_z8 + _z9)
        _k4_multiplier0 = _z10*(_z11*_z28_4 + _z12*_z33_4 + _z13*_z31_4 + _z26*_z36_4)
        _k4_multiplier1 = _z23*(_z15*_z29_4 + _z16*_z37_4 + _z17*_z39_4 + _z17*_z40_4)
        return (x + _sixth * (x_dot + 2.0 * (_s2_x_dot + _s3_x_dot) + _s4_x_dot),
            y + _sixth * (y_dot + 2.0 * (_s2_y_dot + _s3_y_dot) + _s4_y_dot),
            phi + _sixth * (phi_dot + 2.0 * (_s2_phi_dot + _s3_phi_dot) + _s4_phi_dot),
            theta + _sixth * (theta_dot + 2.0 * (_s2_theta_dot + _s3_theta_dot) + _s4_theta_dot),
            x_dot + _sixth * (_k1_x_dot + 2.0 * (_k2_x_dot + _k3_x_dot) + _k4_x_dot),
            y_dot + _sixth * (_k1_y_dot + 2.0 * (_k2_y_dot + _k3_y_dot) + _k4_y_dot),
            phi_dot + _sixth * (_k1_phi_dot + 2.0 * (_k2_phi_dot + _k3_phi_dot) + _k4_phi_dot),
            theta_dot + _sixth * (_k1_theta_dot + 2.0 * (_k2_theta_dot + _k3_theta_dot) + _k4_theta_dot),
            multiplier0 + _sixth * (_k1_multiplier0 + 2.0 * (_k2_multiplier0 + _k3_multiplier0) + _k4_multiplier0),
            multiplier1 + _sixth * (_k1_multiplier1 + 2.0 * (_k2_multiplier1 + _k3_multiplier1) + _k4_multiplier1))
    return rk4_step


def energy(mass, radius, inertia_axle, inertia_diameter):
    """T + V at (q, q')."""
    m = mass
    I = inertia_axle
    J = inertia_diameter
    _z0 = (1/2)*I
    _z1 = (1/2)*J
    _z2 = (1/2)*m
    def energy(_state):
        _, _, _, _, x_dot, y_dot, phi_dot, theta_dot, _, _ = _state
        return _z0*(theta_dot*theta_dot) + _z1*(phi_dot*phi_dot) + _z2*(x_dot*x_dot) + _z2*(y_dot*y_dot)
    return energy


def residuals(mass, radius, inertia_axle, inertia_diameter):
    """A(q) q', one value per constraint (0 on the motion)."""
    R = radius
    def residuals(_state):
        _, _, phi, _, x_dot, y_dot, _, theta_dot, _, _ = _state
        _z0 = R*theta_dot
        return (-_z0*cos(phi) + x_dot, -_z0*sin(phi) + y_dot)
    return residuals
