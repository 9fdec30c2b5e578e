"""The Whipple bicycle as a PyDy user writes it, for bench/peers.py: an independent
derivation of nh_sim's bicycle (nh_sim.models.bicycle) to step beside it.

Written in sympy.physics.mechanics after Moore's formulation (J. K. Moore, "Human control
of a bicycle", PhD thesis, UC Davis 2012, ch. 2; PyDy's examples/bicycle/whipple.py):
Kane's method with the pitch a dependent coordinate and the yaw, pitch and front-wheel
rates dependent speeds, and Moore's geometry (d1, d2, d3, l1 … l4: the rear frame's
axes along and across the steer axis) computed here from the benchmark's Table 1
(Meijaard et al. 2007) by :func:`moore_constants`. nh_sim's declaration
(nh_sim.mechanics.systems.WHIPPLE_BICYCLE) is Lagrange–d'Alembert's with the benchmark's
own geometry; the two share nothing but sympy.physics.mechanics' frames.

Frames (z down, y right, as the paper's): A = N turned by the yaw q3 about n3, B = A by
the roll q4 about a1, C = B by the pitch q5 about b2 (q5 = λ + nh_sim's pitch θ: c3 is the
steer axis), D = C by the rear wheel's q6 about c2, E = C by the steer q7 about c3, F = E
by the front wheel's q8 about e2. nh_sim's wheel angles turn about −y (positive rolling
forwards): q6 = −rear_wheel, q8 = −front_wheel. The rear contact (q1, q2) moves as the
rear wheel rolls: its velocity is −rR (u5 + u6) b1 (the wheel's rate about its axle
relative to B). As PyDy users do, the pitch is integrated from its rate, not projected.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
import sympy.physics.mechanics as me

CONSTANTS = ('rR rF d1 d2 d3 l1 l2 l3 l4 g mR mB mH mF IRxx IRyy IFxx IFyy '
             'IB11 IB22 IB33 IB31 IH11 IH22 IH33 IH31').split()


def moore_constants(p: dict[str, float]) -> list[float]:
    """The values of CONSTANTS from the benchmark's parameters ``p`` (its symbols: w, c,
    lam, rR, xB, IBxx …): the steer axis through the ground at w + c with direction
    s = (sin λ, 0, cos λ) in the upright frame, c1 = (cos λ, 0, −sin λ) across it;
    d1 = c1 ⋅ (axis point − rear centre), d3 the front centre's c1 offset from the axis,
    d2 the distance between the wheel centres' feet along it; l1, l2 (l3, l4) the rear
    (front) frame's mass centre from the rear (front) wheel centre along c1, c3; the
    frames' inertia matrices turned into the c axes, Q I Qᵀ."""
    lam = p['lam']
    s, c1 = np.array([math.sin(lam), 0.0, math.cos(lam)]), np.array([math.cos(lam), 0.0,
                                                                      -math.sin(lam)])
    rear, front = np.array([0.0, 0.0, -p['rR']]), np.array([p['w'], 0.0, -p['rF']])
    axis = np.array([p['w'] + p['c'], 0.0, 0.0])
    d1, d3 = c1 @ (axis - rear), c1 @ (front - axis)
    d2 = s @ (front - rear)
    rear_com, front_com = np.array([p['xB'], 0.0, p['zB']]), np.array([p['xH'], 0.0, p['zH']])
    l1, l2 = c1 @ (rear_com - rear), s @ (rear_com - rear)
    l3, l4 = c1 @ (front_com - front), s @ (front_com - front)
    q = np.array([c1, [0.0, 1.0, 0.0], s])

    def turned(x):
        i = np.array([[p[f'I{x}xx'], 0.0, p[f'I{x}xz']], [0.0, p[f'I{x}yy'], 0.0],
                      [p[f'I{x}xz'], 0.0, p[f'I{x}zz']]])
        j = q @ i @ q.T
        return [j[0, 0], j[1, 1], j[2, 2], j[2, 0]]
    return [p['rR'], p['rF'], d1, d2, d3, l1, l2, l3, l4, p['g'], p['mR'], p['mB'], p['mH'],
            p['mF'], p['IRxx'], p['IRyy'], p['IFxx'], p['IFyy'], *turned('B'), *turned('H')]


# DynamicistToolKit's names of CONSTANTS (dtk.bicycle.benchmark_to_moore)
DTK_NAMES = dict(zip(CONSTANTS, ('rr rf d1 d2 d3 l1 l2 l3 l4 g md mc me mf id11 id22 if11 if22 '
                                 'ic11 ic22 ic33 ic31 ie11 ie22 ie33 ie31').split()))


def against_dtk(p: dict[str, float]) -> float | None:
    """The largest difference of :func:`moore_constants` to DynamicistToolKit's own
    conversion (``dtk``, installed with bicycleparameters, the test extra), or None where
    it does not import."""
    try:
        from dtk.bicycle import benchmark_to_moore
    except ImportError:
        return None
    theirs = benchmark_to_moore(p)
    return max(abs(v - theirs[DTK_NAMES[k]]) for k, v in zip(CONSTANTS, moore_constants(p)))


def kanes_method():
    """(KanesMethod with its equations formed, the constants' symbols in CONSTANTS' order).

    The dependent speeds are solved from the velocity constraints by Cramer's rule
    (``constraint_solver='CRAMER'``): sympy's default, a symbolic LU of their 3 × 3 block,
    pivots on an expression that is zero though not simplified to it (−4.9e-15 at a
    random state), and its dependent speeds come out wrong by O(10) rad/s."""
    q1, q2, q3, q4, q5, q6, q7, q8 = me.dynamicsymbols('q1:9')
    u3, u4, u5, u6, u7, u8 = me.dynamicsymbols('u3:9')
    k = dict(zip(CONSTANTS, sp.symbols(CONSTANTS, real=True)))
    N = me.ReferenceFrame('N')
    A = N.orientnew('A', 'Axis', (q3, N.z))
    B = A.orientnew('B', 'Axis', (q4, A.x))
    C = B.orientnew('C', 'Axis', (q5, B.y))
    D = C.orientnew('D', 'Axis', (q6, C.y))
    E = C.orientnew('E', 'Axis', (q7, C.z))
    F = E.orientnew('F', 'Axis', (q8, E.y))
    for frame, parent, rate, axis in ((A, N, u3, N.z), (B, A, u4, A.x), (C, B, u5, B.y),
                                      (D, C, u6, C.y), (E, C, u7, C.z), (F, E, u8, E.y)):
        frame.set_ang_vel(parent, rate * axis)
    # the rear wheel's point in contact has no velocity: the other points from it
    rear_contact = me.Point('rear_contact')
    rear_contact.set_vel(N, 0)
    rear_centre = rear_contact.locatenew('rear_centre', -k['rR'] * B.z)
    rear_com = rear_centre.locatenew('rear_com', k['l1'] * C.x + k['l2'] * C.z)
    axis_point = rear_centre.locatenew('axis_point', k['d1'] * C.x)
    front_centre = axis_point.locatenew('front_centre', k['d2'] * E.z + k['d3'] * E.x)
    front_com = front_centre.locatenew('front_com', k['l3'] * E.x + k['l4'] * E.z)
    # the front rim's point lowest along gravity (a3): a3's part across the wheel's axle
    down = (A.z - A.z.dot(E.y) * E.y)
    front_contact = front_centre.locatenew(
        'front_contact', k['rF'] * down / sp.sqrt(1 - A.z.dot(E.y) ** 2))
    rear_centre.v2pt_theory(rear_contact, N, D)
    for point, base, frame in ((rear_com, rear_centre, C), (axis_point, rear_centre, C),
                               (front_centre, axis_point, E), (front_com, front_centre, E),
                               (front_contact, front_centre, F)):
        point.v2pt_theory(base, N, frame)
    holonomic = front_contact.pos_from(rear_contact).dot(A.z)
    nonholonomic = [front_contact.vel(N).dot(axis) for axis in A]
    t = me.dynamicsymbols._t
    rolling = -k['rR'] * (u5 + u6)  # the rear contact's speed along b1 = a1
    kinematical = [q1.diff(t) - rolling * sp.cos(q3), q2.diff(t) - rolling * sp.sin(q3),
                   *(qi.diff(t) - ui for qi, ui in ((q3, u3), (q4, u4), (q5, u5),
                                                     (q6, u6), (q7, u7), (q8, u8)))]
    bodies = [
        me.RigidBody('rear_wheel', rear_centre, D, k['mR'],
                     (me.inertia(C, k['IRxx'], k['IRyy'], k['IRxx']), rear_centre)),
        me.RigidBody('rear_frame', rear_com, C, k['mB'],
                     (me.inertia(C, k['IB11'], k['IB22'], k['IB33'], 0, 0, k['IB31']),
                      rear_com)),
        me.RigidBody('front_frame', front_com, E, k['mH'],
                     (me.inertia(E, k['IH11'], k['IH22'], k['IH33'], 0, 0, k['IH31']),
                      front_com)),
        me.RigidBody('front_wheel', front_centre, F, k['mF'],
                     (me.inertia(E, k['IFxx'], k['IFyy'], k['IFxx']), front_centre)),
    ]
    gravity = [(body.masscenter, body.mass * k['g'] * A.z) for body in bodies]
    kane = me.KanesMethod(N, q_ind=[q1, q2, q3, q4, q6, q7, q8], u_ind=[u4, u6, u7],
                          kd_eqs=kinematical, q_dependent=[q5],
                          configuration_constraints=[holonomic],
                          u_dependent=[u3, u5, u8], velocity_constraints=nonholonomic,
                          constraint_solver='CRAMER')
    kane.kanes_equations(bodies, gravity)
    return kane, [k[name] for name in CONSTANTS]


def rhs():
    """(PyDy's Cython right-hand side f(x, t, p), x in the KanesMethod's q and u order:
    (q1, q2, q3, q4, q6, q7, q8, q5, u4, u6, u7, u3, u5, u8)); the user's form of PyDy's
    bicycle example: the 6 × 6 mass matrix of the speeds solved at every call. It returns
    the one array it allocated, overwritten at every call: copy what is kept."""
    from pydy.codegen.ode_function_generators import generate_ode_function
    kane, constants = kanes_method()
    derivatives = sp.Matrix([kane.kindiffdict()[q.diff()] for q in kane.q])
    return generate_ode_function(kane.forcing.xreplace(kane.kindiffdict()), kane.q[:],
                                 kane.u[:], constants, mass_matrix=kane.mass_matrix,
                                 coordinate_derivatives=derivatives, generator='cython')


def from_nh_sim(model, x) -> np.ndarray:
    """PyDy's state of nh_sim's bicycle state ``x`` (x, y, yaw, roll, pitch, steer,
    rear_wheel, front_wheel, roll_rate, steer_rate, rear_wheel_rate): the pitch on its
    constraint, the dependent rates from nh_sim's constraint rows."""
    q = model.coordinates(x)
    q_dot, _ = model.velocities(q, np.asarray(x[8:11], dtype=float))
    lam = model.steer_axis_tilt
    return np.array([q[0], q[1], q[2], q[3], -q[6], q[5], -q[7], q[4] + lam,
                     q_dot[3], -q_dot[6], q_dot[5], q_dot[2], q_dot[4], -q_dot[7]])


def to_nh_sim(state, tilt: float) -> np.ndarray:
    """nh_sim's state of PyDy's ``state`` (the inverse of :func:`from_nh_sim`; the pitch as
    integrated), the steer axis tilted ``tilt`` (λ; 0 maps the rates of a state)."""
    q1, q2, q3, q4, q6, q7, q8, q5, u4, u6, u7 = state[:11]
    return np.array([q1, q2, q3, q4, q5 - tilt, q7, -q6, -q8, u4, u7, -u6])
