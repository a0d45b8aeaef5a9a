"""Consistency of every bundled catalogue entry, and the thesis's numbers they carry.

Reference values name their source: "thesis" is Condessa (2024) as restated in
docs/model.md §2; data-sheet values cite catalog-sources.md's document and page.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from hydsize.catalog import FIELDS, bundled_catalog_dir, derived_values, load_catalog, parse_part
from hydsize.requirements import ROLES
from hydsize.units import parse_quantity

ROOT = Path(__file__).resolve().parents[1]
GPM = 3.785411784e-3 / 60  # US gallon per minute [m³/s]

CATALOG = load_catalog()
PARTS = list(CATALOG)
FILES = sorted(bundled_catalog_dir().glob("*.toml"))


def test_bundled_folder_holds_the_repository_catalogs() -> None:
    """The catalogues hydsize finds are the repository's, whether it is installed editable
    (src/hydsize/catalog/loader.py → parents[3] / "catalogs") or from the wheel
    (hydsize/catalogs inside the package)."""
    repo = sorted((ROOT / "catalogs").glob("*.toml"))
    assert [f.name for f in FILES] == [f.name for f in repo]
    for mine, theirs in zip(FILES, repo, strict=True):
        assert mine.read_bytes() == theirs.read_bytes(), mine.name
    assert len(FILES) >= 6


def test_wheel_ships_the_catalogues() -> None:
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())
    force = pyproject["tool"]["hatch"]["build"]["targets"]["wheel"]["force-include"]
    assert force.get("catalogs") == "hydsize/catalogs"


def test_one_file_per_required_series() -> None:
    series = {(CATALOG.file_info[str(f)].manufacturer, CATALOG.file_info[str(f)].role)
              for f in FILES}
    for expected in [("Bosch Rexroth", "cylinder"), ("Bosch Rexroth", "pump"),
                     ("Bosch Rexroth", "relief_valve"), ("Moog", "servo_valve"),
                     ("HYDAC", "accumulator"), ("Parker", "reservoir")]:
        assert expected in series


def test_every_role_has_parts() -> None:
    for role in ROLES:
        assert CATALOG.parts(role), role


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_file_header(path: Path) -> None:
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    assert doc["schema_version"] == 1
    assert doc["source"]["document"].strip() and doc["source"]["number"].strip()


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_value_is_a_string_and_every_entry_has_its_source(path: Path) -> None:
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    ids = [e["id"] for e in doc["parts"]]
    assert len(ids) == len(set(ids))
    role = doc["role"]
    for entry in doc["parts"]:
        assert entry["source"].strip() and entry["type_code"].strip()
        for key, value in entry.items():
            spec = FIELDS[role].get(key)
            if spec is not None and spec.kind == "quantity":
                assert isinstance(value, str), (entry["id"], key)
                parse_quantity(value, spec.unit)  # units parse (raises otherwise)


def test_ids_unique_across_all_files() -> None:
    ids = []
    for path in FILES:
        ids += [e["id"] for e in tomllib.loads(path.read_text(encoding="utf-8"))["parts"]]
    assert len(ids) == len(set(ids)) == len(PARTS)


@pytest.mark.parametrize("part", PARTS, ids=lambda p: p.id)
def test_derived_values_match_their_inputs(part) -> None:
    """area = π/4 (bore² − rod²), K_v = Q_n/√Δp_n, ratio = A_S/A_T, … to 0.1 %."""
    computed = derived_values(part.role, part.data)
    for name in part.derived:
        assert name in computed, f"{part.id}: {name} is marked derived but has no formula"
        assert part.get(name) == pytest.approx(computed[name][0], rel=1e-3), (part.id, name)
    # a value that could be derived but is not marked is read: it must still agree (1 %)
    for name, (value, _) in computed.items():
        if name in part.data and name not in part.derived:
            assert part.get(name) == pytest.approx(value, rel=1e-2), (part.id, name)


@pytest.mark.parametrize("part", PARTS, ids=lambda p: p.id)
def test_ratings_positive_and_geometry_sane(part) -> None:
    for name, v in part.data.items():
        if isinstance(v, float):
            assert v > 0, (part.id, name)
    if part.role == "cylinder":
        assert part.get("rod") < part.get("bore")


@pytest.mark.parametrize("part", PARTS, ids=lambda p: p.id)
def test_every_field_has_a_source(part) -> None:
    for name in part.data:
        assert part.field_source(name).strip(), (part.id, name)


@pytest.mark.parametrize("part", PARTS, ids=lambda p: p.id)
def test_raw_round_trips_through_parse_part(part) -> None:
    """A design file copies Part.to_table(); parse_part must read it back unchanged."""
    again = parse_part(part.to_table(), role=part.role, file="design.toml",
                       where=f"parts.{part.role}")
    assert again == part


@pytest.mark.parametrize("part", PARTS, ids=lambda p: p.id)
def test_part_round_trips_through_toml_text(part) -> None:
    """Part → [parts.<role>] written with tomli-w → read → parse_part gives the same part."""
    import tomli_w

    text = tomli_w.dumps({"parts": {part.role: part.to_table()}})
    table = tomllib.loads(text)["parts"][part.role]
    again = parse_part(table, role=part.role, file="design.toml", where=f"parts.{part.role}")
    assert again == part and again.data == part.data


# --- the thesis's parts (docs/model.md §2 "Parts the thesis selected") -------------------------


def test_thesis_cylinder() -> None:
    p = CATALOG.get("rexroth-cgt3-ms2-50-22-500")
    assert p.type_code == "CGT3 MS2 50/22-500"
    assert p.get("bore") == 0.050 and p.get("rod") == 0.022 and p.get("stroke") == 0.5
    assert p.get("area") == pytest.approx(1.58e-3, abs=0.005e-3)  # thesis: 1.58e-3 m²
    assert p.get("oil_volume") == pytest.approx(3.95e-4)  # thesis: 3.95e-4 m³
    assert p.get("mass") == pytest.approx(13.1)  # thesis: 13.1 kg
    assert p.get("rated_pressure") == pytest.approx(160e5)  # RE 17039/09.05 p.1
    # the thesis's "volume" is one chamber at mid-stroke, A·L/2 (our reading, 3 figures)
    assert p.get("oil_volume") == pytest.approx(p.get("area") * p.get("stroke") / 2, rel=5e-3)


def test_thesis_pump() -> None:
    p = CATALOG.get("rexroth-a10vo-53-18")
    assert p.get("displacement") == pytest.approx(18e-6)  # thesis: 18 cm³
    assert p.get("max_flow") == pytest.approx(59 / 6e4)  # thesis: 59 L/min
    assert p.get("suction_port_area") == pytest.approx(7.9e-4)  # thesis
    assert p.get("outlet_port_area") == pytest.approx(2.8e-4)  # thesis
    assert p.get("chamber_volume") == pytest.approx(6e-5)  # thesis
    assert p.flag("variable") is True
    # series 52/53 speed and suction limit were not found (catalog-sources.md §2, NF)
    assert p.get("max_speed") is None and p.get("suction_pressure_min_abs") is None


# thesis Table 4.3: rated flow [gpm] → K_v [m³/(s·√Pa)]; the text says 7 MPa, the values
# follow from Moog's 1000 psi = 68.95 bar total drop (docs/model.md §2 item 7)
TABLE_4_3 = {"moog-760-1gpm": (1, 2.40e-8), "moog-760-2.5gpm": (2.5, 6.01e-8),
             "moog-760-5gpm": (5, 1.20e-7), "moog-760c262a": (10, 2.40e-7),
             "moog-760-15gpm": (15, 3.61e-7)}


@pytest.mark.parametrize("pid", TABLE_4_3)
def test_moog_760_table_4_3(pid: str) -> None:
    gpm, kv_thesis = TABLE_4_3[pid]
    p = CATALOG.get(pid)
    assert p.get("rated_flow") == pytest.approx(gpm * GPM)
    assert p.get("rated_pressure_drop") == pytest.approx(1000 * 6894.757293168)  # 1000 psi
    # reproduced at the table's 3 figures; its 15 gpm value 3.61e-7 is one unit in the last
    # digit above Q_n/√Δp_n = 3.604e-7 (the only one that is)
    kv = p.get("flow_coefficient")
    if gpm == 15:
        assert kv == pytest.approx(kv_thesis, abs=1e-9)
    else:
        assert float(f"{kv:.3g}") == kv_thesis
    assert kv == pytest.approx(p.get("rated_flow") / math.sqrt(p.get("rated_pressure_drop")),
                               rel=1e-4)


def test_only_760c262a_has_a_natural_frequency() -> None:
    valves = CATALOG.parts("servo_valve")
    with_f = [p.id for p in valves if p.get("natural_frequency") is not None]
    assert with_f == ["moog-760c262a"]  # thesis gives 87.3 Hz for that valve only
    p = CATALOG.get("moog-760c262a")
    assert p.get("natural_frequency") == pytest.approx(87.3)
    assert p.get("damping_ratio") == pytest.approx(0.9) and "damping_ratio" in p.assumed
    assert p.get("spool_diameter") == pytest.approx(6.6e-3)  # thesis
    assert (p.get("radial_clearance_min"), p.get("radial_clearance_max")) == \
        pytest.approx((2.54e-6, 4.32e-6))  # thesis
    assert p.get("nominal_signal") == pytest.approx(10.0)


def test_servo_valve_leakage_data() -> None:
    """Thesis: K_vin 3.63e-9 (1 L/min at 21 MPa), pilot 2.90e-9 (0.8 L/min at 21 MPa)."""
    p = CATALOG.get("moog-760c262a")
    assert p.get("internal_leakage_coefficient") == pytest.approx(3.63e-9, rel=3e-3)
    assert p.get("pilot_leakage_coefficient") == pytest.approx(2.90e-9, rel=5e-3)
    assert p.get("internal_leakage_flow") == pytest.approx(1 / 6e4)
    assert p.get("pilot_leakage_pressure") == pytest.approx(21e6)


def test_thesis_relief_valve() -> None:
    p = CATALOG.get("rexroth-dbd-6k1x-315")
    expected = {"inlet_orifice_area": 1.13e-4, "poppet_mass": 0.1, "internal_volume": 1.63e-6,
                "seat_diameter": 4e-3, "cone_angle": math.radians(60), "spring_rate": 22000.0,
                "pressure_stage": 315e5}
    for name, value in expected.items():
        assert p.get(name) == pytest.approx(value), name


#: RE 25402/10.10 (and 2016-07, 2024-01) p.2 ordering code: size → the port it is named by;
#: type of connection G (threaded) for every size, K (cartridge) for 6, 10, 20, 30.
DBD_PORTS = {6: "G1/4", 8: "G3/8", 10: "G1/2", 15: "G3/4", 20: "G1", 25: "G1 1/4",
             30: "G1 1/2"}


def test_dbd_pressure_stages_from_re_25402() -> None:
    """Every (size, connection) the catalogue lists carries the stages of the ordering code,
    25, 50, 100, 200, 315, 400 bar (630: footnote not read), and no maximum flow (NF)."""
    groups: dict[tuple[str, str], list[float]] = {}
    for p in CATALOG.parts("relief_valve"):
        groups.setdefault((p.data["nominal_size"], p.data["connection"]), []).append(
            p.get("pressure_stage") / 1e5)
    assert ("NG6", "K (cartridge)") in groups
    assert {ng for ng, conn in groups if conn == "G (threaded)"} == \
        {f"NG{n}" for n in DBD_PORTS}
    for key, stages in groups.items():
        assert sorted(stages) == [25, 50, 100, 200, 315, 400], key
    assert all(p.get("max_flow") is None for p in CATALOG.parts("relief_valve"))  # NF


def test_dbd_threaded_ports_from_re_25402() -> None:
    for p in CATALOG.parts("relief_valve"):
        if p.data["connection"] == "G (threaded)":
            ng = int(str(p.data["nominal_size"])[2:])
            assert p.data["port_thread"] == DBD_PORTS[ng], p.id
            assert p.id == f"rexroth-dbd-{ng}g1x-{round(p.get('pressure_stage') / 1e5)}"


# chnfcs.com G77x table (S-3rd): rated flow at 35 bar per land [L/min], step time [ms]
G77X = {"moog-g771-4lpm": (4, 4), "moog-g771-10lpm": (10, 4), "moog-g772-10lpm": (10, 4),
        "moog-g772-19lpm": (19, 4), "moog-g772-38lpm": (38, 4), "moog-g773-38lpm": (38, 10),
        "moog-g773-57lpm": (57, 10)}


@pytest.mark.parametrize("pid", G77X)
def test_moog_g77x_rated_at_35_bar_per_land(pid: str) -> None:
    """The per-land rating 35 bar is stated as the total drop 2 × 35 = 70 bar
    (catalog-sources.md §7), so K_v = Q_n/√(70 bar); 210 bar maximum (same table)."""
    lpm, ms = G77X[pid]
    p = CATALOG.get(pid)
    assert p.get("rated_flow") == pytest.approx(lpm / 6e4)
    assert p.get("rated_pressure_drop") == pytest.approx(2 * 35e5)
    assert p.get("flow_coefficient") == pytest.approx(lpm / 6e4 / math.sqrt(70e5), rel=1e-4)
    assert p.get("step_response_time") == pytest.approx(ms * 1e-3)
    assert p.get("max_pressure") == pytest.approx(210e5)
    assert p.get("natural_frequency") is None  # not rated: estimated for the simulation
    # the 771/2/3 catalogue (P copy) rates the series 1 … 15 gpm at 1000 psi valve drop
    assert 0.99 * GPM <= p.get("rated_flow") * math.sqrt(1000 * 6894.757 / 70e5) <= 15.1 * GPM


def test_moog_d661() -> None:
    p = CATALOG.get("moog-d661-5628c")  # topsdevice.com (S-dist): 20 L/min at 35 bar/land
    assert p.get("rated_flow") == pytest.approx(20 / 6e4)
    assert p.get("rated_pressure_drop") == pytest.approx(70e5)
    assert p.get("step_response_time") == pytest.approx(6.5e-3)


@pytest.mark.parametrize("pid, gas, mass, port, flow", [
    ("hydac-sb330-4", 3.7, 15, "G1 1/4", 10), ("hydac-sb330-10", 9.3, 33, "G2", 15)])
def test_hydac_sb330(pid: str, gas: float, mass: float, port: str, flow: float) -> None:
    """HYDAC EN 3.201.32/05.24 via the S-2nd seed file: effective gas volume [L], mass [kg],
    fluid port, maximum flow [L/s]; 330 bar class (E 3.201.25 p.1)."""
    p = CATALOG.get(pid)
    assert p.get("volume") == pytest.approx(gas * 1e-3)
    assert p.get("mass") == pytest.approx(mass)
    assert p.data["port_thread"] == port
    assert p.get("max_flow") == pytest.approx(flow * 1e-3)
    assert p.get("max_pressure") == pytest.approx(330e5)
    assert p.get("inlet_diameter") is None  # not published: estimated for the simulation


def test_thesis_accumulator_area_from_diameter() -> None:
    p = CATALOG.get("hydac-sm50p-0.38")
    assert p.get("volume") == pytest.approx(3.8e-4)  # thesis
    assert p.get("precharge_pressure") == pytest.approx(6.75e6)  # thesis
    # docs/model.md inconsistency 3: a 12.7 mm circle is 1.27e-4 m², not Table 4.6's 1.27e-3
    assert p.get("inlet_area") == pytest.approx(1.27e-4, rel=3e-3)
    assert p.get("max_pressure") is None  # not given


def test_thesis_reservoir() -> None:
    p = CATALOG.get("parker-3810041")
    assert p.get("low_pressure_area") == pytest.approx(4.8e-2)  # thesis
    assert p.get("high_pressure_area") == pytest.approx(1.9e-3)  # thesis
    assert p.get("area_ratio") == pytest.approx(0.04, abs=0.0005)  # thesis: 0.04
    assert p.get("max_reservoir_pressure") == pytest.approx(2.75e5)  # thesis: 2.75 bar
    assert p.get("mass") == pytest.approx(19.2)


# --- A10V(S)O series 31 (FluiDyne p.5, reproducing RE 92701) ------------------------------

SERIES_31 = {18: 3300, 28: 3000, 45: 2600, 71: 2200, 100: 2000, 140: 1800}


def test_series_31_sizes_and_speeds() -> None:
    got = {round(p.get("displacement") * 1e6): round(p.get("max_speed") * 60)
           for p in CATALOG.parts("pump") if p.get("max_speed") is not None}
    assert got == SERIES_31


@pytest.mark.parametrize("part", [p for p in CATALOG.parts("pump")
                                  if p.get("max_power") is not None], ids=lambda p: p.id)
def test_series_31_power_and_torque_consistent(part) -> None:
    """P_max ≈ q_max · p_nom and T_max ≈ V_g · p_nom / 2π (data-sheet rounding, 3 %)."""
    q, p, vg = part.get("max_flow"), part.get("nominal_pressure"), part.get("displacement")
    assert part.get("max_power") == pytest.approx(q * p, rel=3e-2)
    assert part.get("max_torque") == pytest.approx(vg * p / (2 * math.pi), rel=3e-2)
    assert part.get("suction_pressure_min_abs") == pytest.approx(0.8e5)  # RE 92701-01-B p.27
