#!/usr/bin/env python3
"""Regenerates the malformed-input corpus: tests/malformed/<family>/NNN_name.chitin.

Run it from anywhere: `python3 tests/malformed/tools/generate.py`. It deletes the
generated family folders and writes them again; commit the result together
with any change here. The files, not this script, are the tests (CTest never
runs python). See tests/malformed/README.md for the format of a case.
"""
import pathlib
import shutil
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from corpus import write_all  # noqa: E402
import families  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    cases = families.all_cases()
    for family in {c.family for c in cases}:
        shutil.rmtree(ROOT / family, ignore_errors=True)
    counts = write_all(cases, ROOT)
    for family, n in sorted(counts.items()):
        print(f"{family:12s} {n:4d}")
    print(f"{'total':12s} {sum(counts.values()):4d}")


if __name__ == "__main__":
    main()
