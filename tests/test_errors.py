"""Errors name library keys; the command line shows its option names (issue 22 item 2)."""

from __future__ import annotations

from hydsize.errors import InputError, SimulationError, renamed_message

NAMES = {"duration": "--duration", "out": "--out", "vary": "--vary",
         "fluid_temperature": "--fluid-temperature"}


def test_a_key_without_a_file_is_an_option() -> None:
    exc = InputError("out of range", key="duration", value=1e9, expected="at most 3600 s")
    assert str(exc) == "duration: out of range; got 1000000000.0; expected at most 3600 s"
    assert renamed_message(exc, NAMES) == str(exc).replace("duration:", "--duration:", 1)


def test_a_key_inside_a_file_is_the_files_own() -> None:
    """A scenario file's ``duration`` key is not the --duration option."""
    exc = InputError("must be > 0 s", file="scenario.toml", key="duration", value="0 s")
    assert renamed_message(exc, NAMES) == str(exc)


def test_an_option_beside_the_file_it_concerns() -> None:
    exc = InputError("leaves the stroke", file="d.toml", key="duration", option=True)
    assert renamed_message(exc, NAMES) == "d.toml › --duration: leaves the stroke"


def test_keys_in_backquotes_and_a_file_that_is_an_option() -> None:
    exc = InputError("cannot resume", file="vary", key='vary."simulation.x"',
                     expected="a `vary` entry", hint="Drop `out`; keep `unknown_word`")
    text = renamed_message(exc, NAMES)
    assert text == ('--vary › vary."simulation.x": cannot resume; expected a --vary entry. '
                    "Drop --out; keep `unknown_word`")
    assert "`vary`" in str(exc)  # the library's own message keeps its key


def test_other_errors_keep_their_text_apart_from_backquoted_keys() -> None:
    exc = SimulationError("d.toml: the solver stopped at t = 1 s; `fluid_temperature` too low")
    assert renamed_message(exc, NAMES) == ("d.toml: the solver stopped at t = 1 s; "
                                           "--fluid-temperature too low")
    assert renamed_message(exc, {}) == str(exc)
