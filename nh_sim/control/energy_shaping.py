"""Stabilisation by energy shaping (controlled Lagrangians) and LQR baselines.

Cart–pendulum (model :class:`~nh_sim.models.CartPendulum`, (1.9.23)). The
controlled Lagrangian of Bloch, Leonard & Marsden (2000) and Bloch, Chang,
Leonard & Marsden (2001) is, with τ = κ β cos φ / γ, the horizontal/vertical
split of the mechanical connection ds + (β cos φ/γ) dφ and the shaped potential,

    L_c = L(s' + τ φ', φ') + ½ σ γ τ² φ'² + ½ (ρ − 1) γ (s' + (β cos φ/γ + τ) φ')²
          + D cos φ − ½ ε (s + c1 sin φ)².

Its kinetic metric is, in closed form,

    M_c(φ) = [[ρ γ, ρ (1 + κ) β cos φ],
              [ρ (1 + κ) β cos φ, α + (1 + κ)(ρ (1 + κ) − 1) β² cos² φ / γ]],

det M_c = ρ (α γ − (1 + κ) β² cos² φ). The closed loop is the Euler–Lagrange
system of L_c plus a force F_c; it is realisable by a force u on the cart
(matching) iff its φ-equation is the open loop's: that holds for any ρ with
σ = −1/κ and c1 = β (ρ (κ + 1) − 1)/(γ ρ) (checked symbolically in the tests),
and for F_c along v = M_c M⁻¹ e_s ("the matched direction"). Here
F_c = −δ (vᵀ q') v/ρ, so dE_c/dt = −(δ/ρ)(vᵀ q')²: for ρ < 0 and δ > 0 the
closed-loop energy E_c = ½ q'ᵀ M_c q' − D cos φ + ½ ε (s + c1 sin φ)² rises to its
maximum at the upright, which is a maximum for ρ < 0, ε < 0, κ > αγ/β² − 1. The
feedback is u = e_sᵀ (M q''_c − f) with q''_c the closed-loop accelerations.
With ρ = 1, ε = δ = 0 this is the kinetic-shaping law

    u = κ β sin φ (α φ'² + D cos φ) / (α − (1 + κ) β² cos² φ / γ),

stabilising φ (the cart drifts) for κ > αγ/β² − 1 on
|φ| < arccos √(αγ / ((1 + κ) β²)), where det M_c ≠ 0.

Satellite with rotor (model :class:`~nh_sim.models.SatelliteRotor`,
Bloch, Krishnaprasad, Marsden & Alvarez 1992): u = k a3 Π1 Π2, a3 = 1/λ2 − 1/λ1,
makes l3 − k Π3 conserved; with l3 = k Π3 the closed loop is the rigid body
Π' = Π × ∇H_c with H_c = ½ (Π1²/λ1 + Π2²/λ2 + (1 − k) Π3²/I3) (for
l3 = k Π3 + c: − c Π3/I3 more). The
energy–Casimir function H_c − |Π|²/(2 λ2) = ½ (Π1² (1/λ1 − 1/λ2) +
Π3² ((1 − k)/I3 − 1/λ2)) is conserved and has a strict maximum on the
momentum sphere at the middle-axis spin Π = (0, Π2, 0) iff k > 1 − I3/λ2:
that spin is then stable. The ``full`` law adds a rotor damping
−δ (l3 − k Π3) that drives the rotor momentum back to the stabilising manifold.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.linalg import solve_continuous_are

from nh_sim.models import CartPendulum, SatelliteRotor, UnicycleRotor

LAWS = ('kinetic', 'full', 'lqr', 'off')


class GainError(ValueError):
    """A gain for which the law does not stabilise; ``name`` is the law's field."""

    def __init__(self, name: str, reason: str) -> None:
        super().__init__(reason)
        self.name = name


@dataclasses.dataclass(frozen=True)
class CartPendulumShaping:
    """The controlled-Lagrangian feedback for the cart–pendulum."""

    model: CartPendulum
    kappa: float
    rho: float = 1.0
    epsilon: float = 0.0
    damping: float = 0.0

    @staticmethod
    def kappa_bound(model: CartPendulum) -> float:
        """κ must exceed αγ/β² − 1 (= M/m) to stabilise (Bloch–Leonard–Marsden 2000)."""
        alpha, beta, gamma, _ = model.constants
        return alpha * gamma / beta**2 - 1

    def __post_init__(self):
        bound = self.kappa_bound(self.model)
        # (a relative margin: at κ = M/m within rounding the domain |φ| < max_angle is empty)
        if not self.kappa > bound * (1 + 1e-9):
            raise GainError('kappa', f'kappa = {self.kappa} must exceed alpha gamma / beta^2 - 1'
                            f' = {bound:.6g} (M/m) to stabilise')
        if not abs(self.rho) > 0:
            raise GainError('rho', f'rho must be non-zero, got {self.rho}')

    @classmethod
    def full(cls, model: CartPendulum, kappa: float, rho: float, epsilon: float,
             damping: float) -> CartPendulumShaping:
        """The law with potential shaping and dissipation, for gains that make the upright
        asymptotically stable: a maximum of E_c (ρ < 0, ε < 0, κ > M/m) that E_c rises to
        (dE_c/dt = −(δ/ρ)(vᵀq')² > 0 needs δ > 0); GainError otherwise."""
        for name, value, stable, bound in (('rho', rho, rho < 0, '< 0'),
                                           ('epsilon', epsilon, epsilon < 0, '< 0'),
                                           ('damping', damping, damping > 0, '> 0')):
            if not stable:
                raise GainError(name, f'{name} must be {bound} for the full law (the upright '
                                f'is then an attracting maximum of E_c), got {value}')
        return cls(model, kappa, rho, epsilon, damping)

    @property
    def sigma(self) -> float:
        """The matching condition σ = −1/κ."""
        return -1.0 / self.kappa

    @property
    def c1(self) -> float:
        """The potential-shaping matching constant c1 = β (ρ (κ + 1) − 1)/(γ ρ)."""
        _, beta, gamma, _ = self.model.constants
        return beta * (self.rho * (self.kappa + 1) - 1) / (gamma * self.rho)

    @property
    def max_angle(self) -> float:
        """|φ| below which M_c is regular: arccos √(αγ / ((1 + κ) β²))."""
        alpha, beta, gamma, _ = self.model.constants
        return math.acos(math.sqrt(alpha * gamma / ((1 + self.kappa) * beta**2)))

    def problem(self, x) -> str | None:
        if not abs(x[1]) < self.max_angle:
            return (f'|phi| = {abs(x[1]):.4f} rad is outside the domain of the law, '
                    f'|phi| < {self.max_angle:.4f} rad')
        return None

    def closed_loop_metric(self, phi):
        """M_c(φ) and ∂M_c/∂φ."""
        alpha, beta, gamma, _ = self.model.constants
        k, rho = self.kappa, self.rho
        cos, sin = math.cos(phi), math.sin(phi)
        shape = (1 + k) * (rho * (1 + k) - 1) * beta**2 / gamma
        metric = np.array([[rho * gamma, rho * (1 + k) * beta * cos],
                           [rho * (1 + k) * beta * cos, alpha + shape * cos**2]])
        slope = np.array([[0.0, -rho * (1 + k) * beta * sin],
                          [-rho * (1 + k) * beta * sin, -2 * shape * cos * sin]])
        return metric, slope

    def closed_loop_energy(self, x) -> float:
        s, phi, s_dot, phi_dot = x
        q_dot = np.array([s_dot, phi_dot])
        metric, _ = self.closed_loop_metric(phi)
        d = self.model.constants[3]
        return (0.5 * q_dot @ metric @ q_dot - d * math.cos(phi)
                + 0.5 * self.epsilon * (s + self.c1 * math.sin(phi))**2)

    def matched_direction(self, phi):
        """v = M_c M⁻¹ e_s: the direction a realisable closed-loop force must have."""
        metric, _ = self.closed_loop_metric(phi)
        return metric @ np.linalg.solve(self.model.mass_matrix((0.0, phi)), [1.0, 0.0])

    def closed_loop_accelerations(self, x):
        s, phi, s_dot, phi_dot = x
        q_dot = np.array([s_dot, phi_dot])
        metric, slope = self.closed_loop_metric(phi)
        d = self.model.constants[3]
        shaped = self.epsilon * (s + self.c1 * math.sin(phi))
        grad_potential = np.array([shaped, d * math.sin(phi) + shaped * self.c1 * math.cos(phi)])
        v = self.matched_direction(phi)
        force = -self.damping * (v @ q_dot) * v / self.rho
        rest = (-phi_dot * slope @ q_dot + np.array([0.0, 0.5 * q_dot @ slope @ q_dot])
                - grad_potential + force)
        return np.linalg.solve(metric, rest)

    def __call__(self, x) -> float:
        """The force on the cart, u = e_sᵀ (M q''_c − f), M and f from the declaration
        (the cart row of the model's reduced equations, where u enters with coefficient 1)."""
        (cart_row, _), (free, _) = self.model.reduced_equations(x, (0.0,))
        s_ddot, phi_ddot = self.closed_loop_accelerations(x)
        return cart_row[0] * s_ddot + cart_row[1] * phi_ddot - free


def kinetic_shaping_force(model: CartPendulum, kappa: float, x) -> float:
    """The closed-form kinetic-shaping law (BLM 2000), for reference and tests."""
    alpha, beta, gamma, d = model.constants
    _, phi, _, phi_dot = x
    return (kappa * beta * math.sin(phi) * (alpha * phi_dot**2 + d * math.cos(phi))
            / (alpha - (1 + kappa) * beta**2 * math.cos(phi)**2 / gamma))


@dataclasses.dataclass(frozen=True)
class SatelliteShaping:
    """u = k a3 Π1 Π2 (− δ (l3 − k Π3) for the full law)."""

    model: SatelliteRotor
    gain: float
    damping: float = 0.0

    @property
    def a3(self) -> float:
        l1, l2, _ = self.model.lambdas
        return 1.0 / l2 - 1.0 / l1

    @staticmethod
    def gain_bound(model: SatelliteRotor) -> float:
        """k must exceed 1 − I3/λ2 for the middle-axis spin to be stable."""
        return 1.0 - model.inertia_3 / model.lambdas[1]

    @property
    def min_gain(self) -> float:
        return self.gain_bound(self.model)

    @classmethod
    def stabilising(cls, model: SatelliteRotor, gain: float,
                    damping: float = 0.0) -> SatelliteShaping:
        """The law for a gain that stabilises the middle-axis spin, k > 1 − I3/λ2;
        GainError otherwise."""
        law = cls(model, gain, damping)
        if not gain > law.min_gain:
            raise GainError('gain', f'rotor gain {gain} must exceed 1 - I3/lambda2 = '
                            f'{law.min_gain:.6g}')
        return law

    @classmethod
    def full(cls, model: SatelliteRotor, gain: float, damping: float) -> SatelliteShaping:
        """The stabilising law with rotor damping δ > 0, which makes c = l3 − kΠ3 decay
        (c' = −δ c); GainError otherwise."""
        if not damping > 0:
            raise GainError('damping', f'damping must be > 0 for the full law (l3 - k Pi3 '
                            f'then decays as exp(-damping t)), got {damping}')
        return cls.stabilising(model, gain, damping)

    def energy_casimir(self, x) -> float:
        """H_c − |Π|²/(2λ2), H_c = ½(Π1²/λ1 + Π2²/λ2 + (1 − k)Π3²/I3) − c Π3/I3
        with the conserved c = l3 − k Π3 (∂H_c/∂Π = Ω); conserved by the undamped law."""
        l1, l2, _ = self.model.lambdas
        pi1, pi2, pi3, l3 = self.model.momenta(x)
        i3 = self.model.inertia_3
        offset = l3 - self.gain * pi3
        return (0.5 * (pi1**2 / l1 + pi2**2 / l2 + (1 - self.gain) * pi3**2 / i3)
                - offset * pi3 / i3 - (pi1**2 + pi2**2 + pi3**2) / (2 * l2))

    def problem(self, x) -> str | None:
        return None

    def __call__(self, x) -> float:
        pi1, pi2, pi3, l3 = self.model.momenta(x)
        return self.gain * self.a3 * pi1 * pi2 - self.damping * (l3 - self.gain * pi3)


@dataclasses.dataclass(frozen=True)
class LinearQuadratic:
    """u = −K (x − x_eq) from the continuous-time Riccati equation at an equilibrium."""

    gain: np.ndarray
    equilibrium: np.ndarray
    indices: tuple[int, ...]

    @classmethod
    def design(cls, linearisation, equilibrium, indices, state_weight, effort_weight=1.0):
        """Solve the ARE of the model's ``linearisation(x, u) -> (∂f/∂x, ∂f/∂u)`` (the
        generated Jacobian of a declared model, the analytic one of a hand-written model)
        at (x_eq, u = 0), restricted to the rows and columns ``indices``."""
        equilibrium = np.asarray(equilibrium, dtype=float)
        jx, ju = linearisation(equilibrium, [0.0])
        rows = list(indices)
        a = np.asarray(jx, dtype=float)[np.ix_(rows, rows)]
        b = np.asarray(ju, dtype=float)[rows]
        q = np.diag(state_weight)
        r = np.array([[effort_weight]])
        p = solve_continuous_are(a, b, q, r)
        return cls(np.linalg.solve(r, b.T @ p).ravel(), equilibrium, tuple(indices))

    def problem(self, x) -> str | None:
        return None

    def __call__(self, x) -> float:
        deviation = (np.asarray(x) - self.equilibrium)[list(self.indices)]
        return float(-self.gain @ deviation)


@dataclasses.dataclass(frozen=True)
class UnicycleBalance:
    """[u_ψ, u_χ] = [−k_w (ψ' − Ω), k θ + k_d θ' + k_r χ'] at the design wheel rate Ω."""

    model: UnicycleRotor
    wheel_rate: float
    tilt_gain: float
    tilt_rate_gain: float
    rotor_rate_gain: float = 0.0
    wheel_gain: float = 0.0

    @property
    def constants(self) -> tuple[float, float, float]:
        """(K, a, b) = (J + mR², I (I + mR²) Ω²/J − m g R, −(I + mR²) Ω/J) (Ω > 0 rolls
        forwards: the text's spin rate is −Ω)."""
        md = self.model
        m, r, i, j = md.mass, md.radius, md.inertia_axle, md.inertia_diameter
        omega = self.wheel_rate
        return (j + m * r**2, i * (i + m * r**2) * omega**2 / j - m * md.gravity * r,
                -(i + m * r**2) * omega / j)

    @property
    def min_tilt_gain(self) -> float:
        """k must exceed m g R − I (I + mR²) Ω²/J."""
        return -self.constants[1]

    def characteristic_polynomial(self) -> np.ndarray:
        """Coefficients (s³ … s⁰) of the linearised tilt–rotor loop."""
        big_k, a, _ = self.constants
        c = self.model.rotor_inertia
        k, k_d, k_r = self.tilt_gain, self.tilt_rate_gain, self.rotor_rate_gain
        return np.array([big_k * c, k_d * c - k_r * (big_k + c), (a + k) * c, -k_r * a])

    def steady_state(self, heading_momentum: float) -> tuple[float, float, float]:
        """(θ*, φ'*, χ'*) the linearised loop tends to for c = J φ' − I Ω θ
        (for k_r = 0: θ* = b c/(a + k), and the rotor rate grows without bound: inf)."""
        big_k, a, b = self.constants
        md = self.model
        if self.rotor_rate_gain == 0:
            theta = b * heading_momentum / (a + self.tilt_gain)
            rotor_rate = math.copysign(math.inf, self.tilt_gain * theta) if theta else 0.0
        else:
            theta = b * heading_momentum / a
            rotor_rate = -self.tilt_gain * theta / self.rotor_rate_gain
        heading_rate = (heading_momentum
                        + md.inertia_axle * self.wheel_rate * theta) / md.inertia_diameter
        return theta, heading_rate, rotor_rate

    @classmethod
    def stabilising(cls, model: UnicycleRotor, wheel_rate: float, tilt_gain: float,
                    tilt_rate_gain: float, rotor_rate_gain: float = 0.0,
                    wheel_gain: float = 0.0) -> UnicycleBalance:
        """The law for gains that make the linearised tilt–rotor loop stable (for
        k_r = 0: the tilt, with the rotor rate a free integral); GainError otherwise."""
        law = cls(model, wheel_rate, tilt_gain, tilt_rate_gain, rotor_rate_gain, wheel_gain)
        if not tilt_gain > law.min_tilt_gain:
            raise GainError('tilt_gain', f'tilt_gain {tilt_gain} must exceed m g R - I (I + '
                            f'm R^2) Omega^2 / J = {law.min_tilt_gain:.6g} at wheel_rate '
                            f'{wheel_rate}')
        if not wheel_gain >= 0:
            raise GainError('wheel_gain', f'wheel_gain must be >= 0, got {wheel_gain}')
        p3, p2, p1, p0 = law.characteristic_polynomial()
        if rotor_rate_gain == 0:
            if not tilt_rate_gain > 0:
                raise GainError('tilt_rate_gain', f'tilt_rate_gain must be > 0, got '
                                f'{tilt_rate_gain}')
            return law
        if not p0 > 0:
            raise GainError('rotor_rate_gain', f'rotor_rate_gain must have the sign of '
                            f'-a = {law.min_tilt_gain:.6g} (m g R - I (I + m R^2) '
                            f'Omega^2 / J), got {rotor_rate_gain}')
        if not (p2 > 0 and p2 * p1 > p3 * p0):
            raise GainError('tilt_rate_gain', f'tilt_rate_gain {tilt_rate_gain} too small '
                            f'for rotor_rate_gain {rotor_rate_gain} (Hurwitz: k_d C > k_r (K '
                            f'+ C) and (k_d C - k_r (K + C)) (a + k) > -K k_r a)')
        return law

    @classmethod
    def linear_quadratic(cls, model: UnicycleRotor, wheel_rate: float, state_weight,
                         wheel_gain: float = 0.0, effort_weight: float = 1.0):
        """LQR on (θ, θ', χ') of the loop above with c = 0; its gain is a rotor law."""
        big_k, a, _ = cls(model, wheel_rate, 0.0, 0.0).constants
        c = model.rotor_inertia
        system = np.array([[0.0, 1.0, 0.0], [-a / big_k, 0.0, 0.0], [a / big_k, 0.0, 0.0]])
        inputs = np.array([[0.0], [-1.0 / big_k], [1.0 / c + 1.0 / big_k]])
        p = solve_continuous_are(system, inputs, np.diag(state_weight), [[effort_weight]])
        gain = -(inputs.T @ p).ravel() / effort_weight
        return cls.stabilising(model, wheel_rate, *gain, wheel_gain)

    def problem(self, x) -> str | None:
        return None

    def __call__(self, x) -> np.ndarray:
        theta, _, _, _, _, _, theta_dot, chi_dot, psi_dot, _ = x
        return np.array([-self.wheel_gain * (psi_dot - self.wheel_rate),
                         self.tilt_gain * theta + self.tilt_rate_gain * theta_dot
                         + self.rotor_rate_gain * chi_dot])


def saturate(u: float, limit: float) -> float:
    """u clipped to [−limit, limit]; NaN stays NaN (max/min alone would make it +limit):
    callers check finiteness before they saturate."""
    return u if math.isnan(u) else max(-limit, min(limit, u))
