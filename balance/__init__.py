"""Balance: robot models, posture generation, the MCB controller and the MuJoCo harness.

Thesis 6.1-6.2 on Pinocchio (dynamics) and MuJoCo (simulation); the entry point is
:func:`balance.validate.validate_scene`. Nothing is imported here, so that ``import balance``
loads neither MuJoCo nor Pinocchio.
"""
