"""McbGains validates on construction and scales with mass."""

from __future__ import annotations

import pytest

from balance.control.gains import McbGains
from feasibility.exceptions import InvalidInputError


def test_rejects_negative_and_zero_weights() -> None:
    """A negative stiffness or a zero QP weight raises with the field name and value."""
    with pytest.raises(InvalidInputError, match="com_stiffness must be >= 0"):
        McbGains(com_stiffness=(-1.0, 1.0, 1.0))
    with pytest.raises(InvalidInputError, match="q_sup must be > 0"):
        McbGains(q_sup=(0.0,) * 6)


def test_weight_ordering_and_scaling() -> None:
    """Defaults keep Q_c >> Q_int >> Q_sup (Table 6.1); scaled() multiplies stiffness only."""
    gains = McbGains()
    assert min(gains.q_com) >= 10 * max(gains.q_int)
    assert min(gains.q_int) >= 100 * max(gains.q_sup)
    scaled = gains.scaled(mass_ratio=2.0)
    assert scaled.com_stiffness == tuple(2 * k for k in gains.com_stiffness)
    assert scaled.q_com == gains.q_com
