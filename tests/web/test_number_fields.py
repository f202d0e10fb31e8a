"""Our own number parsing: every float notation exactly, nothing else, display rounding that
never changes a value."""

from __future__ import annotations

import pytest

from web.number_fields import format_number, format_numbers, parse_number, parse_numbers


@pytest.mark.parametrize(("text", "value"), [
    ("1e-1", 0.1), ("5e-1", 0.5), ("-1E-1", -0.1), ("1e308", 1e308), ("0.452", 0.452),
    (".5", 0.5), ("+3", 3.0), ("7.", 7.0), (" 2.5e+2 ", 250.0), ("-0", -0.0)])
def test_any_float_notation_is_read_exactly(text, value) -> None:
    """The value is Python's float of the text, bit for bit."""
    assert parse_number(text, "x") == value


@pytest.mark.parametrize("text", ["abc", "", "1e", "1,5", "0x10", "nan", "inf", "1_000", "--1",
                                  "1e-1e2"])
def test_anything_else_is_refused_with_the_field_named(text) -> None:
    """Not-a-number text, hex, underscores and non-finite words are refused."""
    assert parse_number(text, "friction") == f"friction: expected a number, got {text.strip()!r}"


def test_overflow_is_refused() -> None:
    """1e309 is not a finite double."""
    message = parse_number("1e309", "mass")
    assert isinstance(message, str) and message.startswith("mass: 1e309 is out of range")


def test_vectors_keep_unchanged_components_exactly() -> None:
    """A component shown rounded keeps its exact value when its text is left alone."""
    current = (0.0123456789012, 0.1, 0.7)
    assert format_numbers(current) == "0.0123457, 0.1, 0.7"
    assert parse_numbers("0.0123457, 0.1, 0.75", 3, "CoM", current) == (0.0123456789012, 0.1,
                                                                         0.75)
    assert parse_numbers("0.0123457 0.1 0.75", 3, "CoM") == (0.0123457, 0.1, 0.75)
    assert parse_numbers("1, 2", 3, "CoM") == ("CoM: expected 3 numbers separated by commas, "
                                               "got '1, 2'")


def test_format_is_exact_when_short() -> None:
    """Short values print exactly (shortest round-trip form), integers without '.0'."""
    assert [format_number(v) for v in (0.452, 2.0, 1e308, 1e-05, 33.341142)] == [
        "0.452", "2", "1e+308", "1e-05", "33.341142"]
    assert float(format_number(0.452)) == 0.452
