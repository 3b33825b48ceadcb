#!/usr/bin/env python3
"""Cost of the converged studies, as multiples of one MoorDyn run measured alongside.

    python bench/study_cost.py [--studies paper-converged,resonance] [--rk4-seconds 0.05]
                               [--reuse]

For each built-in study: the CPU time of the whole `riserdyn study NAME --jobs 1` with
its default (implicit generalised-alpha) integrator (--reuse: the wall time, one thread,
recorded in the summary.json of an earlier run in the work directory), then the same
study with `simulation.integrator=rk4` and every case cut to a and to 2a of simulated time
(a = --rk4-seconds; no modal analysis), extrapolated to the cases' full durations from
the difference of the two, so that start-up costs (statics) are not multiplied. RK4's
stable step on the fine meshes is tiny (the material damping's element modes bound it as
the element length squared: 1.9e-5 s on 0.61 m elements), hence the short runs. Each is also given as a
multiple of one MoorDyn v2 run of the paper's empty riser in its wave (400 s at
dtM = 5 ms, RK2, C++ stepping alone: bench/compare.py's set-up), measured in the same
process. CPU times are of the child processes (getrusage).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "bench"))
sys.path.insert(0, str(REPO / "validation"))
import common  # noqa: E402
import compare  # noqa: E402
from implicit_speed import timed  # noqa: E402

BINARY = REPO / "target" / "release" / "riserdyn"
STUDIES = REPO / "cases" / "studies"


def durations(out: Path) -> list[float]:
    """The simulated duration of every case of a finished study, s."""
    summary = json.loads((out / "study" / "summary.json").read_text())
    return [c["end_time_s"] for c in summary["cases"]]


def shortened(name: str, seconds: float, work: Path) -> Path:
    """The study file with RK4, every case cut to `seconds` and no modal analysis."""
    text = (STUDIES / f"{name}.toml").read_text()
    extra = (f', "simulation.integrator=rk4", "simulation.duration={seconds}", '
             f'"simulation.output_interval={seconds / 5}"')
    # Last in the study-wide list, after the study's own duration and output interval.
    start = re.search(r"^set = \[", text, flags=re.M)
    assert start, name
    end = text.index("]", start.end())
    text = text[:end].rstrip().rstrip(",") + extra + text[end:]
    text = re.sub(r"^modes = \d+", "modes = 0", text, flags=re.M)
    if not re.search(r"^modes = ", text, flags=re.M):
        text = text.replace("\nset = [", "\nmodes = 0\nset = [", 1)
    path = work / f"{name}-rk4-short.toml"
    path.write_text(text)
    return path


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--studies", default="paper-converged,resonance")
    p.add_argument("--rk4-seconds", type=float, default=0.05)
    p.add_argument("--reuse", action="store_true")
    p.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "riserdyn-study-cost")
    a = p.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    case = REPO / "validation" / "cases" / "wave_free" / "case.toml"
    cdict, _ = common.run_riserdyn(case, a.work / "cdict", [], BINARY)
    md = min(compare.moordyn(cdict, "rk2", 0.005, a.work / "md", 400.0, core=True)[1] for _ in range(3))
    results = {"moordyn_empty_riser_400s_cpu_s": md}
    for name in a.studies.split(","):
        out = a.work / name
        summary = out / "study" / "summary.json"
        if a.reuse and summary.exists():
            done = json.loads(summary.read_text())
            implicit = done["wall_time_s"] + done["report_time_s"]
        else:
            implicit = timed([str(BINARY), "study", name, "--jobs", "1", "--quiet", "--out", str(out)])
        full = sum(durations(out))
        short = []
        for k, seconds in enumerate([a.rk4_seconds, 2 * a.rk4_seconds]):
            short_out = a.work / f"{name}-rk4-{k}"
            cpu = timed([str(BINARY), "study", str(shortened(name, seconds, a.work)), "--jobs", "1",
                         "--quiet", "--out", str(short_out)])
            short.append((cpu, sum(durations(short_out))))
        (c1, t1), (c2, t2) = short
        rk4 = c1 + (c2 - c1) / (t2 - t1) * (full - t1)
        results[name] = {
            "cases": len(durations(out)), "simulated_s": full,
            "implicit_s": implicit, "implicit_over_moordyn": implicit / md,
            "rk4_cpu_s_extrapolated": rk4, "rk4_over_moordyn": rk4 / md,
            "rk4_over_implicit": rk4 / implicit,
            "rk4_short_runs": [{"cpu_s": c, "simulated_s": t} for c, t in short],
        }
        print(name, json.dumps(results[name], indent=1), flush=True)
    print(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
