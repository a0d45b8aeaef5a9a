"""One UTF-8 reader for every file people write (hydsize.textfile, issue 21): a file in
another encoding is refused naming the byte, its line and its column."""

from __future__ import annotations

from pathlib import Path

import pytest

from hydsize.errors import InputError
from hydsize.textfile import decode_utf8, read_text, read_toml


def test_the_first_bad_byte_is_located() -> None:
    data = 'a = "1"\nb = "40 °C"\n'.encode("cp1252")
    with pytest.raises(InputError) as info:
        decode_utf8(data, file="f.toml", what="a TOML file")
    err = info.value
    assert str(err).startswith("f.toml › line 2: not UTF-8 text: byte 0xb0 at line 2, column 9 "
                               "(offset 16); expected a TOML file (save it as UTF-8)")
    assert (err.line, err.column) == (2, 9)  # type: ignore[attr-defined]
    assert data[16:17] == b"\xb0"


def test_a_utf16_file_is_refused_at_its_first_byte() -> None:
    with pytest.raises(InputError, match="byte 0xff at line 1, column 1"):
        decode_utf8("x = 1\n".encode("utf-16"), file="f")


def test_bom_and_missing_files(tmp_path: Path) -> None:
    assert decode_utf8("\ufeffx".encode(), file="f", strip_bom=True) == "x"
    with pytest.raises(InputError, match="file not found"):
        read_text(tmp_path / "nope.toml")
    with pytest.raises(InputError, match="is a directory"):
        read_text(tmp_path)
    f = tmp_path / "t.toml"
    f.write_text("x = [\n", encoding="utf-8")
    with pytest.raises(InputError, match="TOML syntax error"):
        read_toml(f)
