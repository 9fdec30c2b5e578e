"""The unicycle with rotor (Bloch, Nonholonomic Mechanics and Control, §1.5).

The falling rolling disk of §1.5 (mass m, radius R, moments of inertia I about
the axle and J about a diameter, tilt θ from the vertical, wheel angle ψ,
heading φ, contact point (x, y)) with a balanced rotor of inertia C at the
wheel centre spinning about the tilt axis at the angle χ relative to the
frame (Zenkov, Bloch & Marsden 2002). The Lagrangian is §1.5's plus the rotor:

    L = m/2 [(ξ − R(φ' sin θ + ψ'))² + η² sin² θ + (η cos θ + R θ')²]
        + ½ [J (θ'² + φ'² cos² θ) + I (φ' sin θ + ψ')²] − m g R cos θ + C/2 (θ' + χ')²,

with ξ = x' cos φ + y' sin φ + R ψ', η = −x' sin φ + y' cos φ and the rolling
constraints ξ = η = 0, i.e. x' = −R ψ' cos φ, y' = −R ψ' sin φ. With
ω3 = φ' sin θ + ψ', the torque u_ψ on the wheel and u_χ on the rotor, the
Lagrange–d'Alembert equations reduce to

    (J + mR²) θ'' + J φ'² sin θ cos θ − (I + mR²) ω3 φ' cos θ − m g R sin θ = −u_χ,
    C (θ'' + χ'') = u_χ,
    J (φ'' cos θ − 2 φ' θ' sin θ) + I θ' ω3 = −u_ψ tan θ,
    (I + mR²) ω3' + m R² φ' θ' cos θ = u_ψ,

and dE/dt = u_χ χ' + u_ψ ψ'. (Re-derived from L and the constraints with
sympy in test/test_unicycle_rotor.py; they agree with the equations of Zenkov,
Bloch & Marsden as quoted in the issue.) Vertical rolling at wheel rate Ω is
stable without control iff Ω² > J m g R / (I (I + mR²)); the rotor feedback
u_χ = k θ + k_d θ' stabilises it for k > m g R − I (I + mR²) Ω² / J.

The heading equation is singular at θ = ±π/2, where the disk lies on the
ground: the model reports a fall as a fault at |θ| ≥ ``FALL_TILT`` and the
simulation stops there instead of running through the ground.
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim.models.base import Model, Outputs, PhysicalParameter, cos, sin

FALL_TILT = math.pi / 2 - 0.02  # rad: lying on the ground


class UnicycleRotor(Model):
    """Unicycle with rotor; defaults: a uniform 1 kg wheel of 0.3 m radius."""

    name = 'unicycle_rotor'
    parameters = (
        PhysicalParameter('mass', 1.0, 1e-6, 1e6, 'm: mass of the wheel (kg)'),
        PhysicalParameter('radius', 0.3, 1e-6, 1e3, 'R: radius of the wheel (m)'),
        PhysicalParameter('inertia_axle', 0.045, 1e-12, 1e9,
                          'I: moment of inertia of the wheel about its axle (kg m^2)'),
        PhysicalParameter('inertia_diameter', 0.0225, 1e-12, 1e9,
                          'J: moment of inertia of the wheel about a diameter (kg m^2)'),
        PhysicalParameter('rotor_inertia', 0.01, 1e-12, 1e9,
                          'C: moment of inertia of the rotor about the tilt axis (kg m^2)'),
        PhysicalParameter('gravity', 9.81, 0.0, 1e3, 'g: gravitational acceleration (m/s^2)'),
    )
    state_names = ('theta', 'chi', 'psi', 'phi', 'x', 'y',
                   'theta_dot', 'chi_dot', 'psi_dot', 'phi_dot')
    input_names = ('wheel', 'rotor')
    joint_names = ('wheel', 'rotor', 'tilt')

    @property
    def critical_wheel_rate(self) -> float:
        """Ω above which vertical rolling is stable without control (rad/s)."""
        m, r, i, j, g = self.mass, self.radius, self.inertia_axle, self.inertia_diameter, \
            self.gravity
        return math.sqrt(j * m * g * r / (i * (i + m * r**2)))

    def rates(self, x, u):
        theta, _, _, phi, _, _, theta_dot, chi_dot, psi_dot, phi_dot = x
        u_psi, u_chi = u
        m, r, i, j, rotor, g = (self.mass, self.radius, self.inertia_axle,
                                self.inertia_diameter, self.rotor_inertia, self.gravity)
        s, c = sin(theta), cos(theta)
        roll_inertia = i + m * r**2
        omega3 = phi_dot * s + psi_dot
        omega3_dot = (u_psi - m * r**2 * phi_dot * theta_dot * c) / roll_inertia
        phi_ddot = (2 * j * phi_dot * theta_dot * s - i * theta_dot * omega3
                    - u_psi * s / c) / (j * c)
        psi_ddot = omega3_dot - phi_ddot * s - phi_dot * theta_dot * c
        theta_ddot = (-u_chi - j * phi_dot**2 * s * c + roll_inertia * omega3 * phi_dot * c
                      + m * g * r * s) / (j + m * r**2)
        chi_ddot = u_chi / rotor - theta_ddot
        return (theta_dot, chi_dot, psi_dot, phi_dot,
                -r * psi_dot * cos(phi), -r * psi_dot * sin(phi),
                theta_ddot, chi_ddot, psi_ddot, phi_ddot)

    def energy(self, x):
        """Kinetic energy on the constraints plus m g R cos θ."""
        theta, theta_dot, chi_dot, psi_dot, phi_dot = x[0], x[6], x[7], x[8], x[9]
        m, r = self.mass, self.radius
        omega3 = phi_dot * np.sin(theta) + psi_dot
        return 0.5 * ((self.inertia_diameter + m * r**2) * theta_dot**2
                      + self.inertia_diameter * phi_dot**2 * np.cos(theta)**2
                      + (self.inertia_axle + m * r**2) * omega3**2
                      + self.rotor_inertia * (theta_dot + chi_dot)**2) \
            + m * self.gravity * r * np.cos(theta)

    def fault(self, x):
        if abs(x[0]) >= FALL_TILT:
            return f'fell over: tilt {x[0]:.3f} rad (|tilt| >= {FALL_TILT:.3f})'
        return None

    def outputs(self, x) -> Outputs:
        """Pose of the contact point: heading φ about z, then tilt θ about the heading
        axis; body twist in that tilted frame: forward speed −R ψ', rates (θ', φ' sin θ,
        φ' cos θ)."""
        theta, chi, psi, phi, px, py, theta_dot, chi_dot, psi_dot, phi_dot = x
        cz, sz, cx, sx = math.cos(phi / 2), math.sin(phi / 2), math.cos(theta / 2), \
            math.sin(theta / 2)
        return Outputs(
            position=(float(px), float(py), 0.0),
            orientation=(cz * cx, cz * sx, sz * sx, sz * cx),
            linear_velocity=(float(-self.radius * psi_dot), 0.0, 0.0),
            angular_velocity=(float(theta_dot), float(phi_dot * math.sin(theta)),
                              float(phi_dot * math.cos(theta))),
            joint_positions=(float(psi), float(chi), float(theta)),
            joint_velocities=(float(psi_dot), float(chi_dot), float(theta_dot)),
        )
