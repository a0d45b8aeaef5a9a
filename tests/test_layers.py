"""The package's layers import only downward (DEVELOPERS' layering; README "Layout").

Every ``import hydsize.X`` / ``from hydsize.X import ...`` of every module, deferred imports
inside functions included, is read with ``ast`` and checked against :data:`LAYERS`: a
module may import its own layer and the layers below it, never one above.  The rooms are
checked too: figures and sheets are drawn only in ``report/`` (matplotlib, Jinja2; rich
there and in the CLI), files are written only in ``io/``, ``atomic`` and the jobs of
``workflows/`` (issue 22 item 3).
"""

from __future__ import annotations

import ast
from pathlib import Path

import hydsize

#: Bottom to top.  Units within one tuple may import each other.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors",),
    ("units", "units_table", "atomic", "json_safe", "fluid", "atmosphere", "roots", "examples",
     "checks", "textfile", "ranges", "lazy"),
    ("components",),
    ("requirements",),
    ("simulation",),
    ("analysis", "batch"),  # linear analysis beside simulation; the batch engine above it
    ("sweep", "envelope", "assumptions"),  # on the batch engine
    ("sizing", "sizing_custom"),  # parts designed to specification beside the sizing
    ("catalog",),
    ("design",),
    ("io",),  # reads and writes files only
    ("search",),  # building a design, and the design search (size --verify)
    ("design_check",),
    ("report", "export"),  # draws the results of the layers below; the Hopsan export beside
    ("workflows",),  # one function per job: the CLI and the API call the same ones
    ("api", "cli"),
)
ROOT = Path(hydsize.__file__).resolve().parent


def _unit(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "hydsize"


def _level(unit: str) -> int:
    for i, layer in enumerate(LAYERS):
        if unit in layer:
            return i
    raise AssertionError(f"hydsize.{unit} is in no layer of tests/test_layers.py")


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module.startswith("hydsize."):
                out.add(_unit(node.module))
        elif isinstance(node, ast.Import):
            out |= {_unit(a.name) for a in node.names if a.name.startswith("hydsize.")}
    return out


def test_every_unit_has_a_layer() -> None:
    units = {p.stem if p.is_file() else p.name for p in ROOT.iterdir()
             if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").exists()}
    for unit in sorted(units):
        _level(unit)


def test_no_import_goes_up_a_layer() -> None:
    upward = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT)
        if rel.parts[0] == "__init__.py":
            continue  # the package's lazy re-export of the API
        here = rel.parts[0].removesuffix(".py")
        for target in _imports(path) - {here}:
            if _level(target) > _level(here):
                upward.append(f"{rel} imports hydsize.{target}")
    assert not upward, upward


#: Third-party packages that draw, and the units allowed to import them (run-time imports;
#: the API names matplotlib's types for its annotations only, under TYPE_CHECKING).
DRAWING = {"matplotlib": {"report"}, "jinja2": {"report"}, "markupsafe": {"report"},
           "rich": {"report", "cli"}}
#: Calls that write a file, and the units allowed to make them.
WRITERS = ("write_text", "write_bytes", "savefig", "mkdir", "mkdtemp", "mkstemp")
WRITING_UNITS = {"io", "atomic", "workflows"}
#: Writers outside those units, each with its reason.
WRITING_ELSEWHERE = {
    "simulation/runtime.py": "the compiled-kernel runtime: its cache folder, the ahead-of-time "
                             "build's work folder and its unavailable.txt (issue 22 item 4)",
    "units.py": "pint's own definition cache folder",
    "report/figures/__init__.py": "figure_bytes: savefig into memory (io.BytesIO), no file",
}


def _runtime_imports(path: Path) -> set[str]:
    """Top-level packages imported outside ``if TYPE_CHECKING:`` blocks."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    typing_only: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            typing_only |= {id(n) for b in node.body for n in ast.walk(b)}
    out: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module.split(".")[0])
        elif isinstance(node, ast.Import):
            out |= {a.name.split(".")[0] for a in node.names}
    return out


def _writes(path: Path) -> list[str]:
    """Calls in ``path`` that write files: the writers above, and ``open`` for writing."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) \
            else ""
        if name in WRITERS:
            found.append(name)
        elif name in ("open", "fdopen"):
            modes = [a.value for a in node.args[1:2] if isinstance(a, ast.Constant)]
            modes += [k.value.value for k in node.keywords
                      if k.arg == "mode" and isinstance(k.value, ast.Constant)]
            if any(isinstance(m, str) and set(m) & set("wax") for m in modes):
                found.append(name)
    return found


def test_drawing_only_in_report() -> None:
    misplaced = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT)
        here = rel.parts[0].removesuffix(".py")
        for package in _runtime_imports(path) & set(DRAWING):
            if here not in DRAWING[package]:
                misplaced.append(f"{rel} imports {package}")
    assert not misplaced, misplaced


def test_files_written_only_in_io_and_the_jobs() -> None:
    misplaced = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT)
        if rel.parts[0].removesuffix(".py") in WRITING_UNITS or rel.as_posix() in \
                WRITING_ELSEWHERE:
            continue
        misplaced += [f"{rel}: {call}" for call in _writes(path)]
    assert not misplaced, misplaced


def test_the_room_checks_can_fail(tmp_path: Path) -> None:
    bad = tmp_path / "bad.py"
    bad.write_text("import matplotlib.pyplot as plt\n"
                   "def f(p):\n    p.write_text('x')\n    open(p, 'w')\n    open(p)\n",
                   encoding="utf-8")
    assert "matplotlib" in _runtime_imports(bad)
    assert _writes(bad) == ["write_text", "open"]


def test_the_check_can_fail(tmp_path: Path) -> None:
    """A module of a low layer importing the CLI is found."""
    bad = tmp_path / "bad.py"
    bad.write_text("def f():\n    from hydsize.cli import app\n", encoding="utf-8")
    assert _imports(bad) == {"cli"} and _level("cli") > _level("components")
