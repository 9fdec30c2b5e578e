"""Declarations with attitudes (nh_sim/mechanics/attitude.py, derive_attitude.py), checked
against equations written here: Euler's (1.9.2)–(1.9.3) in body velocities, the
conservation of the spatial momentum in spatial ones, the heavy top's Euler–Poisson
equations (a potential of the attitude), and the ball on a turning plate declared in
the plate's frame (a kinetic energy with terms linear in the velocities and linear
constraints) against the built-in inertial declaration (affine constraints).
"""

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from nh_sim.mechanics.attitude import Attitude, AttitudeDeclaration
from nh_sim.mechanics.declaration import Parameter
from nh_sim.mechanics.derive_attitude import derive
from nh_sim.models.rolling_ball import RollingBall

RNG = np.random.default_rng(18)


def numeric(equations, outputs):
    """f(state, inputs, parameters) of sympy ``outputs`` of the derived equations."""
    function = sp.lambdify([equations.state, equations.inputs, equations.parameters],
                           outputs, 'numpy', cse=True)
    return lambda x, u, p: np.array(function(x, u, p), dtype=float)


def body(frame='body', potential='0', top=False):
    moments = tuple(Parameter(f'inertia{i}', f'J{i}', 1.0, 1e-3, 1e3, 'kg m^2', 'moment')
                    for i in (1, 2, 3))
    weight = (Parameter('weight', 'mgl', 1.0, 0, 1e3, 'N m', 'm g l'),) if top else ()
    attitude = Attitude(frame=frame)
    return AttitudeDeclaration(
        name='body', title='a rigid body', coordinates=(), attitudes=(attitude,),
        parameters=moments + weight,
        kinetic='(J1*Omega1**2 + J2*Omega2**2 + J3*Omega3**2)/2', potential=potential,
        speeds=tuple((name, name) for name in attitude.velocities))


def quaternion():
    q = RNG.normal(size=4)
    return q / np.linalg.norm(q)


def matrix(q):
    return Rotation.from_quat(np.roll(q, -1)).as_matrix()


def product(p, q):
    return Rotation.from_quat(np.roll(p, -1)) * Rotation.from_quat(np.roll(q, -1))


def as_wxyz(rotation):
    return np.roll(rotation.as_quat(), 1)


def quaternion_rate(q, w, frame):
    """½ P ⊗ (0, Ω) or ½ (0, ω) ⊗ P, written out (Hamilton product)."""
    a, b = (q, np.array([0.0, *w])) if frame == 'body' else (np.array([0.0, *w]), q)
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return 0.5 * np.array([aw * bw - ax * bx - ay * by - az * bz,
                           aw * bx + ax * bw + ay * bz - az * by,
                           aw * by - ax * bz + ay * bw + az * bx,
                           aw * bz + ax * by - ay * bx + az * bw])


@pytest.mark.parametrize('frame', ['body', 'spatial'])
def test_the_free_rigid_body_in_body_and_spatial_velocities(frame):
    """Body: J Ω' = J Ω × Ω (1.9.3). Spatial: d/dt (𝕁ω) = 0 with 𝕁' = ω̂𝕁 − 𝕁ω̂, so
    ω' = 𝕁⁻¹ (𝕁ω × ω). The quaternion's rate is that of Ṗ = P Ω̂ (= ω̂ P); the energy
    ½ Ωᵀ J Ω."""
    equations = derive(body(frame))
    rates, energy = numeric(equations, equations.rates), numeric(equations, equations.energy)
    for _ in range(200):
        j, q, w = RNG.uniform(0.1, 3, 3), quaternion(), RNG.normal(size=3)
        got = rates([*q, *w], [], j)
        p = matrix(q)
        if frame == 'body':
            expected = np.cross(j * w, w) / j
            kinetic = 0.5 * w @ (j * w)
        else:
            inertia = p @ np.diag(j) @ p.T
            expected = np.linalg.solve(inertia, np.cross(inertia @ w, w))
            kinetic = 0.5 * w @ inertia @ w
        assert np.allclose(got[4:], expected, rtol=1e-12, atol=1e-12)
        assert np.allclose(got[:4], quaternion_rate(q, w, frame), rtol=1e-12, atol=1e-14)
        assert energy([*q, *w], [], j) == pytest.approx(kinetic, rel=1e-12)


def test_the_heavy_top_obeys_euler_poisson():
    """V = m g l e₃ᵀ P e₃ (the centre of mass at l on the body's axis 3 above the fixed
    point): J Ω' = J Ω × Ω + m g l Γ × e₃, Γ = Pᵀ e₃ (the torque of gravity, body frame)."""
    equations = derive(body(potential='mgl*R_33', top=True))
    rates = numeric(equations, equations.rates)
    for _ in range(200):
        j, q, w, mgl = RNG.uniform(0.1, 3, 3), quaternion(), RNG.normal(size=3), RNG.uniform()
        gamma = matrix(q).T @ [0.0, 0.0, 1.0]
        expected = (np.cross(j * w, w) + mgl * np.cross(gamma, [0.0, 0.0, 1.0])) / j
        assert np.allclose(rates([*q, *w], [], [*j, mgl])[4:], expected, rtol=1e-12,
                           atol=1e-12)


def plate_frame_ball():
    """The ball in the frame of the plate (turning at Ω̃): X, Y and the attitude P' are the
    plate's, Ω' the body rate relative to the plate. The inertial body rate is
    Ω' + Ω̃ P'ᵀ e₃ and the inertial velocity of the centre (Ẋ − Ω̃ Y, Ẏ + Ω̃ X) in the
    plate's axes: T has terms linear in the velocities; the contact point is at rest on
    the plate, Ẋ − a ω'₂ = 0, Ẏ + a ω'₁ = 0 (linear)."""
    parameters = tuple(p for p in RollingBall.declaration.parameters)
    return AttitudeDeclaration(
        name='plate_frame_ball', title='the ball in the plate\'s frame', coordinates=('X', 'Y'),
        attitudes=(Attitude(),), parameters=parameters,
        definitions=(('W1', 'Omega1 + Omega_plate*R_31'), ('W2', 'Omega2 + Omega_plate*R_32'),
                     ('W3', 'Omega3 + Omega_plate*R_33')),
        kinetic='m/2*((X_dot - Omega_plate*Y)**2 + (Y_dot + Omega_plate*X)**2)'
                ' + (J1*W1**2 + J2*W2**2 + J3*W3**2)/2',
        constraints=('X_dot - a*omega2', 'Y_dot + a*omega1'),
        speeds=(('Omega1', 'Omega1'), ('Omega2', 'Omega2'), ('Omega3', 'Omega3')),
        inputs=(('force_x', 'X_dot'), ('force_y', 'Y_dot')))


def test_the_ball_in_the_plate_frame_equals_the_inertial_ball():
    """At the instant the frames coincide: the same centre velocity and the same inertial
    body acceleration d/dt (Ω' + Ω̃ P'ᵀe₃) = Ω'' − Ω̃ Ω' × P'ᵀe₃ (Ṗ'ᵀ = −Ω̂' P'ᵀ); the plate
    frame's energy T₂ − T₀ is the inertial ball's plate_frame_energy."""
    equations = derive(plate_frame_ball())
    rates, energy = numeric(equations, equations.rates), numeric(equations, equations.energy)
    for _ in range(200):
        rate = RNG.uniform(-2, 2)
        ball = RollingBall(mass=RNG.uniform(0.5, 2), radius=RNG.uniform(0.05, 1),
                           inertia=tuple(RNG.uniform(0.01, 1, 3)), plate_rate=rate)
        q, w, r, u = quaternion(), RNG.normal(size=3), RNG.normal(size=2), RNG.normal(size=2)
        state = [*r, *q, *w]
        inertial = np.array(ball.rates(state, u.tolist()))
        gamma = matrix(q).T @ [0.0, 0.0, 1.0]
        relative = [*r, *q, *(w - rate * gamma)]
        parameters = [ball.mass, ball.radius, *ball.inertia, rate]
        got = rates(relative, u, parameters)
        velocity = got[:2] + rate * np.array([-r[1], r[0]])
        assert np.allclose(velocity, inertial[:2], rtol=1e-12, atol=1e-12)
        acceleration = got[6:] + rate * np.cross(gamma, w - rate * gamma)
        assert np.allclose(acceleration, inertial[6:], rtol=1e-10, atol=1e-10)
        assert energy(relative, u, parameters) == pytest.approx(
            ball.conserved(np.array(state))['plate_frame_energy'], rel=1e-12, abs=1e-14)


def test_a_kept_definition_gives_the_equations_written_out():
    """The heavy top with its height kept whole (a function of R's entries, differentiated
    by the chain rule and written out in the end) and written in place."""
    import dataclasses
    top = body(potential='mgl*R_33', top=True)
    kept = dataclasses.replace(top, potential='mgl*lever', definitions=(('lever', 'R_33'),),
                               kept=('lever',), reported=('lever',))
    inline, whole = derive(top), derive(kept)
    assert not any(e.has(sp.Function, sp.Derivative) for e in whole.rates)
    a, b = numeric(inline, inline.rates), numeric(whole, whole.rates)
    lever = numeric(whole, whole.reported)
    for _ in range(50):
        q = quaternion()
        x, p = [*q, *RNG.normal(size=3)], RNG.uniform(0.5, 2, 4)
        assert np.allclose(a(x, [], p), b(x, [], p), rtol=1e-12, atol=1e-12)
        assert lever(x, [], p)[0] == pytest.approx(matrix(q)[2, 2], abs=1e-12)


def test_the_orthogonality_of_r_leaves_only_what_the_vertical_needs():
    """R's first two rows go from an expression invariant under turns about the vertical
    (R → R_z R); what is left equals it on SO(3)."""
    from nh_sim.mechanics.derive_attitude import on_rotations
    entries = sp.symbols('R_11 R_12 R_13 R_21 R_22 R_23 R_31 R_32 R_33', real=True)
    R = sp.Matrix(3, 3, entries)
    v = sp.Matrix(sp.symbols('v1:4', real=True))
    invariant = ((R * v)[0]**2 + (R * v)[1]**2 + sp.Function('f')(entries[6]) * R[0, 0]**2
                 + sp.Function('f')(entries[6]) * R[1, 0]**2)
    reduced = on_rotations(invariant, entries)
    assert not reduced.has(*entries[:6])
    value = sp.lambdify([entries, v], [invariant, reduced.replace(
        sp.Function('f'), sp.cos)], modules=[{'f': np.cos}, 'numpy'])
    for _ in range(20):
        a, b = value(matrix(quaternion()).ravel(), RNG.normal(size=3))
        assert a == pytest.approx(b, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize('changes, words', [
    (dict(kept=('lever',)), 'not definitions'),
    (dict(definitions=(('lever', 'Omega1*R_33'),), kept=('lever',)), 'kept definition'),
    (dict(speeds=(('Omega1', 'Omega1 + 1'), ('Omega2', 'Omega2'), ('Omega3', 'Omega3'))),
     'linear'),
    (dict(kinetic='J1*Omega1**3'), 'degree at most 2'),
    (dict(constraints=('Omega1**2',)), 'affine'),
    (dict(potential='Omega1'), 'must not depend on the velocities'),
    (dict(attitudes=(Attitude(frame='world'),)), 'frame'),
])
def test_bad_attitude_declarations_are_refused_with_a_reason(changes, words):
    import dataclasses
    with pytest.raises(ValueError, match=words):
        derive(dataclasses.replace(body(), **changes))
