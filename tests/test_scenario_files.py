"""Scenario TOML files (issue 21 item 2): every key checked, a load or reference that is not a
file named as such, a constant load accepted (docs/simulation.md, Scenario files)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hydsize.errors import InputError
from hydsize.simulation.scenarios import load_scenario_toml


def scenario(tmp_path: Path, text: str | bytes):  # type: ignore[no-untyped-def]
    f = tmp_path / "s.toml"
    if isinstance(text, bytes):
        f.write_bytes(text)
    else:
        f.write_text(text, encoding="utf-8")
    return load_scenario_toml(f, 0.05)


def test_a_constant_load_is_read_as_one(tmp_path: Path) -> None:
    sc = scenario(tmp_path, 'reference = "step"\nload = "9 kN"\n')
    assert sc.load_force is not None and np.all(sc.load_force == 9000.0)
    assert sc.load_force.shape == sc.time.shape and "constant load 9 kN" in sc.provenance


@pytest.mark.parametrize("text, needle", [
    ('load = "9 kPa"', "s.toml › load: wrong dimension"),
    ('load = "9 kQ"', "s.toml › load: unknown unit 'kQ'; got '9 kQ'; expected a constant force"),
    ('load = "gust.csv"', "s.toml › load: the load CSV file does not exist"),
    ('load = "nine kN"', "s.toml › load: cannot read this quantity"),
    ('load = "-5 kN"', "s.toml › load: out of range (external load); got '-5 kN'"),
    ('load = "1e9 N"', "s.toml › load: out of range (external load)"),
    ("load = 9000", "s.toml › load: a bare number is ambiguous"),
    ('reference = "9 kN"', "A force belongs in load"),
    ('reference = "profile.csv"', "s.toml › reference: the reference CSV file does not exist"),
    ('reference = "stepp"', "unknown reference: not a profile name nor a .csv file"),
    ('duration = "2 h"', "s.toml › duration: out of range (simulated time); got '2 h'"),
    ("name = 5", "s.toml › name: not a string"),
    # issue 19: a scenario judges every verdict; only [exclude] names one, with a reason
    ('[exclud]\nsettling_time = "held still"', "Did you mean 'exclude'"),
    ('verdicts = ["settling_time"]', "a scenario no longer picks its verdicts"),
    ('events = ["pump-stpo at 1 s"]', "s.toml › events[0]: unknown event kind; got 'pump-stpo'"),
])
def test_bad_scenario_files_name_file_key_and_expected(tmp_path: Path, text: str,
                                                       needle: str) -> None:
    with pytest.raises(InputError) as info:
        scenario(tmp_path, text + "\n")
    assert needle in str(info.value)
    assert str(info.value).startswith(str(tmp_path / "s.toml"))


def test_a_bad_csv_is_named_from_the_scenario_key_that_points_to_it(tmp_path: Path) -> None:
    """A load profile given as the reference, or a position profile as the load: the message
    starts with the scenario file and its key, then names the CSV file's line and column."""
    (tmp_path / "gust.csv").write_text("time [s],load [kN]\n0,6.88\n3,9\n", encoding="utf-8")
    (tmp_path / "path.csv").write_text("time [s],position [mm]\n0,0\n3,10\n",
                                       encoding="utf-8")
    with pytest.raises(InputError) as info:
        scenario(tmp_path, 'reference = "gust.csv"\n')
    assert str(info.value).startswith(f"{tmp_path / 's.toml'} › reference: gust.csv › line 1, "
                                      "column 2: bad unit for the position column")
    with pytest.raises(InputError) as info:
        scenario(tmp_path, 'load = "path.csv"\n')
    assert str(info.value).startswith(f"{tmp_path / 's.toml'} › load: path.csv › line 1, "
                                      "column 2: bad unit for the load column")


def test_the_load_message_says_what_is_expected(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r'expected a constant force such as "9 kN", or a CSV '
                                         r"file 'time \[s\],load \[N\]'"):
        scenario(tmp_path, 'load = "nine kN"\n')


def test_a_scenario_file_that_is_not_utf8_names_the_byte(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"s\.toml › line 1: not UTF-8 text: byte 0xe9 at line 1, "
                                         r"column 10"):
        scenario(tmp_path, 'name = "r\xe9sum\xe9"\n'.encode("latin-1"))
