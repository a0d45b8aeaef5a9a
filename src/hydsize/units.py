"""Units at the boundary: the package's single pint registry, and its table of the units
hydsize's own files use.

Files and people write quantities as strings with units (``"70 bar"``, ``"14.25 L/min"``);
this module turns them into SI floats for the library and back into engineering units for
display.  No pint quantity goes further into the library than this module's callers.

**Start-up** (issue 23).  Importing pint and building its registry costs about 0.15–0.3 s,
a third of a ``hydsize simulate``, for the few dozen units a design, a catalogue or a
report uses.  So the conversions of those units are looked up in
:mod:`hydsize.units_table` — pint's own factors, generated with pint and checked against it
bit for bit by tests/test_units_table.py — and pint is imported only for a unit spelling the
table does not hold, a temperature (an offset unit) or a message about a wrong unit.  The
same float either way: pint converts by one multiplication with the same factor.
"""

from __future__ import annotations

import functools
import math
import os
import re
import tempfile
import unicodedata
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize import units_table
from hydsize.errors import InputError

if TYPE_CHECKING:
    import pint


def _cache_folders() -> list[Path]:
    """Where pint may cache its parsed unit definitions, best first.

    ``HYDSIZE_CACHE_DIR`` if set, the user cache folder (``~/.cache/hydsize`` on Linux),
    then a per-user folder in the system's temporary directory.
    """
    folders = []
    env = os.environ.get("HYDSIZE_CACHE_DIR")
    if env:
        folders.append(Path(env) / "pint")
    try:
        import platformdirs  # a dependency of pint

        folders.append(platformdirs.user_cache_path("hydsize") / "pint")
    except Exception:  # pragma: no cover - platformdirs missing or no home directory
        pass
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    folders.append(Path(tempfile.gettempdir()) / f"hydsize-{uid}" / "pint")
    return folders


def _build_registry() -> pint.UnitRegistry:
    """The package's registry, from pint's cache when one is writable (issue 11: building
    it from the definition file takes 0.15–0.35 s at every start; loading the cache a few
    hundredths).  Without a writable cache folder it is built from the definitions."""
    import pint

    for folder in _cache_folders():
        try:
            folder.mkdir(mode=0o700, parents=True, exist_ok=True)
            st = folder.stat()
            # pint's cache is pickles: use only a folder of ours that nobody else can write
            if (hasattr(os, "getuid") and st.st_uid != os.getuid()) or st.st_mode & 0o022 \
                    or not os.access(folder, os.W_OK):
                continue
            return pint.UnitRegistry(autoconvert_offset_to_baseunit=True, cache_folder=folder)
        except Exception:  # an unwritable or corrupt cache must not stop hydsize
            continue
    return pint.UnitRegistry(autoconvert_offset_to_baseunit=True)


@functools.cache
def registry() -> pint.UnitRegistry:
    """The package's pint registry, built at its first use (``hydsize.units.ureg`` is it)."""
    reg = _build_registry()
    # gallons in hydraulics are US gallons (Moog rates its valves in US gpm); pint's "gallon"
    # is US.
    reg.define("gpm = gallon / minute")
    return reg


def __getattr__(name: str) -> Any:
    if name == "ureg":  # the registry, built on first use (PEP 562)
        return registry()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@lru_cache(maxsize=256)
def _unit(unit: str) -> pint.Unit:
    return registry().Unit(unit)


#: Conversions this process made with pint because :mod:`hydsize.units_table` lacks them:
#: ("parse", unit text, SI unit) or ("display", SI unit, display unit).
table_misses: set[tuple[str, str, str]] = set()
#: The offset conversions read and shown without pint (the table holds factors only):
#: degrees Celsius and kelvin, T [K] = t [°C] + 273.15 (the Celsius scale's definition, SI
#: Brochure, 9th ed., 2019, §2.3.1).  Added, not multiplied — the arithmetic pint does
#: (tests/test_units_table.py checks they agree bit for bit).
OFFSET_PARSE: dict[tuple[str, str], float] = {("degC", "K"): 273.15}
OFFSET_DISPLAY: dict[tuple[str, str], float] = {("K", "degC"): -273.15}


# --- Reading what people write -------------------------------------------------------------
#
# Every quantity hydsize reads (requirement, design and catalogue files, command-line
# options, scenario CSV headers and cells) goes through :func:`normalise_quantity_text`, so
# that a look-alike character is understood, or refused naming it, the same way everywhere.
# docs/cli.md lists these decisions; tests/test_units_parsing.py tests every one.

#: Characters read as their ASCII meaning (character → replacement).
UNDERSTOOD: dict[str, str] = {
    "\u2212": "-",  # MINUS SIGN: what PDFs and word processors paste for a minus
    "\u00d7": "*",  # MULTIPLICATION SIGN: 1.2×10⁻⁷, N×s/m
    "\u00b7": "*",  # MIDDLE DOT: N·s/m
    "\u22c5": "*",  # DOT OPERATOR
    "\u2044": "/",  # FRACTION SLASH
    "\u2215": "/",  # DIVISION SLASH
    "\u00b5": "u",  # MICRO SIGN: µm
    "\u03bc": "u",  # GREEK SMALL LETTER MU: μm
    "\u2113": "l",  # SCRIPT SMALL L: ℓ/min
}
#: Characters refused, with the reason given in the message.
_NOT_A_MINUS = ("is not read as a minus sign (hydsize reads only '-' and U+2212 MINUS SIGN "
                "as one)")
REFUSED: dict[str, str] = {
    "\u2013": _NOT_A_MINUS + "; an en dash also marks ranges such as 10–20 bar",
    "\u2014": _NOT_A_MINUS,
    "\u2010": _NOT_A_MINUS,
    "\u2011": _NOT_A_MINUS,
    "\u2012": _NOT_A_MINUS,
    "\ufe63": _NOT_A_MINUS,
    ",": ("is ambiguous in a number: a decimal comma (2,75 = 2.75) or a thousands separator "
          "(1,500 = 1500); write the number with a decimal point and no separator"),
}
_SUPERSCRIPTS = {"⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6",
                 "⁷": "7", "⁸": "8", "⁹": "9", "⁻": "-", "⁺": ""}
_SUP = "[" + "".join(_SUPERSCRIPTS) + "]"
_NUM = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?"
_NUM_RE = re.compile(_NUM)
_NONFINITE_RE = re.compile(r"[+-]?(?:nan|inf(?:inity)?)\b", re.IGNORECASE)
#: A quantity as hydsize writes it: ASCII blanks, one number, a unit without blanks.
_PLAIN_RE = re.compile(rf"[ \t]*({_NUM})[ \t]*([A-Za-z][A-Za-z0-9_*/().^-]*)[ \t]*")
_EXPONENT_RE = re.compile(r"(?:\*\*|\^)\s*\(?\s*[+-]?\d+(?:\.\d+)?(?:\s*/\s*\d+)?\s*\)?")


def _char_name(c: str) -> str:
    return f"U+{ord(c):04X} {unicodedata.name(c, 'unnamed character')}"


def _refuse(what: str, text: str, file: str | None, key: str | None, expected: str,
            hint: str | None = None) -> InputError:
    return InputError(what, file=file, key=key, value=text, expected=expected, hint=hint)


def _sup_to_ascii(run: str) -> str:
    return "".join(_SUPERSCRIPTS[c] for c in run)


def normalise_quantity_text(text: str, *, file: str | None = None,
                            key: str | None = None) -> str:
    """The one normalisation of a quantity's text: look-alike characters → ASCII, or refused.

    Understood: U+2212 MINUS SIGN as ``-``; every Unicode space (no-break, thin, narrow
    no-break, figure space, ...) as a space; ``×``, ``·``, ``⋅`` as ``*`` and
    ``1.2×10⁻⁷`` as ``1.2e-7``; superscript exponents after a unit (``cm²``, ``s⁻¹``) as
    ``**``; ``µ``/``μ`` as the micro prefix; ``√Pa`` as ``Pa**0.5``; ``°`` as degrees
    (``°C`` as degC); fullwidth forms and other Unicode decimal digits as their ASCII
    characters (as Python's ``float`` reads them); ``%`` as percent.

    Refused, naming the character by its Unicode name: dashes that are not a minus (en dash,
    em dash, hyphen, figure dash), a comma (decimal comma or thousands separator?), a
    superscript right after a number (a footnote mark or a power?), invisible characters
    (zero-width space, soft hyphen, byte-order mark, ...), and any other character
    outside ASCII.

    Raises
    ------
    InputError
        Naming the file, the key, the value and the character.
    """
    out: list[str] = []
    for c in text:
        if c in UNDERSTOOD:
            out.append(UNDERSTOOD[c])
        elif c in REFUSED:
            raise _refuse(f"the character {_char_name(c)} {REFUSED[c]}", text, file, key,
                          "a number with a decimal point, then a unit (docs/cli.md §4)")
        elif c.isspace():
            out.append(" ")
        elif c in _SUPERSCRIPTS or c in "√°":
            out.append(c)
        elif c.isascii():
            if not c.isprintable():
                raise _refuse(f"the control character {_char_name(c)} is not accepted", text,
                              file, key, "printable text such as \"70 bar\"")
            out.append(c)
        elif 0xFF01 <= ord(c) <= 0xFF5E:  # fullwidth forms of ASCII
            a = chr(ord(c) - 0xFEE0)
            if a in REFUSED:
                raise _refuse(f"the character {_char_name(c)} {REFUSED[a]}", text, file, key,
                              "a number with a decimal point, then a unit (docs/cli.md §4)")
            out.append(a)
        elif unicodedata.category(c) == "Nd":
            out.append(str(unicodedata.decimal(c)))
        elif unicodedata.category(c) == "Cf":
            raise _refuse(f"the invisible character {_char_name(c)} is not accepted", text,
                          file, key, "the value without it (retype it, or delete and re-paste)")
        else:
            raise _refuse(f"the character {_char_name(c)} is not accepted in a quantity",
                          text, file, key,
                          "ASCII, or one of the characters docs/cli.md lists as understood")
    t = "".join(out).strip()
    # powers of ten: 1.2×10⁻⁷, 1.2*10^-7, 1.2x10**-7, 10⁻⁷
    t = re.sub(rf"^({_NUM})\s*[*xX]\s*10({_SUP}+)",
               lambda m: f"{m.group(1)}e{_sup_to_ascii(m.group(2))}", t)
    t = re.sub(rf"^({_NUM})\s*[*xX]\s*10\s*(?:\^|\*\*)\s*\(?\s*([+-]?\d+)\s*\)?",
               lambda m: f"{m.group(1)}e{m.group(2)}", t)
    t = re.sub(rf"^([+-]?)10({_SUP}+)", lambda m: f"{m.group(1)}1e{_sup_to_ascii(m.group(2))}",
               t)
    # exponents of units: cm², s⁻¹, (s·√Pa)⁻¹
    t = re.sub(rf"(?<=[A-Za-z)°])({_SUP}+)", lambda m: "**" + _sup_to_ascii(m.group(1)), t)
    m = re.search(_SUP, t)
    if m:
        c = m.group()
        raise _refuse(f"the superscript {_char_name(c)} after a number is ambiguous (a "
                      "footnote mark, or a power?)", text, file, key,
                      "a number such as 1.2e-7 or 1.2×10⁻⁷, and exponents on units only "
                      "(cm², s⁻¹)")
    t = re.sub(r"√\s*\(([^()]*)\)", r"(\1)**0.5", t)
    t = re.sub(r"√\s*([A-Za-z_]+)", r"\1**0.5", t)
    if "√" in t:
        raise _refuse("a square root √ must be followed by a unit or a parenthesis", text,
                      file, key, "e.g. m³/(s·√Pa)")
    t = t.replace("°C", "degC").replace("°F", "degF").replace("°", "deg")
    t = t.replace("%", " percent")
    # shaft speeds as people write them: rev/min, r/min, rev/s
    t = re.sub(r"\b(?:rev|r)\s*/", "revolution/", t)
    t = re.sub(r"/\s*(?:rev|r)\b", "/revolution", t)
    return t.strip()


def parse_number(value: Any, *, file: str | None = None, key: str | None = None) -> float:
    """A plain number written as text (a scenario CSV cell), through the same normalisation.

    Raises
    ------
    InputError
        Not exactly one finite number (``"1 500"``, ``"2,5"``, ``"12 mm"`` are refused).
    """
    text = str(value)
    t = normalise_quantity_text(text, file=file, key=key)
    m = _NUM_RE.fullmatch(t)
    if m is None:
        raise InputError("not a finite number", file=file, key=key, value=text,
                         expected="one number, e.g. -1.5 or 2e-3 (the unit is in the header)")
    v = float(t)
    if not math.isfinite(v):
        raise InputError("not a finite number", file=file, key=key, value=text,
                         expected="a finite number")
    return v


def _split(t: str, text: str, file: str | None, key: str | None,
           unit: str) -> tuple[float, str]:
    """(number, unit text) of a normalised quantity: exactly one number, at the start."""
    if _NONFINITE_RE.match(t):
        raise InputError("not a finite number", file=file, key=key, value=text,
                         expected=f"a finite value in {_dimension_text(unit)}")
    m = _NUM_RE.match(t)
    if m is None:
        raise InputError("cannot read this quantity: it must start with a number", file=file, key=key, value=text,
                         expected=f"a number and a unit, e.g. \"2 {_example_unit(unit)}\"")
    rest = t[m.end():].strip()
    cleaned = re.sub(r"^1\s*/", "/", _EXPONENT_RE.sub(" ", rest))
    if re.search(r"\d", cleaned):
        what = ("cannot read this quantity: a second number after the first: a space (or thin space) as a thousands "
                "separator is not accepted" if re.match(r"\d", rest)
                else "cannot read this quantity: a number inside the unit (only exponents may "
                "be numbers there)")
        raise InputError(what, file=file, key=key, value=text,
                         expected=f"one number, then a unit, e.g. \"1500 "
                                  f"{_example_unit(unit)}\"")
    if rest.startswith("/"):
        rest = "1" + rest
    return float(m.group()), rest


_GAUGE_RE = re.compile(r"\b(psi|bar)([ga])\b")


def _pressure_kind(rest: str, text: str, file: str | None, key: str | None,
                   absolute: bool | None) -> str:
    """Strip a gauge/absolute suffix (psig, psia, barg, bara); refuse one against the key."""
    m = _GAUGE_RE.search(rest)
    if m is None:
        return rest
    is_abs = absolute if absolute is not None else bool(key and re.search(r"_abs\b", key))
    given_abs = m.group(2) == "a"
    if given_abs != is_abs:
        kind, other = ("absolute", "gauge") if given_abs else ("gauge", "absolute")
        raise InputError(
            f"{m.group()} is a{'n' if kind == 'absolute' else ''} {kind} pressure, but this "
            f"key is {other}", file=file, key=key, value=text,
            expected=f"a {other} pressure (e.g. \"{m.group(1)}{other[0]}\" or plain "
                     f"\"{m.group(1)}\"); hydsize does not convert between gauge and absolute "
                     "(keys ending in _abs are absolute, all others gauge)")
    return rest[:m.start()] + m.group(1) + rest[m.end():]


def _angle_exponent(u: pint.Unit) -> float:
    return float(registry().get_root_units(u)[1]._units.get("radian", 0))  # type: ignore[arg-type]


def _convert(number: float, u: pint.Unit, target: pint.Unit, value: str, file: str | None,
             key: str | None, unit: str) -> float:
    import pint

    ureg = registry()
    q = ureg.Quantity(number, u)
    if q.dimensionless and target.dimensionality != ureg.dimensionless.dimensionality:
        if _angle_exponent(u):
            raise InputError(
                "wrong dimension: an angle", file=file, key=key, value=value,
                expected=f"{_dimension_text(unit)}; accepted spellings: "
                         f"{accepted_spellings(unit)}")
        raise InputError(
            "the value has no unit",
            file=file, key=key, value=value,
            expected=f"a string with units in {_dimension_text(unit)}, e.g. \"{number:g} "
                     f"{_example_unit(unit)}\"",
        )
    a_in, a_target = _angle_exponent(u), _angle_exponent(target)
    if a_in != a_target:
        dims = q.dimensionality
        per_time = float(dims.get("[time]", 0)) < 0  # type: ignore[arg-type]  # speed, frequency
        per_rev_volume = a_in == -1 and dims == ureg.m.dimensionality ** 3  # cm³/rev
        if per_time or per_rev_volume:
            # a speed or frequency without an angle is per revolution (cycle): 1/min = rpm
            q = q * ureg.revolution ** (a_target - a_in)
        else:
            raise InputError(
                "an angle needs an angle unit" if a_target > a_in
                else "an angle unit where none belongs",
                file=file, key=key, value=value,
                expected=f"{_dimension_text(unit)}; accepted spellings: "
                         f"{accepted_spellings(unit)}")
    try:
        si = float(q.to(target).magnitude)
    except pint.DimensionalityError:
        raise InputError(
            f"wrong dimension {_dimension_of(q)}",
            file=file, key=key, value=value,
            expected=f"{_dimension_text(unit)}; accepted spellings: {accepted_spellings(unit)}",
        ) from None
    return si


def parse_quantity(
    value: Any,
    unit: str,
    *,
    file: str | None = None,
    key: str | None = None,
    allow_zero: bool = False,
    allow_negative: bool = False,
    absolute: bool | None = None,
    bare_unit: str | None = None,
) -> float:
    """Parse a string with units into an SI float expressed in ``unit``.

    Parameters
    ----------
    value : str
        What the file says, e.g. ``"70 bar"``: exactly one number, then a unit.  A bare
        number is rejected (it is ambiguous), and so is a second number (``"1 500 rpm"``,
        ``"70 bar 2"``).  The text first goes through :func:`normalise_quantity_text`.
    unit : str
        The SI unit the library wants the value in (``"Pa"``, ``"m**3/s"``, ``"1"``).
    file, key : str, optional
        Where the value came from, for the error message.
    allow_zero, allow_negative : bool
        Sign constraints; by default a value must be finite and strictly positive.
    absolute : bool, optional
        Whether a pressure is absolute; None: absolute when ``key`` ends in ``_abs``.
        ``psig``/``barg`` in an absolute key, or ``psia``/``bara`` in a gauge key, is refused.
    bare_unit : str, optional
        The unit of a number written without one (command-line options), e.g. ``"s"``.

    A shaft speed or frequency written without an angle (``1/min``, ``min⁻¹``, ``Hz``) is
    per revolution (cycle): ``1500 1/min`` = 1500 rpm, ``548 rad/s`` = 87.2 Hz.

    Raises
    ------
    InputError
        Naming the file, the key, the value and the expected dimension; for an unknown
        unit, the accepted spellings.
    """
    if isinstance(value, bool) or isinstance(value, (int, float)):
        raise InputError(
            "a bare number is ambiguous",
            file=file,
            key=key,
            value=value,
            expected=f"a string with units, e.g. \"{value} {_example_unit(unit)}\" "
                     f"({_dimension_text(unit)})",
        )
    if not isinstance(value, str):
        raise InputError(
            "not a quantity", file=file, key=key, value=value,
            expected=f"a string with units ({_dimension_text(unit)})",
        )
    plain = _PLAIN_RE.fullmatch(value)
    factor = None if plain is None else units_table.PARSE.get((plain.group(2), unit))
    if factor is not None:
        # "70 bar": ASCII, one number and a unit of the table, which normalisation leaves as
        # it is (tests/test_units_table.py checks both paths agree)
        si = float(plain.group(1)) * factor  # type: ignore[union-attr]
    else:
        t = normalise_quantity_text(value, file=file, key=key)
        number, rest = _split(t, value, file, key, unit)
        if not rest and bare_unit is not None:
            rest = bare_unit
        rest = _pressure_kind(rest, value, file, key, absolute)
        factor = units_table.PARSE.get((rest, unit))
        if factor is not None:
            si = number * factor  # pint's conversion: one multiplication by this factor
        elif (rest, unit) in OFFSET_PARSE:
            si = number + OFFSET_PARSE[rest, unit]  # a temperature: pint's offset, added
        else:
            table_misses.add(("parse", rest, unit))
            si = _convert_with_pint(number, rest, unit, value, file, key)
    if not math.isfinite(si):
        raise InputError("not a finite number", file=file, key=key, value=value,
                         expected=f"a finite value in {_dimension_text(unit)}")
    if si < 0 and not allow_negative:
        raise InputError("must not be negative", file=file, key=key, value=value,
                         expected=f"a positive value in {_dimension_text(unit)}")
    if si == 0 and not allow_zero:
        raise InputError("must not be zero", file=file, key=key, value=value,
                         expected=f"a positive value in {_dimension_text(unit)}")
    return si


def _convert_with_pint(number: float, rest: str, unit: str, value: str, file: str | None,
                       key: str | None) -> float:
    """``number`` ``rest`` in ``unit`` [SI float], by pint (a unit the table lacks)."""
    import pint

    ureg = registry()
    target = _unit(unit)
    try:
        u = ureg.parse_units(rest) if rest else ureg.dimensionless
    except Exception as exc:  # pint raises many types for unparsable text
        undefined = getattr(exc, "unit_names", None) or getattr(exc, "args", [None])[:1]
        name = f" {undefined[0]!r}" if isinstance(exc, pint.UndefinedUnitError) and undefined \
            else ""
        raise InputError(
            f"unknown unit{name}" if name else f"cannot read the unit ({type(exc).__name__})",
            file=file, key=key, value=value,
            expected=f"{_dimension_text(unit)}; accepted spellings: {accepted_spellings(unit)}",
        ) from None
    try:
        return _convert(number, u, target, value, file, key, unit)
    except (ArithmeticError, ValueError) as exc:
        if isinstance(exc, InputError):
            raise
        raise InputError(f"cannot convert this quantity ({type(exc).__name__})", file=file,
                         key=key, value=value,
                         expected=f"a finite value in {_dimension_text(unit)}") from None


def parse_temperature(value: Any, *, file: str | None = None, key: str | None = None) -> float:
    """A temperature with its scale (``"-40 degC"``, ``"233.15 K"``, ``"-40 degF"``) → K.

    A bare number is refused everywhere, the command line included: ``300`` could be
    kelvin or degrees Celsius (or Fahrenheit), three readings 273 K apart.

    Raises
    ------
    InputError
        A bare number (the scales listed), or what :func:`parse_quantity` refuses.
    """
    text = value if isinstance(value, str) else None
    if text is not None:
        try:
            number: float | None = parse_number(text)
        except InputError:
            number = None
        if number is not None:
            raise InputError("a temperature without its scale", file=file, key=key, value=value,
                             expected=f'a value with its scale, e.g. "{number:g} K", '
                                      f'"{number:g} degC" or "{number:g} degF" (°C and °F '
                                      "also read)")
    return parse_quantity(value, "K", file=file, key=key)


#: Unit spellings people write, per SI target unit (shown when a unit is refused).
SPELLINGS: dict[str, str] = {
    "Pa": "Pa, kPa, MPa, GPa, bar, mbar, psi; psig/barg (gauge) or psia/bara (absolute) "
          "where the key is",
    "revolution/s": "rpm, rev/min, r/min, 1/min, min⁻¹, rev/s, Hz",
    "Hz": "Hz, kHz, rad/s",
    "rad/s": "rad/s, Hz (cycles per second)",
    "m": "m, mm, cm, µm, in, ft",
    "m**2": "m², cm², mm², in² (or m**2, cm^2)",
    "m**3": "m³, L, cm³, in³",
    "m**3/s": "L/min, l/min, gpm (US gallon per minute), m³/s, cm³/s",
    "N": "N, kN, lbf",
    "kg": "kg, g, lb",
    "s": "s, ms, min, h",
    "1": "%, or a plain number such as 0.35",
}


def accepted_spellings(unit: str) -> str:
    """The unit spellings hydsize accepts for quantities in ``unit`` (for messages)."""
    return SPELLINGS.get(unit, f"{unit} or any compatible unit pint knows")


_EXAMPLES = {
    "m": "mm", "s": "s", "Pa": "bar", "N": "N", "kg": "kg", "m**2": "cm**2",
    "m**3": "L", "m**3/s": "L/min", "Hz": "Hz", "rad/s": "rad/s", "1": "%",
    "N*s/m": "N*s/m", "N/m": "N/m", "K": "degC", "revolution/s": "rpm",
}


def _example_unit(unit: str) -> str:
    return _EXAMPLES.get(unit, unit)


def _dimension_of(q: pint.Quantity) -> str:
    d = q.dimensionality
    return "dimensionless" if not d else str(d)


def _dimension_text(unit: str) -> str:
    u = _unit(unit)
    if u.dimensionality == registry().dimensionless.dimensionality:
        return "a dimensionless number such as \"35 %\""
    return f"{unit} or a compatible unit {u.dimensionality}"


def to_unit(value_si: float, si_unit: str, display_unit: str) -> float:
    """Convert an SI float in ``si_unit`` to ``display_unit`` (a float)."""
    factor = units_table.DISPLAY.get((si_unit, display_unit))
    if factor is not None:
        return float(value_si * factor)  # pint's conversion: one multiplication by it
    if (si_unit, display_unit) in OFFSET_DISPLAY:
        return float(value_si + OFFSET_DISPLAY[si_unit, display_unit])  # a temperature
    table_misses.add(("display", si_unit, display_unit))
    return float(registry().Quantity(value_si, _unit(si_unit)).to(_unit(display_unit))
                 .magnitude)


def table_entry(kind: str, source: str, target: str) -> float | None:
    """pint's factor of one conversion for :mod:`hydsize.units_table` (``kind`` "parse": unit
    text as :func:`parse_quantity` reads it, after normalisation, → SI unit; "display": SI
    unit → display unit); None for an offset unit (a temperature), which is left to pint."""
    if kind == "parse":
        def convert(x: float) -> float:
            return _convert_with_pint(x, source, target, f"1 {source}", None, None)
    else:
        def convert(x: float) -> float:
            return float(registry().Quantity(x, _unit(source)).to(_unit(target)).magnitude)
    factor = convert(1.0)
    if convert(0.0) != 0.0 or convert(2.0) != 2.0 * factor:
        return None
    return factor


def format_quantity(value_si: float, si_unit: str, display_unit: str, digits: int = 4) -> str:
    """A string with units for files and tables, e.g. ``"70 bar"`` (``digits`` significant)."""
    v = to_unit(value_si, si_unit, display_unit)
    return f"{v:.{digits}g} {display_unit}"


def quantity_string(value_si: float, si_unit: str) -> str:
    """A loss-free string with units for machine-written files (``repr`` precision)."""
    if si_unit == "1":
        return f"{value_si!r}"  # never used for files: dimensionless values are written as %
    return f"{value_si!r} {si_unit}"


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_FACTOR = re.compile(r"^([A-Za-z_°µΩ]+)(?:\*\*(-?[0-9.]+))?$")
#: pint names shown in their engineering symbol.
_SYMBOLS = {"degree": "°", "degC": "°C", "revolution": "rev", "micrometer": "µm"}


def _factor_text(factor: str) -> str:
    m = _FACTOR.match(factor)
    if m is None:
        return factor
    name, power = m.group(1), m.group(2)
    name = _SYMBOLS.get(name, name)
    if power is None or power == "1":
        return name
    if power == "0.5":
        return f"√{name}"
    if power.lstrip("-").isdigit():
        return name + power.translate(_SUPERSCRIPT)
    return f"{name}^{power}"


def engineering_unit(unit: str) -> str:
    """A pint unit spelling in engineering spelling for people: ``"m**3/s/Pa**0.5"`` and
    ``"m**3/(s*Pa**0.5)"`` → ``"m³/(s·√Pa)"``, ``"cm**2"`` → ``"cm²"``, ``"N*m"`` →
    ``"N·m"``, ``"Pa*s**2/m**6"`` → ``"Pa·s²/m⁶"``; ``"1"`` → ``""``.  A spelling it does
    not recognise is returned as it is."""
    text = unit.strip()
    if text in ("1", ""):
        return ""
    parts = text.split("/")
    num, dens = parts[0], parts[1:]
    if len(dens) == 1 and dens[0].startswith("(") and dens[0].endswith(")"):
        dens = [dens[0][1:-1]]
    if any("(" in d or ")" in d for d in [num, *dens]):
        return unit

    def factors(term: str) -> list[str]:  # "a*b**2": split at a single "*", not "**"
        return [f for f in re.split(r"(?<!\*)\*(?!\*)", term) if f]

    top = "·".join(_factor_text(f) for f in factors(num)) if num != "1" else "1"
    bottom = [_factor_text(f) for d in dens for f in factors(d)]
    if not bottom:
        return top
    below = bottom[0] if len(bottom) == 1 else "(" + "·".join(bottom) + ")"
    return f"{top}/{below}"
