"""The marker of a compiled kernel: ``@kernel`` and ``@kernel(entry="signature")``.

A component's scalar functions (and the simulator's model and solver) are ordinary Python
over SI floats.  ``@kernel`` marks one as numba-compilable code and returns it unchanged:
it stays a plain Python function wherever Python calls it (a scalar helper, a unit test),
with the same floats.  ``entry="..."`` is the numba signature of a kernel that Python calls
once compiled (the solver, the right-hand side, the signals, the event and load lookups).

This module only marks: it imports nothing, touches no file and writes nothing.  How marked
functions become machine code — numba's ahead-of-time module, its JIT, the cache folder,
the first-compile notices — is the simulation layer's business
(:mod:`hydsize.simulation.runtime`), which builds compiled copies of the kernels with their
own globals and leaves every module's attributes as they are.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

#: The attribute ``@kernel`` sets on a function: its entry signature, or "" for a kernel that
#: only compiled code calls.
MARK = "__hydsize_kernel__"


def kernel(fn: F | None = None, *, entry: str | None = None) -> Any:
    """Mark ``fn`` as a compiled kernel and return it unchanged.

    ``entry``: the numba signature under which Python calls the compiled function
    (exported by the ahead-of-time module; :func:`hydsize.simulation.runtime.compiled`).
    """
    if fn is None:
        return lambda f: kernel(f, entry=entry)
    setattr(fn, MARK, entry or "")
    return fn


def is_kernel(obj: object) -> bool:
    """Return True for a function marked with :func:`kernel`."""
    return isinstance(getattr(obj, MARK, None), str) and callable(obj)


def entry_signature(obj: object) -> str | None:
    """Return the entry signature of a marked function, or None (not an entry, or not a kernel)."""
    sig = getattr(obj, MARK, None)
    return sig if isinstance(sig, str) and sig else None
