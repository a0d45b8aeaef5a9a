"""Modes of a linearised circuit: eigenvalues, participation factors, names in words.

For an eigenvalue λ_k with right eigenvector v_k and left eigenvector w_k, the participation
of state i in mode k is p_ik = |w_ik v_ik| (Pérez-Arriaga, Verghese & Schweppe 1982), here
normalised so that Σ_i p_ik = 1.  It is scale-invariant, so the states' units do not bias it.
A mode is named after the component whose states take the largest share (docs/analysis.md §3).
States are known by name only (``states.STATE_NAMES``): a state this module does not know
is still listed, and a mode it dominates is called "mode of <state>".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg

#: Component of each state, by name (a new state the table does not know is its own group).
STATE_GROUPS: dict[str, str] = {
    "x_c": "cylinder", "v_c": "cylinder", "p_A": "cylinder", "p_B": "cylinder",
    "U_c": "spool", "dU_c": "spool",
    "e_int": "controller",
    "p_S": "supply node", "p_T": "reservoir node",
    "x_R": "bootstrap", "v_R": "bootstrap", "z_R": "bootstrap",
    "V_acc": "accumulator",
    "p_rv": "relief chamber", "x_rv": "relief poppet", "v_rv": "relief poppet",
    "p_in": "pump suction", "p_out": "pump delivery",
}
#: A state takes part in a mode when its normalised participation is at least this [-].
PARTICIPATION_LISTED = 0.05
#: |λ| below this × the largest |λ| counts as zero (a conserved quantity) [-].
ZERO_EIGENVALUE = 1e-12


@dataclass(frozen=True)
class Mode:
    """One eigenvalue (a complex pair counted once).

    ``frequency`` is the natural frequency |λ| [rad/s], ``damping`` −Re λ/|λ| [-] (1 for a
    stable real pole, < 0 unstable), ``states`` the participating states with their share.
    """

    name: str
    eigenvalue: complex
    frequency: float
    damping: float
    states: dict[str, float]
    oscillatory: bool

    @property
    def frequency_hz(self) -> float:
        return self.frequency / (2.0 * math.pi)

    @property
    def stable(self) -> bool:
        return self.eigenvalue.real < 0.0

    def to_json(self) -> dict[str, object]:
        return {"name": self.name, "frequency": self.frequency, "frequency_hz": self.frequency_hz,
                "damping": self.damping, "real": self.eigenvalue.real,
                "imag": abs(self.eigenvalue.imag), "oscillatory": self.oscillatory,
                "states": dict(self.states)}


def _name(groups: dict[str, float], shares: dict[str, float], oscillatory: bool,
          zero: bool) -> str:
    top = max(groups, key=lambda g: groups[g])
    if zero:
        return ("fluid content of the closed circuit (conserved, λ = 0)"
                if "x_R" in shares else f"neutral mode of {', '.join(shares)} (λ = 0)")
    if top == "cylinder":
        if oscillatory and shares.get("v_c", 0.0) >= 0.2:
            return "cylinder hydraulic mode (ω_h)"
        if shares.get("x_c", 0.0) >= 0.5:
            return "position-loop pole"
        return "cylinder chamber pressures (valve leakage)"
    if top == "bootstrap":
        if oscillatory and shares.get("v_R", 0.0) >= 0.1:
            return "bootstrap piston on its oil column"
        if shares.get("v_R", 0.0) >= 0.5:
            # a real, fast v_R pole: the slope of a (regularised) seal friction at rest
            return "bootstrap piston held by its seal friction"
        return "bootstrap piston position"
    return {
        "spool": "servo-valve spool",
        "controller": "integral action (slow position-loop pole)",
        "supply node": "supply node S oil column",
        "reservoir node": "reservoir node T oil column",
        "accumulator": "accumulator",
        "relief poppet": "relief poppet",
        "relief chamber": "relief valve chamber oil column",
        "pump suction": "pump suction chamber oil column",
        "pump delivery": "pump delivery chamber oil column",
    }.get(top, f"mode of {top}")


def participation(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``a`` and the normalised participation matrix (rows states, columns modes)."""
    ev, vl, vr = linalg.eig(a, left=True, right=True)
    p = np.abs(vl.conj() * vr)
    tot = p.sum(axis=0)
    tot[tot == 0] = 1.0
    return ev, p / tot


def compute_modes(a: np.ndarray, state_names: tuple[str, ...]) -> list[Mode]:
    """Every mode of ``a`` (complex pairs once), slowest first, named in words.

    ``a`` may be in scaled states (same eigenvalues and participation factors).
    """
    ev, p = participation(a)
    big = float(np.max(np.abs(ev))) if ev.size else 0.0
    modes = []
    for k in range(ev.size):
        lam = complex(ev[k])
        if lam.imag < 0:
            continue
        w = abs(lam)
        zero = w <= ZERO_EIGENVALUE * big
        osc = lam.imag > 1e-9 * max(w, 1e-300)
        shares = {state_names[i]: float(p[i, k]) for i in np.argsort(-p[:, k])
                  if p[i, k] >= PARTICIPATION_LISTED}
        groups: dict[str, float] = {}
        for i, nm in enumerate(state_names):
            g = STATE_GROUPS.get(nm, nm)
            groups[g] = groups.get(g, 0.0) + float(p[i, k])
        damping = 1.0 if zero else -lam.real / w
        modes.append(Mode(_name(groups, shares, osc, zero), complex(0.0, 0.0) if zero else lam,
                          0.0 if zero else w, damping, shares, bool(osc and not zero)))
    modes.sort(key=lambda m: m.frequency)
    return modes
