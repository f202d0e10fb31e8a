"""Push: impulses become forces over the duration; parsing and validation."""

from __future__ import annotations

import numpy as np
import pytest

from balance.sim.pushes import Push
from feasibility.exceptions import InvalidInputError


def test_impulse_and_force_forms() -> None:
    """6 N·s over 0.1 s is 60 N; a force push keeps its force; active on [start, start+dur)."""
    push = Push("torso_link", start=1.0, duration=0.1, impulse=[0, 6, 0])
    np.testing.assert_allclose(push.force, [0, 60, 0])
    np.testing.assert_allclose(push.impulse, [0, 6, 0])
    assert push.active(1.0) and push.active(1.0999) and not push.active(1.1)
    parsed = Push.parse("pelvis@2:10,0,0/0.5")
    np.testing.assert_allclose(parsed.force, [10, 0, 0])
    assert parsed.duration == 0.5 and parsed.start == 2.0 and parsed.body == "pelvis"
    np.testing.assert_allclose(Push.parse("pelvis@0:0,3,0J").force, [0, 30, 0])


@pytest.mark.parametrize(("text", "match"), [
    ("pelvis:1,2,3", "must look like"), ("pelvis@1:1,2", "3 finite numbers"),
    ("pelvis@1:1,2,3/0", "duration must be a finite number > 0"),
    ("pelvis@-1:1,2,3", "start must be a finite number >= 0"),
])
def test_bad_pushes_raise(text: str, match: str) -> None:
    """Malformed push strings raise InvalidInputError saying what is wrong."""
    with pytest.raises(InvalidInputError, match=match):
        Push.parse(text)
