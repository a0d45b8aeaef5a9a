"""Reading the text files people write: one decoder for every reader (docs/cli.md §4).

Requirement, design, sweep-spec and scenario files are UTF-8.  A file in another encoding
(Latin-1 and Windows-1252 editors, UTF-16 "Unicode" exports) is refused with one message that
names the first byte that is not UTF-8, its line and column, so the user can find it.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

from hydsize.errors import InputError


def decode_utf8(data: bytes, *, file: str, what: str = "a UTF-8 text file",
                strip_bom: bool = False) -> str:
    """``data`` as text; :class:`InputError` naming the first non-UTF-8 byte, line and column.

    ``strip_bom``: a UTF-8 byte-order mark at the start is dropped (spreadsheet CSVs).
    """
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        byte = data[exc.start:exc.start + 1]
        err = InputError(f"not UTF-8 text: byte 0x{byte.hex()} at line {line}, column {column} "
                         f"(offset {exc.start})", file=file, key=f"line {line}",
                         expected=f"{what} (save it as UTF-8)",
                         hint="Latin-1 or Windows-1252 editors write é, ° or µ this way")
        err.line, err.column = line, column  # type: ignore[attr-defined]
        raise err from None
    if strip_bom:
        text = text.removeprefix("\ufeff")
    return text


def read_text(path: Path | str, *, file: str | None = None, what: str = "a UTF-8 text file",
              strip_bom: bool = False) -> str:
    """The text of ``path``; a missing, unreadable or non-UTF-8 file is an :class:`InputError`."""
    name = file or str(path)
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise InputError("file not found", file=name, hint="Check the path") from None
    except IsADirectoryError:
        raise InputError("is a directory, not a file", file=name) from None
    except OSError as exc:
        raise InputError(f"cannot read the file ({exc.strerror})", file=name) from None
    return decode_utf8(data, file=name, what=what, strip_bom=strip_bom)


def read_toml(path: Path | str, *, file: str | None = None) -> dict[str, Any]:
    """A TOML file parsed; a missing file, non-UTF-8 text or a syntax error (with its line)
    is an :class:`InputError`."""
    name = file or str(path)
    text = read_text(path, file=name, what="a TOML file")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"TOML syntax error: {exc}", file=name) from None
