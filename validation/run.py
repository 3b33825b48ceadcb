#!/usr/bin/env python3
"""Runs the riserdyn-vs-MoorDyn validation suite (validation/README.md).

    python validation/run.py            # every case, 400 s dynamics (a few minutes)
    python validation/run.py --quick    # statics + the 60 s surge case (CI)
    python validation/run.py --only wave_free --keep /tmp/val

Needs the riserdyn binary (cargo build --release -p riserdyn-cli) and the packages of
validation/requirements.txt; installs nothing. Exit status 1 when a check fails that
is not one of the explained, expected failures.
"""

from __future__ import annotations

import importlib.util
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import common  # noqa: E402
import suite  # noqa: E402


def load_cases() -> list:
    cases = []
    for f in sorted((HERE / "cases").glob("*/compare.py")):
        spec = importlib.util.spec_from_file_location(f"case_{f.parent.name}", f)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        cases.append(mod.CASE)
    # statics first, then by name
    return sorted(cases, key=lambda c: (c.kind != "static", c.name))


def main(argv=None) -> int:
    p = suite.parser(__doc__)
    p.add_argument("--only", action="append", default=[], metavar="CASE",
                   help="run only this case (repeatable)")
    p.add_argument("--list", action="store_true", help="list the cases and stop")
    args = p.parse_args(argv)
    cases = load_cases()
    if args.list:
        for c in cases:
            print(f"{c.name:<16}{c.kind:<9}{'quick ' if c.quick else '      '}{c.description}")
        return 0
    if args.only:
        unknown = set(args.only) - {c.name for c in cases}
        if unknown:
            sys.exit(f"unknown case(s): {', '.join(sorted(unknown))}")
        cases = [c for c in cases if c.name in args.only]
    elif args.quick:
        cases = [c for c in cases if c.kind == "static" or c.quick]
    binary = common.riserdyn_binary(args.riserdyn)
    import moordyn  # noqa: F401  (fail early when it is missing)

    print(f"riserdyn: {binary}")
    print(f"MoorDyn: moordyn {_version('moordyn')} (Python API)")
    outcomes = []
    t0 = time.perf_counter()
    for c in cases:
        t = time.perf_counter()
        o = suite.run_case(c, args, binary)
        print(o.text)
        print(f"  ({time.perf_counter() - t:.1f} s)\n", flush=True)
        outcomes.append(o)
    print(f"validation: {len(cases)} cases in {time.perf_counter() - t0:.0f} s")
    return suite.summarize(outcomes)


def _version(pkg: str) -> str:
    try:
        from importlib.metadata import version

        return version(pkg)
    except Exception:
        return "?"


if __name__ == "__main__":
    sys.exit(main())
