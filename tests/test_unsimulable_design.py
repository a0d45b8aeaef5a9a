"""A design that cannot be simulated: every command that simulates refuses it the same way.

Issue 21: ``report`` and ``analyze`` on an unsimulable design must name the design file and
the missing parameter (not an option they do not have), exit 2 and write nothing — as
``simulate`` does.  The design here is the thesis-as-built one with the pump's suction port
area removed and listed under ``[design.missing_simulation_parameters]``, which is how
``hydsize size`` writes a design whose part gives no such value (docs/design.md).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    from hydsize.cli import app

    return runner.invoke(app, list(args))


@pytest.fixture(scope="module")
def unsimulable(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("unsim")
    built = folder / "as-built.toml"
    assert run("size", "--example", "thesis-as-built", "-o", str(built)).exit_code == 1
    text = built.read_text(encoding="utf-8")
    line = 'suction_port_area = "7.9 cm**2"\n'
    assert text.count(line) == 1
    text = text.replace(line, "").replace(
        "[design.missing_simulation_parameters]\n",
        '[design.missing_simulation_parameters]\n"pump.suction_port_area" = "no port area"\n', 1)
    design = folder / "unsimulable.toml"
    design.write_text(text, encoding="utf-8")
    return design


@pytest.mark.parametrize("command", [
    ("simulate",), ("simulate", "--out", "{out}"), ("report", "-o", "{out}.html"),
    ("analyze",), ("analyze", "--out", "{out}")])
def test_each_simulating_command_names_the_file_and_the_parameter(
        unsimulable: Path, tmp_path: Path, command: tuple[str, ...]) -> None:
    out = tmp_path / "result"
    args = [a.format(out=out) for a in command]
    r = run(args[0], str(unsimulable), *args[1:])
    assert r.exit_code == 2, r.output
    assert r.exception is None or isinstance(r.exception, SystemExit)  # no traceback
    message = r.stderr
    assert message.startswith(f"error: {unsimulable}") or f"{unsimulable.name} ›" in message
    assert "simulation.pump.suction_port_area" in message
    assert "--" not in message.split("simulation needs", 1)[-1]  # no option advised
    assert list(tmp_path.iterdir()) == []  # nothing written
