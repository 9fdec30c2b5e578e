# The Whipple bicycle (Meijaard, Papadopoulos, Ruina & Schwab 2007) declared as a system
# file: four rigid bodies, knife-edge wheels rolling without slip, the pitch fixed by the
# front wheel touching the ground. The same declaration as bicycle_sim's
# (nh_sim.mechanics.systems.WHIPPLE_BICYCLE; test/test_system_file_bodies.py checks that
# the equations are equal at random states). Axes as the paper's: x forwards, y to the
# right, z down; the benchmark bicycle of its Table 1.
#   declared_sim --ros-args -p system_file:=whipple_bicycle.yaml
name: whipple_bicycle
title: The Whipple bicycle (Meijaard et al. 2007), declared in a system file
# the rear contact (x, y); the rear frame's yaw, roll and pitch; the steer about the steer
# axis; the wheels' rotations relative to the frames they turn in, positive rolling forwards
coordinates: [x, y, yaw, roll, pitch, steer, rear_wheel, front_wheel]
parameters:                          # run-time name: symbol, default, range, SI unit
  wheelbase: {symbol: w, default: 1.02, range: [0.0, 10.0], unit: m, meaning: wheelbase}
  trail: {symbol: c, default: 0.08, range: [-1.0, 1.0], unit: m,
          meaning: 'trail: the steer axis meets the ground c ahead of the front contact'}
  steer_axis_tilt: {symbol: lam, default: 0.3141592653589793, range: [-1.5, 1.5], unit: rad,
                    meaning: 'λ, steer axis tilt from the vertical, its top backwards'}
  gravity: {symbol: g, default: 9.81, range: [0.0, 100.0], unit: m/s^2,
            meaning: gravitational acceleration}
  rear_wheel_radius: {symbol: rR, default: 0.3, range: [0.01, 10.0], unit: m,
                      meaning: rear wheel radius}
  rear_wheel_mass: {symbol: mR, default: 2.0, range: [0.0, 1.0e4], unit: kg,
                    meaning: rear wheel mass}
  rear_wheel_inertia_xx: {symbol: IRxx, default: 0.0603, range: [0.0, 1.0e4], unit: kg m^2,
                          meaning: rear wheel moment of inertia about a diameter}
  rear_wheel_inertia_yy: {symbol: IRyy, default: 0.12, range: [0.0, 1.0e4], unit: kg m^2,
                          meaning: rear wheel moment of inertia about its axle}
  rear_frame_com_x: {symbol: xB, default: 0.3, range: [-10.0, 10.0], unit: m,
                     meaning: 'rear frame and rider mass centre, ahead of the rear contact'}
  rear_frame_com_z: {symbol: zB, default: -0.9, range: [-10.0, 10.0], unit: m,
                     meaning: 'rear frame and rider mass centre, below the ground'}
  rear_frame_mass: {symbol: mB, default: 85.0, range: [0.0, 1.0e4], unit: kg,
                    meaning: rear frame and rider mass}
  rear_frame_inertia_xx: {symbol: IBxx, default: 9.2, range: [-1.0e4, 1.0e4], unit: kg m^2,
                          meaning: rear frame and rider inertia about its mass centre}
  rear_frame_inertia_yy: {symbol: IByy, default: 11.0, range: [-1.0e4, 1.0e4], unit: kg m^2,
                          meaning: rear frame and rider inertia about its mass centre}
  rear_frame_inertia_zz: {symbol: IBzz, default: 2.8, range: [-1.0e4, 1.0e4], unit: kg m^2,
                          meaning: rear frame and rider inertia about its mass centre}
  rear_frame_inertia_xz: {symbol: IBxz, default: 2.4, range: [-1.0e4, 1.0e4], unit: kg m^2,
                          meaning: rear frame and rider inertia about its mass centre}
  front_frame_com_x: {symbol: xH, default: 0.9, range: [-10.0, 10.0], unit: m,
                      meaning: 'front frame (fork and handlebar) mass centre, ahead of the rear contact'}
  front_frame_com_z: {symbol: zH, default: -0.7, range: [-10.0, 10.0], unit: m,
                      meaning: 'front frame mass centre, below the ground'}
  front_frame_mass: {symbol: mH, default: 4.0, range: [0.0, 1.0e4], unit: kg,
                     meaning: front frame mass}
  front_frame_inertia_xx: {symbol: IHxx, default: 0.05892, range: [-1.0e4, 1.0e4], unit: kg m^2,
                           meaning: front frame inertia about its mass centre}
  front_frame_inertia_yy: {symbol: IHyy, default: 0.06, range: [-1.0e4, 1.0e4], unit: kg m^2,
                           meaning: front frame inertia about its mass centre}
  front_frame_inertia_zz: {symbol: IHzz, default: 0.00708, range: [-1.0e4, 1.0e4], unit: kg m^2,
                           meaning: front frame inertia about its mass centre}
  front_frame_inertia_xz: {symbol: IHxz, default: -0.00756, range: [-1.0e4, 1.0e4], unit: kg m^2,
                           meaning: front frame inertia about its mass centre}
  front_wheel_radius: {symbol: rF, default: 0.35, range: [0.01, 10.0], unit: m,
                       meaning: front wheel radius}
  front_wheel_mass: {symbol: mF, default: 3.0, range: [0.0, 1.0e4], unit: kg,
                     meaning: front wheel mass}
  front_wheel_inertia_xx: {symbol: IFxx, default: 0.1405, range: [0.0, 1.0e4], unit: kg m^2,
                           meaning: front wheel moment of inertia about a diameter}
  front_wheel_inertia_yy: {symbol: IFyy, default: 0.28, range: [0.0, 1.0e4], unit: kg m^2,
                           meaning: front wheel moment of inertia about its axle}
gravity: [0, 0, g]                   # ground components (z down); the ground is z = 0
frames:                              # parent turned by rotations [axis, angle], in order
  leaned: {parent: ground, rotations: [[z, yaw], [x, roll]]}
  rear_frame: {parent: leaned, rotations: [[y, pitch]]}
  rear_wheel: {parent: rear_frame, rotations: [[y, -rear_wheel]]}
  # about the steer axis, down and forwards: at steer 0 the front frame is the rear's
  front_frame: {parent: rear_frame, rotations: [[[sin(lam), 0, cos(lam)], steer]]}
  front_wheel: {parent: front_frame, rotations: [[y, -front_wheel]]}
points:                              # base + offset, its components along frame's axes
  rear_contact: {base: origin, offset: [x, y, 0], frame: ground}
  rear_centre: {base: rear_contact, offset: [0, 0, -rR], frame: leaned}
  rear_frame_com: {base: rear_centre, offset: [xB, 0, zB + rR], frame: rear_frame}
  # where the steer axis meets the ground in the reference configuration
  steer_axis: {base: rear_centre, offset: [w + c, 0, rR], frame: rear_frame}
  front_centre: {base: steer_axis, offset: [-c, 0, -rF], frame: front_frame}
  front_frame_com: {base: steer_axis, offset: [xH - w - c, 0, zH], frame: front_frame}
bodies:                              # inertia [xx, yy, zz, xy, yz, zx] about the mass centre
  rear_wheel: {frame: rear_wheel, mass_centre: rear_centre, mass: mR,
               inertia: [IRxx, IRyy, IRxx, 0, 0, 0], inertia_frame: rear_frame}
  rear_frame: {frame: rear_frame, mass_centre: rear_frame_com, mass: mB,
               inertia: [IBxx, IByy, IBzz, 0, 0, IBxz]}
  front_frame: {frame: front_frame, mass_centre: front_frame_com, mass: mH,
                inertia: [IHxx, IHyy, IHzz, 0, 0, IHxz]}
  front_wheel: {frame: front_wheel, mass_centre: front_centre, mass: mF,
                inertia: [IFxx, IFyy, IFxx, 0, 0, 0], inertia_frame: front_frame}
wheels:                              # knife edges rolling without slip on the ground
  - {body: rear_wheel, centre: rear_centre, axle: y, radius: rR}
  - {body: front_wheel, centre: front_centre, axle: y, radius: rF, dependent: pitch}
speeds:                              # the state's speeds: rates of the free coordinates
  roll_rate: roll_dot
  steer_rate: steer_dot
  rear_wheel_rate: rear_wheel_dot
inputs:                              # the paper's lean and steer torques; the pedal
  lean: roll_dot
  steer: steer_dot
  pedal: rear_wheel_dot
steady:                              # upright straight running at the forward speed v
  upright: {speed: v, rates: {rear_wheel: v/rR}, perturbed: [roll, steer]}
odometry: {x: x, y: -y, yaw: -yaw}   # the rear contact and the heading, REP-103 (z up: the
                                     # paper's y and yaw negated, as bicycle_sim's)
joints: {steer: steer, rear_wheel: rear_wheel, front_wheel: front_wheel, roll: roll,
         pitch: pitch}
