"""Design files (issue 21 item 5): a [simulation.*] value that `hydsize size` derives from the
requirements (or a setting that follows from them) edited on one side only is refused, never
ignored; every derived pair is tested (hydsize.io.design_file.DERIVED_SIMULATION)."""

from __future__ import annotations

import copy
import tomllib
from typing import Any

import pytest
import tomli_w

from hydsize.catalog import load_catalog
from hydsize.errors import DesignError
from hydsize.examples import example_text
from hydsize.io.design_file import DERIVED_SIMULATION, DerivedValue, parse_design
from hydsize.io.requirements_file import parse_requirements
from hydsize.search.build import build_design
from hydsize.simulation.parameters import choice_field, parameter_fields

UNITS = {(s, f): u for s, f, u, *_ in parameter_fields()}


@pytest.fixture(scope="module")
def document() -> dict[str, Any]:
    """thesis-as-built with the controller gains given, so that every pair is in play."""
    raw = tomllib.loads(example_text("thesis-as-built"))
    raw["controller"] = {"proportional_gain": "200 V/m", "integral_gain": "0.1 V/(m*s)"}
    raw["supply"]["pump_control"] = "fixed"
    raw["environment"]["fluid"] = "MIL-PRF-5606"
    raw.setdefault("fluid", {})["discharge_coefficient"] = 0.62
    built = build_design(parse_requirements(raw), raw, "req.toml", load_catalog())
    return tomllib.loads(tomli_w.dumps(built.document))


def test_the_design_as_written_is_consistent(document: dict[str, Any]) -> None:
    parse_design(copy.deepcopy(document), file="d.toml")


def _other(d: DerivedValue, value: Any) -> Any:
    """A different value of the same kind as the design file writes it."""
    options = choice_field(d.section, d.name)
    if options is not None:
        return next(o for o in options if o != value)
    unit = UNITS[(d.section, d.name)]
    if unit == "1":
        return float(value) * 0.9
    number, _, rest = str(value).partition(" ")
    return f"{float(number) * 1.2 + 1.0!r} {rest}"


@pytest.mark.parametrize("pair", DERIVED_SIMULATION, ids=lambda d: f"{d.section}.{d.name}")
def test_each_derived_simulation_value_edited_alone_is_refused(document: dict[str, Any],
                                                               pair: DerivedValue) -> None:
    doc = copy.deepcopy(document)
    sim = doc["simulation"][pair.section]
    # the pair is checked while the provenance is the one hydsize size writes for it
    doc["provenance"][pair.section][pair.name] = pair.provenance[0] + " (as written)"
    sim[pair.name] = _other(pair, sim[pair.name])
    with pytest.raises(DesignError) as info:
        parse_design(doc, file="d.toml")
    msg = str(info.value)
    assert msg.startswith(f"d.toml › simulation.{pair.section}.{pair.name}: the simulation "
                          "value does not follow from "), msg
    assert "edited: …" in msg


@pytest.mark.parametrize("pair", DERIVED_SIMULATION, ids=lambda d: f"{d.section}.{d.name}")
def test_an_edit_said_in_the_provenance_is_used(document: dict[str, Any],
                                                pair: DerivedValue) -> None:
    doc = copy.deepcopy(document)
    sim = doc["simulation"][pair.section]
    sim[pair.name] = _other(pair, sim[pair.name])
    doc["provenance"][pair.section][pair.name] = "edited: a study of this value"
    try:
        loaded = parse_design(doc, file="d.toml")
    except DesignError as exc:  # another rule may refuse the value itself; never this one
        assert "does not follow from" not in str(exc), str(exc)
        return
    assert loaded.simulation[pair.section][pair.name] != document["simulation"][pair.section][
        pair.name]


def test_an_edited_requirement_is_not_simulated_at_its_old_value(document: dict[str, Any]
                                                                 ) -> None:
    """The issue's case: [requirements.environment] altitude edited, simulation not."""
    doc = copy.deepcopy(document)
    doc["requirements"]["environment"]["altitude"] = "10000 m"
    with pytest.raises(DesignError, match=r"simulation\.load\.altitude: the simulation value does "
                                          r"not follow from requirements\.environment\.altitude; "
                                          r"got '0 m'; expected 10000 m"):
        parse_design(doc, file="d.toml")


def test_a_default_the_requirements_do_not_state_may_be_edited() -> None:
    """thesis-as-built states no fluid and no pump control: its [simulation.fluid] and
    pump.control are the design's own (defaults), editable without a provenance note."""
    raw = tomllib.loads(example_text("thesis-as-built"))
    built = build_design(parse_requirements(raw), raw, "req.toml", load_catalog())
    doc = tomllib.loads(tomli_w.dumps(built.document))
    doc["simulation"]["fluid"]["bulk_modulus"] = "1.0 GPa"
    doc["simulation"]["fluid"]["kinematic_viscosity"] = "30 mm**2/s"
    loaded = parse_design(doc, file="d.toml")
    assert loaded.simulation["fluid"]["bulk_modulus"] == 1.0e9


def test_an_edited_fluid_is_refused(document: dict[str, Any]) -> None:
    """A named fluid added to the requirements: its bulk modulus moves the sizing's ω_h (that
    rule speaks first); its viscosity, which the sizing does not use, this one."""
    doc = copy.deepcopy(document)
    doc["requirements"]["environment"] |= {"fluid": "MIL-PRF-5606", "fluid_temperature": "0 degC"}
    with pytest.raises(DesignError, match="does not follow from"):  # noqa: PT012
        parse_design(copy.deepcopy(doc), file="d.toml")
    fixed = parse_requirements(doc["requirements"])
    doc["simulation"]["fluid"]["bulk_modulus"] = f"{fixed.fluid.bulk_modulus!r} Pa"
    doc["simulation"]["fluid"]["density"] = f"{fixed.fluid.density!r} kg/m**3"
    doc["sizing"] = build_design(fixed, doc["requirements"], "req.toml",
                                 load_catalog()).document["sizing"]
    with pytest.raises(DesignError, match=r"simulation\.fluid\.kinematic_viscosity: the "
                                          r"simulation value does not follow from requirements\."
                                          r"environment\.fluid = 'MIL-PRF-5606' at "
                                          r"fluid_temperature = 0 °C"):
        parse_design(doc, file="d.toml")
