"""Property tests over the sweep-spec and scenario-TOML readers (issue 21 item 8), in the
style of tests/test_cli_fuzz.py: any input gives a result or one InputError (exit 2 at the
CLI), never another exception; a result never holds a value other than the one written."""

from __future__ import annotations

import math
import os
import tomllib
from typing import Any

import pytest
import tomli_w
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.errors import InputError
from hydsize.simulation.parameters import choice_field, parameter_fields
from hydsize.simulation.scenarios import load_scenario_toml
from hydsize.sweep.spec import (
    ENTRY_KEYS,
    INITIALS,
    METHODS,
    SWEEP_KEYS,
    SweepSpec,
    check_plan,
    merge_vary,
    parse_spec,
)
from hydsize.units import parse_quantity

_QUIET = [HealthCheck.function_scoped_fixture, HealthCheck.too_slow]
_N = int(os.environ.get("HYDSIZE_FUZZ_EXAMPLES", "25"))
FUZZ = settings(max_examples=_N * 2, deadline=None, suppress_health_check=_QUIET)
FEW = settings(max_examples=max(_N // 3, 1), deadline=None, suppress_health_check=_QUIET)

KEYS = [f"simulation.{s}.{f}" for s, f, *_ in parameter_fields()]
PIECES = st.sampled_from([
    "0", "1", "2.5", "1e9", "-3", "\u2212", "\u2013", "..", ":", ":3", ",", "+-", "x", "x0.5",
    "GPa", "bar", "N", "kN", "%", "mm", "s", "V/m", " ", "seat", "thesis", "nan", "°C", "\u200b",
])
TEXT = st.lists(PIECES, max_size=7).map("".join) | st.text(max_size=10)
SCALAR: st.SearchStrategy[Any] = st.one_of(
    TEXT, st.integers(-10**9, 10**9), st.floats(allow_nan=True, allow_infinity=True),
    st.booleans())
VALUE: st.SearchStrategy[Any] = st.one_of(
    SCALAR, st.lists(SCALAR, max_size=4),
    st.dictionaries(st.sampled_from([*ENTRY_KEYS, "stepz"]), st.one_of(SCALAR, st.lists(
        SCALAR, max_size=3)), max_size=4))
SWEEP = st.dictionaries(st.sampled_from([*SWEEP_KEYS, "sample"]), st.one_of(
    SCALAR, st.sampled_from([*METHODS, *INITIALS, "step", "aileron"])), max_size=5)
VARY = st.dictionaries(st.sampled_from(KEYS + ["simulation.fluid.bulk_modulos", "x"]), VALUE,
                       max_size=3)


def _written_values(key: str, value: Any) -> list[float]:
    """What a list entry says, in SI (numbers read as the reader reads them)."""
    unit = next(u for s, f, u, *_ in parameter_fields() if f"simulation.{s}.{f}" == key)
    out = []
    for v in value:
        if unit == "1" and isinstance(v, (int, float)) and not isinstance(v, bool):
            out.append(float(v))
        else:
            out.append(parse_quantity(v, unit, allow_zero=True, allow_negative=True))
    return out


@pytest.mark.filterwarnings("ignore::hydsize.errors.InputWarning")
@FUZZ
@given(sweep=SWEEP, vary=VARY)
@example(sweep={"method": "sobol", "samples": 3}, vary={KEYS[0]: {"low": "1 GPa",
                                                                  "high": "2 GPa"}})
@example(sweep={}, vary={"simulation.relief_valve.area_law": {"factor": [0.5, 2.0]}})
def test_any_spec_document_gives_a_spec_or_one_input_error(sweep: dict, vary: dict) -> None:
    doc = {"sweep": sweep, "vary": vary}
    try:
        spec = parse_spec(tomllib.loads(tomli_w.dumps(doc)), file="spec.toml")
        check_plan(spec)
    except InputError as exc:
        assert str(exc).startswith(("spec.toml", "vary")), str(exc)
        return
    except (ValueError, TypeError) as exc:  # tomli_w refuses what TOML cannot hold
        assert "TOML" in type(exc).__name__ or not isinstance(exc, InputError)
        pytest.skip("not representable in TOML")
    # no silent change: every list entry holds exactly what was written
    for v in spec.vary:
        written = vary[v.key]
        if v.choices:
            assert [v.choices[int(i)] for i in v.values] == [w.strip() for w in written]
        elif v.kind == "values":
            assert list(v.values) == _written_values(v.key, written)
        if v.kind in ("range", "factor"):
            assert v.low <= v.high
    if "duration" in sweep:
        assert spec.duration is not None and 0 < spec.duration <= 3600
    if "rtol" in sweep:
        assert spec.rtol is not None and 1e-10 <= spec.rtol <= 1e-2


@FUZZ
@given(key=st.sampled_from(KEYS[:6] + ["simulation.relief_valve.area_law",
                                       "simulation.load.external_force"]), rhs=TEXT)
@example(key="simulation.fluid.bulk_modulus", rhs="1 GPa\u20131.6 GPa:4")
@example(key="simulation.fluid.bulk_modulus", rhs="1e9..2e9:3")
@example(key="simulation.relief_valve.area_law", rhs="seat,thesis")
def test_any_vary_option_gives_a_spec_or_one_input_error(key: str, rhs: str) -> None:
    try:
        spec = merge_vary(SweepSpec(), [f"{key}={rhs}"])
    except InputError as exc:
        assert str(exc).startswith("vary"), str(exc)  # the library key (the CLI: --vary)
        return
    v = spec.vary[0]
    assert v.key == key
    if choice_field(v.section, v.name) is not None:
        assert v.kind == "values" and v.choices and all(
            float(i) == int(i) for i in v.values)  # only names, never arithmetic
    for x in (*v.values, v.low, v.high, v.nominal):
        assert math.isnan(x) or math.isfinite(x)


SCENARIO_KEYS = st.sampled_from(["name", "description", "reference", "duration", "load",
                                 "hold_tolerance", "events", "verdicts", "refrence"])
EVENT = st.one_of(TEXT, st.sampled_from([
    "pump-stop at 1 s", "pump-start at 2 s", "pump-start at 1 s", "valve-wear 2 at 1 s",
    "load 5 kN from 1 s to 3 s", "load 6 kN at 2 s", "relief-setting 60 bar at 1 s",
    "suction-restriction 0.5 bar at 14 L/min from 2 s to 4 s", "pump-wear 2 at 1 s"]))
SC_VALUE: st.SearchStrategy[Any] = st.one_of(
    SCALAR, st.sampled_from(["step", "aileron", "hold", "hold 20 mm", "9 kN", "8 s", "1 mm",
                             "gust.csv", "missing.csv"]),
    st.lists(EVENT, max_size=4))


@FUZZ
@given(doc=st.dictionaries(SCENARIO_KEYS, SC_VALUE, max_size=5))
@example(doc={"load": "9 kN"})
@example(doc={"events": ["pump-start at 3 s"]})
@example(doc={"name": "", "reference": "gust.csv"})  # a load CSV as the reference (found by CI)
def test_any_scenario_file_gives_a_scenario_or_one_input_error(
        tmp_path_factory: pytest.TempPathFactory, doc: dict) -> None:
    folder = tmp_path_factory.mktemp("sc")
    (folder / "gust.csv").write_text("time [s],load [kN]\n0,6.88\n3,9\n", encoding="utf-8")
    f = folder / "s.toml"
    try:
        f.write_text(tomli_w.dumps(doc), encoding="utf-8")
    except (ValueError, TypeError):
        pytest.skip("not representable in TOML")
    try:
        sc = load_scenario_toml(f, 0.05)
    except InputError as exc:
        assert str(exc).startswith(str(f)), str(exc)
        return
    if isinstance(doc.get("load"), str) and doc["load"].strip() == "9 kN":
        assert sc.load_force is not None and set(sc.load_force) == {9000.0}
    if "duration" in doc:
        assert sc.duration == parse_quantity(doc["duration"], "s")
    assert [e.text for e in sc.events] == sorted(
        (" ".join(t.split()) for t in doc.get("events", [])),
        key=lambda t: [e.time for e in sc.events if e.text == t][0])


runner = CliRunner()


@FEW
@given(data=st.binary(max_size=200) | st.lists(PIECES, max_size=20).map(
    lambda p: "[vary]\n\"simulation.fluid.bulk_modulus\" = " + "".join(p) + "\n").map(str.encode))
def test_any_bytes_as_a_spec_file_exit_2_at_most(tmp_path_factory: pytest.TempPathFactory,
                                                 data: bytes) -> None:
    """At the CLI a bad spec is exit 2, one message, nothing written (no simulation runs:
    the plan fails first, or the one-row grid is refused for having nothing to run)."""
    folder = tmp_path_factory.mktemp("spec")
    spec, out = folder / "spec.toml", folder / "out"
    spec.write_bytes(data)
    r = runner.invoke(app, ["sweep", "--example", "thesis-as-built", str(spec), "--out",
                            str(out), "--jobs", "1", "--no-plots"])
    text = (r.stdout or "") + (r.stderr or "")
    assert r.exit_code in (0, 1, 2), text[-2000:]
    assert "Traceback" not in text and "internal error" not in text, text[-2000:]
    if r.exit_code == 2:
        assert not out.exists()
        assert sum(line.startswith("error:") for line in text.splitlines()) == 1, text
