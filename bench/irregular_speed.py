"""Cost of an irregular sea against a regular wave, as a ratio measured in one run.

    python bench/irregular_speed.py [--repeat 3] [--duration 10800] [--components 200]
                                    [--stretching wheeler]

The paper's empty riser (validation/cases/wave_free, 80 elements), the implicit
integrator at its default step, output every 1 s, for `--duration` s (3 h by default):
once in the paper's regular wave (H 6 m, T 10 s) and once in a JONSWAP sea (Hs 6 m,
Tp 10 s, `--components` components), both with the kinematics stretched to the surface
by `--stretching` (default "wheeler", the key's default; the case file's is "none", as
MoorDyn is fed). Prints, for each, the CPU time of the whole
`riserdyn run` (best of --repeat), the steps, force evaluations and Newton iterations,
and the ratio of the costs per simulated second (the issue's target: at most 2).
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"
CASE = REPO / "validation" / "cases" / "wave_free" / "case.toml"


def cpu(args: list[str]) -> float:
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--duration", type=float, default=10800.0)
    p.add_argument("--components", type=int, default=200)
    p.add_argument("--stretching", default="wheeler", choices=["wheeler", "vertical", "none"])
    a = p.parse_args()
    work = Path(tempfile.mkdtemp(prefix="riserdyn-irregular-bench-"))
    common = ["simulation.integrator=generalized-alpha", f"simulation.duration={a.duration}",
              "simulation.output_interval=1", f"waves.stretching={a.stretching}"]
    seas = {
        "regular": [],
        "jonswap": ["waves.kind=jonswap", "waves.significant_height=6", "waves.peak_period=10",
                    f"waves.components={a.components}"],
    }
    best = {k: float("inf") for k in seas}
    for _ in range(a.repeat):  # alternated, so that drift of the machine hits both
        for name, sets in seas.items():
            args = [str(BINARY), "run", str(CASE), "--quiet", "--out", str(work / name)]
            for s in common + sets:
                args += ["--set", s]
            best[name] = min(best[name], cpu(args))
    for name in seas:
        s = json.loads((work / name / "summary.json").read_text())
        print(f"{name}: {best[name]:.2f} s CPU for {a.duration:g} s simulated "
              f"({1e3 * best[name] / a.duration:.3f} ms per simulated second); {s['steps']} steps, "
              f"{s['force_evaluations']} force evaluations, {s['newton_iterations']} Newton iterations")
    print(f"irregular / regular cost per simulated second: {best['jonswap'] / best['regular']:.2f} "
          f"(target: at most 2)")


if __name__ == "__main__":
    main()
