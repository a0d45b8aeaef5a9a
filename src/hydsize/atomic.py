"""Write files atomically: into a temporary file beside the target, then rename.

The file gets the permissions ``open()`` would give it (``0o666`` less the umask), or keeps
the mode of the file it replaces; a symlinked path is written through to its target (the
link stays); the data and the directory entry are flushed to disk (``fsync``) before and
after the rename, so that a crash leaves the old file or the whole new one.
"""

from __future__ import annotations

import os
import shutil
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

from hydsize.errors import InputError


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # pragma: no cover - e.g. a platform without directory descriptors
        return
    try:
        os.fsync(fd)
    except OSError:  # pragma: no cover - some file systems refuse fsync on directories
        pass
    finally:
        os.close(fd)


def fsync_tree(folder: Path) -> None:
    """fsync every file directly in ``folder`` and the folder itself (before renaming a
    folder of outputs into place), where the operating system allows it."""
    for path in [p for p in Path(folder).iterdir() if p.is_file()]:
        try:
            fd = os.open(path, os.O_RDONLY)
        except OSError:  # pragma: no cover
            continue
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    _fsync_dir(Path(folder))


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` as :func:`write_text_atomic` writes text."""
    _write_atomic(path, data)


def write_text_atomic(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` so that a reader sees the old file or the whole new one.

    * mode: an existing file keeps its mode; a new file gets ``0o666 & ~umask``;
    * a symlink is followed: its target is replaced, the link stays;
    * ``fsync`` of the file before the rename and of its folder after it.

    On any failure the temporary file is removed and ``path`` is untouched.

    Raises
    ------
    InputError
        The output folder does not exist, ``path`` is a folder, or the folder is not
        writable.
    """
    _write_atomic(path, text)


def _write_atomic(path: Path, data: str | bytes) -> None:
    path = Path(path)
    target = Path(os.path.realpath(path)) if path.is_symlink() else path
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError("the output folder does not exist", file=str(path),
                         hint=f"Create {parent} first")
    if target.is_dir():
        raise InputError("is a folder, not a file", file=str(path),
                         hint="Name a file to write")
    try:
        mode = stat.S_IMODE(target.stat().st_mode)
    except FileNotFoundError:
        mode = 0o666 & ~_current_umask()
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=parent)
    except OSError as exc:
        raise InputError(f"cannot write into the folder ({exc.strerror})", file=str(path),
                         hint="Choose a writable folder") from None
    try:
        fh: IO[Any] = (os.fdopen(fd, "wb") if isinstance(data, bytes)
                       else os.fdopen(fd, "w", encoding="utf-8"))
        with fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)  # mkstemp makes it 0600; os.chmod also exists on Windows
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    _fsync_dir(parent)


@contextmanager
def folder_atomic(out_dir: Path) -> Iterator[Path]:
    """Build a folder of outputs in a temporary sibling and rename it to ``out_dir``.

    Yields the temporary folder to write into (mode ``0o777 & ~umask``, as ``mkdir`` gives).
    On success its files and the folder are flushed to disk, an existing ``out_dir`` is
    replaced in one rename (and removed after), and the parent folder is flushed; on any
    failure the temporary folder is removed and ``out_dir`` is untouched.
    """
    out_dir = Path(out_dir)
    parent = out_dir.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.tmp-", dir=parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it private
    old: Path | None = None
    try:
        yield tmp
        fsync_tree(tmp)  # the data is on disk before the rename
        if out_dir.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.old-", dir=parent))
            old.rmdir()
            out_dir.rename(old)
        tmp.rename(out_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if old is not None and old.exists() and not out_dir.exists():
            old.rename(out_dir)
        raise
    _fsync_dir(parent)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
