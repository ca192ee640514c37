#!/usr/bin/env python3
"""Checks that every number of a report page is fixed text or comes from results.json.

Usage: report_numbers.py PAGE results.json REPORT_DIR

A number on the page that also appears in the templates (README.template.md,
BENCHMARKS.template.md, sections/*.md) is fixed text; any other must be a value of results.json
(a number, or a number inside one of its strings) as the page prints it: rounded to the page's
decimals, or to three significant digits. Code spans, indented code, link targets and image
names are not read. Prints the numbers that trace to nothing and exits 1 if there is any.
"""
import json
import pathlib
import re
import sys

NUMBER = re.compile(r"(?<![\w.])(\d{1,3}(?:,\d{3})+(?:\.\d+)?|\d+(?:\.\d+)?)(?![\w])")


def numbers(text):
    return [m.group(1) for m in NUMBER.finditer(text)]


def values_of(x, found):
    if isinstance(x, bool):
        return found
    if isinstance(x, (int, float)):
        found.append(float(x))
    elif isinstance(x, str):
        found.extend(float(t.replace(",", "")) for t in numbers(x))
    elif isinstance(x, dict):
        for v in x.values():
            values_of(v, found)
    elif isinstance(x, list):
        for v in x:
            values_of(v, found)
    return found


def prints_as(value, token):
    shown = float(token.replace(",", ""))
    decimals = len(token.split(".")[1]) if "." in token else 0
    return round(value, decimals) == shown or (value != 0 and float("%.3g" % value) == shown)


def main():
    page_path, results_path, report_dir = (pathlib.Path(a) for a in sys.argv[1:4])
    templates = [report_dir / "README.template.md", report_dir / "BENCHMARKS.template.md",
                 *sorted((report_dir / "sections").glob("*.md"))]
    fixed = set(numbers("".join(p.read_text() for p in templates)))
    known = values_of(json.loads(results_path.read_text()), [])
    page = page_path.read_text()
    page = re.sub(r"`[^`]*`", "", page)
    page = re.sub(r"\]\([^)]*\)", "]", page)
    page = "\n".join(line for line in page.split("\n") if not line.startswith("    "))
    untraced = [t for t in numbers(page) if t not in fixed and not any(prints_as(v, t) for v in known)]
    for token in untraced:
        print("%s: %s is neither fixed text nor a value of %s" % (page_path, token, results_path.name))
    sys.exit(1 if untraced else 0)


if __name__ == "__main__":
    main()
