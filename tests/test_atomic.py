"""Files hydsize writes: normal permissions, existing mode kept, symlinks followed, fsync.

Before issue 7 every file came out 0600 whatever the umask (``mkstemp``'s mode), an
overwritten 0644 file became 0600, and a symlinked output path was replaced by a file.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize import atomic
from hydsize.atomic import write_text_atomic
from hydsize.cli import app
from hydsize.errors import InputError

runner = CliRunner()


def mode(p: Path) -> int:
    return stat.S_IMODE(p.stat().st_mode)


@pytest.mark.parametrize(("umask", "expected"), [(0o022, 0o644), (0o077, 0o600),
                                                 (0o002, 0o664)])
def test_new_file_gets_the_umask_mode(tmp_path: Path, umask: int, expected: int) -> None:
    old = os.umask(umask)
    try:
        write_text_atomic(tmp_path / "a.toml", "x = 1\n")
    finally:
        os.umask(old)
    assert mode(tmp_path / "a.toml") == expected


@pytest.mark.parametrize("existing", [0o644, 0o640, 0o600, 0o664])
def test_existing_mode_is_kept(tmp_path: Path, existing: int) -> None:
    f = tmp_path / "a.toml"
    f.write_text("old")
    f.chmod(existing)
    old = os.umask(0o077)
    try:
        write_text_atomic(f, "new")
    finally:
        os.umask(old)
    assert f.read_text() == "new" and mode(f) == existing


def test_symlink_is_written_through(tmp_path: Path) -> None:
    real = tmp_path / "real" / "design.toml"
    real.parent.mkdir()
    real.write_text("old")
    link = tmp_path / "design.toml"
    link.symlink_to(real)
    write_text_atomic(link, "new")
    assert link.is_symlink() and real.read_text() == "new"
    assert sorted(p.name for p in real.parent.iterdir()) == ["design.toml"]  # no temp left


def test_dangling_symlink_creates_its_target(tmp_path: Path) -> None:
    link = tmp_path / "out.toml"
    link.symlink_to(tmp_path / "target.toml")
    write_text_atomic(link, "new")
    assert link.is_symlink() and (tmp_path / "target.toml").read_text() == "new"


def test_fsync_before_rename(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The file's data is fsynced before os.replace, its folder after."""
    events: list[str] = []
    real_fsync, real_replace = os.fsync, os.replace

    def fsync(fd: int) -> None:
        events.append("fsync-dir" if stat.S_ISDIR(os.fstat(fd).st_mode) else "fsync-file")
        real_fsync(fd)

    def replace(a: str, b: str) -> None:
        events.append("replace")
        real_replace(a, b)

    monkeypatch.setattr(atomic.os, "fsync", fsync)
    monkeypatch.setattr(atomic.os, "replace", replace)
    write_text_atomic(tmp_path / "a.toml", "x")
    assert events == ["fsync-file", "replace", "fsync-dir"]


def test_folder_target_and_missing_folder_are_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="is a folder"):
        write_text_atomic(tmp_path, "x")
    with pytest.raises(InputError, match="does not exist"):
        write_text_atomic(tmp_path / "no" / "a.toml", "x")


def test_cli_outputs_get_normal_modes(tmp_path: Path) -> None:
    """size -o, example -o and check --junit: 0644 under umask 022; an existing 0664 kept."""
    old = os.umask(0o022)
    try:
        d, req, junit = tmp_path / "d.toml", tmp_path / "req.toml", tmp_path / "r.xml"
        assert runner.invoke(app, ["example", "thesis", "-o", str(req)]).exit_code == 0
        # catalogue parts only: the thesis's reservoir fails, the design is written anyway
        assert runner.invoke(app, ["size", str(req), "-o", str(d), "--no-custom"]).exit_code == 1
        junit.write_text("")
        junit.chmod(0o664)
        assert runner.invoke(app, ["check", str(d), "--junit", str(junit)]).exit_code == 1
    finally:
        os.umask(old)
    assert (mode(req), mode(d), mode(junit)) == (0o644, 0o644, 0o664)
