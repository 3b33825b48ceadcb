"""Run-loop time of two riserdyn binaries, interleaved, as a ratio measured in one run.

    python bench/against_commit.py --old OLD_BINARY --new NEW_BINARY [--pairs 15]
    python bench/against_commit.py --old OLD --new NEW --pairs 7 --process --cases issue9

Build the old one in a worktree, e.g.
    git worktree add /tmp/old <commit>
    CARGO_TARGET_DIR=/tmp/old-target cargo build --release -p riserdyn-cli --manifest-path /tmp/old/Cargo.toml

Each case runs `riserdyn run` with both binaries in alternation, `--pairs` times, and
reads `wall_time_s` from summary.json (the run loop only: no start-up, no statics, no
final fsync). Prints the median of each and the median and interquartile range of the
paired ratios new/old: machines drift within a session, so only the ratio means much.

With `--process` it takes the whole process's CPU time instead (start-up, statics,
results files: what bench/implicit_speed.py compares with MoorDyn), and `--cases
issue9` runs issue 9's two speed cases: the paper's empty riser in its wave with the
implicit integrator (validation/cases/wave_free, 400 s) and T2 at 640 elements, 40 s.
"""

import argparse
import json
import resource
import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
WAVE_FREE = str(REPO / "validation" / "cases" / "wave_free" / "case.toml")

CASES = {
    "default T2, 80 elements": [],
    "T2 at 640 elements, outputs every 10 s": ["riser.elements=640", "simulation.output_interval=10"],
    "T2 at 640 elements, 4001 outputs": ["riser.elements=640"],
}


# Issue 9's speed cases: (case file or None for the embedded one, --set values).
ISSUE9 = {
    "empty riser in its wave, 400 s, generalized-alpha": (WAVE_FREE, ["simulation.integrator=generalized-alpha"]),
    "T2 at 640 elements, 40 s": (None, ["riser.elements=640", "simulation.duration=40"]),
}


def child_cpu():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def run_time(binary, case, sets, out, process):
    """The run loop's wall time from summary.json, or with `process` the process's CPU."""
    shutil.rmtree(out, ignore_errors=True)
    args = [binary, "run"] + ([case] if case else []) + ["--out", str(out), "--quiet"]
    for s in sets:
        args += ["--set", s]
    before = child_cpu()
    subprocess.run(args, check=True, capture_output=True)
    if process:
        return child_cpu() - before
    return json.loads((out / "summary.json").read_text())["wall_time_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True)
    parser.add_argument("--new", required=True)
    parser.add_argument("--pairs", type=int, default=15)
    parser.add_argument("--dir", help="where the results go (default: a temporary directory)")
    parser.add_argument("--process", action="store_true", help="whole-process CPU time")
    parser.add_argument("--cases", choices=["default", "issue9"], default="default")
    a = parser.parse_args()
    root = Path(a.dir) if a.dir else Path(tempfile.mkdtemp(prefix="riserdyn-against-"))
    cases = ISSUE9 if a.cases == "issue9" else {k: (None, v) for k, v in CASES.items()}
    for name, (case, sets) in cases.items():
        old, new = [], []
        for _ in range(a.pairs):
            old.append(run_time(a.old, case, sets, root / "old", a.process))
            new.append(run_time(a.new, case, sets, root / "new", a.process))
        ratios = sorted(n / o for n, o in zip(new, old))
        q = len(ratios) // 4
        print(
            f"{name}: old {statistics.median(old):.3f} s, new {statistics.median(new):.3f} s, "
            f"new/old {statistics.median(ratios):.3f} (interquartile {ratios[q]:.3f}-{ratios[-1 - q]:.3f})"
        )
    if not a.dir:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
