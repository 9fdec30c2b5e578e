"""The declared systems (Bloch, Nonholonomic Mechanics and Control, ch. 1).

Each system is written once, as its Lagrangian, constraints, inputs and chart
(:class:`~nh_sim.mechanics.declaration.Declaration`); the equations, energy,
discrete-mechanics terms and the fused RK4 step in ``nh_sim/models/generated/``
are generated from these by ``python -m nh_sim.mechanics.generate``; the models
in ``nh_sim/models/`` take their physical parameters from here.
"""

from __future__ import annotations

import math

from nh_sim.mechanics.attitude import Attitude, AttitudeDeclaration
from nh_sim.mechanics.bodies import (GROUND, ORIGIN, BodiesDeclaration, Body, Frame, Point,
                                     Steady, Wheel)
from nh_sim.mechanics.declaration import Declaration, Parameter

_DISK_MASS, _DISK_RADIUS = 1.0, 0.1

VERTICAL_DISK = Declaration(
    name='vertical_disk',
    title='The vertical rolling disk (Bloch §1.4): (1.4.1)–(1.4.5)',
    coordinates=('x', 'y', 'phi', 'theta'),
    parameters=(
        Parameter('mass', 'm', _DISK_MASS, 1e-6, 1e6, 'kg', 'mass of the disk'),
        Parameter('radius', 'R', _DISK_RADIUS, 1e-6, 1e3, 'm', 'radius of the disk'),
        Parameter('inertia_axle', 'I', 0.5 * _DISK_MASS * _DISK_RADIUS**2, 1e-12, 1e9,
                  'kg m^2', 'moment of inertia about the axle, normal to the disk'),
        Parameter('inertia_diameter', 'J', 0.25 * _DISK_MASS * _DISK_RADIUS**2, 1e-12, 1e9,
                  'kg m^2', 'moment of inertia about a diameter'),
    ),
    kinetic='m/2*(x_dot**2 + y_dot**2) + I/2*theta_dot**2 + J/2*phi_dot**2',  # (1.4.1)
    constraints=('x_dot - R*cos(phi)*theta_dot', 'y_dot - R*sin(phi)*theta_dot'),  # (1.4.2)
    speeds=(('phi_dot', 'phi_dot'), ('theta_dot', 'theta_dot')),
    inputs=(('steer', 'phi_dot'), ('wheel', 'theta_dot')),
)

CHAPLYGIN_SLEIGH = Declaration(
    name='sleigh',
    title='The Chaplygin sleigh (Bloch §1.7): (1.7.4)–(1.7.7)',
    coordinates=('x', 'y', 'theta'),
    parameters=(
        Parameter('mass', 'm', 1.0, 1e-6, 1e6, 'kg', 'mass of the sleigh'),
        Parameter('inertia', 'I', 0.1, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia about the centre of mass'),
        Parameter('blade_offset', 'a', 0.3, -1e3, 1e3, 'm',
                  'distance from the blade A to the centre of mass C along the blade',
                  '; a < 0 puts C behind the blade'),
    ),
    kinetic='(m*x_dot**2 + m*y_dot**2 + (I + m*a**2)*theta_dot**2'
            ' - 2*m*a*x_dot*theta_dot*sin(theta) + 2*m*a*y_dot*theta_dot*cos(theta))/2',  # (1.7.4)
    constraints=('y_dot*cos(theta) - x_dot*sin(theta)',),  # (1.7.5)
    speeds=(('v', 'x_dot*cos(theta) + y_dot*sin(theta)'), ('omega', 'theta_dot')),  # (1.7.7)
    inputs=(('blade_force', 'x_dot*cos(theta) + y_dot*sin(theta)'),
            ('yaw_torque', 'theta_dot')),
)

CART_PENDULUM = Declaration(
    name='cart_pendulum',
    title='The inverted pendulum on a cart (Bloch §1.9): (1.9.20)–(1.9.23)',
    coordinates=('s', 'phi'),
    parameters=(
        Parameter('cart_mass', 'M', 1.0, 1e-6, 1e6, 'kg', 'mass of the cart'),
        Parameter('pendulum_mass', 'm', 0.1, 1e-6, 1e6, 'kg', 'mass of the pendulum bob'),
        Parameter('length', 'l', 0.5, 1e-6, 1e3, 'm', 'length of the pendulum'),
        Parameter('gravity', 'g', 9.81, 0.0, 1e3, 'm/s^2', 'gravitational acceleration'),
    ),
    # (1.9.23) with α = m l², β = m l, γ = M + m, D = −m g l (φ from the upright)
    kinetic='(m*l**2*phi_dot**2 + 2*m*l*cos(phi)*s_dot*phi_dot + (M + m)*s_dot**2)/2',
    potential='m*g*l*cos(phi)',
    speeds=(('s_dot', 's_dot'), ('phi_dot', 'phi_dot')),
    inputs=(('cart', 's_dot'),),
)

ROLLER_RACER = Declaration(
    name='roller_racer',
    title='The roller racer (Bloch §1.11), with viscous wheel drag',
    coordinates=('x', 'y', 'theta', 'phi'),
    parameters=(
        Parameter('mass', 'm', 1.0, 1e-6, 1e6, 'kg', 'mass of body 1'),
        Parameter('inertia_body1', 'I1', 0.1, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia of body 1 about its centre of mass'),
        Parameter('inertia_body2', 'I2', 0.05, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia of body 2 about its centre of mass'),
        Parameter('d1', 'd1', 0.5, 1e-6, 1e3, 'm',
                  'from the centre of mass of body 1 to the joint'),
        Parameter('d2', 'd2', 0.2, 1e-6, 1e3, 'm',
                  'from the joint to the centre of mass of body 2'),
        Parameter('wheel_damping', 'b', 0.0, 0.0, 1e6, 'N s/m',
                  'viscous drag of each wheel pair on its rolling speed'),
    ),
    # body 2's centre r2 = (x, y) + d1 e(θ) + d2 e(θ + φ); its wheels roll along e(θ + φ)
    definitions=(
        ('rolling1', 'x_dot*cos(theta) + y_dot*sin(theta)'),
        ('rolling2', 'x_dot*cos(theta + phi) + y_dot*sin(theta + phi)'
                     ' + d1*theta_dot*sin(phi)'),
    ),
    kinetic='m/2*(x_dot**2 + y_dot**2) + I1/2*theta_dot**2 + I2/2*(theta_dot + phi_dot)**2',
    constraints=('-x_dot*sin(theta) + y_dot*cos(theta)',  # body 1 does not slip
                 '-x_dot*sin(theta + phi) + y_dot*cos(theta + phi)'
                 ' + d1*theta_dot*cos(phi) + d2*(theta_dot + phi_dot)'),  # nor body 2
    speeds=(('v', 'rolling1'), ('phi_dot', 'phi_dot')),
    inputs=(('handlebar', 'phi_dot'),),
    dissipation='b/2*(rolling1**2 + rolling2**2)',
)

UNICYCLE_ROTOR = Declaration(
    name='unicycle_rotor',
    title='The unicycle with rotor (Bloch §1.5; Zenkov, Bloch & Marsden 2002)',
    coordinates=('theta', 'chi', 'psi', 'phi', 'x', 'y'),
    parameters=(
        Parameter('mass', 'm', 1.0, 1e-6, 1e6, 'kg', 'mass of the wheel'),
        Parameter('radius', 'R', 0.3, 1e-6, 1e3, 'm', 'radius of the wheel'),
        Parameter('inertia_axle', 'I', 0.045, 1e-12, 1e9, 'kg m^2',
                  'moment of inertia of the wheel about its axle'),
        Parameter('inertia_diameter', 'J', 0.0225, 1e-12, 1e9, 'kg m^2',
                  'moment of inertia of the wheel about a diameter'),
        Parameter('rotor_inertia', 'C', 0.01, 1e-12, 1e9, 'kg m^2',
                  'moment of inertia of the rotor about the tilt axis'),
        Parameter('gravity', 'g', 9.81, 0.0, 1e3, 'm/s^2', 'gravitational acceleration'),
    ),
    # the text's spin is −ψ: here ψ' > 0 rolls the wheel forwards, as in the other simulators
    definitions=(('spin', '-psi_dot'),
                 ('xi', 'x_dot*cos(phi) + y_dot*sin(phi) + R*spin'),
                 ('eta', '-x_dot*sin(phi) + y_dot*cos(phi)')),
    # §1.5's falling disk plus the rotor
    kinetic='m/2*((xi - R*(phi_dot*sin(theta) + spin))**2 + eta**2*sin(theta)**2'
            ' + (eta*cos(theta) + R*theta_dot)**2)'
            ' + (J*(theta_dot**2 + phi_dot**2*cos(theta)**2)'
            ' + I*(phi_dot*sin(theta) + spin)**2)/2 + C/2*(theta_dot + chi_dot)**2',
    potential='m*g*R*cos(theta)',
    constraints=('xi', 'eta'),
    speeds=(('theta_dot', 'theta_dot'), ('chi_dot', 'chi_dot'), ('psi_dot', 'psi_dot'),
            ('phi_dot', 'phi_dot')),
    inputs=(('wheel', 'psi_dot'), ('rotor', 'chi_dot')),
)

_FALLING_MASS, _FALLING_RADIUS = 1.0, 0.3

FALLING_DISK = Declaration(
    name='falling_disk',
    title='The falling rolling disk (Bloch §1.5)',
    coordinates=('x', 'y', 'theta', 'phi', 'psi'),
    parameters=(
        Parameter('mass', 'm', _FALLING_MASS, 1e-6, 1e6, 'kg', 'mass of the disk'),
        Parameter('radius', 'R', _FALLING_RADIUS, 1e-6, 1e3, 'm', 'radius of the disk'),
        Parameter('inertia_axle', 'I', 0.5 * _FALLING_MASS * _FALLING_RADIUS**2, 1e-12, 1e9,
                  'kg m^2', 'moment of inertia about the axle, normal to the disk'),
        Parameter('inertia_diameter', 'J', 0.25 * _FALLING_MASS * _FALLING_RADIUS**2, 1e-12,
                  1e9, 'kg m^2', 'moment of inertia about a diameter'),
        Parameter('gravity', 'g', 9.81, 0.0, 1e3, 'm/s^2', 'gravitational acceleration'),
    ),
    # the text's spin is −ψ: here ψ' > 0 rolls the wheel forwards, as in the other simulators
    definitions=(('spin', '-psi_dot'),
                 ('xi', 'x_dot*cos(phi) + y_dot*sin(phi) + R*spin'),
                 ('eta', '-x_dot*sin(phi) + y_dot*cos(phi)')),
    # §1.5: L = T − V as in the text, tilt θ from the vertical, heading φ, spin ψ
    kinetic='m/2*((xi - R*(phi_dot*sin(theta) + spin))**2 + eta**2*sin(theta)**2'
            ' + (eta*cos(theta) + R*theta_dot)**2)'
            ' + (J*(theta_dot**2 + phi_dot**2*cos(theta)**2)'
            ' + I*(phi_dot*sin(theta) + spin)**2)/2',
    potential='m*g*R*cos(theta)',
    constraints=('xi', 'eta'),  # x' = R ψ' cos φ, y' = R ψ' sin φ
    speeds=(('theta_dot', 'theta_dot'), ('phi_dot', 'phi_dot'), ('psi_dot', 'psi_dot')),
    inputs=(('steer', 'phi_dot'), ('wheel', 'psi_dot')),
)

KNIFE_EDGE = Declaration(
    name='knife_edge',
    title='The knife edge on an inclined plane (Bloch §1.6): (1.6.1)–(1.6.2)',
    coordinates=('x', 'y', 'phi'),
    parameters=(
        Parameter('mass', 'm', 1.0, 1e-6, 1e6, 'kg', 'mass of the knife edge'),
        Parameter('inertia', 'J', 0.01, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia about the vertical axis through the contact point'),
        Parameter('slope', 'alpha', 0.3, -0.5 * math.pi, 0.5 * math.pi, 'rad',
                  'angle of the plane from the horizontal', '; x points down the slope'),
        Parameter('gravity', 'g', 9.81, 0.0, 1e3, 'm/s^2', 'gravitational acceleration'),
    ),
    kinetic='m/2*(x_dot**2 + y_dot**2) + J/2*phi_dot**2',  # (1.6.1)
    potential='-m*g*x*sin(alpha)',  # L = T + m g x sin α (1.6.1)
    constraints=('x_dot*sin(phi) - y_dot*cos(phi)',),  # (1.6.2)
    speeds=(('v', 'x_dot*cos(phi) + y_dot*sin(phi)'), ('phi_dot', 'phi_dot')),
    inputs=(('blade_force', 'x_dot*cos(phi) + y_dot*sin(phi)'), ('yaw_torque', 'phi_dot')),
)

HEISENBERG = Declaration(
    name='heisenberg',
    title='The dynamic Heisenberg system (Bloch §1.8): (1.8.1)–(1.8.3)',
    coordinates=('x', 'y', 'z'),
    parameters=(),
    kinetic='(x_dot**2 + y_dot**2 + z_dot**2)/2',  # L of §1.8, unit mass
    constraints=('z_dot - y*x_dot + x*y_dot',),  # (1.8.1): z' = y x' − x y'
    speeds=(('x_dot', 'x_dot'), ('y_dot', 'y_dot')),
    inputs=(('u1', 'x_dot'), ('u2', 'y_dot')),  # (1.8.2): the forces u1 X1 + u2 X2
)

# The car of car_sim's dynamic mode (nh_sim.models.car_dynamics): the bicycle model of a
# car (DESIGN.md §7), its rear-axle midpoint (x, y), heading θ and steering angle φ; the
# body's centre of mass b ahead of the rear axle, the steered front axle a body of its own
# turning at θ' + φ' (massless wheels); rear-wheel drive
CAR = Declaration(
    name='car',
    title='The car (bicycle model): both axles roll without slipping, rear-wheel drive',
    coordinates=('x', 'y', 'theta', 'phi'),
    parameters=(
        Parameter('wheelbase', 'l', 0.3, 1e-3, 100.0, 'm', 'rear axle to front axle'),
        Parameter('mass', 'm', 2.0, 1e-6, 1e6, 'kg', 'mass of the car'),
        Parameter('yaw_inertia', 'I', 0.03, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia of the body about the vertical through its centre of '
                  'mass'),
        Parameter('com_offset', 'b', 0.15, -1e3, 1e3, 'm',
                  'centre of mass ahead of the rear axle midpoint, on the axis of the car'),
        Parameter('steering_inertia', 'J', 1e-3, 1e-9, 1e9, 'kg m^2',
                  'moment of inertia of the steered front axle about its steering axis'),
    ),
    # the body's centre of mass (x + b cos θ, y + b sin θ), the front axle turning at θ' + φ'
    kinetic='m/2*(x_dot**2 + y_dot**2) + m*b*theta_dot*(y_dot*cos(theta) - x_dot*sin(theta))'
            ' + (I + m*b**2)/2*theta_dot**2 + J/2*(theta_dot + phi_dot)**2',
    constraints=('y_dot*cos(theta) - x_dot*sin(theta)',  # the rear axle does not slip
                 # nor the front one: its midpoint (x + l cos θ, y + l sin θ) moves along θ + φ
                 'y_dot*cos(theta + phi) - x_dot*sin(theta + phi) + l*theta_dot*cos(phi)'),
    speeds=(('v', 'x_dot*cos(theta) + y_dot*sin(theta)'), ('phi_dot', 'phi_dot')),
    # the drive force at the rear axle along the heading; the steering torque between the
    # body and the front axle (its power τ (θ' + φ') − τ θ')
    inputs=(('drive', 'x_dot*cos(theta) + y_dot*sin(theta)'), ('steering', 'phi_dot')),
)

ALL = (VERTICAL_DISK, CHAPLYGIN_SLEIGH, CART_PENDULUM, ROLLER_RACER, UNICYCLE_ROTOR,
       FALLING_DISK, KNIFE_EDGE, HEISENBERG,
       CAR)

# The systems whose variational (vakonomic) equations are generated too
# (nh_sim.mechanics.vakonomic): the declaration and its multipliers (state name, sign σ of
# L_C = L + Σ σ ν A q'), as the text writes them.
VAKONOMIC = (
    (VERTICAL_DISK, (('mu_1', 1), ('mu_2', 1))),  # §1.4: L + μ1 (x' − R θ' cos φ) + μ2 (...)
    (KNIFE_EDGE, (('lambda', -1),)),  # §1.6: L_C = L − λ (x' sin φ − y' cos φ)
)

_BALL_MASS, _BALL_RADIUS = 1.0, 0.1

ROLLING_BALL = AttitudeDeclaration(
    name='rolling_ball',
    title='The rolling (Chaplygin) ball on a plate turning at Ω̃ (Bloch §1.9): '
          '(1.9.6)–(1.9.17)',
    coordinates=('x', 'y'),  # the centre, in the inertial frame
    attitudes=(Attitude(),),  # P body to space: q_w..q_z, R_ij; Ω body, ω = R Ω spatial
    parameters=(
        Parameter('mass', 'm', _BALL_MASS, 1e-6, 1e6, 'kg', 'mass of the ball'),
        Parameter('radius', 'a', _BALL_RADIUS, 1e-6, 1e3, 'm', 'radius of the ball'),
        *(Parameter(f'inertia{i}', f'J{i}', 0.4 * _BALL_MASS * _BALL_RADIUS**2, 1e-12, 1e9,
                    'kg m^2', f'principal moment {i} about the centre (body axis {i})')
          for i in (1, 2, 3)),
        Parameter('plate_rate', 'Omega_plate', 0.0, -1e3, 1e3, 'rad/s',
                  'rate of the plate turning about the vertical through the origin'),
    ),
    # (1.9.14), the centre of mass at the centre; the body frame is principal
    kinetic='m/2*(x_dot**2 + y_dot**2) + (J1*Omega1**2 + J2*Omega2**2 + J3*Omega3**2)/2',
    # (1.9.15): the contact point r − a e₃ moves with the plate, ṙ + ω × (−a e₃) = Ω̃ e₃ × r
    constraints=('x_dot - a*omega2 + Omega_plate*y', 'y_dot + a*omega1 - Omega_plate*x'),
    speeds=(('Omega1', 'Omega1'), ('Omega2', 'Omega2'), ('Omega3', 'Omega3')),
    inputs=(('force_x', 'x_dot'), ('force_y', 'y_dot')),  # u₁, u₂ at the centre
    fused=('rk4', 'dopri5', 'dop853'),  # DOP853: its default integrator
)

SATELLITE = AttitudeDeclaration(
    name='satellite',
    title='The rigid body with a rotor (Bloch §1.9): (1.9.24)–(1.9.25)',
    coordinates=('alpha',),  # the rotor's angle relative to the carrier
    attitudes=(Attitude(),),  # the carrier: P body to inertial, Ω its body rates
    parameters=(
        *(Parameter(f'inertia{i}', f'I{i}', float(4 - i), 1e-9, 1e9, 'kg m^2',
                    f'principal moment {i} of the carrier') for i in (1, 2, 3)),
        Parameter('rotor_inertia12', 'J12', 0.1, 0.0, 1e9, 'kg m^2',
                  'moment of the rotor about a transverse axis (J1 = J2)'),
        Parameter('rotor_inertia3', 'J3', 0.2, 1e-12, 1e9, 'kg m^2',
                  'moment of the rotor about its spin axis, axis 3'),
    ),
    # (1.9.24), λ_i = I_i + J_i
    kinetic='((I1 + J12)*Omega1**2 + (I2 + J12)*Omega2**2 + I3*Omega3**2'
            ' + J3*(Omega3 + alpha_dot)**2)/2',
    speeds=(('Omega1', 'Omega1'), ('Omega2', 'Omega2'), ('Omega3', 'Omega3'),
            ('alpha_dot', 'alpha_dot')),
    inputs=(('rotor', 'alpha_dot'),),  # the torque of the carrier on the rotor
    order=('q_w', 'q_x', 'q_y', 'q_z', 'Omega1', 'Omega2', 'Omega3', 'alpha', 'alpha_dot'),
)

ALL += (ROLLING_BALL, SATELLITE)

RIGID_BODY = AttitudeDeclaration(
    name='rigid_body',
    title='The free rigid body on SO(3) (Bloch §1.10): (1.10.2)–(1.10.3), Euler–Poincaré',
    coordinates=(),
    attitudes=(Attitude(),),  # Q body to space: q_w..q_z, R_ij; Ω body (no constraints)
    parameters=tuple(
        Parameter(f'lambda{i}', f'Lambda{i}', float(i), -1e9, 1e9, 'kg m^2',
                  f'Λ_{i} of J(Ω) = ΛΩ + ΩΛ (I_1 = Λ_2 + Λ_3, I_2 = Λ_3 + Λ_1, '
                  'I_3 = Λ_1 + Λ_2)') for i in (1, 2, 3)),
    # (1.10.3) for n = 3: l(Ω) = ½⟨Ω, J(Ω)⟩ = ½ Σ I_i Ω_i² with hat(Ω) the skew matrix Ω
    kinetic='((Lambda2 + Lambda3)*Omega1**2 + (Lambda3 + Lambda1)*Omega2**2'
            ' + (Lambda1 + Lambda2)*Omega3**2)/2',
    speeds=(('Omega1', 'Omega1'), ('Omega2', 'Omega2'), ('Omega3', 'Omega3')),
)

# The rattleback of Kane and Levinson (1982), "Realistic mathematical modeling of the
# rattleback", Int. J. Non-Linear Mech. 17, 175–186 (also Garcia and Hubbard 1988, Table 1)
RATTLEBACK_SEMI_AXES = (0.20, 0.03, 0.02)  # m
RATTLEBACK_COM_OFFSET = 0.01  # m: G below the ellipsoid's centre
RATTLEBACK_INERTIA_PER_MASS = (2e-4, 16e-4, 17e-4)  # m^2: A, B, C
RATTLEBACK_PRODUCT_PER_MASS = -0.2e-4  # m^2: D


def _rattleback(name: str, surface: str, geometry, contact) -> AttitudeDeclaration:
    """The rattleback (§1.12) on a convex ``surface``: its ``geometry`` parameters and
    the contact point r(γ) = (r1, r2, r3) (``contact``, body frame, from G) of the
    point of the surface whose outward normal is −γ, γ = Rᵀ e₃ the upward vertical in
    the body frame (the third row of R)."""
    return AttitudeDeclaration(
        name=name,
        title=f'The rattleback on {surface} (Bloch §1.12): rolling without slipping',
        coordinates=('x', 'y'),  # G on the plane; its height is the contact's (below)
        attitudes=(Attitude(body=('omega_1', 'omega_2', 'omega_3'),
                            spatial=('omega_x', 'omega_y', 'omega_z')),),
        parameters=(
            Parameter('mass', 'm', 1.0, 1e-6, 1e6, 'kg', 'mass'),
            *(Parameter(f'inertia_per_mass{i}', s, v, 1e-12, 1e6, 'm^2',
                        f'moment of inertia about G along the geometric axis {i}, per unit '
                        'mass') for i, s, v in zip((1, 2, 3), 'ABC',
                                                   RATTLEBACK_INERTIA_PER_MASS)),
            Parameter('product_per_mass', 'D', RATTLEBACK_PRODUCT_PER_MASS, -1e6, 1e6, 'm^2',
                      'the product of inertia I_12 / m in the a-b plane'),
            Parameter('gravity', 'g', 9.81, 0.0, 1e3, 'm/s^2', 'gravitational acceleration'),
            *geometry,
        ),
        definitions=(
            ('gamma1', 'R_31'), ('gamma2', 'R_32'), ('gamma3', 'R_33'),
            *contact,
            # v_G = r × Ω (body frame): the material point at the contact is at rest
            ('v1', 'r2*omega_3 - r3*omega_2'), ('v2', 'r3*omega_1 - r1*omega_3'),
            ('v3', 'r1*omega_2 - r2*omega_1'),
            # z_G = −γ·r, and its rate γ·(r × Ω) (γ' = γ × Ω; γ·∂r/∂γ = 0 on the surface)
            ('height', '-(gamma1*r1 + gamma2*r2 + gamma3*r3)'),
            ('climb', 'gamma1*v1 + gamma2*v2 + gamma3*v3'),
        ),
        kept=('r1', 'r2', 'r3'),
        reported=('r1', 'r2', 'r3', 'height', 'v1', 'v2', 'v3'),
        # L = ½ ωᵀ I ω + ½ m |v_G|² − m g z_G, I = m [[A, D, 0], [D, B, 0], [0, 0, C]]
        kinetic='m/2*(x_dot**2 + y_dot**2 + climb**2)'
                ' + m/2*(A*omega_1**2 + 2*D*omega_1*omega_2 + B*omega_2**2 + C*omega_3**2)',
        potential='m*g*height',
        # (rolling): the horizontal part of v_G = R (r × Ω); its vertical part is climb
        constraints=('x_dot - (R_11*v1 + R_12*v2 + R_13*v3)',
                     'y_dot - (R_21*v1 + R_22*v2 + R_23*v3)'),
        speeds=(('omega_1', 'omega_1'), ('omega_2', 'omega_2'), ('omega_3', 'omega_3')),
        order=('q_w', 'q_x', 'q_y', 'q_z', 'omega_1', 'omega_2', 'omega_3', 'x', 'y'),
        # the fused DOP853 pair (the default integrator: compiled, bitwise the interpreted
        # one); the generic RK4 and 5(4) pair over the generated rates are faster here
        # interpreted than fused ones (bench/README.md, "stepping": 18.9 against 22.5 us)
        fused=('dop853',),
    )


RATTLEBACK = _rattleback(
    'rattleback', 'an ellipsoid',
    geometry=(*(Parameter(f'semi_axis{i}', s, v, 1e-6, 1e3, 'm',
                          f'semi-axis of the ellipsoid along the body axis {i}')
                for i, s, v in zip((1, 2, 3), 'abc', RATTLEBACK_SEMI_AXES)),
              Parameter('com_offset', 'h', RATTLEBACK_COM_OFFSET, -1e3, 1e3, 'm',
                        'the ellipsoid centre lies h above the centre of mass')),
    # r = (0, 0, h) − G γ/√(γᵀ G γ), G = diag(a², b², c²)
    contact=(('support', 'sqrt(a**2*gamma1**2 + b**2*gamma2**2 + c**2*gamma3**2)'),
             ('r1', '-a**2*gamma1/support'), ('r2', '-b**2*gamma2/support'),
             ('r3', 'h - c**2*gamma3/support')))

RATTLEBACK_PARABOLOID = _rattleback(
    'rattleback_paraboloid', 'a paraboloid',
    geometry=(*(Parameter(f'curvature{i}', s, RATTLEBACK_SEMI_AXES[2] / v**2, 1e-6, 1e6,
                          '1/m', f'curvature of the surface at its vertex along the body '
                          f'axis {i}') for i, s, v in zip((1, 2), ('kappa1', 'kappa2'),
                                                          RATTLEBACK_SEMI_AXES)),
              Parameter('vertex_depth', 'd', RATTLEBACK_SEMI_AXES[2] - RATTLEBACK_COM_OFFSET,
                        0.0, 1e3, 'm', 'the vertex of the paraboloid lies d below the centre '
                        'of mass')),
    # z = −d + ½(κ1 x² + κ2 y²): the outward normal (κ1 x, κ2 y, −1) along −γ
    contact=(('r1', '-gamma1/(kappa1*gamma3)'), ('r2', '-gamma2/(kappa2*gamma3)'),
             ('r3', '-d + (kappa1*r1**2 + kappa2*r2**2)/2')))

ALL += (RATTLEBACK, RATTLEBACK_PARABOLOID)

TODA_SIZES = range(2, 9)  # the lattices with a generated module: particles = 2 … 8


def toda(particles: int) -> Declaration:
    """The nonperiodic Toda lattice of ``particles`` (Bloch §1.13, (1.13.1)): unit masses
    at x_1 … x_n, L = ½ Σ x_k'² − Σ exp(x_k − x_{k+1}), the speeds y_k = x_k'."""
    k = range(1, particles + 1)
    return Declaration(
        name=f'toda_{particles}',
        title=f'The Toda lattice of {particles} particles (Bloch §1.13): (1.13.1)',
        coordinates=tuple(f'x_{i}' for i in k),
        parameters=(),
        kinetic=' + '.join(f'x_{i}_dot**2/2' for i in k),
        potential=' + '.join(f'exp(x_{i} - x_{i + 1})' for i in k[:-1]),
        speeds=tuple((f'y_{i}', f'x_{i}_dot') for i in k),
    )


TODA = tuple(toda(n) for n in TODA_SIZES)

ALL += (RIGID_BODY, *TODA)

# The Whipple bicycle of Meijaard, Papadopoulos, Ruina & Schwab (2007), "Linearized
# dynamics equations for the balance and steer of a bicycle: a benchmark and review",
# Proc. R. Soc. A 463, 1955–1982: four rigid bodies, the parameters of their Table 1
# (the benchmark bicycle as defaults) and their axes: x forward, y to the right, z down;
# the positions are those of the upright reference configuration, from the rear contact.


def _bicycle_parameter(name, symbol, default, meaning, unit='m', low=-1e3, high=1e3):
    return Parameter(name, symbol, default, low, high, unit, meaning)


def _wheel(which, letter, radius, mass, inertia):
    """A wheel's radius r, mass m and moments (about a diameter, about its axle)."""
    return (
        _bicycle_parameter(f'{which}_wheel_radius', f'r{letter}', radius,
                           f'{which} wheel radius'),
        Parameter(f'{which}_wheel_mass', f'm{letter}', mass, -1e6, 1e6, 'kg',
                  f'{which} wheel mass', ' (a mass that is not positive is refused)'),
        *(Parameter(f'{which}_wheel_inertia_{axes}', f'I{letter}{axes}', value, -1e6, 1e6,
                    'kg m^2', f'{which} wheel moment of inertia about {what}')
          for axes, value, what in zip(('xx', 'yy'), inertia, ('a diameter', 'its axle'))))


def _frame(which, letter, what, com, mass, inertia):
    """A frame's mass centre (x, z), mass and inertia (xx, yy, zz, xz) about its mass
    centre, the products as the inertia matrix's entries."""
    return (
        *(_bicycle_parameter(f'{which}_frame_com_{axis}', f'{axis}{letter}', value,
                             f'{what} mass centre, {where}')
          for axis, value, where in zip('xz', com, ('ahead of the rear contact',
                                                     'below the ground (negative: above)'))),
        Parameter(f'{which}_frame_mass', f'm{letter}', mass, -1e6, 1e6, 'kg',
                  f'{what} mass', ' (a mass that is not positive is refused)'),
        *(Parameter(f'{which}_frame_inertia_{axes}', f'I{letter}{axes}', value, -1e6, 1e6,
                    'kg m^2', f'{what} inertia about its mass centre',
                    ' (an inertia that is not one of a body is refused)')
          for axes, value in zip(('xx', 'yy', 'zz', 'xz'), inertia)))


WHIPPLE_BICYCLE = BodiesDeclaration(
    name='whipple_bicycle',
    title='The Whipple bicycle (Meijaard, Papadopoulos, Ruina & Schwab 2007): four bodies, '
          'knife-edge wheels rolling without slip',
    # the rear contact (x, y); the rear frame's yaw ψ, roll φ, pitch θ; the steer δ about
    # the steer axis; the wheels' rotations relative to the frames they turn in, positive
    # rolling forwards (the paper's θR, θF negated: they turn about −y, y pointing right)
    coordinates=('x', 'y', 'yaw', 'roll', 'pitch', 'steer', 'rear_wheel', 'front_wheel'),
    parameters=(
        _bicycle_parameter('wheelbase', 'w', 1.02, 'wheelbase'),
        _bicycle_parameter('trail', 'c', 0.08, 'trail: the steer axis meets the ground c '
                           'ahead of the front contact'),
        _bicycle_parameter('steer_axis_tilt', 'lam', math.pi / 10, 'λ, steer axis tilt from '
                           'the vertical, its top backwards', unit='rad', low=-0.5 * math.pi,
                           high=0.5 * math.pi),
        _bicycle_parameter('gravity', 'g', 9.81, 'gravitational acceleration', 'm/s^2',
                           low=0.0),
        *_wheel('rear', 'R', 0.3, 2.0, (0.0603, 0.12)),
        *_frame('rear', 'B', 'rear frame and rider', (0.3, -0.9), 85.0, (9.2, 11.0, 2.8, 2.4)),
        *_frame('front', 'H', 'front frame (fork and handlebar)', (0.9, -0.7), 4.0,
                (0.05892, 0.06, 0.00708, -0.00756)),
        *_wheel('front', 'F', 0.35, 3.0, (0.1405, 0.28)),
    ),
    frames=(
        Frame('leaned', GROUND, (('z', 'yaw'), ('x', 'roll'))),
        Frame('rear_frame', 'leaned', (('y', 'pitch'),)),
        Frame('rear_wheel', 'rear_frame', (('y', '-rear_wheel'),)),
        # about the steer axis, down and forwards: at δ = 0 the front frame is the rear's
        Frame('front_frame', 'rear_frame', ((('sin(lam)', '0', 'cos(lam)'), 'steer'),)),
        Frame('front_wheel', 'front_frame', (('y', '-front_wheel'),)),
    ),
    points=(
        Point('rear_contact', ORIGIN, ('x', 'y', '0'), GROUND),
        Point('rear_centre', 'rear_contact', ('0', '0', '-rR'), 'leaned'),
        Point('rear_frame_com', 'rear_centre', ('xB', '0', 'zB + rR'), 'rear_frame'),
        # where the steer axis meets the ground in the reference configuration
        Point('steer_axis', 'rear_centre', ('w + c', '0', 'rR'), 'rear_frame'),
        Point('front_centre', 'steer_axis', ('-c', '0', '-rF'), 'front_frame'),
        Point('front_frame_com', 'steer_axis', ('xH - w - c', '0', 'zH'), 'front_frame'),
    ),
    bodies=(
        Body('rear_wheel', 'rear_wheel', 'rear_centre', 'mR',
             ('IRxx', 'IRyy', 'IRxx', '0', '0', '0'), inertia_frame='rear_frame'),
        Body('rear_frame', 'rear_frame', 'rear_frame_com', 'mB',
             ('IBxx', 'IByy', 'IBzz', '0', '0', 'IBxz')),
        Body('front_frame', 'front_frame', 'front_frame_com', 'mH',
             ('IHxx', 'IHyy', 'IHzz', '0', '0', 'IHxz')),
        Body('front_wheel', 'front_wheel', 'front_centre', 'mF',
             ('IFxx', 'IFyy', 'IFxx', '0', '0', '0'), inertia_frame='front_frame'),
    ),
    gravity=('0', '0', 'g'),
    wheels=(Wheel('rear_wheel', 'rear_centre', 'y', 'rR'),
            Wheel('front_wheel', 'front_centre', 'y', 'rF', dependent='pitch')),
    speeds=(('roll_rate', 'roll_dot'), ('steer_rate', 'steer_dot'),
            ('rear_wheel_rate', 'rear_wheel_dot')),
    # the paper's f = (Tφ, Tδ): a lean torque on the rear frame about the roll axis, the
    # steer torque between the frames; and the pedalling torque on the rear wheel
    inputs=(('lean', 'roll_dot'), ('steer', 'steer_dot'), ('pedal', 'rear_wheel_dot')),
    # upright straight running at the forward speed v = rR θR' (§2 of the paper: −θR' rR)
    steady=(Steady('upright', 'v', (('rear_wheel', 'v/rR'),), ('roll', 'steer')),),
)

# The declarations of bodies (their steady motions' linearisations are generated)
BODIES = (WHIPPLE_BICYCLE,)
