"""``--clip`` / ``--strict``: the coefficient value rule's options, shared by every command
that reads coefficients (see :mod:`facekit.coefficients.values`)."""

from __future__ import annotations

import argparse
from typing import TypedDict


def add_value_rule_arguments(parser: argparse.ArgumentParser) -> None:
    """``--clip`` / ``--strict``: the coefficient value rule's two choices (the default clips
    filter overshoot in a stated band with one summary line and refuses the rest)."""
    from ..tolerances import COEFFICIENT_OVERSHOOT_BAND

    low, high = COEFFICIENT_OVERSHOOT_BAND
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--clip",
        action="store_true",
        help=f"clip every coefficient outside [0, 1] (by default values in [{low:g}, {high:g}], "
        "a filter's overshoot, are clipped and values beyond it refused)",
    )
    group.add_argument(
        "--strict", action="store_true", help="refuse any coefficient outside [0, 1]"
    )


class ValueRuleOptions(TypedDict):
    """The value rule's keyword arguments (``clip``, ``strict``)."""

    clip: bool
    strict: bool


def value_rule_options(args: argparse.Namespace) -> ValueRuleOptions:
    """The value rule's keyword arguments from ``--clip`` / ``--strict``."""
    return {"clip": bool(args.clip), "strict": bool(args.strict)}
