"""Bundled example requirement files (``hydsize example NAME``)."""

from __future__ import annotations

import difflib
from importlib import resources

from hydsize.errors import InputError

EXAMPLES: dict[str, str] = {
    "thesis": "the thesis's design inputs; hydsize selects the parts",
    "thesis-as-built": "the thesis's inputs with the parts the thesis chose pinned",
    "thesis-envelope": "thesis-as-built with an environment envelope (altitude and fluid "
                       "temperature ranges, illustrative) for simulate --envelope",
    "spoiler": "a ground-spoiler actuator with a single-rod (differential) cylinder at 1500 psi "
               "(illustrative requirements)",
    "light-jet-aileron": "a light-jet aileron actuator at 1500 psi; the reservoir designed to "
                         "specification (illustrative requirements)",
    "uav-rudder": "a small UAV rudder actuator at 70 bar; the reservoir designed to "
                  "specification (illustrative requirements)",
    "nose-wheel-steering": "a nose-wheel steering actuator with a single-rod cylinder at "
                           "1500 psi; the reservoir designed to specification (illustrative "
                           "requirements)",
}


def example_text(name: str) -> str:
    """The TOML text of bundled example ``name``."""
    if name not in EXAMPLES:
        close = difflib.get_close_matches(name, list(EXAMPLES), n=1)
        raise InputError(
            "unknown example", key="example", value=name,
            expected="one of " + ", ".join(EXAMPLES),
            hint=f"Did you mean {close[0]!r}?" if close else None,
        )
    return (resources.files(__package__) / f"{name}.toml").read_text(encoding="utf-8")
