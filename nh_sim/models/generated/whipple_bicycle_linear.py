"""The Whipple bicycle (Meijaard, Papadopoulos, Ruina & Schwab 2007): four bodies, knife-edge wheels rolling without slip: linearised, and its holonomic constraints.

Generated from the declaration 'whipple_bicycle' in nh_sim.mechanics.systems
by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_bicycle_linear.py
regenerates it and fails on any difference.

Each function takes the parameters ('wheelbase', 'trail', 'steer_axis_tilt', 'gravity', 'rear_wheel_radius', 'rear_wheel_mass', 'rear_wheel_inertia_xx', 'rear_wheel_inertia_yy', 'rear_frame_com_x', 'rear_frame_com_z', 'rear_frame_mass', 'rear_frame_inertia_xx', 'rear_frame_inertia_yy', 'rear_frame_inertia_zz', 'rear_frame_inertia_xz', 'front_frame_com_x', 'front_frame_com_z', 'front_frame_mass', 'front_frame_inertia_xx', 'front_frame_inertia_yy', 'front_frame_inertia_zz', 'front_frame_inertia_xz', 'front_wheel_radius', 'front_wheel_mass', 'front_wheel_inertia_xx', 'front_wheel_inertia_yy').
"""

# flake8: noqa
from math import acos, asin, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401


def upright(wheelbase, trail, steer_axis_tilt, gravity, rear_wheel_radius, rear_wheel_mass, rear_wheel_inertia_xx, rear_wheel_inertia_yy, rear_frame_com_x, rear_frame_com_z, rear_frame_mass, rear_frame_inertia_xx, rear_frame_inertia_yy, rear_frame_inertia_zz, rear_frame_inertia_xz, front_frame_com_x, front_frame_com_z, front_frame_mass, front_frame_inertia_xx, front_frame_inertia_yy, front_frame_inertia_zz, front_frame_inertia_xz, front_wheel_radius, front_wheel_mass, front_wheel_inertia_xx, front_wheel_inertia_yy):
    """(M, C1, K0, K2, F) at 'upright': M z'' + v C1 z' + (g K0 + v² K2) z = F u, z = ('roll', 'steer'), u = ('lean', 'steer', 'pedal')."""
    w = wheelbase
    c = trail
    lam = steer_axis_tilt
    rR = rear_wheel_radius
    mR = rear_wheel_mass
    IRxx = rear_wheel_inertia_xx
    IRyy = rear_wheel_inertia_yy
    xB = rear_frame_com_x
    zB = rear_frame_com_z
    mB = rear_frame_mass
    IBxx = rear_frame_inertia_xx
    IBzz = rear_frame_inertia_zz
    IBxz = rear_frame_inertia_xz
    xH = front_frame_com_x
    zH = front_frame_com_z
    mH = front_frame_mass
    IHxx = front_frame_inertia_xx
    IHzz = front_frame_inertia_zz
    IHxz = front_frame_inertia_xz
    rF = front_wheel_radius
    mF = front_wheel_mass
    IFxx = front_wheel_inertia_xx
    IFyy = front_wheel_inertia_yy
    _z0 = IFxx + IRxx
    _z1 = sin(lam)
    _z2 = (_z1*_z1)
    _z3 = cos(lam)
    _z4 = (_z3*_z3)
    _z5 = _z2 + _z4
    _z6 = 1/sqrt(_z5)
    _z7 = _z3*c
    _z8 = _z6*_z7
    _z9 = -_z1*_z6*rF + _z8
    _z10 = -_z9
    _z11 = mF*rF
    _z12 = _z1*zH
    _z13 = -c - w + xH
    _z14 = -_z12*_z6 + _z13*_z3*_z6
    _z15 = mH*zH
    _z16 = mB*zB
    _z17 = IBxz + IHxz + _z11*w - _z15*xH - _z16*xB
    _z18 = 1/w
    _z19 = _z1*rF
    _z20 = _z19 + _z9
    _z21 = -_z18*_z20
    _z22 = IHxx*_z1 + IHxz*_z3
    _z23 = IFxx*_z1 + _z10*_z11 - _z14*_z15 - _z17*_z21 + _z22
    _z24 = IHxz*_z1 + IHzz*_z3
    _z25 = _z10*mF
    _z26 = _z14*mH
    _z27 = IFxx*_z3 + _z24 + _z25*w + _z26*xH
    _z28 = IBzz + IHzz + _z0 + mB*(xB*xB) + mF*(w*w) + mH*(xH*xH)
    _z29 = IFyy/rF
    _z30 = _z29*_z6
    _z31 = _z3*_z30
    _z32 = _z18*_z3
    _z33 = _z32*_z6
    _z34 = IRyy/rR + _z29
    _z35 = _z15 + _z16 - mF*rF - mR*rR
    _z36 = _z1*_z30
    _z37 = _z25 + _z26
    _z38 = mB*xB + mF*w + mH*xH
    _z39 = _z18*_z38
    _z40 = -_z37 - _z39*_z8
    _z41 = 1/_z5
    _z42 = _z1*_z41
    _z43 = _z4*_z41 - 1
    _z44 = _z42*_z7 + _z43*rF
    _z45 = _z13*_z3
    return ((IBxx + IHxx + _z0 + mB*(zB*zB) + mF*(rF*rF) + mH*(zH*zH) + mR*(rR*rR), _z23), (_z23, IFxx*_z2 + IFxx*_z4 + _z1*_z22 + (_z10*_z10)*mF + (_z14*_z14)*mH - _z21*_z27 - _z21*(-_z21*_z28 + _z27) + _z24*_z3)), ((0, _z17*_z33 - _z21*_z34 + _z21*_z35 + _z31), (_z21*_z34 - _z31, _z18*_z27*_z3*_z6 - _z21*_z36 - _z21*_z37 - _z21*(_z18*_z28*_z3*_z6 - _z21*_z38 - _z36))), ((_z35, _z40), (_z40, _z18*_z38*(-_z2*_z41*rF - _z44) + _z44*mF - mH*(_z42*_z45 + _z43*zH))), ((0, _z33*(_z11 - _z15 - _z16 + _z34 + mR*rR)), (0, _z32*(_z20*_z39*_z6 + _z29*_z42 - _z41*(mF*(-_z19 + _z7) + mH*(_z12 - _z45))))), ((1, 0, 0), (0, 1, 0))


def holonomic(wheelbase, trail, steer_axis_tilt, gravity, rear_wheel_radius, rear_wheel_mass, rear_wheel_inertia_xx, rear_wheel_inertia_yy, rear_frame_com_x, rear_frame_com_z, rear_frame_mass, rear_frame_inertia_xx, rear_frame_inertia_yy, rear_frame_inertia_zz, rear_frame_inertia_xz, front_frame_com_x, front_frame_com_z, front_frame_mass, front_frame_inertia_xx, front_frame_inertia_yy, front_frame_inertia_zz, front_frame_inertia_xz, front_wheel_radius, front_wheel_mass, front_wheel_inertia_xx, front_wheel_inertia_yy):
    """(f(q), ∂f/∂('pitch',)) of the holonomic constraints f(q) = 0 at the coordinates q."""
    w = wheelbase
    c = trail
    lam = steer_axis_tilt
    rR = rear_wheel_radius
    rF = front_wheel_radius
    _z13 = cos(lam)
    _z14 = sin(lam)
    _z15 = (_z14*_z14)
    _z16 = (_z13*_z13)
    _z17 = _z15 + _z16
    _z18 = 1/sqrt(_z17)
    _z19 = _z13*_z18
    _z20 = _z14*_z18
    _z21 = 1/_z17
    _z22 = _z13*_z14*_z21
    _z23 = _z15*_z21
    _z24 = _z16*_z21
    _z2 = -_z22
    _z4 = 1 - _z23
    _z6 = 1 - _z24
    _z8 = -_z20
    _z9 = -c - w
    _z10 = -2*_z20
    _z11 = 2*_z19
    _z12 = -1/2*rF
    def holonomic(_coordinates):
        _, _, _, roll, pitch, steer, _, _ = _coordinates
        _z25 = cos(roll)
        _z26 = _z25*rR
        _z27 = sin(pitch)
        _z28 = _z25*_z27
        _z29 = cos(pitch)
        _z30 = sin(roll)
        _z31 = cos(steer)
        _z32 = sin(steer)
        _z33 = _z28*_z32
        _z34 = _z25*_z29
        _z35 = _z32*_z34
        _z38 = _z30*_z32
        _z36 = _z19*_z33 + _z20*_z35 + _z30*_z31
        _z37 = sqrt(1 - (_z36*_z36))
        _z39 = _z2*_z31 + _z22
        _z40 = _z34*_z39
        _z41 = _z23 + _z31*_z4
        _z42 = _z24 + _z31*_z6
        _z43 = _z28*_z39
        return (_z26*_z29 - _z26 + _z28*_z9 + _z37*rF - c*(_z19*_z38 - _z28*_z41 + _z40) - rF*(_z34*_z42 + _z38*_z8 - _z43),), ((_z12*_z36*(_z10*_z33 + _z11*_z35)/_z37 + _z25*_z29*_z9 - _z26*_z27 - c*(-_z34*_z41 - _z43) - rF*(-_z28*_z42 - _z40),),)
    return holonomic
