"""Documents cited by the README, docs/ and the sources exist in the repository (issue 11).

Users have the repository (or the installed package), not the development notes: a help
text or docstring that says "see X.md" must name a file they can open.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# a file name ending in .md, optionally with a folder path: docs/model.md, MODEL.md, ...
CITED = re.compile(r"(?<![\w/.-])((?:[\w.-]+/)*[\w-]+\.md)\b")


def _scanned_files() -> list[Path]:
    files = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    src = ROOT / "src" / "hydsize"
    files += sorted(p for p in src.rglob("*") if p.suffix in {".py", ".md", ".toml"})
    return [p for p in files if p.is_file()]


def _documents() -> list[Path]:
    """Every document a user of the repository or the package has (not .venv, not .git)."""
    return [ROOT / "README.md", *(ROOT / "docs").rglob("*.md"), *(ROOT / "src").rglob("*.md"),
            *(ROOT / "catalogs").rglob("*.md")]


def _resolves(name: str, citing: Path) -> bool:
    candidates = [ROOT / name, citing.parent / name, ROOT / "src" / name]
    if "/" not in name:  # a bare name: any document of that name in the repository
        return any(p.name == name for p in _documents()) or any(p.exists() for p in candidates)
    return any(p.exists() for p in candidates)


def cited_files() -> list[tuple[Path, int, str]]:
    """(citing file, line number, cited name) for every .md name cited."""
    found = []
    for path in _scanned_files():
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            for m in CITED.finditer(line):
                if re.search(r"github", line[:m.start()], re.IGNORECASE):
                    continue  # a file of another, named public repository: a source, not ours
                found.append((path, n, m.group(1)))
    return found


#: .md names that are files hydsize writes (examples of output paths), not documents cited
OUTPUT_NAMES = {"REPORT.md", "thesis.md"}


def missing_citations() -> list[str]:
    return sorted({f"{p.relative_to(ROOT)}:{n}: {name}" for p, n, name in cited_files()
                   if name not in OUTPUT_NAMES and not _resolves(name, p)})


def test_scanner_finds_and_resolves_known_citations() -> None:
    cited = {(p.relative_to(ROOT).as_posix(), name) for p, _n, name in cited_files()}
    # the README links docs/simulation.md; docs/model.md links simulation.md next to it
    assert ("README.md", "docs/simulation.md") in cited
    assert ("docs/model.md", "simulation.md") in cited
    assert _resolves("docs/simulation.md", ROOT / "README.md")
    assert _resolves("simulation.md", ROOT / "docs" / "model.md")
    assert not _resolves("docs/no-such-file.md", ROOT / "README.md")
    assert not _resolves("MODEL.md", ROOT / "README.md")


def test_model_doc_keeps_the_section_numbering() -> None:
    """docs/model.md has every section the citations use (§0–§6, §3.1–§3.9, items 1–8)."""
    text = (ROOT / "docs" / "model.md").read_text(encoding="utf-8")
    headings = re.findall(r"^#{2,3} (\d+(?:\.\d+)?)\.? ", text, flags=re.M)
    assert headings == ["0", "1", "2", "3", "3.1", "3.2", "3.3", "3.4", "3.5", "3.6", "3.7",
                        "3.8", "3.9", "4", "5", "6"]
    section = text.split("### Known inconsistencies", 1)[1].split("\n## 3.", 1)[0]
    assert re.findall(r"^(\d)\. \*\*", section, flags=re.M) == [str(i) for i in range(1, 9)]


def test_every_cited_document_exists() -> None:
    missing = missing_citations()
    assert not missing, "cited documents the repository lacks:\n" + "\n".join(missing)
