"""MCB-PC's experiments (thesis 6.4.5; validation cases V2-V4) on the G1, scaled, in MuJoCo.

The G1 (33.3 kg) stands on both feet 0.2 m apart, the left foot on a platform:

* E-PC1 (V2): a position-servoed platform moves the left foot 4 cm up and back twice (the
  thesis's rocker board, 5.6 cm on TORO, scaled by the leg lengths 0.76), symmetric Q_sup;
* E-PC2 (V3): a passive spring-damper platform (3e4 N/m, 100 N·s/m, and the pitch spring of a
  spring bed under the sole), the gym mats;
* E-PC3 (V4): the same with the thesis's energy tanks T_max = (3, 0.2, 5) J.

Measured (validate_scene, 1 kHz): E-PC1 MCB-PC's set point goes down 2.00 cm = A/2 and back
to 0.0 at the second top; E = -6.5 J (m g A / 2 = 6.5 J: the robot rides the floor down and the
motors absorb its potential energy), MCB's E +0.10 J over its second cycle (it makes up for the
joints' friction; the thesis's +11.4 J came from a human-flipped board) and -0.14 J overall (its
CoM sags 2 mm on the first cycle). E-PC2: MCB's oscillation grows (E +57 J by 2 s, a foot
topples at 1.0 s), as the thesis's grew to 2.6 cm / 10 deg before it was stopped; MCB-PC's CoM x
oscillation decays (peaks 8.8, 2.9, 1.4, 1.4 mm) and |E| stays below 0.6 J. E-PC3: the x and y
tanks empty at 0.64 and 0.68 s, z never; then MCB-PC holds the robot.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.mcb_pc_setup import PcSettings
from balance.validate import ValidationSettings, validate_scene
from scenes.g1_samples import flat_feet_scene
from scenes.ground_block import CompliantGround, MovingGround

AMPLITUDE, PERIOD, START = 0.04, 1.5, 0.5
ROCKER = MovingGround("left_foot", AMPLITUDE, PERIOD, cycles=2, start=START)
MATS = CompliantGround("left_foot", 3.0e4, 100.0)
NO_TANKS = PcSettings(tanks=(0.0, 0.0, 0.0))


def _validate(controller: str, ground, duration: float, pc: PcSettings = NO_TANKS):
    settings = ValidationSettings(controller=controller, ground=(ground,), duration=duration,
                                  pc=pc)
    return validate_scene(flat_feet_scene(0.02), settings=settings)


def _at(report, t: float) -> int:
    return int(np.searchsorted(report.trajectory.time, t))


@pytest.fixture(scope="module")
def rocker_pc():
    return _validate("mcb-pc", ROCKER, START + 2 * PERIOD + 0.5)


@pytest.fixture(scope="module")
def rocker_mcb():
    return _validate("mcb", ROCKER, START + 2 * PERIOD + 0.5)


def _weight_lift(report) -> float:
    """m g A / 2 [J]: the potential energy of the CoM lowered by half the foot's amplitude."""
    return report.mass_simulated * 9.81 * AMPLITUDE / 2


def test_e_pc1_set_points_move_half_the_foot_and_return(rocker_pc):
    tr = rocker_pc.trajectory
    offset = tr.com_target[:, 2] - tr.com_target[0, 2]
    foot = tr.frame_positions[:, 0, 2] - tr.frame_positions[0, 0, 2]
    assert foot.max() == pytest.approx(AMPLITUDE, abs=2e-3)  # the servo follows its path
    # first up-motion: dissipative, the set point holds (6.91 line 1; the settling moved it 0.6 mm)
    assert abs(offset[_at(rocker_pc, START + PERIOD / 2)]) < 1.5e-3
    # down-motion: the set point goes down with v_bar = half the foot's velocity (line 3)
    assert offset[_at(rocker_pc, START + PERIOD)] == pytest.approx(-AMPLITUDE / 2, abs=1.5e-3)
    # second up-motion: lifted back to where it started (line 2) ...
    assert abs(offset[_at(rocker_pc, START + 1.5 * PERIOD)]) < 1.5e-3
    # ... and down again; horizontally it stays within 5 mm
    assert offset[-1] == pytest.approx(-AMPLITUDE / 2, abs=1.5e-3)
    assert np.abs(tr.com_target[:, :2] - tr.com_target[0, :2]).max() < 5e-3
    assert rocker_pc.passed


def test_e_pc1_energy_drained_by_mcb_pc_and_put_in_by_mcb(rocker_pc, rocker_mcb):
    """Net E = int qdot^T tau dt <= 0 for MCB-PC (about -m g A / 2), > 0 for MCB over a cycle
    between equal states (the thesis's measure), and near zero for MCB overall."""
    lift = _weight_lift(rocker_pc)
    e_pc = rocker_pc.energy["joint_energy"]
    assert e_pc <= 0.0
    assert e_pc == pytest.approx(-lift, rel=0.25)
    energy = rocker_mcb.trajectory.joint_energy()
    first, second = _at(rocker_mcb, START + PERIOD), _at(rocker_mcb, START + 2 * PERIOD)
    com = rocker_mcb.trajectory.com[:, 2]
    assert abs(com[second] - com[first]) < 5e-4  # the same state at both ends
    assert energy[second] - energy[first] > 0.0
    assert abs(rocker_mcb.energy["joint_energy"]) < 0.15 * lift
    assert rocker_mcb.passed
    assert "pc" not in rocker_mcb.energy and "pc" in rocker_pc.energy


@pytest.fixture(scope="module")
def mats_pc():
    return _validate("mcb-pc", MATS, 5.0)


def test_e_pc2_mcb_pc_oscillation_decays_with_no_energy_transfer(mats_pc):
    tr = mats_pc.trajectory
    x = tr.com[:, 0]
    peaks = []
    for start in (1.0, 2.0, 3.0, 4.0):  # after standing onto the mat (the first second)
        window = x[_at(mats_pc, start):_at(mats_pc, start + 1.0)]
        peaks.append(np.abs(window - x[_at(mats_pc, 1.0):].mean()).max())
    assert all(b <= a + 1e-3 for a, b in zip(peaks, peaks[1:], strict=False)), peaks
    assert peaks[-1] < 5e-3
    energy = tr.joint_energy()
    assert abs(energy[-1]) < 0.5 and np.abs(energy).max() < 1.0  # MCB: +57 J by 2 s
    assert mats_pc.passed


def test_e_pc2_mcb_oscillation_grows_until_it_falls():
    """What MCB does on the same mats: energy flows in periodically and the robot falls."""
    report = _validate("mcb", MATS, 3.0)
    energy = report.trajectory.joint_energy()
    assert energy[_at(report, 2.0)] > 20.0
    assert report.metrics.fell and report.metrics.fall_time < 3.0


@pytest.fixture(scope="module")
def mats_tanks():
    return _validate("mcb-pc", MATS, 3.0, PcSettings())


def test_e_pc3_tanks_bound_and_drain_only_when_empty(mats_tanks):
    tr = mats_tanks.trajectory
    levels = tr.tank_levels
    capacity = np.array([3.0, 0.2, 5.0])
    assert levels[0] == pytest.approx(capacity)
    assert np.all(levels >= 0.0) and np.all(levels <= capacity + 1e-12)
    moved = np.abs(np.diff(tr.com_target, axis=0)) > 0.0  # step k -> k+1
    # the set point of a DoF moves only at steps whose tank is at zero, and its level then
    # stays at zero (the drain cancels the injection): no move before the tank first empties
    assert np.all(levels[1:][moved] == 0.0)
    for k in range(3):
        if moved[:, k].any():
            assert int(np.argmax(moved[:, k])) + 1 >= int(np.argmax(levels[:, k] == 0.0))
    # the x and y tanks empty (the thesis: y first), then MCB-PC holds the robot
    empty = [int(np.argmax(levels[:, k] == 0.0)) for k in range(2)]
    assert all(e > 0 for e in empty)
    assert mats_tanks.passed
    pc = mats_tanks.energy["pc"]
    assert pc["tank_capacity"] == pytest.approx([3.0, 0.2, 5.0])
    assert pc["polygon_edge_time"] is None
