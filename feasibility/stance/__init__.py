"""Stances and their wrench-level analysis: P(A, b), (3.51), wrench distribution, robustness."""

from feasibility.stance.com_potential import ComPotential, PotentialState, ResultantPolytope
from feasibility.stance.com_transition import TransitionPlan, plan_transition
from feasibility.stance.com_wrench_check import (
    ComWrenchCheck,
    check_com_wrench,
    wrench_at_com_to_origin,
)
from feasibility.stance.optimal_com import BarrierOptimum, minimise_facet_barrier, optimal_com
from feasibility.stance.robustness import ForceRobustness, RobustnessStatus, force_robustness
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.stance.wrench_distribution import (
    ContactConstraints,
    DistributionResiduals,
    WrenchDistribution,
    WrenchDistributionLp,
    build_contact_constraints,
    build_wrench_distribution,
    solve_wrench_distribution,
    solve_wrench_distribution_lp,
)
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set

__all__ = [
    "BarrierOptimum",
    "ComPotential",
    "ComWrenchCheck",
    "ContactConstraints",
    "DistributionResiduals",
    "ExternalLoad",
    "ForceRobustness",
    "PotentialState",
    "ResultantPolytope",
    "RobustnessStatus",
    "Stance",
    "StanceWrenchSet",
    "TransitionPlan",
    "WrenchDistribution",
    "WrenchDistributionLp",
    "build_contact_constraints",
    "build_stance_wrench_set",
    "build_wrench_distribution",
    "check_com_wrench",
    "force_robustness",
    "minimise_facet_barrier",
    "optimal_com",
    "plan_transition",
    "solve_wrench_distribution",
    "solve_wrench_distribution_lp",
    "wrench_at_com_to_origin",
]
