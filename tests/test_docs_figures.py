"""The numbers README.md and docs/*.md quote from runs agree with a fresh run (issue 19 item 8).

``docs/figures.py`` registers every quoted figure with its run, format and tolerance; the
documents mark each as ``<!-- fig:NAME -->VALUE<!-- /fig -->``.  These tests recompute them:
a span naming no figure, a figure no document quotes, or a quoted value off by more than its
tolerance fails (regenerate with ``python docs/figures.py --write``).  The figures of the
design search (``size --verify``, about a hundred simulations) are in the slow test.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _figures():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("hydsize_docs_figures", ROOT / "docs" / "figures.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


figures = _figures()


def test_every_span_names_a_figure_and_every_figure_is_quoted() -> None:
    spans = figures.spans()
    names = {s.name for s in spans}
    assert names, "no figure is marked in the documents"
    assert not names - set(figures.FIGURES), sorted(names - set(figures.FIGURES))
    assert not set(figures.FIGURES) - names, sorted(set(figures.FIGURES) - names)


def test_the_span_markup_round_trips() -> None:
    """A span's text is what --write puts there: the figure's format and unit."""
    f = figures.Figure("x", lambda: 3.14159, ".2f", " bar", 0.01)
    assert f.text(3.14159) == "3.14 bar" and f.agrees("3.14 bar", 3.14159)
    assert not f.agrees("3.30 bar", 3.14159)
    assert f.text(-0.5) == "−0.50 bar" and f.agrees("−0.50 bar", -0.5)


def test_quoted_figures_agree_with_a_fresh_run() -> None:
    bad = figures.problems(fast=True)
    assert not bad, "\n".join(bad) + "\nregenerate: python docs/figures.py --write"


@pytest.mark.slow
def test_quoted_search_figures_agree_with_a_fresh_run() -> None:
    bad = figures.problems(fast=False)
    assert not bad, "\n".join(bad) + "\nregenerate: python docs/figures.py --write"
