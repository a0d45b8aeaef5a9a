"""All errors hydsize raises on purpose.

Every class subclasses a matching builtin so that library users can catch either.  The CLI
prints a :class:`HydsizeError`'s message and exits with status 2 (bad input); any other
exception is a bug: exit status 3, one line, the traceback only with ``hydsize --debug``
(docs/cli.md §1).
"""

from __future__ import annotations

import re
from collections.abc import Mapping


class HydsizeError(Exception):
    """Base class of every error hydsize raises on purpose (CLI exit status 2)."""


def describe(
    what: str,
    *,
    file: str | None = None,
    key: str | None = None,
    value: object = None,
    expected: str | None = None,
    hint: str | None = None,
) -> str:
    """One message: ``file › key: what; got value; expected ...``, then the hint."""
    parts = []
    where = " › ".join(p for p in (file, key) if p)
    if where:
        parts.append(f"{where}: {what}")
    else:
        parts.append(what)
    if value is not None:
        parts.append(f"got {value!r}")
    if expected:
        parts.append(f"expected {expected}")
    msg = "; ".join(parts)
    if hint:
        msg += f". {hint}"
    return msg


#: How a message names another library key in prose: in backquotes (`` `out` ``), so that
#: the command line can show its own option name there (``--out``; hydsize.cli.base).
KEY_IN_TEXT = re.compile(r"`([a-z][a-z_]*)`")


def renamed_text(text: str, names: Mapping[str, str]) -> str:
    """``text`` with each library key in backquotes shown under its name in ``names``."""
    return KEY_IN_TEXT.sub(lambda m: names.get(m.group(1), m.group(0)), text)


def renamed_message(exc: BaseException, names: Mapping[str, str]) -> str:
    """``exc``'s message with library keys shown under the names of ``names``.

    The command line shows its option names this way (``duration`` → ``--duration``): the
    key of an :class:`InputError` that is an option's (``InputError.option``), a ``file``
    that is itself a library key (the entries of an option such as ``vary``), and every key
    in backquotes in the text.  A key inside a file is the file's own and stays as it is.
    """
    def text(t: str | None) -> str | None:
        return None if t is None else renamed_text(t, names)

    if not isinstance(exc, InputError):
        return renamed_text(str(exc), names)
    file = names.get(exc.file, exc.file) if exc.file is not None else None
    key = names.get(exc.key, exc.key) if exc.option and exc.key is not None else exc.key
    return describe(text(exc.what) or "", file=file, key=key, value=exc.value,
                    expected=text(exc.expected), hint=text(exc.hint))


class InputError(HydsizeError, ValueError):
    """A requirement, design or scenario file (or a command-line value) is wrong.

    The message names the file, the key, the value and what was expected.  ``key`` is a
    library key: a file's key (``motion.max_step``) or the name of a workflow option
    (``duration``, ``scheduler``), which the command line shows as its option name
    (``--duration``).  ``option`` says which: by default a key is an option's when no file
    is named; ``option=True`` marks an option's key beside the file it concerns (a
    scenario that leaves the stroke of the design in ``file``).  Each part is kept as an
    attribute.
    """

    def __init__(
        self,
        what: str,
        *,
        file: str | None = None,
        key: str | None = None,
        value: object = None,
        expected: str | None = None,
        hint: str | None = None,
        option: bool | None = None,
    ) -> None:
        self.what = what
        self.option = file is None if option is None else option
        self.file = file
        self.key = key
        self.value = value
        self.expected = expected
        self.hint = hint
        super().__init__(
            describe(what, file=file, key=key, value=value, expected=expected, hint=hint)
        )


class CatalogError(InputError):
    """A catalogue file is malformed, or a part id / role is unknown."""


class DesignError(InputError):
    """A design file is inconsistent (edited by hand into a state that cannot be checked)."""


class ScenarioError(InputError):
    """A simulation scenario (CSV reference) is malformed."""


class InputWarning(UserWarning):
    """An input hydsize accepts but a user should reconsider (a Sobol' sample count that is
    not a power of two).  The library warns; the CLI prints it on stderr as ``warning: …``."""


class ParameterError(HydsizeError, ValueError):
    """A physical parameter is out of its valid range (value, unit, limit in the message).

    ``field`` names the dataclass field when the check knows it (``check_range``), so that a
    file's reader can name its key (:class:`ParameterInputError`).
    """

    def __init__(self, message: str = "", *, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field


class ParameterInputError(InputError, ParameterError):
    """A parameter given in a file (or an API mapping) is out of its range: the message names
    the file and the key (``simulation.<section>.<field>``), the value, unit and limit."""


class SizingError(HydsizeError, ValueError):
    """The sizing method has no solution for the requirements (e.g. load exceeds supply)."""


class SimulationError(HydsizeError, RuntimeError):
    """The time-domain solver failed; the message gives the time reached and the bad state."""


class HydsizeWarning(UserWarning):
    """Base class of the warnings hydsize issues (the library warns; it does not print)."""


class CompileNotice(HydsizeWarning):
    """The simulator is being compiled, or where its compiled code is kept changed.

    Issued once a process, around a wait of several seconds (a first run on a machine, or
    after the model's sources changed); the command line shows it as one line on stderr.
    A library user silences it with ``warnings.simplefilter("ignore", CompileNotice)``.
    """
