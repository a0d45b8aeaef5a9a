"""Requirements files: every key documented, and bad input gives one clear error."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

from hydsize.errors import InputError
from hydsize.examples import example_text
from hydsize.io.requirements_file import (
    REQUIREMENT_KEYS,
    known_keys,
    load_requirements,
    parse_requirements,
)

ROOT = Path(__file__).resolve().parents[1]


def thesis_data() -> dict:
    return tomllib.loads(example_text("thesis"))


def with_value(section: str, key: str, value: object) -> dict:
    data = thesis_data()
    data.setdefault(section, {})[key] = value
    return data


def test_thesis_example_reads_to_si() -> None:
    req = parse_requirements(thesis_data(), file="thesis.toml")
    assert req.max_step == pytest.approx(0.05)
    assert req.supply_pressure == pytest.approx(70e5)  # 70 bar gauge
    assert req.pump_speed == pytest.approx(25.0)  # 1500 rpm in rev/s
    assert req.flow_margin == pytest.approx(0.35)
    assert req.reservoir_pressure == pytest.approx(2.8e5)
    assert req.accumulator_precharge_fraction == pytest.approx(0.9)
    assert req.relief_cracking_pressure == pytest.approx(70e5)  # default: the supply pressure


def test_optional_keys() -> None:
    data = thesis_data()
    data["supply"]["relief_cracking_pressure"] = "75 bar"
    data["pump"] = {"min_inlet_pressure_abs": "0.8 bar"}
    data["fluid"] = {"bulk_modulus": "1.2 GPa", "density": "870 kg/m^3"}
    data["criteria"] = {"valve_frequency_ratio": 4, "kv_band_factor": 2}
    data["selection"] = {"servo_valve": "some-id", "cylinder_area": "15.8 cm^2"}
    req = parse_requirements(data, file="f.toml")
    assert req.relief_cracking_pressure == pytest.approx(75e5)
    assert req.pump_min_inlet_pressure_abs == pytest.approx(0.8e5)
    assert req.fluid.bulk_modulus == pytest.approx(1.2e9)
    assert req.valve_frequency_ratio == 4
    assert req.pins == {"servo_valve": "some-id"}
    assert req.cylinder_area == pytest.approx(15.8e-4)


@pytest.mark.parametrize(
    ("data_edit", "pattern"),
    [
        (lambda d: d["motion"].pop("max_step"), r"f\.toml › motion\.max_step: missing key.*50 mm"),
        (lambda d: d.pop("load"), r"f\.toml › load\.force: missing section \[load\]"),
        (lambda d: d["motion"].update(max_stepp="50 mm"),
         r"motion\.max_stepp: unknown key.*Did you mean 'max_step'"),
        (lambda d: d.update(motoin={}), r"\[motoin\]: unknown section.*Did you mean 'motion'"),
        (lambda d: d["motion"].update(max_step="50 kg"),
         r"motion\.max_step: wrong dimension \[mass\]; got '50 kg'; expected m or a compatible"),
        (lambda d: d["motion"].update(max_step=50), r"motion\.max_step: a bare number is ambiguous"),
        (lambda d: d["motion"].update(moving_mass="-13.1 kg"),
         r"motion\.moving_mass: must not be negative; got '-13.1 kg'"),
        (lambda d: d["motion"].update(settling_time="0 s"), r"settling_time: must not be zero"),
        (lambda d: d["motion"].update(settling_time="nan s"), r"settling_time: not a finite"),
        (lambda d: d["motion"].update(settling_time="inf s"), r"settling_time: not a finite"),
        (lambda d: d["motion"].update(settling_time="1000 s"),
         r"settling_time: outside the sensible range; got '1000 s'.*between 0\.001 and 100 s"),
        (lambda d: d["motion"].update(max_step="300 mm"),
         r"max_step: the step does not fit in the stroke.*at most half the stroke \(250 mm\)"),
        (lambda d: d["supply"].update(flow_margin="abc"), r"flow_margin: cannot read this quantity"),
        (lambda d: d.update(selection={"servo_valve": 3}), r"selection\.servo_valve: a pinned"),
        (lambda d: d.update(load="6880 N"), r"load: must be a table"),
    ],
)
def test_bad_input_messages(data_edit, pattern: str) -> None:  # type: ignore[no-untyped-def]
    data = thesis_data()
    data_edit(data)
    with pytest.raises(InputError, match=pattern):
        parse_requirements(data, file="f.toml")


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"nope\.toml: file not found"):
        load_requirements(tmp_path / "nope.toml")


def test_toml_syntax_error_names_the_line(tmp_path: Path) -> None:
    f = tmp_path / "bad.toml"
    f.write_text('[motion]\nmax_step = "50 mm"\nstroke = \n')
    with pytest.raises(InputError, match=r"bad\.toml: TOML syntax error.*line 3"):
        load_requirements(f)


def test_every_key_is_documented() -> None:
    """docs/requirements.md documents every key with its unit and default."""
    doc = (ROOT / "docs" / "requirements.md").read_text(encoding="utf-8")
    for dotted in known_keys():
        section, key = dotted.split(".")
        assert re.search(rf"\[{section}\]", doc), section
        assert f"`{key}`" in doc, dotted
    for k in REQUIREMENT_KEYS:
        if not k.required:
            assert k.default.split(" (")[0] in doc, (k.name, k.default)


# --- differential cylinders: [cylinder] and load.retraction_force (issue 17) ----------------

def differential(**cylinder: object) -> dict:
    data = thesis_data()
    data["cylinder"] = {"type": "differential", **cylinder}
    return data


def test_differential_keys_read_to_si() -> None:
    data = differential(area_ratio=2, bore="63 mm", rod="44.5 mm")
    data["load"]["retraction_force"] = "3 kN"
    req = parse_requirements(data, file="f.toml")
    assert req.differential and req.cylinder_type == "differential"
    assert req.cylinder_area_ratio == 2.0 and req.retraction_force == pytest.approx(3000.0)
    assert req.cylinder_bore == pytest.approx(0.063) and req.cylinder_rod == pytest.approx(0.0445)
    assert req.retraction_load == pytest.approx(3000.0)
    # without a retraction load the constant F_L aids retraction: −F_L opposes it
    assert parse_requirements(differential(), file="f.toml").retraction_load == -6880.0
    assert not parse_requirements(thesis_data(), file="f.toml").differential  # the default


def _with_retraction(data: dict) -> dict:
    data["load"]["retraction_force"] = "3 kN"
    return data


@pytest.mark.parametrize("data, key, value, expected", [
    (differential() | {"cylinder": {"type": "single-rod"}}, "cylinder.type", "single-rod",
     '"double-rod", "differential"'),
    (_with_retraction(thesis_data()), "load.retraction_force", "3 kN",
     'cylinder.type = "differential"'),
    (thesis_data() | {"cylinder": {"area_ratio": 2}}, "cylinder.area_ratio", "2",
     'cylinder.type = "differential"'),
    (differential(area_ratio=1), "cylinder.area_ratio", "1", "in (1, 5]"),
    (differential(area_ratio=6), "cylinder.area_ratio", "6", "between 1 and 5"),
    (differential(bore="50 mm", rod="50 mm"), "cylinder.rod", "50 mm",
     "smaller than cylinder.bore = 50 mm"),
    (differential(bore="50 mm"), "cylinder.rod", None, "together"),
    (differential(bore="50 mm", rod="22 mm", area_ratio=3), "cylinder.area_ratio", "3",
     "bore²/(bore² − rod²) = 1.24"),
])
def test_differential_bad_input_names_file_key_value_expected(data, key, value, expected) -> None:  # type: ignore[no-untyped-def]
    """Issue 17's bad input: one message with the file, the key, the value and what was
    expected (the CLI turns it into exit 2, nothing written: tests/test_cli_size.py)."""
    with pytest.raises(InputError) as info:
        parse_requirements(data, file="req.toml")
    msg = str(info.value)
    assert msg.startswith("req.toml") and key in msg and expected in msg, msg
    if value is not None:
        assert value in msg, msg
