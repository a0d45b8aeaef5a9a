"""Estimated simulation parameters of catalogue parts (docs/catalogs.md "Estimated parameters").

The simulation needs values no data sheet gives: a pump's port areas and chamber volume, a
relief poppet's mass, seat, cone, spring, inlet orifice and chamber volume, a servo valve's
natural frequency and leakage where only its flow is rated, an accumulator's inlet
diameter.  Each is *estimated* here by one stated rule from the part's rated data, with a
plausible range (:class:`hydsize.components._param.PlausibleRange`) that the robustness
runs of ``size --verify`` cover (:mod:`hydsize.search.robustness`).

One function per rule, SI floats in and out; :func:`estimate_part` applies the rules a part
needs (only for parameters the part does not give) and says why a rule could not apply.
A rule whose input the part lacks gives no estimate: the parameter then stays *missing*
(the design is not simulable for want of a rated value, not of an estimate).

Anchors.  Where a rule scales from a part the thesis sized (Condessa 2024, Tables 4.1–4.7,
restated in docs/model.md §2), the anchor's numbers are the constants below, so that the
thesis's part is reproduced exactly by construction; the tests check such rules against
independent data where there is any.  Rules that use independent data (a line velocity
band, the ISO 228-1 thread of a port, a second-order step response) are tested against the
thesis's own part, which they do not see.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from hydsize.catalog.schema import Part
from hydsize.components._param import PlausibleRange
from hydsize.components.reservoir import (
    PISTON_DISC_THICKNESS,
    PISTON_MASS_RANGE,
    PLUNGER_EXTRA_LENGTH,
    ReservoirParameters,
    estimated_piston_mass,
)

# --- anchors: the thesis's parts (docs/model.md §2 "Parts the thesis selected") ------------

#: A10VO 53 size 18 (thesis pump table): displacement [m³], piston chamber volume V_P0 [m³].
THESIS_PUMP_DISPLACEMENT = 18e-6
THESIS_PUMP_CHAMBER_VOLUME = 6e-5
#: DBD…6K1X/315 (thesis relief table): size, stage [Pa], seat [m], cone [rad], poppet
#: [kg], chamber [m³], spring [N/m].
THESIS_RELIEF_SIZE = 6.0
THESIS_RELIEF_STAGE = 315e5
THESIS_RELIEF_SEAT = 4e-3
THESIS_RELIEF_CONE = math.radians(60.0)
THESIS_RELIEF_POPPET_MASS = 0.1
THESIS_RELIEF_VOLUME = 1.63e-6
THESIS_RELIEF_SPRING = 22000.0
#: Moog 760C262A (thesis valve table): −90° frequency [Hz]; leakage coefficients of a Moog
#: 760 measured per ISO 10770-1 §8.1.3 as the thesis states them (K_vin 3.63e-9 from 1 L/min
#: at 21 MPa, pilot 2.90e-9 from 0.8 L/min; the simulator's defaults) [m³/(s·√Pa)].
THESIS_VALVE_SERIES = ("Moog", "760")
THESIS_VALVE_FREQUENCY = 87.3
THESIS_VALVE_INTERNAL_LEAKAGE = 3.63e-9
THESIS_VALVE_PILOT_LEAKAGE = 2.90e-9
#: Spool damping ratio the step-response rule assumes: the thesis's assumed 0.9 (Table 4.3),
#: the simulator's default.
THESIS_VALVE_DAMPING = 0.9
#: HYDAC SM50P-0.38 (thesis Table 4.6): gas volume [m³], inlet diameter [m].
THESIS_ACCUMULATOR_VOLUME = 0.38e-3
THESIS_ACCUMULATOR_INLET = 12.7e-3

# --- independent data ------------------------------------------------------------------------

#: Recommended oil velocities [m/s] in suction and pressure lines (hytec-hydraulik.com FAQ
#: "Determination of the nominal width": suction 0.5…1.5, pressure 3…10 m/s; S-3rd, in line
#: with flodraulic.com "Line sizing and fluid velocity": suction 2–4 ft/s, pressure 15–25
#: ft/s).  A port is taken as wide as the line it feeds.
SUCTION_VELOCITY_BAND = (0.5, 1.5)
PRESSURE_VELOCITY_BAND = (3.0, 10.0)

#: ISO 228-1 parallel pipe threads: minor diameter D1 [m] (threadchart.net BSP chart, "Ø
#: Minor"; G1/4 and G3/8 also Mechanical Engineer's Pocket Book §4.1.38 Table 1: 11.445,
#: 14.950 mm).  The bore behind a port cannot exceed its thread's minor diameter.
ISO228_MINOR_DIAMETER: dict[str, float] = {
    "G1/4": 11.445e-3, "G3/8": 14.950e-3, "G1/2": 18.631e-3, "G3/4": 24.117e-3,
    "G1": 30.292e-3, "G1 1/4": 38.953e-3, "G1 1/2": 44.846e-3, "G2": 56.657e-3,
}

#: Rexroth DBD: the port thread each size is named by (RE 25402/10.10, 2016-07 and 2024-01
#: p.2 ordering code: "Size 6 (port G1/4)" … "Size 30 (port G1 1/2)").
DBD_SIZE_PORTS: dict[int, str] = {6: "G1/4", 8: "G3/8", 10: "G1/2", 15: "G3/4", 20: "G1",
                                  25: "G1 1/4", 30: "G1 1/2"}


#: SI unit and display unit of every parameter a rule here estimates (the simulator's own,
#: hydsize.simulation.parameters; a test keeps them equal).
SIM_UNITS: dict[tuple[str, str], tuple[str, str]] = {
    ("pump", "suction_port_area"): ("m**2", "cm**2"),
    ("pump", "outlet_port_area"): ("m**2", "cm**2"),
    ("pump", "chamber_volume"): ("m**3", "L"),
    ("relief_valve", "seat_diameter"): ("m", "mm"),
    ("relief_valve", "cone_angle"): ("rad", "degree"),
    ("relief_valve", "poppet_mass"): ("kg", "g"),
    ("relief_valve", "chamber_volume"): ("m**3", "cm**3"),
    ("relief_valve", "inlet_orifice_area"): ("m**2", "mm**2"),
    ("relief_valve", "spring_stiffness"): ("N/m", "N/mm"),
    ("servo_valve", "natural_frequency"): ("Hz", "Hz"),
    ("servo_valve", "internal_leakage_coefficient"): ("m**3/s/Pa**0.5", "m**3/s/Pa**0.5"),
    ("servo_valve", "pilot_leakage_coefficient"): ("m**3/s/Pa**0.5", "m**3/s/Pa**0.5"),
    ("accumulator", "inlet_diameter"): ("m", "mm"),
    ("reservoir", "piston_mass"): ("kg", "kg"),
}


@dataclass(frozen=True)
class Estimate:
    """One estimated simulation parameter.

    Attributes
    ----------
    section, field : str
        The simulation parameter (``[simulation.<section>] <field>``).
    value : float
        The estimate [SI unit of the parameter].
    low, high : float
        Its plausible range [same unit].
    rule : str
        Name of the rule (the function of this module that gave it).
    how : str
        The rule as applied, with its numbers and the source of each factor.
    """

    section: str
    field: str
    value: float
    low: float
    high: float
    rule: str
    how: str

    @property
    def plausible(self) -> PlausibleRange:
        """The range as a :class:`PlausibleRange` (its reason: the rule)."""
        return PlausibleRange(self.low, self.high, f"estimated ({self.rule}): {self.how}")

    @property
    def unit(self) -> str:
        """SI unit of the value."""
        return SIM_UNITS[(self.section, self.field)][0]

    def provenance(self, part_id: str) -> str:
        """The design file's provenance text of this value."""
        unit = "" if self.unit == "1" else f" {self.unit}"
        return (f"ESTIMATED ({self.rule}) for part {part_id}, which gives no value: "
                f"{self.how}; plausible {self.low:.4g} … {self.high:.4g}{unit}")


#: Prefix of the provenance of every estimated value (design files, reports).
ESTIMATED_PREFIX = "ESTIMATED ("


def rule_of(provenance: str) -> str | None:
    """The rule name of an estimated value's provenance text, None if it is not one."""
    m = re.match(r"ESTIMATED \(([a-z_]+)\)", provenance)
    return m.group(1) if m else None


# --- pump -----------------------------------------------------------------------------------


def port_area_from_flow(flow: float, velocity_band: tuple[float, float]) -> tuple[float, float, float]:
    """Port flow area from the rated flow at a recommended line velocity.

    A = q / v with v the geometric mean of the band; the band's ends give the range.

    Parameters
    ----------
    flow : float
        Rated (maximum) flow q_max [m³/s].
    velocity_band : (float, float)
        Recommended mean velocities (low, high) [m/s] (:data:`SUCTION_VELOCITY_BAND`,
        :data:`PRESSURE_VELOCITY_BAND`).

    Returns
    -------
    (area, low, high) : float
        Estimate and plausible range [m²]: q/√(v_lo·v_hi), q/v_hi, q/v_lo.

    References
    ----------
    hytec-hydraulik.com, "Determination of the nominal width" (suction 0.5…1.5 m/s,
    pressure 3…10 m/s).  Applied to the thesis's A10VO 18 (q_max 59 L/min) it gives 1.14e-3
    and 1.80e-4 m² for the 7.9e-4 and 2.8e-4 m² the thesis gives, both inside the bands.
    """
    v_lo, v_hi = velocity_band
    return flow / math.sqrt(v_lo * v_hi), flow / v_hi, flow / v_lo


def pump_chamber_volume(displacement: float) -> tuple[float, float, float]:
    """Pump chamber volume V_P0 from the displacement, scaled from the thesis's pump.

    V_P0 = (6e-5 m³ / 18 cm³) · V_g = 3.33·V_g (geometric similarity: volumes scale as
    the displacement, exponent 1).  Range: V_g (the thesis's own (3.21) takes V_P0 as the
    displacement per revolution, docs/model.md §2 item 5) … 2 × the estimate.

    Parameters
    ----------
    displacement : float
        Maximum displacement V_g [m³/rev].

    Returns
    -------
    (volume, low, high) : float
        [m³].
    """
    v = THESIS_PUMP_CHAMBER_VOLUME / THESIS_PUMP_DISPLACEMENT * displacement
    return v, displacement, 2.0 * v


# --- relief valve ---------------------------------------------------------------------------


def nominal_size_number(text: str | None) -> float | None:
    """The number of a nominal size text ("NG6", "6", "NG 10") [mm], None if none."""
    if not text:
        return None
    m = re.search(r"(\d+(?:\.\d+)?)", text)
    return float(m.group(1)) if m else None


def relief_seat_diameter(size: float) -> tuple[float, float, float]:
    """Seat diameter from the nominal size, scaled from the thesis's NG6 (Ø 4 mm).

    d = 4 mm · NG/6 (geometric similarity, exponent 1); range ×0.5 … ×1.5.

    Parameters
    ----------
    size : float
        Nominal size NG [mm].

    Returns
    -------
    (diameter, low, high) : float
        [m].
    """
    d = THESIS_RELIEF_SEAT * size / THESIS_RELIEF_SIZE
    return d, 0.5 * d, 1.5 * d


def relief_cone_angle() -> tuple[float, float, float]:
    """Poppet cone vertex angle: the thesis's 60°, range 30° … 90° [rad]."""
    return THESIS_RELIEF_CONE, math.radians(30.0), math.radians(90.0)


def relief_poppet_mass(size: float) -> tuple[float, float, float]:
    """Poppet mass from the nominal size, scaled from the thesis's NG6 (0.1 kg).

    m = 0.1 kg · (NG/6)³ (geometric similarity: mass ∝ size³); range ×0.25 … ×2 (the
    thesis's 0.1 kg may include the spring's moving share).

    Parameters
    ----------
    size : float
        Nominal size NG [mm].

    Returns
    -------
    (mass, low, high) : float
        [kg].
    """
    m = THESIS_RELIEF_POPPET_MASS * (size / THESIS_RELIEF_SIZE) ** 3
    return m, 0.25 * m, 2.0 * m


def relief_chamber_volume(size: float) -> tuple[float, float, float]:
    """Chamber volume V_rv from the nominal size, scaled from the thesis's NG6 (1.63 cm³).

    V = 1.63e-6 m³ · (NG/6)³ (geometric similarity); range ×0.5 … ×2.

    Parameters
    ----------
    size : float
        Nominal size NG [mm].

    Returns
    -------
    (volume, low, high) : float
        [m³].
    """
    v = THESIS_RELIEF_VOLUME * (size / THESIS_RELIEF_SIZE) ** 3
    return v, 0.5 * v, 2.0 * v


def relief_inlet_orifice_area(port_thread: str) -> tuple[float, float, float]:
    """Inlet orifice area from the valve's port thread (ISO 228-1 minor diameter D1).

    A = π/4·D1² (the bore behind the port as wide as the thread allows); range ×0.5 … ×1.5.

    Parameters
    ----------
    port_thread : str
        A key of :data:`ISO228_MINOR_DIAMETER` ("G1/4").

    Returns
    -------
    (area, low, high) : float
        [m²].

    References
    ----------
    ISO 228-1 minor diameters (threadchart.net BSP chart).  For the thesis's NG6 (port G1/4,
    RE 25402 p.2) it gives 1.03e-4 m² for the 1.13e-4 m² the thesis gives (−9 %).
    """
    d1 = ISO228_MINOR_DIAMETER[port_thread]
    a = math.pi / 4.0 * d1**2
    return a, 0.5 * a, 1.5 * a


def relief_spring_rate(stage: float, size: float) -> tuple[float, float, float]:
    """Spring rate from the pressure stage and size, scaled from the thesis's NG6/315.

    k = 22 000 N/m · (p_stage / 315 bar) · (NG / 6): the spring of each stage is compressed
    as far at the stage's highest setting as the thesis's at 315 bar, and that travel scales
    with the size (geometric similarity: force ∝ p·d², travel ∝ d).  Range ×0.5 … ×2.

    Parameters
    ----------
    stage : float
        Pressure stage (highest setting) [Pa gauge].
    size : float
        Nominal size NG [mm].

    Returns
    -------
    (rate, low, high) : float
        [N/m].
    """
    k = THESIS_RELIEF_SPRING * stage / THESIS_RELIEF_STAGE * size / THESIS_RELIEF_SIZE
    return k, 0.5 * k, 2.0 * k


# --- servo valve ----------------------------------------------------------------------------


def natural_frequency_from_step(step_time: float, damping: float = THESIS_VALVE_DAMPING
                                ) -> tuple[float, float, float]:
    """Spool natural frequency (−90° point) from a 0–100 % step response time.

    A second-order spool first reaches 100 % at t_r = (π − arccos ζ) / (ω_n √(1 − ζ²))
    (Ogata, *Modern Control Engineering*, 5th ed., 2010, §5-3, rise time of the underdamped
    second-order system), so ω_n = (π − arccos ζ) / (t_r √(1 − ζ²)); its phase is −90° at
    ω_n.  ζ = 0.9, the thesis's assumed damping.  Range ×0.5 … ×2 (the data sheet's
    definition of the step time and ζ are not stated).

    Parameters
    ----------
    step_time : float
        0–100 % step response time t_r [s].
    damping : float
        Damping ratio ζ, 0 < ζ < 1 [-].

    Returns
    -------
    (frequency, low, high) : float
        [Hz].
    """
    wn = (math.pi - math.acos(damping)) / (step_time * math.sqrt(1.0 - damping**2))
    f = wn / (2.0 * math.pi)
    return f, 0.5 * f, 2.0 * f


def natural_frequency_from_series(same_series: bool) -> tuple[float, float, float]:
    """Spool natural frequency of a valve whose data sheet gives no dynamics: the thesis's
    Moog 760C262A, 87.3 Hz.

    Range ×0.5 … ×2 for the Moog 760 series (same construction; Moog's G771/G772 quote one
    4 ms step time for rated flows 4 … 38 L/min, so the frequency is taken independent of
    the rated flow within a family), ×0.25 … ×4 for another make or series.

    Returns
    -------
    (frequency, low, high) : float
        [Hz].
    """
    f = THESIS_VALVE_FREQUENCY
    lo, hi = (0.5, 2.0) if same_series else (0.25, 4.0)
    return f, lo * f, hi * f


def valve_leakage_from_series(coefficient: float, same_series: bool) -> tuple[float, float, float]:
    """Leakage coefficient q/√p of a valve that rates no leakage: the one measured on the
    thesis's Moog 760 (same pilot stage).

    Range ×0.5 … ×3 in the Moog 760 series (the ``[tolerances]`` valve-leakage band),
    ×0.25 … ×4 for another make or series.

    Parameters
    ----------
    coefficient : float
        The measured coefficient [m³/(s·√Pa)] (:data:`THESIS_VALVE_INTERNAL_LEAKAGE` or
        :data:`THESIS_VALVE_PILOT_LEAKAGE`).

    Returns
    -------
    (coefficient, low, high) : float
        [m³/(s·√Pa)].
    """
    lo, hi = (0.5, 3.0) if same_series else (0.25, 4.0)
    return coefficient, lo * coefficient, hi * coefficient


# --- accumulator ----------------------------------------------------------------------------


def accumulator_inlet_diameter(volume: float, port_thread: str | None = None
                               ) -> tuple[float, float, float]:
    """Fluid inlet diameter from the gas volume, scaled from the thesis's SM50P-0.38.

    d = 12.7 mm · (V_0 / 0.38 L)^(1/3) (geometric similarity: a length ∝ volume^(1/3));
    range ×0.5 … ×2, capped at the minor diameter of the fluid port's ISO 228-1 thread
    when the part names it (the bore cannot exceed it).

    Parameters
    ----------
    volume : float
        Gas volume V_0 [m³].
    port_thread : str, optional
        A key of :data:`ISO228_MINOR_DIAMETER`.

    Returns
    -------
    (diameter, low, high) : float
        [m].
    """
    d = THESIS_ACCUMULATOR_INLET * (volume / THESIS_ACCUMULATOR_VOLUME) ** (1.0 / 3.0)
    hi = 2.0 * d
    if port_thread is not None and port_thread in ISO228_MINOR_DIAMETER:
        hi = min(hi, ISO228_MINOR_DIAMETER[port_thread])
        d = min(d, hi)
    return d, 0.5 * d, hi


# --- bootstrap reservoir --------------------------------------------------------------------


def reservoir_piston_mass(low_pressure_area: float, high_pressure_area: float,
                          stroke: float) -> tuple[float, float, float]:
    """Moving mass of a bootstrap piston pair whose maker gives only the whole unit's mass.

    :func:`hydsize.components.reservoir.estimated_piston_mass` (an aluminium reservoir
    piston on A_T, a solid steel plunger on A_S over the stroke); range
    :data:`hydsize.components.reservoir.PISTON_MASS_RANGE` × 0.5 … × 3 (issue 19).

    Parameters
    ----------
    low_pressure_area, high_pressure_area : float
        Piston areas A_T, A_S [m²].
    stroke : float
        Piston stroke x_R,max [m].

    Returns
    -------
    (mass, low, high) : float
        [kg].
    """
    m = estimated_piston_mass(low_pressure_area, high_pressure_area, stroke)
    lo, hi = PISTON_MASS_RANGE
    return m, lo * m, hi * m


def _default_reservoir_stroke() -> float:
    """The simulator's documented default reservoir stroke [m] (for a part without one)."""
    default: object = ReservoirParameters.__dataclass_fields__["stroke"].default
    assert isinstance(default, float)
    return default


# --- per part -------------------------------------------------------------------------------


def _thread(text: object) -> str | None:
    """A port thread as the key of :data:`ISO228_MINOR_DIAMETER` ("G 1 1/4" → "G1 1/4")."""
    if not isinstance(text, str):
        return None
    t = re.sub(r"\s+", " ", text.strip().upper().replace("G ", "G"))
    return t if t in ISO228_MINOR_DIAMETER else None


def _flow_of(part: Part) -> float | None:
    q = part.get("max_flow")
    if q is None:
        vg, n = part.get("displacement"), part.get("max_speed")
        if vg is not None and n is not None:
            q = vg * n
    return q


def estimate_part(part: Part) -> tuple[dict[tuple[str, str], Estimate], dict[tuple[str, str], str]]:
    """The estimates of every simulation parameter ``part`` does not give.

    Returns
    -------
    estimates : dict
        (section, field) → :class:`Estimate`.
    unavailable : dict
        (section, field) → why no rule applies (the rated value the rule needs is missing).
    """
    out: dict[tuple[str, str], Estimate] = {}
    why: dict[tuple[str, str], str] = {}
    role = part.role

    def add(sec: str, fld: str, given: str, vals: tuple[float, float, float], rule: str,
            how: str) -> None:
        if part.get(given) is None:
            out[(sec, fld)] = Estimate(sec, fld, vals[0], vals[1], vals[2], rule, how)

    if role == "pump":
        q = _flow_of(part)
        vg = part.get("displacement")
        if q is None:
            for f in ("suction_port_area", "outlet_port_area"):
                if part.get(f) is None:
                    why[("pump", f)] = "the part rates no maximum flow (max_flow or max_speed)"
        else:
            add("pump", "suction_port_area", "suction_port_area",
                port_area_from_flow(q, SUCTION_VELOCITY_BAND), "port_area_from_flow",
                f"q_max {q * 6e4:.4g} L/min at a suction-line velocity of 0.5…1.5 m/s "
                "(geometric mean 0.87 m/s; hytec-hydraulik.com nominal-width FAQ)")
            add("pump", "outlet_port_area", "outlet_port_area",
                port_area_from_flow(q, PRESSURE_VELOCITY_BAND), "port_area_from_flow",
                f"q_max {q * 6e4:.4g} L/min at a pressure-line velocity of 3…10 m/s "
                "(geometric mean 5.5 m/s; hytec-hydraulik.com nominal-width FAQ)")
        assert vg is not None  # a required pump field
        add("pump", "chamber_volume", "chamber_volume", pump_chamber_volume(vg),
            "pump_chamber_volume",
            f"3.33·V_g = 3.33 × {vg * 1e6:.4g} cm³, the thesis's 6e-5 m³ for 18 cm³ scaled "
            "with the displacement; range V_g (thesis (3.21)) … 2× the estimate")
    elif role == "relief_valve":
        size = nominal_size_number(part.data.get("nominal_size"))  # type: ignore[arg-type]
        stage = part.get("pressure_stage")
        assert stage is not None  # a required relief_valve field
        if size is None:
            for sec_f, given in (("seat_diameter", "seat_diameter"),
                                 ("poppet_mass", "poppet_mass"),
                                 ("chamber_volume", "internal_volume"),
                                 ("spring_stiffness", "spring_rate"),
                                 ("inlet_orifice_area", "inlet_orifice_area")):
                if part.get(given) is None:
                    why[("relief_valve", sec_f)] = "the part gives no nominal_size (NG)"
        else:
            ng = f"NG{size:g}"
            add("relief_valve", "seat_diameter", "seat_diameter", relief_seat_diameter(size),
                "relief_seat_diameter", f"4 mm × {ng}/NG6, the thesis's DBD NG6 seat scaled "
                "with the size; range ×0.5…×1.5")
            add("relief_valve", "poppet_mass", "poppet_mass", relief_poppet_mass(size),
                "relief_poppet_mass", f"0.1 kg × ({ng}/NG6)³, the thesis's DBD NG6 poppet "
                "scaled as size³; range ×0.25…×2")
            add("relief_valve", "chamber_volume", "internal_volume",
                relief_chamber_volume(size), "relief_chamber_volume",
                f"1.63 cm³ × ({ng}/NG6)³, the thesis's DBD NG6 volume scaled as size³; "
                "range ×0.5…×2")
            add("relief_valve", "spring_stiffness", "spring_rate",
                relief_spring_rate(stage, size), "relief_spring_rate",
                f"22 N/mm × ({stage / 1e5:g} bar / 315 bar) × ({ng}/NG6): the thesis's "
                "NG6/315 spring, compressed as far at the stage's highest setting, travel "
                "scaled with the size; range ×0.5…×2")
            thread = _thread(part.data.get("port_thread")) or DBD_SIZE_PORTS.get(int(size))
            if thread is None:
                if part.get("inlet_orifice_area") is None:
                    why[("relief_valve", "inlet_orifice_area")] = (
                        "the part gives no port_thread and its size has no port in RE 25402")
            else:
                add("relief_valve", "inlet_orifice_area", "inlet_orifice_area",
                    relief_inlet_orifice_area(thread), "relief_inlet_orifice_area",
                    f"π/4·D1² of the port thread {thread} (ISO 228-1 minor diameter "
                    f"{ISO228_MINOR_DIAMETER[thread] * 1e3:.3f} mm; size → port: RE 25402 "
                    "p.2); range ×0.5…×1.5")
        add("relief_valve", "cone_angle", "cone_angle", relief_cone_angle(),
            "relief_cone_angle", "the thesis's DBD cone, 60°; range 30°…90°")
    elif role == "servo_valve":
        same = (part.manufacturer, part.series) == THESIS_VALVE_SERIES
        step = part.get("step_response_time")
        if step is not None:
            add("servo_valve", "natural_frequency", "natural_frequency",
                natural_frequency_from_step(step), "natural_frequency_from_step",
                f"second-order spool with ζ = {THESIS_VALVE_DAMPING:g} reaching 100 % in the "
                f"rated {step * 1e3:.3g} ms step time: ω_n = (π − arccos ζ)/(t_r√(1 − ζ²)) "
                "(Ogata 2010 §5-3); range ×0.5…×2")
        else:
            add("servo_valve", "natural_frequency", "natural_frequency",
                natural_frequency_from_series(same), "natural_frequency_from_series",
                "the thesis's Moog 760C262A, 87.3 Hz at −90° (no dynamics rated for this "
                "valve); range " + ("×0.5…×2 (same series)" if same
                                    else "×0.25…×4 (another series)"))
        band = "×0.5…×3 (same series)" if same else "×0.25…×4 (another series)"
        add("servo_valve", "internal_leakage_coefficient", "internal_leakage_coefficient",
            valve_leakage_from_series(THESIS_VALVE_INTERNAL_LEAKAGE, same),
            "valve_leakage_from_series",
            f"the internal leakage measured on the thesis's Moog 760, 1 L/min at 21 MPa "
            f"(ISO 10770-1 §8.1.3); range {band}")
        add("servo_valve", "pilot_leakage_coefficient", "pilot_leakage_coefficient",
            valve_leakage_from_series(THESIS_VALVE_PILOT_LEAKAGE, same),
            "valve_leakage_from_series",
            f"the pilot leakage measured on the thesis's Moog 760, 0.8 L/min at 21 MPa; "
            f"range {band}")
    elif role == "accumulator":
        vol = part.get("volume")
        assert vol is not None  # a required accumulator field
        thread = _thread(part.data.get("port_thread"))
        add("accumulator", "inlet_diameter", "inlet_diameter",
            accumulator_inlet_diameter(vol, thread), "accumulator_inlet_diameter",
            f"12.7 mm × ({vol * 1e3:.4g} L / 0.38 L)^(1/3), the thesis's SM50P-0.38 inlet "
            "scaled as volume^(1/3); range ×0.5…×2"
            + (f", capped at the {thread} port's ISO 228-1 minor diameter "
               f"{ISO228_MINOR_DIAMETER[thread] * 1e3:.3f} mm" if thread else ""))
    elif role == "reservoir":
        a_t, a_s = part.get("low_pressure_area"), part.get("high_pressure_area")
        if a_t is None or a_s is None:
            if part.get("piston_mass") is None:
                why[("reservoir", "piston_mass")] = (
                    "the piston-mass rule needs the part's low_pressure_area and "
                    "high_pressure_area")
        else:
            stroke = part.get("stroke")
            stroke_text = (f"the part's stroke {stroke * 1e3:.4g} mm" if stroke is not None
                           else "the default stroke")
            if stroke is None:
                stroke = _default_reservoir_stroke()
            add("reservoir", "piston_mass", "piston_mass",
                reservoir_piston_mass(a_t, a_s, stroke), "reservoir_piston_mass",
                f"an aluminium piston {PISTON_DISC_THICKNESS * 1e3:g} mm thick on A_T = "
                f"{a_t * 1e4:.4g} cm² and a solid steel plunger on A_S = {a_s * 1e4:.4g} cm² "
                f"over {stroke_text} + {PLUNGER_EXTRA_LENGTH * 1e3:g} mm "
                "(hydsize.components.reservoir.estimated_piston_mass; the maker gives only "
                "the whole unit's mass); range ×0.5…×3: a hollow plunger or a thinner disc "
                "halves it, a steel reservoir piston or a longer rod triples it")
    return out, why
