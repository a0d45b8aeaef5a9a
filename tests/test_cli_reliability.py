"""Issue 7 at the command line: one class of defect per test group, each failing before.

Exit statuses (docs/cli.md): 0 every verdict passes, 1 a verdict fails, 2 bad input,
3 internal error.
"""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.cli import app
from hydsize.examples import example_text

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def flat(text: str) -> str:
    return text.replace("\n", "")


@pytest.fixture(scope="module")
def as_built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("d") / "as-built.toml"
    assert run("size", "--example", "thesis-as-built", "-o", str(f)).exit_code == 1
    return f


def edited(design: Path, tmp_path: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    doc = tomllib.loads(design.read_text())
    edit(doc)
    f = tmp_path / "edited.toml"
    f.write_text(tomli_w.dumps(doc))
    return f


# --- silent wrong values: look-alike characters, everywhere a quantity is read --------------

def test_minus_sign_in_requirements_is_a_minus(tmp_path: Path) -> None:
    """'−13.1 kg' (U+2212) was read as +13.1 kg and sized with exit 0."""
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis").replace('"13.1 kg"', '"\u221213.1 kg"'))
    out = tmp_path / "d.toml"
    r = run("size", str(req), "-o", str(out))
    assert r.exit_code == 2 and "must not be negative" in r.stderr
    assert "motion.moving_mass" in flat(r.stderr) and not out.exists()


def test_minus_sign_in_design_file(as_built: Path, tmp_path: Path) -> None:
    f = edited(as_built, tmp_path,
               lambda d: d["simulation"]["cylinder"].update(moving_mass="\u221213.1 kg"))
    r = run("simulate", str(f))
    assert r.exit_code == 2 and "moving_mass" in r.stderr and "Traceback" not in r.stderr


def test_minus_sign_in_user_catalogue(tmp_path: Path) -> None:
    """The issue's example: a reservoir mass '−19.2 kg' in a user catalogue."""
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('mass = "19.2 kg"', 'mass = "\u221219.2 kg"'))
    r = run("catalog", "list", "--catalog", str(user))
    assert r.exit_code == 2 and "mass" in r.stderr and "negative" in flat(r.stderr)


@pytest.mark.parametrize(("char", "name"), [("\u2013", "EN DASH"), (",", "COMMA"),
                                            ("\u200b", "ZERO WIDTH SPACE")])
def test_refused_look_alikes_name_the_character(tmp_path: Path, char: str, name: str) -> None:
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis").replace('"6880 N"', f'"68{char}80 N"'))
    r = run("size", str(req))
    assert r.exit_code == 2 and name in flat(r.stderr) and "load.force" in flat(r.stderr)


def test_thousands_separator_is_refused_not_misread(tmp_path: Path) -> None:
    """'1 500 rpm' was read as 500 rpm."""
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis").replace('"1500 rpm"', '"1\u2009500 rpm"'))
    r = run("size", str(req))
    assert r.exit_code == 2 and "thousands separator" in flat(r.stderr)


def test_unit_spellings_give_the_thesis_sizing(tmp_path: Path) -> None:
    """rev/min, 1/min, psi(g), lbf, in² read as the thesis's values (NIST SP 811 factors)."""
    base = json.loads(run("size", "--example", "thesis", "--json").stdout)["sizing"]
    for speed in ("1500 rev/min", "1500 r/min", "1500 1/min", "1500 min⁻¹"):
        text = (example_text("thesis").replace('"1500 rpm"', f'"{speed}"')
                .replace('"70 bar"', '"1015.264 psig"')  # 70 bar / 6894.757 Pa
                .replace('"6880 N"', '"1546.68 lbf"'))  # 6880 N / 4.448222 N
        req = tmp_path / "req.toml"
        req.write_text(text)
        r = run("size", str(req), "--json")
        assert r.exit_code in (0, 1), r.stderr
        got = json.loads(r.stdout)["sizing"]
        for key in ("omega_n", "area_required", "pump_displacement", "kv_required"):
            assert got[key]["value"] == pytest.approx(base[key]["value"], rel=1e-5), key


def test_absolute_spelling_in_a_gauge_key_is_refused(tmp_path: Path) -> None:
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis").replace('pressure = "70 bar"', 'pressure = "70 bara"'))
    r = run("size", str(req))
    assert r.exit_code == 2 and "bara is an absolute pressure" in flat(r.stderr)


def test_scenario_csv_look_alikes(tmp_path: Path) -> None:
    """Header and cells go through the same parser: U+2212 and a thin space understood."""
    ascii_csv, uni_csv = tmp_path / "a.csv", tmp_path / "u.csv"
    ascii_csv.write_text("time [s],position [mm]\n0,0\n0.5,-10\n1,-10\n")
    uni_csv.write_text("time [s],position\u2009[mm]\n0,0\n0.5,\u221210\n1,\u221210\n")
    a = run("simulate", "--example", "thesis-as-built", "--scenario", str(ascii_csv), "--json")
    u = run("simulate", "--example", "thesis-as-built", "--scenario", str(uni_csv), "--json")
    assert a.exit_code in (0, 1) and u.exit_code == a.exit_code, u.stderr
    assert json.loads(u.stdout)["scenario"]["position_min"] == pytest.approx(-0.01)
    bad = tmp_path / "b.csv"
    bad.write_text("time [s],position [mm]\n0,0\n0.5,1,5\n")
    r = run("simulate", "--example", "thesis-as-built", "--scenario", str(bad))
    assert r.exit_code == 2
    bad.write_text("time [s],position [mm]\n0,0\n0.5,\u201310\n1,0\n")
    r = run("simulate", "--example", "thesis-as-built", "--scenario", str(bad))
    assert r.exit_code == 2 and "line 3, column 2" in flat(r.stderr)


@pytest.mark.parametrize(("value", "code", "words"), [
    ("3\u00a0s", 1, ""),  # NO-BREAK SPACE understood
    ("\u22123", 2, "must not be negative"),
    ("3,5 s", 2, "COMMA"),
    ("1 000 s", 2, "thousands separator"),
])
def test_option_look_alikes(value: str, code: int, words: str) -> None:
    r = run("simulate", "--example", "thesis-as-built", "--duration", value)
    assert r.exit_code == code and words in flat(r.stderr)


# --- one consistency rule for every command that reads a design ---------------------------

@pytest.mark.parametrize("edit", [
    lambda d: d["requirements"]["load"].update(force="7000 N"),
    lambda d: d["sizing"].update(kv_required="2e-7 m**3/(s*Pa**0.5)"),
    lambda d: d["requirements"]["selection"].update(pump="rexroth-a10vo-53-28"),
    lambda d: d["settings"].update(relief_cracking_pressure="8000000.0 Pa"),
    lambda d: d["requirements"]["supply"].update(relief_cracking_pressure="80 bar"),
])
@pytest.mark.parametrize("command", ["check", "simulate"])
def test_edited_design_refused_by_every_reader(as_built: Path, tmp_path: Path, edit,
                                               command: str) -> None:  # type: ignore[no-untyped-def]
    """simulate ran such a design with the old values and wrote output (exit 0/1)."""
    f = edited(as_built, tmp_path, edit)
    out = tmp_path / "run"
    args = [command, str(f)] + (["--out", str(out)] if command == "simulate" else [])
    r = run(*args)
    assert r.exit_code == 2, r.stdout
    assert str(f) in flat(r.stderr) and "Traceback" not in r.stderr
    assert not out.exists()


def test_check_refuses_an_unknown_pinned_id_with_close_ids(as_built: Path,
                                                           tmp_path: Path) -> None:
    f = edited(as_built, tmp_path, lambda d: (
        d["requirements"]["selection"].update(servo_valve="moog-760c262"),
        d["parts"]["servo_valve"].update(id="moog-760c262")))
    junit = tmp_path / "r.xml"
    r = run("check", str(f), "--junit", str(junit))
    assert r.exit_code == 2 and "moog-760c262a" in flat(r.stderr)
    assert "requirements.selection.servo_valve" in flat(r.stderr) and not junit.exists()


# --- tracebacks: encodings, option ranges, internal errors --------------------------------

def test_non_utf8_catalogue_and_scenario(tmp_path: Path) -> None:
    cat = tmp_path / "latin1.toml"
    cat.write_bytes('schema_version = 1\nmanufacturer = "M\u00fcller"\n'.encode("latin-1"))
    r = run("catalog", "list", "--catalog", str(cat))
    assert r.exit_code == 2 and "not UTF-8" in r.stderr and "latin1.toml" in flat(r.stderr)
    csv = tmp_path / "ref.csv"
    csv.write_bytes("time [s],position [mm]\n0,0\n1,\u00b5\n".encode("latin-1"))
    r = run("simulate", "--example", "thesis-as-built", "--scenario", str(csv))
    assert r.exit_code == 2 and "not UTF-8" in r.stderr and "ref.csv" in flat(r.stderr)


@pytest.mark.parametrize(("args", "words"), [
    (("--rtol", "0"), "--rtol: out of range"),
    (("--rtol", "-1"), "--rtol: out of range"),
    (("--rtol", "0.5"), "--rtol: out of range"),
    (("--duration", "1e9"), "--duration: out of range"),
    (("--duration", "2 h"), "at most 3600 s"),
    (("--load", "1e9 N"), "--load: out of range"),
    (("--load", "-5 kN"), "--load: out of range (external load); got '-5 kN'; expected at least 0 N"),
    (("--altitude", "30000 m"), "--altitude: out of range"),
    (("--altitude", "-600 m"), "at least -500 m"),
])
def test_option_ranges_refused_at_once(args: tuple[str, ...], words: str,
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    import hydsize.simulation as sim

    def never(*a, **k):  # type: ignore[no-untyped-def]
        raise AssertionError("simulated although an option is out of range")

    monkeypatch.setattr(sim, "simulate", never)
    r = run("simulate", "--example", "thesis-as-built", *args)
    assert r.exit_code == 2 and words in flat(r.stderr), r.stderr


def _crash(*a, **k):  # type: ignore[no-untyped-def]
    raise ZeroDivisionError("float division by zero")


@pytest.mark.parametrize("args", [("size", "--example", "thesis"),
                                  ("check", "--example", "thesis"),
                                  ("simulate", "--example", "thesis")])
def test_internal_error_is_exit_3_one_line(args: tuple[str, ...],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    import hydsize.io.requirements_file as requirements_file

    monkeypatch.setattr(requirements_file, "parse_requirements", _crash)
    r = run(*args)
    assert r.exit_code == 3
    assert "internal error" in r.stderr and "this is a bug" in r.stderr
    assert "Traceback" not in r.stderr
    r = run("--debug", *args)
    assert r.exit_code == 3 and "Traceback" in r.stderr and "ZeroDivisionError" in r.stderr


def test_unwritable_output_is_bad_input(tmp_path: Path) -> None:
    folder = tmp_path / "out.toml"
    folder.mkdir()
    r = run("size", "--example", "thesis", "-o", str(folder))
    assert r.exit_code == 2 and "is a folder" in r.stderr


# --- one exit scheme ------------------------------------------------------------------------

def test_size_exit_1_still_writes_the_failing_design(tmp_path: Path) -> None:
    d = tmp_path / "d.toml"
    r = run("size", "--example", "thesis", "-o", str(d), "--no-custom")  # catalogue parts only
    assert r.exit_code == 1
    assert tomllib.loads(d.read_text())["design"]["selection_passed"] is False
    assert run("check", str(d)).exit_code == 1  # the same verdict, the same status


def _reservoir_35bar(tmp_path: Path) -> Path:
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "3.5 bar"'))
    return user


def test_strict_means_unknown_fails_in_size_and_check(tmp_path: Path) -> None:
    """With a 3.5 bar reservoir every known criterion passes, some stay unknown."""
    user = _reservoir_35bar(tmp_path)
    for cmd in ("size", "check"):
        r = run(cmd, "--example", "thesis", "--catalog", str(user), "--json")
        assert r.exit_code == 0, (cmd, r.stdout[-1000:])
        assert "relief_valve.relief_flow" in json.loads(r.stdout)["unknown"]
        assert run(cmd, "--example", "thesis", "--catalog", str(user), "--strict").exit_code == 1


def test_strict_means_unknown_fails_in_simulate(as_built: Path, tmp_path: Path) -> None:
    """As built with a reservoir rated 5 bar: every simulated verdict passes except the pump
    inlet check, unknown (no public suction limit for the A10VO 18)."""
    f = edited(as_built, tmp_path,
               lambda d: d["parts"]["reservoir"].update(max_reservoir_pressure="5 bar"))
    r = run("simulate", str(f), "--json")
    assert r.exit_code == 0, r.stdout[-1000:]
    assert json.loads(r.stdout)["unknown"] == ["pump_inlet_pressure"]
    assert run("simulate", str(f), "--strict").exit_code == 1


def test_solver_failure_names_the_design_file(as_built: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import hydsize.simulation as sim

    real = sim.simulate
    monkeypatch.setattr(sim, "simulate", lambda *a, **k: real(*a, max_steps=50, **k))
    r = run("simulate", str(as_built))
    assert r.exit_code == 2 and str(as_built) in flat(r.stderr)
    assert re.search(r"t =|time", r.stderr)


def test_interrupt_is_not_a_verdict(monkeypatch: pytest.MonkeyPatch) -> None:
    """Ctrl-C was click's exit 1, the status of a failing design."""
    import hydsize.io.requirements_file as requirements_file

    def interrupted(*a, **k):  # type: ignore[no-untyped-def]
        raise KeyboardInterrupt

    monkeypatch.setattr(requirements_file, "parse_requirements", interrupted)
    r = run("size", "--example", "thesis")
    assert r.exit_code == 130 and "Traceback" not in r.stderr


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="names fds through /proc")
def test_simulate_out_is_fsynced_before_the_rename(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    from hydsize import atomic

    synced: list[str] = []
    real = os.fsync

    def fsync(fd: int) -> None:
        synced.append(os.readlink(f"/proc/self/fd/{fd}"))
        real(fd)

    monkeypatch.setattr(atomic.os, "fsync", fsync)
    out = tmp_path / "run"
    r = run("simulate", "--example", "thesis-as-built", "--duration", "0.1 s", "--out", str(out))
    assert r.exit_code in (0, 1), r.stderr
    names = {Path(s).name for s in synced}
    assert {"timeseries.csv", "summary.json", "position.png"} <= names
    assert str(tmp_path) in synced  # the parent folder, after the rename


def test_reference_beyond_the_stroke_is_bad_input(as_built: Path, tmp_path: Path) -> None:
    """A scenario (or an edited stroke) asking the piston to leave its stroke: exit 2, not a
    simulation against the end stops.  The CGT3 50/22-500 spans ±250 mm."""
    csv = tmp_path / "far.csv"
    csv.write_text("time [s],position [mm]\n0,0\n1,300\n")
    r = run("simulate", str(as_built), "--scenario", str(csv))
    assert r.exit_code == 2 and "leaves the cylinder's stroke" in flat(r.stderr)
    f = edited(as_built, tmp_path,
               lambda d: d["simulation"]["cylinder"].update(stroke="80 mm"))  # x_st 50 > 40
    r = run("simulate", str(f))
    assert r.exit_code == 2 and "at most half the stroke (40 mm)" in flat(r.stderr)


def test_scenario_longer_than_the_duration_range(tmp_path: Path) -> None:
    """A CSV whose last time is 1e9 s would run for hours: refused unless --duration."""
    csv = tmp_path / "long.csv"
    csv.write_text("time [s],position [mm]\n0,0\n1e9,0\n")
    r = run("simulate", "--example", "thesis-as-built", "--scenario", str(csv))
    assert r.exit_code == 2 and "lasts longer" in flat(r.stderr)
    r = run("simulate", "--example", "thesis-as-built", "--scenario", str(csv),
            "--duration", "0.1 s")
    assert r.exit_code in (0, 1), r.stderr


@pytest.fixture(scope="module")
def passing(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A design whose every known verdict passes: the thesis's requirements with
    K_P = 400 V/m (README), the thesis's 5 gpm valve and its DBD 6K1X/315 relief valve
    (its own poppet data: with a DBD whose spring is estimated for the 100 bar stage the
    supply droops more and a chamber cavitates at this gain), a user reservoir rated 5 bar,
    and a closed-loop bandwidth of 0.8 ω_n accepted (the linearised loop reaches ≈ 5.2 rad/s
    of the 6 rad/s asked).  (design, user catalogue)."""
    d = tmp_path_factory.mktemp("pass")
    user = d / "u5.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "5 bar"'))
    req = d / "req.toml"
    req.write_text(example_text("thesis") + '\n[controller]\nproportional_gain = "400 V/m"\n'
                   '\n[criteria]\nbandwidth_ratio_min = 0.8\n'
                   '\n[selection]\nservo_valve = "moog-760-5gpm"\n'
                   'relief_valve = "rexroth-dbd-6k1x-315"\n')
    design = d / "d.toml"
    assert run("size", str(req), "--catalog", str(user), "-o", str(design)).exit_code == 0
    return design, user


@pytest.mark.parametrize("command", ["check", "simulate", "analyze", "report", "size"])
def test_strict_is_the_same_in_every_command(passing: tuple[Path, Path], tmp_path: Path,
                                             command: str) -> None:
    """0 when every known verdict passes; --strict: 1, since unknowns remain (e.g. the
    A10VO 18's suction limit, not public) — except where nothing is unknown."""
    design, user = passing
    target = [str(design)] if command != "size" else [
        str(design.parent / "req.toml")]
    extra = {"check": ["--catalog", str(user)], "size": ["--catalog", str(user)],
             "report": ["--catalog", str(user), "-o", str(tmp_path / "r.html")],
             "simulate": [], "analyze": []}[command]
    plain = run(command, *target, *extra)
    # the report's file exists by now: replacing it needs --force (docs/cli.md §5)
    strict = run(command, *target, *extra, "--strict", *(["--force"] if command == "report"
                                                         else []))
    assert plain.exit_code == 0, (plain.stdout[-1500:], plain.stderr)
    unknown_shown = "unknown (" in plain.stdout + plain.stderr
    assert strict.exit_code == (1 if unknown_shown else 0), strict.stdout[-1500:]
    if command != "analyze":  # the linear checks all have data
        assert unknown_shown


@pytest.mark.parametrize(("args", "words"), [
    (("--load", "1e9 N"), "--load: out of range"),
    (("--step", "300 mm"), "the step leaves the stroke"),
    (("--position", "200 mm", "--step", "60 mm"), "at most 50 mm"),
])
def test_analyze_option_ranges(as_built: Path, args: tuple[str, ...], words: str) -> None:
    r = run("analyze", str(as_built), *args)
    assert r.exit_code == 2 and words in flat(r.stderr), r.stderr


@pytest.mark.parametrize("command", ["analyze", "report"])
def test_new_commands_internal_error_exit_3(as_built: Path, tmp_path: Path, command: str,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    import hydsize.io.design_file as design_file

    monkeypatch.setattr(design_file, "check_consistency", _crash)
    out = tmp_path / "r.html"
    r = run(command, str(as_built), *(["-o", str(out)] if command == "report" else []))
    assert r.exit_code == 3 and "this is a bug" in r.stderr and "Traceback" not in r.stderr
    assert not out.exists()


@pytest.mark.parametrize("command", ["analyze", "report"])
def test_new_commands_apply_the_design_consistency_rule(as_built: Path, tmp_path: Path,
                                                        command: str) -> None:
    f = edited(as_built, tmp_path, lambda d: d["requirements"]["load"].update(force="7000 N"))
    out = tmp_path / "r.html"
    r = run(command, str(f), *(["-o", str(out)] if command == "report" else []))
    assert r.exit_code == 2 and "the stored sizing does not follow" in flat(r.stderr)
    assert not out.exists()


def test_altitude_below_sea_level_is_in_range() -> None:
    """ISA covers −500 m (ISO 2533); '−100 m' with U+2212 is read as a minus."""
    r = run("simulate", "--example", "thesis-as-built", "--duration", "0.1 s", "--altitude",
            "\u2212100 m")
    assert r.exit_code in (0, 1), r.stderr
