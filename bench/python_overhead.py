"""The Python package's overhead against the command, as a ratio measured in one run.

    python bench/python_overhead.py [--repeat 5]

Runs the embedded default case (T2, 400 s) `--repeat` times each way, alternated so that
drift of the machine hits both: `riserdyn run` (the release binary, writing its three
files) and `riserdyn.run(riserdyn.Case.default())` in this interpreter (the package
installed: pip install ./crates/riserdyn-py; results kept in memory as numpy arrays).
Prints the best wall time of each and their ratio (the issue's target: the Python run
within 5 % of the command's).
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import time
from pathlib import Path

import riserdyn

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args()
    out = Path(tempfile.mkdtemp(prefix="riserdyn-python-bench-"))
    case = riserdyn.Case.default()
    best = {"command": float("inf"), "python": float("inf")}
    for _ in range(a.repeat):
        start = time.perf_counter()
        subprocess.run([str(BINARY), "run", "--quiet", "--out", str(out)], check=True,
                       capture_output=True)
        best["command"] = min(best["command"], time.perf_counter() - start)
        start = time.perf_counter()
        riserdyn.run(case)
        best["python"] = min(best["python"], time.perf_counter() - start)
    print(f"riserdyn run: {best['command']:.3f} s; riserdyn.run: {best['python']:.3f} s; "
          f"Python / command: {best['python'] / best['command']:.3f} (target: at most 1.05)")


if __name__ == "__main__":
    main()
