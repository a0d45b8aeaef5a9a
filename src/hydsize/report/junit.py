"""JUnit XML for CI systems: one test case per criterion (``hydsize check --junit``)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence

from hydsize.checks import Check


def _fmt(v: object) -> str:
    if isinstance(v, tuple):
        return "…".join(_fmt(x) for x in v)
    if isinstance(v, float):
        return f"{v:.6g}"
    return "unknown" if v is None else str(v)


def _detail(c: Check) -> str:
    """``"15.83 cm² ≥ 14.98 cm²: <rule> (SI: value 0.001583 m**2, limit 0.001498 m**2)"``:
    the check in engineering units, its rule, then the SI numbers (no unit for a pure
    number)."""
    from hydsize.report.selection import check_text

    unit = "" if c.unit == "1" else f" {c.unit}"
    return (f"{check_text(c)}: {c.description} (SI: value {_fmt(c.value)}{unit}, limit "
            f"{_fmt(c.limit)}{unit})")


def junit_xml(suites: Iterable[tuple[str, Sequence[Check]]], *, name: str = "hydsize") -> str:
    """A JUnit XML document: a ``testsuite`` per group (role), a ``testcase`` per check.

    A failed check is a ``<failure>``; a check whose data is unknown is ``<skipped>``.
    """
    root = ET.Element("testsuites", name=name)
    total = fails = skips = 0
    for suite_name, checks in suites:
        s_fail = sum(1 for c in checks if c.passed is False)
        s_skip = sum(1 for c in checks if c.passed is None)
        suite = ET.SubElement(
            root, "testsuite", name=suite_name, tests=str(len(checks)),
            failures=str(s_fail), errors="0", skipped=str(s_skip),
        )
        for c in checks:
            case = ET.SubElement(suite, "testcase", classname=f"{name}.{suite_name}", name=c.name)
            detail = _detail(c)
            if c.passed is False:
                ET.SubElement(case, "failure", message=detail).text = detail
            elif c.passed is None:
                ET.SubElement(case, "skipped", message="unknown: " + detail)
            else:
                ET.SubElement(case, "system-out").text = detail
        total += len(checks)
        fails += s_fail
        skips += s_skip
    root.set("tests", str(total))
    root.set("failures", str(fails))
    root.set("errors", "0")
    root.set("skipped", str(skips))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
