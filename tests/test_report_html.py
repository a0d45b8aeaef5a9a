"""`hydsize report`: the HTML sheet parses, has every section and figure, escapes user
strings; Markdown with PNGs beside it; bad input writes nothing (exit 2)."""

from __future__ import annotations

import tomllib
from html.parser import HTMLParser
from pathlib import Path

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.cli import app

runner = CliRunner()

SECTIONS = ["requirements", "sizing", "selection", "parts", "simulation", "analysis",
            "assumptions", "robustness", "provenance", "version"]
FIGURES = [f"simulation-{i}" for i in range(1, 7)] + ["bode", "loop", "step"]
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}
HOSTILE = "<script>alert('x')</script> & \"quotes\" | pipe"


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


class Sheet(HTMLParser):
    """Collects sections, figures and their SVGs, scripts, text; checks tag nesting."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.sections: list[str] = []
        self.figures: dict[str, int] = {}
        self.current_figure: str | None = None
        self.scripts = 0
        self.text: list[str] = []
        self.h2: list[str] = []
        self._in_h2 = False

    def handle_starttag(self, tag, attrs):  # type: ignore[no-untyped-def]
        a = dict(attrs)
        if tag == "script":
            self.scripts += 1
        if tag == "section":
            self.sections.append(a.get("data-section", ""))
        if tag == "figure":
            self.current_figure = a.get("data-figure")
            self.figures[self.current_figure or ""] = 0
        if tag == "svg" and self.current_figure is not None:
            self.figures[self.current_figure] += 1
        if tag == "h2":
            self._in_h2 = True
            self.h2.append("")
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):  # type: ignore[no-untyped-def]
        pass  # self-closing (SVG) elements need no end tag

    def handle_endtag(self, tag):  # type: ignore[no-untyped-def]
        if tag == "figure":
            self.current_figure = None
        if tag == "h2":
            self._in_h2 = False
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else '-'}>")
            return
        self.stack.pop()

    def handle_data(self, data):  # type: ignore[no-untyped-def]
        self.text.append(data)
        if self._in_h2:
            self.h2[-1] += data


@pytest.fixture(scope="module")
def hostile_design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The thesis-as-built design with a user string full of markup in a result table
    (as `size --verify` writes one) and in the requirements' source."""
    d = tmp_path_factory.mktemp("hostile")
    path = d / "design.toml"
    r = run("size", "--example", "thesis-as-built", "-o", str(path))
    assert r.exit_code == 1, r.stderr  # the thesis's parts fail the selection (issue 7: exit 1)
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    doc["design"]["requirements_source"] = HOSTILE
    doc["design"]["notes"] = [HOSTILE]
    doc["verification"] = {"note": HOSTILE, "passed": False,
                           "reservoir_pressure_max": "427586.0 Pa",
                           "runs": [{"name": "cold oil", "settling_time": "0.8 s"}]}
    path.write_text(tomli_w.dumps(doc), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def sheet(hostile_design: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Sheet, str]:
    out = tmp_path_factory.mktemp("sheet") / "report.html"
    r = run("report", str(hostile_design), "-o", str(out))
    assert r.exit_code in (0, 1), r.stderr
    html = out.read_text(encoding="utf-8")
    p = Sheet()
    p.feed(html)
    p.close()
    return p, html


def test_html_structure_is_balanced(sheet: tuple[Sheet, str]) -> None:
    p, html = sheet
    assert html.startswith("<!DOCTYPE html>")
    assert p.errors == []
    assert p.stack == []


def test_every_section_in_order(sheet: tuple[Sheet, str]) -> None:
    p, _ = sheet
    assert p.sections == SECTIONS
    assert [h.split(".")[0] for h in p.h2] == [str(i) for i in range(1, len(SECTIONS) + 1)]


def test_every_figure_inline_svg(sheet: tuple[Sheet, str]) -> None:
    p, html = sheet
    assert list(p.figures) == FIGURES
    assert all(n == 1 for n in p.figures.values()), p.figures
    # self-contained: nothing fetched from elsewhere
    assert "<img" not in html and "<link" not in html and " src=" not in html
    assert 'href="http' not in html


def test_user_strings_are_escaped(sheet: tuple[Sheet, str]) -> None:
    p, html = sheet
    assert p.scripts == 0  # the hostile <script> never became an element
    assert "&lt;script&gt;" in html
    text = "".join(p.text)
    assert "<script>alert('x')</script>" in text  # shown to the reader as written


def test_result_tables_rendered_generically(sheet: tuple[Sheet, str]) -> None:
    p, _ = sheet
    text = "".join(p.text)
    assert "[verification]" in text
    assert "runs[0].name" in text and "cold oil" in text
    assert "4.276 bar" in text  # an SI string of a result table in engineering units
    assert "false" in text  # booleans in TOML spelling


def test_markdown_with_pngs(hostile_design: Path, tmp_path: Path) -> None:
    out = tmp_path / "sheet.md"
    r = run("report", str(hostile_design), "-o", str(out), "--format", "md")
    assert r.exit_code in (0, 1), r.stderr
    md = out.read_text(encoding="utf-8")
    for i, title in enumerate(["Requirements", "Sizing, step by step", "Part selection"], 1):
        assert f"## {i}. {title}" in md
    for name in FIGURES:
        png = tmp_path / "sheet_files" / f"{name}.png"
        assert png.read_bytes()[:4] == b"\x89PNG"
        assert f"(sheet_files/{name}.png)" in md
    assert "<script>" not in md and "&lt;script&gt;" in md
    assert "\\| pipe" in md  # a user pipe cannot break a table row


@pytest.mark.parametrize("args, message", [
    (["--format", "pdf"], "unknown report format"),
    (["-o", "{tmp}/missing/report.html"], "does not exist"),
])
def test_bad_input_writes_nothing(hostile_design: Path, tmp_path: Path, args: list[str],
                                  message: str) -> None:
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "-o" not in args:
        args += ["-o", str(tmp_path / "r.html")]
    r = run("report", str(hostile_design), *args)
    assert r.exit_code == 2, r.stdout
    assert message in r.stderr and "Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_no_equilibrium_exit_2_nothing_written(hostile_design: Path, tmp_path: Path) -> None:
    doc = tomllib.loads(hostile_design.read_text(encoding="utf-8"))
    doc["simulation"]["load"]["external_force"] = "10000 kN"
    bad = tmp_path / "bad.toml"
    bad.write_text(tomli_w.dumps(doc), encoding="utf-8")
    out = tmp_path / "r.html"
    r = run("report", str(bad), "-o", str(out))
    assert r.exit_code == 2
    assert "equilibrium" in r.stderr
    assert not out.exists()


def test_docs_list_every_section(sheet: tuple[Sheet, str]) -> None:
    """docs/report.md describes each section of the sheet under its title."""
    p, _ = sheet
    text = (Path(__file__).parents[1] / "docs" / "report.md").read_text(encoding="utf-8")
    for h in p.h2:
        title = h.split(". ", 1)[1].strip()
        for badge in ("pass", "FAIL", "unknown"):
            title = title.removesuffix(badge).strip()
        assert f"**{title}**" in text, title


def test_markdown_image_links_survive_paths_that_need_escaping() -> None:
    """Issue 21: a figure folder with spaces (and brackets, parentheses, a backslash) is
    still an image a CommonMark parser reads, pointing at the file (markdown-it-py)."""
    from urllib.parse import unquote

    from markdown_it import MarkdownIt

    from hydsize.report.html import markdown_image

    folder = "my report (v2) [final]\\x_files"
    text = markdown_image("Step [response] \\ *x*\nover time", f"{folder}/step.png")
    md = MarkdownIt("commonmark")
    tokens = md.parseInline(text)[0].children
    images = [t for t in tokens if t.type == "image"]
    assert len(images) == 1 and " " not in images[0].attrs["src"]
    assert unquote(str(images[0].attrs["src"])) == f"{folder}/step.png"
    assert 'alt="Step [response] \\ *x* over time"' in md.renderInline(text)


def test_markdown_report_into_a_folder_with_spaces(hostile_design: Path, tmp_path: Path) -> None:
    from urllib.parse import unquote

    from markdown_it import MarkdownIt

    out = tmp_path / "design review" / "sheet 1.md"
    out.parent.mkdir()
    r = run("report", str(hostile_design), "-o", str(out), "--format", "md")
    assert r.exit_code in (0, 1), r.stderr
    html_tokens = MarkdownIt("commonmark").parse(out.read_text(encoding="utf-8"))
    srcs = [c.attrs["src"] for t in html_tokens if t.type == "inline" for c in t.children or []
            if c.type == "image"]
    assert len(srcs) == len(FIGURES)
    for src in srcs:
        assert (out.parent / unquote(str(src))).is_file(), src
