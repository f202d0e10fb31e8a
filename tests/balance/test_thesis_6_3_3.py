"""Thesis 6.3.3 on the G1: MCB against MCB+ on a CoM sinusoid along y (1/3 Hz, 0 -> A -> 0).

The thesis (TORO): at A = 6 cm the MCB overshoots by 2.5 cm and MCB+ stays under 0.7 cm with
12-14 % less contact-wrench and 50-59 % less CoP excitation; at 8 cm the MCB's left foot reaches
f_min, both CoPs their edges and TORO falls, while MCB+ holds with a 0.9 cm error. On the G1
(feet f_min 50 N scaled by mass, 21.8 N; ramps of 5 s as the thesis's, the hold shortened from
10 s to 1 s, the 8 cm runs stopped 0.5 s after the hold, where the MCB has failed):
- A = 6 cm: MCB+'s largest horizontal CoM error is under 1 cm and under 0.4 times the MCB's
  (measured 0.25 against 0.76 cm), its normal forces and CoPs vary less on both feet;
- A = 8 cm: the MCB lifts a foot off (simulated normal force under half of f_min) and gives up
  the CoM wrench (|delta_c| > 5 N), while MCB+ keeps both feet at f_min or above (2 N
  tolerance on the simulated contact) with |delta_c| under 2 N and a CoM error under 1 cm.
(`mcb` is MCB+ without F_ff and tau_ff: both damp v - v_d. Regulating to the moving point alone,
v_d = 0, gives the 2.5 cm that the issue reports for today's MCB: asserted in [2, 3] cm, and
MCB+'s error under 0.2 times it.)
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes import Scene
from scenes.g1_samples import G1_MASS, SCALE, feet
from tests.balance.com_sinusoid import com_sinusoid

FMIN = 50.0 * SCALE  # TORO's 50 N foot f_min scaled to the G1's mass
RAMP, HOLD = 5.0, 1.0


def _run(amplitude: float, controller: str, duration: float, *, derivatives: bool = True):
    scene = Scene(name="g1-com-sinusoid", contacts=feet(fmin=FMIN, friction=0.5657),
                  mass=G1_MASS, com=(0.0, 0.0, 0.66), robot="g1")
    prepared = prepare_validation(scene, ValidationSettings(controller=controller))
    ctl = prepared.controller
    schedule = com_sinusoid(ctl.com_target.copy(), amplitude, RAMP, HOLD,
                            derivatives=derivatives)
    return run(prepared.world, ctl, duration=duration, schedule=schedule)


@pytest.fixture(scope="module")
def six_cm():
    """A = 6 cm, the whole envelope 5/1/5 s: {controller: trajectory}; "regulation": the MCB
    given the moving position only."""
    runs = {name: _run(0.06, name, 2 * RAMP + HOLD) for name in ("mcb", "mcb+")}
    runs["regulation"] = _run(0.06, "mcb", 2 * RAMP + HOLD, derivatives=False)
    return runs


@pytest.fixture(scope="module")
def eight_cm():
    """A = 8 cm until 0.5 s after the hold: {controller: trajectory}."""
    return {name: _run(0.08, name, RAMP + HOLD + 0.5) for name in ("mcb", "mcb+")}


def _com_error(trajectory) -> float:
    return float(np.linalg.norm((trajectory.com - trajectory.com_target)[:, :2], axis=1).max())


def _cop_y(trajectory) -> np.ndarray:
    """(T, 2) lateral CoP of each foot [m] in its frame (tau_x = y f_z about the frame)."""
    measured = trajectory.measured
    fz = np.maximum(measured[:, :, 2], 1e-6)
    return measured[:, :, 3] / fz


def test_mcb_plus_tracks_the_6_cm_sinusoid(six_cm) -> None:
    mcb, plus = six_cm["mcb"], six_cm["mcb+"]
    e_mcb, e_plus = _com_error(mcb), _com_error(plus)
    assert e_plus < 0.01
    assert e_plus < 0.4 * e_mcb
    assert 0.005 < e_mcb < 0.03  # the MCB lags, but holds
    e_regulation = _com_error(six_cm["regulation"])
    assert 0.02 < e_regulation < 0.03  # the "about 2.5 cm today" (measured 2.55)
    assert e_plus < 0.2 * e_regulation
    # contact-wrench variation (std of the simulated normal force) and CoP excitation per foot
    fz_mcb, fz_plus = np.std(mcb.measured[:, :, 2], axis=0), np.std(plus.measured[:, :, 2],
                                                                        axis=0)
    assert np.all(fz_plus < fz_mcb)
    assert np.all(np.std(_cop_y(plus), axis=0) < np.std(_cop_y(mcb), axis=0))


def test_at_8_cm_the_mcb_breaks_and_mcb_plus_holds(eight_cm) -> None:
    mcb, plus = eight_cm["mcb"], eight_cm["mcb+"]
    assert mcb.measured[:, :, 2].min() < 0.5 * FMIN  # a foot lifts off
    assert np.abs(mcb.delta_c[:, :3]).max() > 5.0  # and the cQP gives up the CoM wrench
    assert plus.measured[:, :, 2].min() > FMIN - 2.0
    assert np.abs(plus.delta_c[:, :3]).max() < 2.0
    assert _com_error(plus) < 0.01


def test_inside_the_robust_region_mcb_plus_holds_and_outside_it_fails(eight_cm) -> None:
    """Issue 19's physics check: the robust region for |a_y| <= A w^2 (the sinusoid's peak
    acceleration, at the CoM height) contains the whole 8 cm path (|y| <= 8 cm, the region
    reaches 8.8 cm) and MCB+ holds it (above); the 9.5 cm path leaves it (the region shrinks
    to 8.3 cm) and MCB+ on it loses a foot or falls."""
    from feasibility.regions.robust_region import AccelerationBox, robust_region
    from scenes.to_stance import scene_to_stance

    scene = Scene(name="g1-com-sinusoid", contacts=feet(fmin=FMIN, friction=0.5657),
                  mass=G1_MASS, com=(0.0, 0.0, 0.66), robot="g1")
    stance, height = scene_to_stance(scene), float(eight_cm["mcb+"].com_target[0, 2])
    omega = 2.0 * np.pi / 3.0

    def reach(amplitude: float) -> float:
        peak = amplitude * omega ** 2
        box = AccelerationBox(np.array([0.0, -peak, 0.0]), np.array([0.0, peak, 0.0]))
        vertices = np.asarray(robust_region(stance, box, height=height).vertices)
        return float(min(vertices[:, 1].max(), -vertices[:, 1].min()))

    assert reach(0.08) > 0.08 + 0.005 and reach(0.095) < 0.095 - 0.005
    outside = _run(0.095, "mcb+", RAMP + HOLD + 0.5)
    lifted = outside.measured[:, :, 2].min() < 0.5 * FMIN
    fell = np.linalg.norm(outside.com - outside.com_target, axis=1).max() > 0.1
    assert lifted or fell
