#!/usr/bin/env python3
"""No reader outside the sweep file's schema (sweeps/file/sweep_schema.cpp, output/run_data.cpp
for a dataset's columns) parses a separator-joined attribute: the figure scripts, the Python
package, the report's page and the docs' examples read arrays through snakesweep.open (or the
report's data), never "a,b;c,d" text. Checks itself on lines that do.

    /usr/bin/python3 tests/sweeps/file/no_attribute_parsing.py SOURCE_DIR
"""
import glob
import os
import re
import sys

# An attribute (h5py's .attrs, a dict of a run's attributes, the report's S.root / r.attrs, the
# attributes the schema moved to arrays) whose text is split, or text of "a;b" split on ';'.
PATTERNS = [
    re.compile(r"""\.attrs\b[^\n]*\.split\("""),
    re.compile(r"""attrs(\.get\(|\[)[^\n]*\.split\("""),
    re.compile(r"""\b(S\.root|r\.attrs|a\.attrs)\b[^\n]*\.split\("""),
    re.compile(r"""split\(\s*["'];["']\s*\)"""),
    re.compile(r"""["'](walls|boxes|ramps|adaptive_cells|swept|grid\.[a-z_]*|car_[a-z_]+|columns)["']\s*\][^\n]*\.split\("""),
]
SELF_TEST = [
    'grids = {k: np.array(str(f.attrs[k]).split(","))}',
    'wheels = omega.attrs["columns"].split(",")',
    'for item in str(text).split(";"):',
    "const named = String(S.root.swept || \"\").split(\",\");",
    'cells = str(attrs.get("adaptive_cells", "")).split(",")',
]


def offending(line):
    return any(p.search(line) for p in PATTERNS)


def main():
    if not all(offending(line) for line in SELF_TEST):
        print("no_attribute_parsing: the check misses a line that parses an attribute:",
              [line for line in SELF_TEST if not offending(line)])
        return 1
    src = sys.argv[1]
    files = sorted(glob.glob(os.path.join(src, "scripts", "**", "*.py"), recursive=True)
                   + glob.glob(os.path.join(src, "python", "**", "*.py"), recursive=True)
                   + glob.glob(os.path.join(src, "sweeps", "report", "assets", "*.js"))
                   + glob.glob(os.path.join(src, "docs", "*.md")) + [os.path.join(src, "README.md")])
    found = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                if offending(line):
                    found.append(f"{os.path.relpath(path, src)}:{n}: {line.strip()}")
    for f in found:
        print("no_attribute_parsing:", f)
    print(f"no_attribute_parsing: {len(files)} files, {len(found)} lines parse an attribute's text")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
