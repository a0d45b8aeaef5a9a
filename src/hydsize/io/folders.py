"""Output folders: checked before anything runs, written whole or not at all.

A folder of outputs (``simulate --out``, ``analyze --out``) is built in a temporary sibling
and renamed into place (:func:`hydsize.atomic.folder_atomic`): a reader sees no folder, or
the complete one.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from hydsize.atomic import folder_atomic
from hydsize.errors import InputError

#: What every refusal to overwrite says (the same rule for every writer, issue 20).
OVERWRITE_HINT = "hydsize never overwrites results unasked: name a new one, or pass `force`"


def check_new_folder(out_dir: Path, *, parent_must_exist: bool = True,
                     force: bool = False, marker: str | None = None) -> None:
    """A folder that does not exist yet, or with ``force`` an existing folder (replaced
    once the new one is complete), in an existing folder unless ``parent_must_exist`` is
    False (then the parents are made); else :class:`InputError` (nothing written).  A file
    in the folder's place is refused even with ``force``, and so is a folder without the
    file ``marker`` (the command's own results: ``force`` never deletes other folders)."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError("is a file, not a folder", file=str(out_dir),
                         expected="a folder for the outputs",
                         hint="Name a folder; hydsize does not replace a file by a folder")
    if out_dir.exists() and not force:
        raise InputError("the output folder exists already", file=str(out_dir),
                         hint=OVERWRITE_HINT)
    if out_dir.exists() and marker is not None and not (out_dir / marker).is_file():
        raise InputError("`force` replaces only a folder of this command's results",
                         file=str(out_dir), expected=f"a folder holding {marker}",
                         hint="Name a new folder")
    parent = out_dir.parent if str(out_dir.parent) else Path(".")
    if parent_must_exist and not parent.is_dir():
        raise InputError("the folder to create the output in does not exist",
                         file=str(out_dir), hint=f"Create {parent} first")


def check_output_file(output: Path, *, force: bool = False, expected: str = "a file name",
                      companions: tuple[Path, ...] = ()) -> None:
    """A file to write: in an existing folder, not a folder itself, and new — or, with
    ``force``, an existing file to replace (atomically); ``companions`` are written with it
    (a Markdown sheet's folder of PNGs) and count as existing output too.  Else
    :class:`InputError` (nothing written)."""
    output = Path(output)
    parent = output.parent if str(output.parent) else Path(".")
    if output.is_dir():
        raise InputError("is a folder, not a file", file=str(output), expected=expected)
    if not parent.is_dir():
        raise InputError("the output folder does not exist", file=str(output),
                         hint=f"Create {parent} first")
    existing = [p for p in (output, *companions) if p.exists()]
    if existing and not force:
        raise InputError("the output exists already", file=str(existing[0]),
                         hint=OVERWRITE_HINT)


def write_folder(out_dir: Path, files: Mapping[str, str | bytes]) -> list[Path]:
    """Write ``files`` (name → UTF-8 text or bytes) as the folder ``out_dir``, atomically;
    an existing folder is replaced only once the new one is complete.  Returns the paths,
    in the order given."""
    out_dir = Path(out_dir)
    with folder_atomic(out_dir) as tmp:
        for name, content in files.items():
            if isinstance(content, bytes):
                (tmp / name).write_bytes(content)
            else:
                (tmp / name).write_text(content, encoding="utf-8", newline="")
    return [out_dir / n for n in files]


def write_text_with_folder(output: Path, text: str, folder: Path,
                           files: Mapping[str, bytes]) -> list[Path]:
    """Write ``output`` (text) and the folder ``folder`` of ``files`` beside it (a Markdown
    sheet and its PNGs), atomically: the folder is built under a temporary name and renamed
    (an old one replaced), then the text file is written; on failure nothing new is left
    behind and an old folder is put back.  Returns the text file, then the files."""
    import os
    import shutil
    import tempfile

    from hydsize.atomic import fsync_tree, write_text_atomic

    output = Path(output)
    parent = folder.parent
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.tmp-", dir=parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)
    old: Path | None = None
    try:
        for name, data in files.items():
            (tmp / name).write_bytes(data)
        fsync_tree(tmp)  # the files are on disk before the folder is renamed into place
        if folder.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{folder.name}.old-", dir=parent))
            old.rmdir()
            folder.rename(old)
        tmp.rename(folder)
        write_text_atomic(output, text)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if old is not None and old.exists():
            if folder.exists():
                shutil.rmtree(folder, ignore_errors=True)
            old.rename(folder)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    return [output, *(folder / n for n in files)]
