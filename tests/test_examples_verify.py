"""The bundled application examples verify (issue 18 item 5; README "The bundled examples").

Each `hydsize example` requirement set for another aircraft actuator (illustrative
requirements: each file names what its values rest on) is sized, its parts selected — the
bootstrap reservoir designed to specification, no catalogue reservoir being rated for its
static pressure — and `size --verify` proves a design: exit 0, the JSON's verdict, the
console's and the exit status agree, the worst step settles within t_s, the reservoir's
simulated peak stays within the custom part's rated pressure.
"""

from __future__ import annotations

import json
import tomllib

import pytest
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.examples import EXAMPLES, example_text
from hydsize.io.requirements_file import parse_requirements

runner = CliRunner()
APPLICATIONS = ("light-jet-aileron", "uav-rudder", "nose-wheel-steering")


def test_the_applications_are_bundled_and_say_they_are_illustrative() -> None:
    for name in APPLICATIONS:
        assert name in EXAMPLES
        text = example_text(name)
        assert "ILLUSTRATIVE" in text
        parse_requirements(tomllib.loads(text), file=f"{name}.toml")
    assert parse_requirements(tomllib.loads(example_text("nose-wheel-steering"))).differential


@pytest.mark.slow
@pytest.mark.parametrize("name", APPLICATIONS)
def test_size_verify_proves_a_design(name: str) -> None:
    req = parse_requirements(tomllib.loads(example_text(name)))
    r = runner.invoke(app, ["size", "--example", name, "--verify", "--json", "--jobs", "1"])
    assert r.exit_code == 0, r.stdout[-2000:] + r.stderr
    doc = json.loads(r.stdout)
    assert doc["passed"] is True and doc["verification"]["verified"] is True
    best = doc["verification"]["designs"][0]
    assert best["verified"] is True
    res = doc["selection"]["reservoir"]
    assert res["custom"] is True and res["specification"]["standard"].startswith("SAE AS5586")
    assert best["parts"]["reservoir"] == res["id"]
    step = best["metrics"]["step"]
    assert step["settling_time"]["value"] <= req.settling_time
    rated = res["specification"]["values"]["low_pressure_rated_pressure"]["value"]
    assert step["reservoir_pressure_max"]["value"] <= float(rated.split()[0]) * 1e5
