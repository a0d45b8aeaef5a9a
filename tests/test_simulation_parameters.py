"""CircuitParameters: sections round trip, defaults with sources, errors (docs/model.md §3.9)."""

import dataclasses
import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize.errors import InputError, ParameterError
from hydsize.simulation.parameters import (
    SECTIONS,
    CircuitParameters,
    circuit_from_sections,
    circuit_to_sections,
    parameter_fields,
    parameter_table_markdown,
    thesis_as_built_parameters,
)
from hydsize.units import ureg

DOCS = Path(__file__).resolve().parents[1] / "docs" / "simulation.md"


def test_round_trip_is_exact():
    p = thesis_as_built_parameters()
    s = circuit_to_sections(p)
    assert circuit_from_sections(s) == p
    assert circuit_to_sections(circuit_from_sections(s)) == s


def test_section_names_are_circuit_fields():
    names = [f.name for f in dataclasses.fields(CircuitParameters)]
    assert sorted(names) == sorted(list(SECTIONS) + ["relief_calibration"])


def test_missing_values_take_defaults_and_required_ones_are_named():
    s = circuit_to_sections(thesis_as_built_parameters())
    del s["reservoir"]["damping_ratio"]
    assert circuit_from_sections(s).reservoir.damping_ratio == 0.05
    del s["cylinder"]["moving_mass"]
    with pytest.raises(InputError, match=r"simulation\.cylinder\.moving_mass.*missing"):
        circuit_from_sections(s, file="design.toml")


def test_unknown_key_suggests_closest():
    s = circuit_to_sections(thesis_as_built_parameters())
    s["pump"]["displacment"] = 1e-5
    with pytest.raises(InputError, match=r"simulation\.pump\.displacment.*Did you mean "
                                         r"'displacement'"):
        circuit_from_sections(s)
    s = {"resevoir": {}}
    with pytest.raises(InputError, match=r"simulation\.resevoir.*'reservoir'"):
        circuit_from_sections(s)


def test_non_physical_values_raise_parameter_error():
    s = circuit_to_sections(thesis_as_built_parameters())
    s["relief_valve"]["chamber_volume"] = 0.0
    with pytest.raises(ParameterError, match=r"chamber_volume = 0 m\*\*3 is not physical"):
        circuit_from_sections(s)
    s = circuit_to_sections(thesis_as_built_parameters())
    s["reservoir"]["piston_mass"] = -19.2
    with pytest.raises(ParameterError, match="piston_mass = -19.2 kg"):
        circuit_from_sections(s)


def test_every_field_has_units_doc_and_source():
    rows = parameter_fields()
    assert len(rows) == sum(len(dataclasses.fields(c)) for c in SECTIONS.values())
    for sec, name, unit, display, default, doc, source in rows:
        u = ureg.Unit(unit)
        ureg.Quantity(1.0, u).to(display)  # display unit compatible with the SI unit
        assert doc and source, (sec, name)
        if default is not None:
            assert math.isfinite(default)
            assert "required" not in source


def test_thesis_values_from_model_tables():
    p = thesis_as_built_parameters()
    # docs/model.md §2: 9.5 cm³ at 1500 rpm; 10 gpm; relief x_0 from 70 bar; accumulator Ø 12.7 mm
    assert p.pump.displacement * p.pump.speed * 6e4 == pytest.approx(14.25)
    assert p.servo_valve.rated_flow == pytest.approx(6.309e-4, rel=1e-3)
    assert p.relief_valve.spring_precompression == pytest.approx(4.0e-3, rel=1e-3)
    assert p.accumulator.inlet_area == pytest.approx(1.267e-4, rel=1e-3)
    assert p.load.external_force == 6880.0 and p.cylinder.moving_mass == 13.1


def test_docs_parameter_table_in_sync():
    assert parameter_table_markdown() in DOCS.read_text(encoding="utf-8"), (
        "regenerate the table in docs/simulation.md from parameter_table_markdown()")


@settings(max_examples=30, deadline=None)
@given(st.floats(0.5, 2.0), st.floats(0.5, 2.0), st.floats(0.5, 2.0))
def test_round_trip_property(a, b, c):
    s = circuit_to_sections(thesis_as_built_parameters())
    s["cylinder"]["dead_volume"] *= a
    s["pump"]["speed"] *= b
    s["reservoir"]["damping_ratio"] *= c
    p = circuit_from_sections(s)
    assert circuit_to_sections(p) == s


def test_a_parameter_key_is_checked_where_it_is_made() -> None:
    """ParameterKey (issue 22 item 5): typed names between the layers; a wrong one fails
    with the closest known name, a good one reads and changes the circuit."""
    from hydsize.simulation.parameters import ParameterKey

    with pytest.raises(InputError, match=r"simulation\.fluid\.bulk_modulu.*bulk_modulus"):
        ParameterKey("fluid", "bulk_modulu")
    with pytest.raises(InputError, match=r"simulation\.fluidd.*'fluid'"):
        ParameterKey.parse("fluidd.bulk_modulus")
    key = ParameterKey.parse("fluid.bulk_modulus")
    assert key == ParameterKey("fluid", "bulk_modulus") and str(key) == "fluid.bulk_modulus"
    assert key.file_key == "simulation.fluid.bulk_modulus" and key.unit == "Pa"
    assert key.choices is None and key.label(1.2e9) == 1.2e9
    friction = ParameterKey("cylinder", "friction_model")
    assert friction.choices == ("viscous", "polynomial") and friction.label(1.0) == "polynomial"
    assert sorted([friction, key]) == [ParameterKey("cylinder", "friction_model"), key]
    p = thesis_as_built_parameters()
    q = p.with_values({key: 1.2e9, friction: "polynomial"})
    assert q == p.replace(fluid={"bulk_modulus": 1.2e9}, cylinder={"friction_model": 1.0})
    assert q.value(key) == 1.2e9 and q.value(friction) == 1.0
    assert p.with_values({}) is p
    with pytest.raises(ParameterError):
        p.with_values({key: -1.0})
