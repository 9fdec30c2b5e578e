"""The nonlinear Whipple bicycle (Meijaard, Papadopoulos, Ruina & Schwab 2007, §2).

Four rigid bodies (rear wheel, rear frame with the rider, front frame, front wheel),
knife-edge wheels rolling without slip, declared once as
:data:`nh_sim.mechanics.systems.WHIPPLE_BICYCLE`. Its coordinates are the rear contact
(x, y), the rear frame's yaw ψ, roll φ and pitch θ, the steer δ and the wheels'
rotations; the axes are the paper's (x forwards, y to the right, z down), the wheels'
rotations positive rolling forwards. The state is the coordinates and the three
independent speeds (φ', δ', the rear wheel's rate); the other five rates follow from the
four no-slip rows and the holonomic constraint's gradient, C(q) q' = 0.

The equations are generated (``nh_sim/models/generated/whipple_bicycle.py``): with the
mass matrix M(q), the inertia and gravity forces h(q, q'), the inputs' forces Q u and the
constraint forces Cᵀ λ, Lagrange–d'Alembert's

    M q'' + h = Q u + Cᵀ λ,   C q'' + Ċ q' = 0

are solved for (q'', λ) at every evaluation (a 13 × 13 linear system). The pitch is not
integrated: every evaluation first puts it on the root of the holonomic constraint (the
front wheel on the ground) by Newton's iteration (:mod:`nh_sim.models.bicycle_pitch`),
so it is kept exactly, not only its rate. The energy T + V is conserved without inputs.

The linearisation of these equations about upright straight running is the paper's
(3.9) (:mod:`nh_sim.models.bicycle_linear`): its eigenvalues are the rates at which a
small roll grows or decays here (test/test_bicycle.py).
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim.compiled import compilable, compiled
from nh_sim.mechanics.systems import WHIPPLE_BICYCLE
from nh_sim.models.base import Outputs
from nh_sim.models.bicycle_linear import problem
from nh_sim.models.bicycle_pitch import PitchSolver, newton
from nh_sim.models.declared import declared_parameters
from nh_sim.models.generated import whipple_bicycle as _generated
from nh_sim.models.multibody import BodiesModel
from nh_sim.rotations import about_x, about_z, from_rotation_vector, multiply

COORDINATES = WHIPPLE_BICYCLE.coordinates
SPEEDS = tuple(name for name, _ in WHIPPLE_BICYCLE.speeds)
PITCH = COORDINATES.index('pitch')
FALL_ROLL = 1.2  # rad: the rear frame rolled this far is on the ground (a fall)


def fall(roll: float) -> str | None:
    """The fault of a bicycle at roll φ: on the ground (|φ| ≥ ``FALL_ROLL``), or None."""
    if abs(roll) >= FALL_ROLL:
        return f'fell over: roll {roll:.3f} rad (|roll| >= {FALL_ROLL})'
    return None


def yaw_of(orientation) -> float:
    """The rear frame's yaw ψ (the paper's axes) of the odometry's orientation (w, x, y, z):
    that quaternion is about_z(−ψ) about_x(φ) about_y(−θ) (:meth:`WhippleBicycle.outputs`),
    so in its rotation matrix R₀₁ = −sin(−ψ) cos φ and R₁₁ = cos(−ψ) cos φ."""
    w, x, y, z = orientation
    return -math.atan2(-2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z))


class WhippleBicycle(BodiesModel):
    """The Whipple bicycle; defaults: the benchmark bicycle (Table 1 of the paper)."""

    declaration = WHIPPLE_BICYCLE
    generated = _generated
    name = 'bicycle'  # its simulator is bicycle_sim (a controller's plant_node)
    parameters = declared_parameters(WHIPPLE_BICYCLE)
    state_names = (*COORDINATES, *SPEEDS)
    input_names = WHIPPLE_BICYCLE.input_names  # lean torque Tφ, steer torque Tδ, pedal
    joint_names = ('steer', 'rear_wheel', 'front_wheel', 'roll', 'pitch')

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        object.__setattr__(self, '_pitch', PitchSolver(**self.parameter_values))

    @classmethod
    def consistency_problem(cls, values):
        """Not a bicycle: a mass or inertia that is not one, or a front wheel that cannot
        touch the ground (:func:`nh_sim.models.bicycle_linear.problem`)."""
        return problem(values)

    def default_state(self):
        """Upright, straight ahead at 5 m/s (in the self-stable band)."""
        state = np.zeros(len(self.state_names))
        state[self.state_names.index('rear_wheel_rate')] = 5.0 / self.rear_wheel_radius
        return state

    def put_on_constraints(self, q):
        """q with the pitch on the holonomic constraint's root near q's pitch (the
        one-coordinate Newton of :class:`~nh_sim.models.bicycle_pitch.PitchSolver`)."""
        q[PITCH] = self._pitch.pitch(q[3], q[5], q[PITCH])
        return q

    def compiled_coordinates(self):
        """The coordinates with the pitch by :func:`~nh_sim.models.bicycle_pitch.newton`
        on the generated constraint, both compiled (NaN where no pitch is found)."""
        pitch = compiled(compilable(newton(compiled(compilable(self._pitch._constraint)))))

        def coordinates(x):
            q = np.empty(8)
            for i in range(8):
                q[i] = x[i]
            q[PITCH] = pitch(x[3], x[5], x[PITCH])
            return q
        return compiled(compilable(coordinates))

    def fault(self, x):
        return fall(x[3])

    def linearisation(self, x, u, step: float = 1e-6):
        """(∂f/∂x, ∂f/∂u) of ``rates`` at (x, u) by central differences (the delay margin
        of a law, :mod:`nh_sim.control.delay_margin`; at upright straight running it is
        the generated (3.9), test/test_bicycle.py)."""
        def column(f, z, i):
            z = np.array(z, dtype=float)
            h = step * max(1.0, abs(z[i]))
            up, down = z.copy(), z.copy()
            up[i] += h
            down[i] -= h
            return (np.array(f(up)) - np.array(f(down))) / (2 * h)
        jx = np.column_stack([column(lambda z: self.rates(z, u), x, i) for i in range(len(x))])
        ju = np.column_stack([column(lambda w: self.rates(x, w), u, i) for i in range(len(u))])
        return jx, ju

    def forward_speed(self, x) -> float:
        """The rear contact's speed along the heading (m/s)."""
        return self.rear_wheel_radius * float(x[10])

    def points(self, x) -> dict[str, np.ndarray]:
        """The declared points and the wheels' axles (``rear_axle``, ``front_axle``), ground
        components in the paper's axes (z down)."""
        rows = self._drawing(self.coordinates(x))
        names = [p.name for p in WHIPPLE_BICYCLE.points] + ['rear_axle', 'front_axle']
        return {name: np.array(row) for name, row in zip(names, rows)}

    def applied_efforts(self, mode, t, x, command):
        """The lean torque on roll, the steer torque on steer, the pedal on the rear wheel."""
        lean, steer, pedal = (float(v) for v in command)
        return (steer, pedal, 0.0, lean, 0.0)

    def outputs(self, x) -> Outputs:
        """Odometry at the rear contact in REP-103 axes (x forwards, y left, z up: the
        paper's y and z negated), oriented as the rear frame: its yaw ψ, roll φ, pitch θ
        are −ψ, φ, −θ about z, x, y there; body twist in those axes. The joints are the
        declaration's coordinates (steer, roll and pitch in the paper's axes)."""
        q = self.coordinates(x)
        q_dot, _ = self.velocities(q, np.asarray(x[8:11], dtype=float))
        yaw, roll, pitch = q[2], q[3], q[4]
        yaw_dot, roll_dot, pitch_dot = q_dot[2], q_dot[3], q_dot[4]
        orientation = multiply(multiply(about_z(-yaw), about_x(roll)),
                               from_rotation_vector((0.0, -pitch, 0.0)))
        # the rear frame's angular velocity in its own (paper) axes
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        leaned = (roll_dot, yaw_dot * sr, yaw_dot * cr)  # ψ' z + φ' x in the leaned axes
        wx = cp * leaned[0] - sp * leaned[2]
        wy = leaned[1] + pitch_dot
        wz = sp * leaned[0] + cp * leaned[2]
        # the rear contact's velocity (x', y', 0) in the rear frame's axes
        vx, vy = q_dot[0], q_dot[1]
        cy, sy = math.cos(yaw), math.sin(yaw)
        heading, lateral = cy * vx + sy * vy, -sy * vx + cy * vy  # after the yaw
        lx, ly, lz = heading, cr * lateral, -sr * lateral  # in the leaned axes
        bx, by, bz = cp * lx - sp * lz, ly, sp * lx + cp * lz
        joints = (q[5], q[6], q[7], roll, pitch)
        rates = (q_dot[5], q_dot[6], q_dot[7], roll_dot, pitch_dot)
        return Outputs(position=(q[0], -q[1], 0.0), orientation=orientation,
                       linear_velocity=(float(bx), float(-by), float(-bz)),
                       angular_velocity=(float(wx), float(-wy), float(-wz)),
                       joint_positions=tuple(float(v) for v in joints),
                       joint_velocities=tuple(float(v) for v in rates))
