"""Option choices are named (issue 22 item 5): every ``*_OPTIONS`` tuple has one named
constant per choice at its index, the design-file reader and writer round-trip each name,
and no module compares a choice field to a bare number or uses it as a coefficient."""

from __future__ import annotations

import ast
import dataclasses
import importlib
from pathlib import Path

import pytest

from hydsize.components._param import choice_index, choice_names
from hydsize.simulation.parameters import (
    SECTIONS,
    choice_label,
    circuit_from_sections,
    circuit_to_sections,
    thesis_as_built_parameters,
)

#: (section, field) → (module, options tuple, {choice name: constant name}).
NAMED = {
    ("relief_valve", "area_law"): ("hydsize.components.relief_valve", "AREA_LAWS",
                                   {"seat": "AREA_SEAT", "thesis": "AREA_THESIS"}),
    ("relief_valve", "flow_force"): ("hydsize.components.relief_valve", "FLOW_FORCE_OPTIONS",
                                     {"off": "FLOW_FORCE_OFF", "on": "FLOW_FORCE_ON"}),
    ("relief_valve", "spring_chamber"): (
        "hydsize.components.relief_valve", "SPRING_CHAMBER_OPTIONS",
        {"vented": "SPRING_CHAMBER_VENTED", "tank": "SPRING_CHAMBER_TANK"}),
    ("accumulator", "oil_compressibility"): (
        "hydsize.components.accumulator", "OIL_COMPRESSIBILITY_OPTIONS",
        {"off": "OIL_COMPRESSIBILITY_OFF", "on": "OIL_COMPRESSIBILITY_ON"}),
    ("pump", "control"): ("hydsize.components.pump", "CONTROL_OPTIONS",
                          {"fixed": "CONTROL_FIXED",
                           "pressure-compensated": "CONTROL_COMPENSATED"}),
    ("pump", "ripple"): ("hydsize.components.pump", "RIPPLE_OPTIONS",
                         {"off": "RIPPLE_OFF", "thesis": "RIPPLE_THESIS"}),
    ("servo_valve", "internal_leakage_law"): (
        "hydsize.components.servo_valve", "LEAKAGE_LAWS",
        {"laminar": "LEAKAGE_LAMINAR", "orifice": "LEAKAGE_ORIFICE"}),
    ("cylinder", "friction_model"): ("hydsize.components.cylinder", "FRICTION_MODELS",
                                     {"viscous": "FRICTION_VISCOUS",
                                      "polynomial": "FRICTION_POLYNOMIAL"}),
    ("load", "retraction"): ("hydsize.simulation.parameters", "LOAD_RETRACTION_OPTIONS",
                             {"aided": "LOAD_RETRACTION_AIDED",
                              "opposed": "LOAD_RETRACTION_OPPOSED"}),
}

#: Numeric 0/1 switches that are not file choices but are compared like them (none left:
#: ``cylinder.friction_model`` became a named choice).
SWITCHES: set[str] = set()

#: Parameter-vector slots (simulation/states.py) that carry a choice's stored index.
CHOICE_SLOTS = {"K_RV_AREA_LAW", "K_RV_SPRING_CHAMBER", "K_ACC_OIL_COMP", "K_PUMP_CONTROL",
                "K_LOAD_MODE", "K_FMODEL"}

#: The options tuples' names.
OPTION_TUPLES = {tuple_name for _, tuple_name, _ in NAMED.values()}

SRC = Path(__file__).resolve().parents[1] / "src" / "hydsize"


def _choice_fields() -> dict[tuple[str, str], tuple[str, ...]]:
    out = {}
    for sec, cls in SECTIONS.items():
        for f in dataclasses.fields(cls):
            names = choice_names(f)
            if names is not None:
                out[(sec, f.name)] = names
    return out


def test_every_choice_parameter_has_named_constants():
    """A new choice parameter must be added to NAMED (and get its constants)."""
    assert set(_choice_fields()) == set(NAMED)


@pytest.mark.parametrize("key", sorted(NAMED))
def test_constants_match_the_options_tuple(key):
    module, tuple_name, constants = NAMED[key]
    mod = importlib.import_module(module)
    options = getattr(mod, tuple_name)
    assert options == _choice_fields()[key]
    assert set(constants) == set(options)
    values = [getattr(mod, c) for c in constants.values()]
    assert len(set(values)) == len(values)
    for name, const in constants.items():
        value = getattr(mod, const)
        assert isinstance(value, float)
        assert value == float(options.index(name))
        assert options[int(value)] == name


@pytest.mark.parametrize("key", sorted(NAMED))
def test_names_round_trip_through_the_design_file_reader_and_writer(key):
    sec, fld = key
    module, tuple_name, constants = NAMED[key]
    mod = importlib.import_module(module)
    options = getattr(mod, tuple_name)
    base = circuit_to_sections(thesis_as_built_parameters())
    # a compensated pump needs its relief 10 % above the setting: 60 bar under the thesis's 70
    base["pump"]["compensator_setting"] = 60e5
    for name, const in constants.items():
        value = getattr(mod, const)
        assert choice_index(options, name, f"simulation.{sec}.{fld}") == value
        sections = {s: dict(v) for s, v in base.items()}
        sections[sec][fld] = name
        circuit = circuit_from_sections(sections)
        assert getattr(getattr(circuit, sec), fld) == value
        assert choice_label(sec, fld, value) == name


def _is_choice(node: ast.AST, fields: set[str]) -> bool:
    if isinstance(node, ast.Attribute):
        return node.attr in fields
    if isinstance(node, ast.Name):
        return node.id in fields
    if isinstance(node, ast.Subscript):
        return isinstance(node.slice, ast.Name) and node.slice.id in CHOICE_SLOTS
    return False


def _is_number(node: ast.AST) -> bool:
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        node = node.operand
    if isinstance(node, (ast.Tuple, ast.List, ast.Set)):
        return bool(node.elts) and all(_is_number(e) for e in node.elts)
    return (isinstance(node, ast.Constant) and isinstance(node.value, (int, float))
            and not isinstance(node.value, bool))


def magic_choice_uses(source: str, fields: set[str]) -> list[tuple[int, str]]:
    """Return (line, text) of comparisons of a choice to a number, arithmetic with one and
    an option tuple indexed by a number."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            if any(_is_choice(o, fields) for o in operands) and any(
                    _is_number(o) for o in operands):
                found.append((node.lineno, ast.unparse(node)))
        elif isinstance(node, ast.BinOp) and (_is_choice(node.left, fields)
                                               or _is_choice(node.right, fields)):
            found.append((node.lineno, ast.unparse(node)))
        elif (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
              and node.value.id in OPTION_TUPLES and _is_number(node.slice)):
            found.append((node.lineno, ast.unparse(node)))  # a name by its magic index
    return found


def test_the_scan_finds_magic_comparisons_and_coefficients():
    """The scan itself can fail: each form of a magic use is found, named uses are not."""
    fields = {fld for _, fld in NAMED} | SWITCHES
    bad = ("if rv.spring_chamber == 1.0: pass\n"
           "x = q[K_LOAD_MODE] != 0.0\n"
           "y = rv.spring_chamber * p_t\n"
           "z = area_law == 0\n"
           "w = c.friction_model not in (0.0, 1.0)\n"
           "v = pump_control == CONTROL_OPTIONS[1]\n")
    assert [line for line, _ in magic_choice_uses(bad, fields)] == [1, 2, 3, 4, 5, 6]
    good = ("if rv.spring_chamber == SPRING_CHAMBER_TANK: pass\n"
            "x = q[K_LOAD_MODE] == LOAD_RETRACTION_OPPOSED\n"
            "y = rv.flow_force_coefficient * 2.0\n"
            "z = AREA_LAWS[int(rv.area_law)]\n")
    assert magic_choice_uses(good, fields) == []


def test_no_module_compares_a_choice_to_a_bare_number():
    fields = {fld for _, fld in NAMED} | SWITCHES
    found = [f"{path.relative_to(SRC)}:{line}: {text}"
             for path in sorted(SRC.rglob("*.py"))
             for line, text in magic_choice_uses(path.read_text(encoding="utf-8"), fields)]
    assert found == []
