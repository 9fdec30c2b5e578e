"""Steady motions of a bodies file linearised at the defaults (nh_sim.mechanics.steady).

Oracles: the bicycle file's upright motion gives the generated benchmark matrices (the
paper's printed M, C1, K0, K2: test_bicycle_linear) to 1e-12 and its weave and capsize
speeds to 1e-9; the rolling disk's upright rolling (the disk of Bloch §1.5 declared as
one body on one wheel) has the eigenvalues of falling_disk_sim's rates (the text's
Lagrangian and constraints) linearised by central differences, and a uniform disk
rolls upright stably exactly above v² = g R / 3, the classical critical speed.
"""

import math

import numpy as np
import pytest

from nh_sim.mechanics import steady
from nh_sim.mechanics.yaml_system import load
from nh_sim.models import FallingDisk
from nh_sim.models.bicycle_linear import LinearBicycle
from rosutil import REPO
from test_system_file_bodies import DISK_FILE

DISK = DISK_FILE + 'steady:\n  rolling: {speed: v, rates: {psi: v/R}, perturbed: [theta, phi]}\n'


def test_the_bicycle_file_is_the_benchmark_linearised():
    d = load(REPO / 'systems' / 'whipple_bicycle.yaml').declaration
    ours, paper = steady.linear_at_defaults(d, d.steady[0]), LinearBicycle()
    for name in ('M', 'C1', 'K0', 'K2'):
        np.testing.assert_allclose(getattr(ours, name), getattr(paper, name), rtol=1e-12,
                                   atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(ours.F[:, :2], paper.F)
    weave, capsize = ours.sign_changes(np.linspace(0.01, 10.0, 200), xtol=1e-14)
    assert (weave, capsize) == pytest.approx(paper.self_stable(), abs=1e-9)


@pytest.fixture(scope='module')
def disk(tmp_path_factory):
    path = tmp_path_factory.mktemp('steady') / 'disk.yaml'
    path.write_text(DISK)
    d = load(path).declaration
    return steady.linear_at_defaults(d, d.steady[0]), {p.name: p.default for p in d.parameters}


def rolling_jacobian_eigenvalues(values, v, h=1e-6):
    """The eigenvalues of falling_disk_sim's rates linearised at upright rolling at speed
    v, by central differences; the directions that do not move (x, y, the heading, the
    wheel angle: ignorable) dropped with their zero eigenvalues."""
    model = FallingDisk(**values)
    x0 = np.zeros(len(model.state_names))
    x0[model.state_names.index('psi_dot')] = v / values['radius']
    u = np.zeros(len(model.input_names))
    columns = []
    for i in range(len(x0)):
        step = np.zeros_like(x0)
        step[i] = h
        columns.append((np.array(model.rates(x0 + step, u)) - np.array(model.rates(x0 - step, u)))
                       / (2 * h))
    eigenvalues = np.linalg.eigvals(np.array(columns).T)
    return np.sort_complex(eigenvalues[abs(eigenvalues) > 1e-6])


@pytest.mark.parametrize('v', [0.4, 2.0])
def test_the_rolling_disk_has_falling_disk_sims_eigenvalues(disk, v):
    linear, values = disk
    ours = linear.eigenvalues(v)
    ours = np.sort_complex(ours[abs(ours) > 1e-6])
    theirs = rolling_jacobian_eigenvalues(values, v)
    print(f'v = {v}: {ours} against {theirs}')
    np.testing.assert_allclose(ours, theirs, rtol=1e-6, atol=1e-6)


def test_a_uniform_disk_rolls_upright_stably_above_the_critical_speed(disk):
    """I = m R²/2 and J = m R²/4 at the file's defaults: v² > g R / 3."""
    linear, values = disk
    m, r = values['mass'], values['radius']
    assert (values['inertia_axle'], values['inertia_diameter']) == \
        pytest.approx((m * r * r / 2, m * r * r / 4))
    critical = math.sqrt(values['gravity'] * r / 3)
    below, above = (max(linear.eigenvalues(f * critical).real) for f in (0.99, 1.01))
    print(f'critical {critical:.6f} m/s: largest real part {below:.2e} below, {above:.2e} above')
    assert below > 1e-2 and abs(above) < 1e-9


def test_a_file_without_a_steady_motion_is_refused_in_one_line(tmp_path, capsys):
    path = tmp_path / 'disk.yaml'
    path.write_text(DISK_FILE)
    assert steady.main([str(path)]) == 2
    error = capsys.readouterr().err
    assert 'no steady motion declared' in error and error.count('\n') == 1
