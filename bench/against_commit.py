"""Run-loop time of two riserdyn binaries, interleaved, as a ratio measured in one run.

    python bench/against_commit.py --old OLD_BINARY --new NEW_BINARY [--pairs 15]

Build the old one in a worktree, e.g.
    git worktree add /tmp/old <commit>
    CARGO_TARGET_DIR=/tmp/old-target cargo build --release -p riserdyn-cli --manifest-path /tmp/old/Cargo.toml

Each case runs `riserdyn run` with both binaries in alternation, `--pairs` times, and
reads `wall_time_s` from summary.json (the run loop only: no start-up, no statics, no
final fsync). Prints the median of each and the median and interquartile range of the
paired ratios new/old: machines drift within a session, so only the ratio means much.
"""

import argparse
import json
import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

CASES = {
    "default T2, 80 elements": [],
    "T2 at 640 elements, outputs every 10 s": ["riser.elements=640", "simulation.output_interval=10"],
    "T2 at 640 elements, 4001 outputs": ["riser.elements=640"],
}


def run_loop_time(binary, sets, out):
    shutil.rmtree(out, ignore_errors=True)
    args = [binary, "run", "--out", str(out), "--quiet"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    return json.loads((out / "summary.json").read_text())["wall_time_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True)
    parser.add_argument("--new", required=True)
    parser.add_argument("--pairs", type=int, default=15)
    parser.add_argument("--dir", help="where the results go (default: a temporary directory)")
    a = parser.parse_args()
    root = Path(a.dir) if a.dir else Path(tempfile.mkdtemp(prefix="riserdyn-against-"))
    for name, sets in CASES.items():
        old, new = [], []
        for _ in range(a.pairs):
            old.append(run_loop_time(a.old, sets, root / "old"))
            new.append(run_loop_time(a.new, sets, root / "new"))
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
