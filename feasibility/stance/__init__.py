"""Stances and their wrench-level analysis: P(A, b), (3.51), wrench distribution, robustness."""

from feasibility.stance.com_wrench_check import (
    ComWrenchCheck,
    check_com_wrench,
    wrench_at_com_to_origin,
)
from feasibility.stance.robustness import ForceRobustness, RobustnessStatus, force_robustness
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.stance.wrench_distribution import (
    WrenchDistribution,
    WrenchDistributionLp,
    build_wrench_distribution,
    solve_wrench_distribution,
)
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set

__all__ = [
    "ComWrenchCheck",
    "ExternalLoad",
    "ForceRobustness",
    "RobustnessStatus",
    "Stance",
    "StanceWrenchSet",
    "WrenchDistribution",
    "WrenchDistributionLp",
    "build_stance_wrench_set",
    "build_wrench_distribution",
    "check_com_wrench",
    "force_robustness",
    "solve_wrench_distribution",
    "wrench_at_com_to_origin",
]
