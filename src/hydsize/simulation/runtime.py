"""The compiled-kernel runtime: how the simulator's marked kernels become machine code.

Components and the model mark their functions with :func:`hydsize.components._kernel.kernel`
and stay plain Python.  Python code that needs the compiled simulator asks this module:
``compiled(model.evaluate)(...)``, ``compiled(solver.integrate)(...)``.  The first such call
of a process settles, once and thread-safely, where the compiled entry points come from:

1. **the package's ahead-of-time module** ``hydsize/_compiled/hydsize_simulator_<hash>_np<NumPy
   version><extension suffix>``, built when hydsize was installed (``hatch_build.py``);
2. else **the cache folder's ahead-of-time module** (``aot/`` in the folder below), built by
   the first process that needs it (``numba.pycc``; a C compiler and the Python headers,
   once, 10–60 s);
3. else **numba's JIT**, with its on-disk cache in the same folder: when no module can be
   built (the reason is said once and remembered in ``aot/unavailable.txt``), or when
   ``HYDSIZE_COMPILE=jit`` is set.

The hash is that of every source file of :mod:`hydsize.components` and
:mod:`hydsize.simulation` (numba's own cache checks only the compiled function's file, not
its callees or the constants it inlines), so changed sources — an editable install edited
since it was installed, an upgrade — never run stale code: they look for another file.  The
NumPy version is in the name because the module is built against NumPy's C interface.  The
module is compiled for the architecture's baseline (not this processor's extensions), so a
cache folder may be shared by machines of one architecture.  A process on an ahead-of-time
module never imports numba (about 0.35 s of a start-up).  Every path gives the same floats:
tests/test_compiled_ahead.py compares the ahead-of-time module with the JIT bit for bit.

**Compiled copies, not rebinding.**  The compiled functions are built from copies of the
kernels (:func:`types.FunctionType` over the same code) whose globals namespace holds
compiled copies of the kernels they call — directly, or as an attribute of a component
module (``ori.orifice_flow``), which the namespace holds as a module object of compiled
copies.  No loaded module's attributes change: ``hydsize.components.orifice.orifice_flow``
is the Python function before and after.  :func:`jit` gives the JIT copy of any kernel
(tests compare it with the Python function).

**Cache folder.**  ``$NUMBA_CACHE_DIR/hydsize-<hash>`` if that variable is set, else
``$XDG_CACHE_HOME`` (or ``~/.cache``) ``/hydsize/numba/<hash>``.  Without a writable home
folder (a service account, a read-only home) a private folder of the temporary directory is
used (``hydsize-numba-cache-<uid>/<hash>``, only when owned by the user and not writable by
others), else nothing is cached (:func:`choose_cache`).

**Notices.**  The runtime does not print: it issues :class:`hydsize.errors.CompileNotice`
warnings — when it starts compiling, when it is done ("compiled in 10.3 s"), when the usual
cache folder cannot be used, when no ahead-of-time module can be built.  The command line
shows them as plain lines on stderr; a library user sees Python's warning display.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.machinery
import os
import stat
import tempfile
import threading
import time
import types
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from hydsize.components._kernel import entry_signature, is_kernel
from hydsize.errors import CompileNotice

#: Environment variable choosing the mode: "jit" forces numba's JIT; "cache" ignores the
#: package's install-time module (the cache folder's module, built if need be, or the JIT:
#: how the first run on a machine without an install-time module behaves); anything else is
#: automatic.
MODE_VARIABLE = "HYDSIZE_COMPILE"
#: The modules whose entry kernels the ahead-of-time module exports (tests check that no other
#: simulation module defines one).
ENTRY_MODULES = ("hydsize.simulation.model", "hydsize.simulation.solver")
#: The package's folder of install-time modules (``hatch_build.py`` fills it).
PACKAGE_FOLDER = Path(__file__).resolve().parent.parent / "_compiled"
_AOT_PREFIX = "hydsize_simulator_"
_UNAVAILABLE = "unavailable.txt"
_PACKAGE_ROOT = Path(__file__).resolve().parent.parent


# --- the key: the compiled layers' sources ------------------------------------------------

def source_hash(root: Path | None = None) -> str:
    """SHA-256 (16 hex digits) of the compiled layers' sources under ``root`` (the package
    directory by default), file names included.  The package's own is read once a process."""
    if root is None:
        return _own_source_hash()
    h = hashlib.sha256()
    for sub in ("components", "simulation"):
        for f in sorted((root / sub).glob("*.py")):
            h.update(f.name.encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


@functools.cache
def _own_source_hash() -> str:
    return source_hash(_PACKAGE_ROOT)


def module_name(numpy_version: str | None = None) -> str:
    """The ahead-of-time module's name for these sources and this (or the given) NumPy."""
    if numpy_version is None:
        import numpy

        numpy_version = numpy.__version__
    np_tag = "".join(c if c.isalnum() else "_" for c in numpy_version)
    return f"{_AOT_PREFIX}{source_hash()}_np{np_tag}"


def module_file(folder: str | Path, numpy_version: str | None = None) -> str:
    """The ahead-of-time module's file in ``folder`` [path] (the extension suffix names the
    interpreter and the architecture)."""
    return os.path.join(folder, module_name(numpy_version)
                        + importlib.machinery.EXTENSION_SUFFIXES[0])


# --- the cache folder ------------------------------------------------------------------------

def default_cache_dir() -> str:
    """The usual cache folder of these sources (see the module docstring)."""
    key = source_hash()
    user = os.environ.get("NUMBA_CACHE_DIR")
    if user:
        return os.path.join(user, f"hydsize-{key}")
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "hydsize", "numba", key)


def _writable(path: str) -> bool:
    """numba's own test of a cache folder: it can be created and a file written in it."""
    try:
        os.makedirs(path, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return False
    return True


def _private_dir(path: str) -> bool:
    """``path`` is a folder of ours that nobody else can write (the cache is code)."""
    try:
        st = os.lstat(path)
    except OSError:
        return False
    uid = getattr(os, "getuid", None)
    return (stat.S_ISDIR(st.st_mode) and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)
            and (uid is None or st.st_uid == uid()))


def _temp_base() -> str | None:
    """This user's private folder in the temporary directory (a fresh one if the usual
    name is taken by someone else), or None."""
    uid = getattr(os, "getuid", lambda: "user")()
    path = os.path.join(tempfile.gettempdir(), f"hydsize-numba-cache-{uid}")
    try:
        os.makedirs(path, mode=0o700, exist_ok=True)
    except OSError:
        pass
    if _private_dir(path) and os.access(path, os.W_OK):
        return path
    try:
        return tempfile.mkdtemp(prefix="hydsize-numba-cache-")
    except OSError:
        return None


def choose_cache(preferred: str | None = None,
                 temp_base: Callable[[], str | None] = _temp_base,
                 writable: Callable[[str], bool] = _writable) -> tuple[str | None, str | None]:
    """Where compiled code is cached: ``(folder or None for no cache, note)``.

    1. ``preferred`` (default :func:`default_cache_dir`) when writable;
    2. else ``<private temporary folder>/<hash>``;
    3. else None: no cache.

    ``note`` is the notice to give in cases 2 and 3 (None in case 1).
    """
    preferred = default_cache_dir() if preferred is None else preferred
    if writable(preferred):
        return preferred, None
    base = temp_base()
    if base is not None:
        folder = os.path.join(base, source_hash())
        if writable(folder):
            return folder, (f"hydsize: note: {preferred} cannot be written (no writable home "
                            f"folder?); compiled code is cached in {folder}")
    return None, (f"hydsize: note: no writable folder for the compiled-code cache ({preferred}, "
                  "the temporary folder): compiled code is not cached, each run compiles "
                  "again (a few seconds)")


def _mode_variable() -> str:
    return os.environ.get(MODE_VARIABLE, "").strip().lower()


def _jit_forced() -> bool:
    return _mode_variable() == "jit"


def installed_module() -> str | None:
    """The package's install-time module for these sources and this NumPy, if present (and
    not ignored: ``HYDSIZE_COMPILE=cache`` or ``jit``)."""
    if _mode_variable() in ("cache", "jit"):
        return None
    path = module_file(PACKAGE_FOLDER)
    return path if os.path.exists(path) else None


def aot_module() -> str | None:
    """The ahead-of-time module this process would load without building one [path]: the
    package's, else the usual cache folder's; None if neither exists or the JIT is forced."""
    if _jit_forced():
        return None
    found = installed_module()
    if found is None:
        path = module_file(os.path.join(default_cache_dir(), "aot"))
        found = path if os.path.exists(path) else None
    return found


# --- compiled copies of the kernels ------------------------------------------------------------

def _global_names(code: types.CodeType) -> Iterator[str]:
    yield from code.co_names
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            yield from _global_names(const)


class _Copier:
    """Copies of kernels whose globals hold compiled copies of their callees.

    ``wrap`` turns a copy into the compiled object a caller's namespace holds (a numba
    dispatcher); copies are shared, so each kernel is compiled once per copier.
    """

    def __init__(self, wrap: Callable[[Callable[..., Any]], Any]):
        self.wrap = wrap
        self.functions: dict[int, Any] = {}
        self.modules: dict[str, types.ModuleType] = {}

    def copy(self, fn: Callable[..., Any]) -> types.FunctionType:
        """A copy of ``fn`` (same code) with callees replaced in its own namespace."""
        namespace = dict(fn.__globals__)
        code = fn.__code__
        new = types.FunctionType(code, namespace, fn.__name__, fn.__defaults__,
                                 fn.__closure__)
        new.__qualname__ = fn.__qualname__
        new.__doc__ = fn.__doc__
        new.__kwdefaults__ = fn.__kwdefaults__
        for name in set(_global_names(code)):
            value = namespace.get(name)
            if is_kernel(value):
                namespace[name] = self.callee(value)  # type: ignore[arg-type]
            elif isinstance(value, types.ModuleType) and _has_kernels(value):
                namespace[name] = self.module(value)
        return new

    def callee(self, fn: Callable[..., Any]) -> Any:
        hit = self.functions.get(id(fn))
        if hit is None:  # (kernels do not call each other in a cycle)
            hit = self.wrap(self.copy(fn))
            self.functions[id(fn)] = hit
        return hit

    def module(self, mod: types.ModuleType) -> types.ModuleType:
        hit = self.modules.get(mod.__name__)
        if hit is None:
            hit = types.ModuleType(mod.__name__, mod.__doc__)
            hit.__dict__.update(vars(mod))
            self.modules[mod.__name__] = hit
            for name, value in vars(mod).items():
                if is_kernel(value):
                    setattr(hit, name, self.callee(value))
        return hit


def _has_kernels(mod: types.ModuleType) -> bool:
    return any(is_kernel(v) for v in vars(mod).values())


def entries() -> list[tuple[Callable[..., Any], str]]:
    """Every entry kernel of :data:`ENTRY_MODULES` with its signature, in a fixed order."""
    import importlib

    out = []
    for name in ENTRY_MODULES:
        mod = importlib.import_module(name)
        for value in vars(mod).values():
            sig = entry_signature(value)
            if sig is not None and value.__module__ == name:
                out.append((value, sig))
    return out


# --- the ahead-of-time module ------------------------------------------------------------------

def build_ahead_of_time(path: str) -> None:
    """Compile every entry kernel with ``numba.pycc`` into the extension module ``path``
    (atomically: built in a private folder beside it, then moved into place).

    The install-time build (``hatch_build.py``) and the first run without a module call this.
    """
    import shutil

    import numba

    copier = _Copier(numba.njit)
    folder = os.path.dirname(path)
    os.makedirs(folder, exist_ok=True)
    work = tempfile.mkdtemp(prefix=".build-", dir=folder)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # numba.pycc's pending-deprecation notice
            from numba.pycc import CC

            name = os.path.basename(path).split(".", 1)[0]
            cc = CC(name)
            cc.output_dir = work
            # the architecture's baseline, not this processor's extensions: a cache folder may
            # be shared by machines of one architecture (a network home), and the file name
            # already carries the architecture (EXTENSION_SUFFIXES)
            cc.target_cpu = "generic"
            cc.verbose = False
            for fn, sig in entries():
                cc.export(fn.__name__, sig)(copier.copy(fn))
            cc.compile()
        built = [f for f in os.listdir(work) if f.startswith(name)]
        os.replace(os.path.join(work, built[0]), path)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _load_extension(path: str) -> Any:
    import importlib.util

    spec = importlib.util.spec_from_file_location(os.path.basename(path).split(".", 1)[0],
                                                  path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# --- the process's state --------------------------------------------------------------------

class _State:
    lock = threading.Lock()
    #: "aot" or "jit" once settled
    mode: str | None = None
    #: where the entries came from: "package", "cache", "built", "jit"
    origin: str | None = None
    targets: dict[tuple[str, str], Callable[..., Any]] = {}
    cache_dir: str | None = None
    cache_chosen = False
    seconds = 0.0
    compiled_here = False
    announced = False


def _cache() -> str | None:
    """This process's cache folder, chosen once (:func:`choose_cache`; its note said)."""
    if not _State.cache_chosen:
        _State.cache_chosen = True
        _State.cache_dir, note = choose_cache()
        if note:
            _notice(note)
    return _State.cache_dir


#: What the first compilation takes, as said on stderr: about 10 s measured on an idle
#: 2-core machine, 31.6 s (issue 20) and 49–56 s on loaded ones; the install-time compile
#: makes it rare.
COMPILE_TIME_RANGE = "10–60 s"


def _notice(text: str) -> None:
    warnings.warn(CompileNotice(text), stacklevel=3)


def _announce_compiling() -> None:
    """The first compilation of the process starts: say so once (the wait is seconds)."""
    _State.compiled_here = True
    if _State.announced:
        return
    _State.announced = True
    why = ""
    note = PACKAGE_FOLDER / _UNAVAILABLE
    if note.exists():
        reason = note.read_text(encoding="utf-8", errors="replace").strip().splitlines()
        why = f" (it could not be compiled when hydsize was installed: {reason[0][:200]})" \
            if reason else ""
    elif _mode_variable() not in ("cache", "jit") and any(PACKAGE_FOLDER.glob(_AOT_PREFIX + "*")):
        why = (" (the module compiled at install is for other sources or another NumPy: the "
               "sources were edited or NumPy changed since)")
    _notice("hydsize: compiling the simulation model — once: later runs on this machine load "
            f"it at once; this takes {COMPILE_TIME_RANGE} (longer on a busy machine){why} …")


def compiled(fn: Callable[..., Any]) -> Callable[..., Any]:
    """The compiled entry point of the entry kernel ``fn`` (resolved on first use).

    Raises
    ------
    TypeError
        If ``fn`` is not an entry kernel of :data:`ENTRY_MODULES`.
    """
    key = (fn.__module__, fn.__name__)
    target = _State.targets.get(key)
    if target is None:
        if entry_signature(fn) is None or fn.__module__ not in ENTRY_MODULES:
            raise TypeError(f"{fn.__module__}.{fn.__qualname__} is not an entry kernel of "
                            f"{', '.join(ENTRY_MODULES)}")
        with _State.lock:  # threads of a library user: one resolves, the others wait
            if _State.mode is None:
                _resolve()
        target = _State.targets[key]
    return target


def _resolve() -> None:
    t0 = time.perf_counter()
    try:
        if not _jit_forced():
            _cache()
            module, origin = _aot_module()
            if module is not None:
                _State.targets = {(fn.__module__, fn.__name__): getattr(module, fn.__name__)
                                  for fn, _sig in entries()}
                _State.mode, _State.origin = "aot", origin
                return
        _use_jit()
    finally:
        _State.seconds += time.perf_counter() - t0
        if _State.compiled_here:
            _notice(f"hydsize: compiled in {time.perf_counter() - t0:.1f} s")


def _aot_module() -> tuple[Any, str | None]:
    """(the ahead-of-time module, where from) — the package's, else the cache folder's,
    built if need be — or (None, None) when none can be had (said once)."""
    path = installed_module()
    if path is not None:
        try:
            return _load_extension(path), "package"
        except Exception:  # noqa: BLE001 - not loadable here: as if it were not installed
            pass
    if _State.cache_dir is None:
        return None, None
    path = module_file(os.path.join(_State.cache_dir, "aot"))
    origin = "cache"
    if not os.path.exists(path):
        if _build_in_cache(path) is None:
            return None, None
        origin = "built"
    try:
        return _load_extension(path), origin
    except Exception as exc:  # noqa: BLE001 - a damaged file: the JIT works without it
        _unavailable(path, exc)
        return None, None


def _build_in_cache(path: str) -> str | None:
    """Build the cache folder's module, or say why not (once: remembered) and return None."""
    marker = os.path.join(os.path.dirname(path), _UNAVAILABLE)
    if os.path.exists(marker):
        return None
    _announce_compiling()
    try:
        build_ahead_of_time(path)
    except Exception as exc:  # noqa: BLE001 - any reason: the JIT works without it
        _unavailable(path, exc)
        return None
    return path


def _unavailable(path: str, exc: BaseException) -> None:
    why = f"{type(exc).__name__}: {exc}".strip().splitlines()[0][:300]
    try:
        with open(os.path.join(os.path.dirname(path), _UNAVAILABLE), "w",
                  encoding="utf-8") as fh:
            fh.write(why + "\n")
    except OSError:
        pass
    _notice(f"hydsize: note: the simulator could not be compiled ahead of time ({why}); "
            "numba's JIT cache is used instead (each start-up about 1 s longer). Install a C "
            "compiler and the Python headers to have it")


def _use_jit() -> None:
    """numba's JIT for every entry (compiled now, one signature each; cached on disk)."""
    import numba
    from numba.core import event

    class FirstCompile(event.Listener):
        def on_start(self, ev: Any) -> None:
            _announce_compiling()

        def on_end(self, ev: Any) -> None:
            pass

    listener = FirstCompile()
    event.register("numba:compile", listener)
    try:
        copier = _Copier(numba.njit)
        targets = {}
        for fn, sig in entries():
            targets[(fn.__module__, fn.__name__)] = _njit_cached(copier.copy(fn), sig)
    finally:
        event.unregister("numba:compile", listener)
    _State.targets = targets
    _State.mode, _State.origin = "jit", "jit"


def _njit_cached(fn: Callable[..., Any], sig: str | None) -> Any:
    """``numba.njit(sig, cache=True)`` (``sig`` None: compiled at the first call) with the
    cache in this process's cache folder (numba's global setting is restored at once);
    without a cache folder, or when numba finds none, without a cache."""
    import numba

    def plain() -> Any:
        return numba.njit(fn) if sig is None else numba.njit(sig)(fn)

    if _cache() is None:
        return plain()
    config: Any = numba.config
    old = config.CACHE_DIR
    config.CACHE_DIR = _State.cache_dir
    try:
        return numba.njit(fn, cache=True) if sig is None else numba.njit(sig, cache=True)(fn)
    except RuntimeError:  # "cannot cache function …: no locator available"
        return plain()
    finally:
        config.CACHE_DIR = old


def jit(fn: Callable[..., Any]) -> Any:
    """A numba JIT copy of the kernel ``fn`` (compiled on first call, cached in the cache
    folder; tests compare it with the Python function and call compiled helpers with it)."""
    if not is_kernel(fn):
        raise TypeError(f"{fn!r} is not marked @kernel")
    return _jit_copier().callee(fn)


@functools.cache
def _jit_copier() -> _Copier:
    return _Copier(lambda f: _njit_cached(f, None))


def mode() -> str | None:
    """"aot" (the ahead-of-time module), "jit" (numba's JIT) or None (not settled yet)."""
    return _State.mode


def origin() -> str | None:
    """Where this process's compiled entries came from: "package" (built at install),
    "cache" (the cache folder's module), "built" (built by this process), "jit"; or None."""
    return _State.origin


def compile_seconds() -> float:
    """Seconds this process has spent compiling the simulator or loading it."""
    return _State.seconds


def compiled_in_this_process() -> bool:
    """True if this process compiled the simulator (not only loaded it)."""
    return _State.compiled_here


def cache_dir() -> str | None:
    """This process's cache folder once settled (None: no cache, or not settled yet)."""
    return _State.cache_dir
