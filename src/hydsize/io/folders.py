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


def check_new_folder(out_dir: Path, *, parent_must_exist: bool = True) -> None:
    """A folder that does not exist yet (in an existing folder, unless
    ``parent_must_exist`` is False: then the parents are made); else :class:`InputError`
    (nothing written)."""
    out_dir = Path(out_dir)
    if out_dir.exists():
        raise InputError("the output folder exists already", file=str(out_dir),
                         hint="Name a new folder; hydsize never overwrites results")
    parent = out_dir.parent if str(out_dir.parent) else Path(".")
    if parent_must_exist and not parent.is_dir():
        raise InputError("the folder to create the output in does not exist",
                         file=str(out_dir), hint=f"Create {parent} first")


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
