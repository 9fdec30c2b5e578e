"""The Whipple bicycle compiled (nh_sim.compiled, issue 29's route): the generated
closures, the pitch's Newton iteration and the evaluation of the rates
(nh_sim.models.multibody.rates_function) compiled by numba from the same source that
runs interpreted give the same numbers. Skipped without numba (the ``fast`` extra).

Oracles: the compiled pitch is bitwise the interpreted one (the same arithmetic, in
``math``); the compiled rates equal the interpreted ones to 1e-12 relative (they differ
in the last bit at some states: numba's linear algebra is scipy's LAPACK and BLAS,
numpy's its own).
"""

import numpy as np
import pytest

from nh_sim.compiled import compilable, compiled
from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.bicycle_pitch import newton

numba = pytest.importorskip('numba')


@pytest.fixture(scope='module')
def bicycle():
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv('NH_SIM_COMPILE', '1')
        model = WhippleBicycle()
        rates = model.compiled_rates()
        pitch = compiled(compilable(newton(compiled(compilable(model._pitch._constraint)))))
        yield model, rates, pitch


def test_the_compiled_pitch_is_bitwise_the_interpreted_one(bicycle):
    model, _, pitch = bicycle
    assert isinstance(pitch, numba.core.registry.CPUDispatcher)
    rng = np.random.default_rng(4)
    for roll, steer, guess in rng.uniform(-0.6, 0.6, (200, 3)):
        assert pitch(roll, steer, guess) == model._pitch.pitch(roll, steer, guess)
    for step in (pitch, model._pitch.pitch):  # the wheel flat on the ground: no contact point
        with pytest.raises(ZeroDivisionError):
            step(np.pi / 2, 0.0, 0.0)


def test_the_compiled_rates_are_the_interpreted_ones(bicycle):
    """At 50 random states and inputs: to 1e-12 relative, most bitwise."""
    model, rates, _ = bicycle
    assert isinstance(rates, numba.core.registry.CPUDispatcher)
    rng = np.random.default_rng(5)
    worst, same = 0.0, 0
    for _ in range(50):
        x = rng.uniform(-0.5, 0.5, 11)
        x[10] = rng.uniform(5.0, 30.0)
        u = rng.uniform(-1.0, 1.0, 3)
        a, b = rates(x, u), np.array(model.rates(x, u))
        same += bool(np.array_equal(a, b))
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))))
    print(f'compiled against interpreted: {same} of 50 states bitwise, the rest within '
          f'{worst:.1e} relative')
    assert worst <= 1e-12 and same >= 10
