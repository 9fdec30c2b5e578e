"""The generalised (n-dimensional) rigid body on SO(n) (Bloch, Nonholonomic Mechanics
and Control, §1.10; Manakov 1976, Ratiu 1980).

With the pairing ⟨ξ, η⟩ = −½ tr(ξη) on so(n) (1.10.1), the attitude Q ∈ SO(n) (body
to space), the body angular velocity Ω = Q⁻¹Q' and the body angular momentum
M = J(Ω) = ΛΩ + ΩΛ (Λ diagonal, Λ_i + Λ_j > 0, so M_ij = (Λ_i + Λ_j) Ω_ij), the
left-invariant equations (1.10.2) are

    Q' = QΩ,   M' = [M, Ω] = MΩ − ΩM,

the Euler–Poincaré equations of l(Ω) = ½⟨Ω, J(Ω)⟩ (the Lagrangian (1.10.3)); the
energy is l = −¼ tr(ΩM). Manakov's Lax form with parameter (1.10.6),
d/dt (M + λΛ²) = [M + λΛ², Ω + λΛ], conserves every coefficient of λ in
tr (M + λΛ²)^k (:meth:`manakov_integrals`). Proposition 1.10.1: (Qᵀ, −M) solves
the right-invariant system (1.10.5). For n = 3, hat(ω) = Ω and hat(m) = M give
Euler's equations m' = m × ω with I_1 = Λ_2 + Λ_3, I_2 = Λ_3 + Λ_1, I_3 = Λ_1 + Λ_2.

State: Q row-major (``Q_i_j``), then the full matrix M row-major (``M_i_j``): M is
skew, and the integration keeps it so (the flow's linear invariant, which RK4
preserves), so skewness is an observable check, not an assumption (n ≠ 3). One RK4 step
on (Q, M), then Q is replaced by its polar factor (the nearest orthogonal matrix), as
the satellite renormalises its quaternion: Q stays on SO(n). The dimension is the
size of the family (``dimension``, default 3); ``lambda_diagonal`` can change at run
time (M is kept, Ω follows). For n = 3 ``odom`` carries the attitude quaternion of Q
and the body rates ω; other dimensions have no pose.

n = 3 is generated from the declaration ``RIGID_BODY`` (:mod:`nh_sim.mechanics.systems`:
an attitude with body angular velocities, no constraints, l(Ω) = ½ Σ I_i Ω_i²;
Euler–Poincaré): :class:`GeneralisedRigidBody` keeps the state (Q, M) of every n and
steps its chart (the quaternion P of Q, Ω = J⁻¹(M)) with the generated fused RK4 step,
writing back Q = R(P/|P|) and M = hat(I Ω) after every step (Q kept on SO(3), M skew).
Other n: :class:`MatrixRigidBody` steps (1.10.2) as written here, in matrices: a
declaration's attitude is a unit quaternion, which is a chart of SO(3) only (SO(n) for
n ≠ 3 has no coordinate kind of the declarations). At n = 3 it is the oracle the
generated equations are checked against (test/test_rigid_body.py).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from nh_sim.integrators import rk4_step
from nh_sim.mechanics.systems import RIGID_BODY
from nh_sim.models.base import Model, Outputs, PhysicalParameter, SizeParameter
from nh_sim.models.generated import rigid_body as generated
from nh_sim.rotations import from_matrix

SO_TOLERANCE = 1e-6  # |QᵀQ − I| of an initial state (Q is then projected exactly)
SKEW_TOLERANCE = 1e-9  # |M + Mᵀ| of an initial state, relative to its largest entry


def body_names(n: int) -> tuple[str, ...]:
    """state_names of the body in dimension n: Q, then M, each row-major."""
    entries = [f'{i}_{j}' for i in range(1, n + 1) for j in range(1, n + 1)]
    return tuple(f'Q_{e}' for e in entries) + tuple(f'M_{e}' for e in entries)


def lambda_parameter(n: int) -> PhysicalParameter:
    return PhysicalParameter(
        'lambda_diagonal', tuple(float(k) for k in range(1, n + 1)), -1e9, 1e9,
        f'(Λ_1 … Λ_{n}): J(Ω) = ΛΩ + ΩΛ, Λ_i + Λ_j > 0 for i ≠ j; for n = 3 the '
        'principal moments are I_1 = Λ_2 + Λ_3, I_2 = Λ_3 + Λ_1, I_3 = Λ_1 + Λ_2 (kg m^2)')


class MatrixRigidBody(Model):
    """The free rigid body on SO(n) (1.10.2), in matrices: the model of n ≠ 3 (and the
    oracle of n = 3); the family's n = 3 is :class:`GeneralisedRigidBody`."""

    default_integrator = 'dopri5'  # bench/accuracy.py: more accurate and faster

    name = 'rigid_body'
    size_parameter = SizeParameter('dimension', 3, 2, 8,
                                   'n: the body turns in SO(n); the state is Q and M (n x n)')
    size = size_parameter.default
    state_names = body_names(size)
    parameters = (lambda_parameter(size),)

    @classmethod
    def sized_attributes(cls, size):
        return {'state_names': body_names(size), 'parameters': (lambda_parameter(size),)}

    @classmethod
    def of_size(cls, size):
        """n = 3: the generated :class:`GeneralisedRigidBody`; other n: this class's."""
        if type(size) is int and size == 3:
            return GeneralisedRigidBody
        return super().of_size(size)

    @classmethod
    def consistency_problem(cls, values):
        lam = values['lambda_diagonal']
        if any(lam[i] + lam[j] <= 0 for i in range(len(lam)) for j in range(i)):
            return f'lambda_diagonal needs Λ_i + Λ_j > 0 for i ≠ j, got {list(lam)}'
        return None

    @functools.cached_property
    def _inverse_sums(self) -> np.ndarray:
        """1/(Λ_i + Λ_j) off the diagonal, 0 on it: Ω = J⁻¹(M) entrywise."""
        lam = np.array(self.lambda_diagonal)
        sums = lam[:, None] + lam[None, :]
        np.fill_diagonal(sums, np.inf)
        return 1.0 / sums

    def default_state(self):
        n = self.size
        return np.concatenate([np.eye(n).ravel(), np.zeros(n * n)])

    def attitude_and_momentum(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(Q, M) of the state, as n x n matrices (views)."""
        n = self.size
        x = np.asarray(x, dtype=float)
        return x[:n * n].reshape(n, n), x[n * n:].reshape(n, n)

    def angular_velocity(self, m) -> np.ndarray:
        """Ω = J⁻¹(M): Ω_ij = M_ij / (Λ_i + Λ_j)."""
        return np.asarray(m) * self._inverse_sums

    def momentum(self, omega) -> np.ndarray:
        """M = J(Ω) = ΛΩ + ΩΛ."""
        lam = np.diag(self.lambda_diagonal)
        return lam @ omega + omega @ lam

    def rates(self, x, u):
        """(1.10.2): Q' = QΩ, M' = MΩ − ΩM, as one flat array."""
        q, m = self.attitude_and_momentum(x)
        omega = m * self._inverse_sums
        return np.concatenate([(q @ omega).ravel(), (m @ omega - omega @ m).ravel()])

    def stepper(self, mode, dt):
        """RK4 on the flat state in numpy (n² + n² values); :meth:`constrain` projects Q."""
        field, dt = self.vector_field(mode), float(dt)
        return lambda t, x, command: rk4_step(field, t, np.asarray(x, dtype=float),
                                              command, dt)

    def constrain(self, mode, t, x, command):
        """Keep the attitude on SO(n): Q becomes its polar factor U Vᵀ (Q = U S Vᵀ)."""
        state = np.array(x, dtype=float)
        n = self.size
        left, _, right = np.linalg.svd(state[:n * n].reshape(n, n))
        state[:n * n] = (left @ right).ravel()
        return state

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is not None:
            return reason
        q, m = self.attitude_and_momentum(x)
        n = self.size
        if np.max(np.abs(q.T @ q - np.eye(n))) > SO_TOLERANCE or np.linalg.det(q) <= 0:
            return f'Q (Q_1_1 … Q_{n}_{n}, row-major) must be a rotation: QᵀQ = I, det Q = 1'
        if np.max(np.abs(m + m.T)) > SKEW_TOLERANCE * max(1.0, np.max(np.abs(m))):
            return f'M (M_1_1 … M_{n}_{n}, row-major) must be skew: M_ij = −M_ji'
        return None

    def energy(self, x):
        """l(Ω) = ½⟨Ω, M⟩ = −¼ tr(ΩM)."""
        _, m = self.attitude_and_momentum(x)
        return -0.25 * float(np.sum(self.angular_velocity(m).T * m))

    def manakov_integrals(self, x) -> dict[tuple[int, int], float]:
        """{(k, j): coefficient of λ^j in tr (M + λΛ²)^k} for k = 2 … n, over the
        coefficients that are not identically constant: those with an even number
        k − j ≥ 2 of factors M (an odd number has zero trace, M being skew; none
        gives tr Λ^{2k}). (2, 0) is tr M², a Casimir; for n = 3, (3, 1) = 3 tr(M²Λ²)."""
        _, m = self.attitude_and_momentum(x)
        lam2 = np.diag(np.square(self.lambda_diagonal))
        n = self.size
        power = [np.eye(n)]  # power[j]: the coefficient of λ^j of (M + λΛ²)^k
        integrals = {}
        for k in range(1, n + 1):
            power = [(power[j] @ m if j < len(power) else 0.0)
                     + (power[j - 1] @ lam2 if j > 0 else 0.0) for j in range(k + 1)]
            integrals.update({(k, j): float(np.trace(power[j]))
                              for j in range(k - 1) if (k - j) % 2 == 0})
        return integrals

    def outputs(self, x) -> Outputs:
        """n = 3: the attitude quaternion of Q (body to space) and the body rates
        ω = (Ω_32, Ω_13, Ω_21); no joints. Other n: no pose."""
        if self.size != 3:
            return Outputs()
        q, m = self.attitude_and_momentum(x)
        omega = self.angular_velocity(m)
        return Outputs(position=(0.0, 0.0, 0.0), orientation=from_matrix(q.tolist()),
                       linear_velocity=(0.0, 0.0, 0.0),
                       angular_velocity=(float(omega[2, 1]), float(omega[0, 2]),
                                         float(omega[1, 0])))


_ATTITUDE = RIGID_BODY.attitudes[0]  # RIGID_BODY's state, the chart: (P, Ω)


class GeneralisedRigidBody(MatrixRigidBody):
    """n = 3, generated from ``RIGID_BODY``; the state (Q, M) as for every n."""

    def __init__(self, **values) -> None:
        super().__init__(**values)
        lam = self.lambda_diagonal
        object.__setattr__(self, '_bound', tuple(lam))
        object.__setattr__(self, '_chart_rates', generated.rates(*lam))
        object.__setattr__(self, '_chart_energy', generated.energy(*lam))
        # the principal moments I_i = Λ_j + Λ_k: m = I Ω, M = hat(m) (§1.10, n = 3)
        object.__setattr__(self, '_inertia', (lam[1] + lam[2], lam[2] + lam[0],
                                              lam[0] + lam[1]))

    def chart(self, x) -> list:
        """(P, Ω) of the state: P the unit quaternion of Q (Shepperd's method), Ω = I⁻¹ m
        with m = (M_32, M_13, M_21) of M's skew part."""
        i1, i2, i3 = self._inertia
        return [*from_matrix((x[0:3], x[3:6], x[6:9])), 0.5 * (x[16] - x[14]) / i1,
                0.5 * (x[11] - x[15]) / i2, 0.5 * (x[12] - x[10]) / i3]

    def state_of(self, chart) -> list:
        """The state (Q, M) of the chart (P, Ω): Q = R(P/|P|), M = hat(I Ω)."""
        w, x, y, z, o1, o2, o3 = chart
        norm = math.sqrt(w * w + x * x + y * y + z * z)
        i1, i2, i3 = self._inertia
        m1, m2, m3 = i1 * o1, i2 * o2, i3 * o3
        return [*_ATTITUDE.matrix_of((w / norm, x / norm, y / norm, z / norm)),
                0.0, -m3, m2, m3, 0.0, -m1, -m2, m1, 0.0]

    def rates(self, x, u):
        """The generated Ω' (Euler–Poincaré) as M' = hat(I Ω'), and Q' = QΩ̂ (the body
        angular velocity's kinematics: row i of Q' is row i of Q × Ω)."""
        chart = self.chart(x)
        *_, d1, d2, d3 = self._chart_rates(chart, u)
        o1, o2, o3 = chart[4:]
        i1, i2, i3 = self._inertia
        m1, m2, m3 = i1 * d1, i2 * d2, i3 * d3
        q_dot = []
        for a, b, c in (x[0:3], x[3:6], x[6:9]):
            q_dot += [b * o3 - c * o2, c * o1 - a * o3, a * o2 - b * o1]
        return (*q_dot, 0.0, -m3, m2, m3, 0.0, -m1, -m2, m1, 0.0)

    def stepper(self, mode, dt):
        """The generated fused RK4 step on the chart, from and back to (Q, M)."""
        step = generated.rk4_step(*self._bound, float(dt))
        return lambda t, x, command: self.state_of(step(t, self.chart(x), command))

    def constrain(self, mode, t, x, command):
        """Q onto SO(3) through its quaternion, M onto its skew part: (Q, M) of its chart."""
        return self.state_of(self.chart(x))

    def energy(self, x):
        """½ Σ I_i Ω_i² (generated), = l(Ω) = −¼ tr(ΩM)."""
        return self._chart_energy(self.chart(x))
