#!/usr/bin/env python3
"""Speed of the implicit integrator, as ratios measured in one run on one machine.

    python bench/implicit_speed.py [--repeat 3] [--only moordyn,mesh,linear,study]

1. moordyn: the paper's empty riser in its 6 m, 10 s wave, 400 s, 80 elements
   (validation/cases/wave_free): the whole `riserdyn run` with generalized-alpha at its
   default step (process CPU: start, statics, time loop, results files) against MoorDyn
   v2 stepping the same riser at dtM = 5 ms with RK2 (its default scheme), both as
   driven from Python with the wave kinematics (bench/compare.py's driver) and its C++
   stepping alone (one Step call, still water: a lower bound of its cost); and both
   codes computing the wave themselves (MoorDyn's WaveKin 7 in C++, one Step call,
   against riserdyn on the same model: own_waves_part). Accuracy of each: RMS of the
   top-tension difference to riserdyn's Dormand-Prince rtol 1e-9 reference of the same
   model over 200-400 s, % of its range.
2. mesh: T2 (the embedded default case) at 640 elements, 40 s: generalized-alpha at its
   default step against RK4 at its default (stable) step, same binary, the two
   alternated (the ratio of the best of each, and the spread of the paired ratios);
   RMS of the top-tension difference between them over 10-40 s, % of RK4's range.
3. linear: T2, 40 s, generalized-alpha at a fixed step of 0.02 s, 80 against 640
   elements.
4. study: `riserdyn study paper` (14 cases, one thread) with the default integrator
   (generalized-alpha) against the same study with RK4.

CPU times are best of --repeat runs (riserdyn: getrusage of the child process).
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "bench"))
sys.path.insert(0, str(REPO / "validation"))
import common  # noqa: E402
import compare  # noqa: E402

BINARY = REPO / "target" / "release" / "riserdyn"


def child_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed(args: list[str]) -> float:
    c = child_cpu()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return child_cpu() - c


def run(case: str | None, out: Path, sets: list[str], repeat: int):
    """Best CPU of `repeat` runs; the time and top tension of the last."""
    args = [str(BINARY), "run"] + ([case] if case else []) + ["--quiet", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    cpu = min(timed(args) for _ in range(repeat))
    d = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())
    return cpu, d["time"], d["top_tension_effective"], summary


def rms_pct(t, x, ref_t, ref, t0):
    w = ref_t >= t0 - 1e-9
    assert np.allclose(t, ref_t)
    d = x[w] - ref[w]
    return 100 * float(np.sqrt(np.mean(d * d)) / np.ptp(ref[w]))


def moordyn_part(work: Path, repeat: int) -> dict:
    case = str(REPO / "validation" / "cases" / "wave_free" / "case.toml")
    ga_sets = ["simulation.integrator=generalized-alpha"]
    dp_sets = ["simulation.integrator=dormand-prince", "simulation.rtol=1e-9", "simulation.atol=1e-9"]
    _, rt, ref, _ = run(case, work / "ref", dp_sets, 1)
    cpu, t, x, s = run(case, work / "ga", ga_sets, repeat)
    ga = {"cpu_s": cpu, "step_s": s["time_step_s"], "steps": s["steps"],
          "force_evaluations": s["force_evaluations"], "factorizations": s["factorizations"],
          "error_pct": rms_pct(t, x, rt, ref, 200.0),
          "mean_diff_pct": 100 * float((x[t >= 200].mean() - ref[rt >= 200].mean()) / ref[rt >= 200].mean())}
    cdict, _ = common.run_riserdyn(Path(case), work / "cdict", [], BINARY)
    md = min((compare.moordyn(cdict, "rk2", 0.005, work / "md", 400.0) for _ in range(repeat)),
             key=lambda r: r[6])
    mt, mtop, wall, kin, h, n, md_cpu = md
    core = min((compare.moordyn(cdict, "rk2", 0.005, work / "md-core", 400.0, core=True)
                for _ in range(repeat)), key=lambda c: c[1])
    # MoorDyn's outputs are at riserdyn's times (bench/compare.py interpolates onto them).
    md_err = rms_pct(mt, mtop, rt, ref, 200.0)
    own = own_waves_part(case, cdict, work, repeat, ga_sets, dp_sets)
    return {"riserdyn_generalized_alpha": ga,
            "moordyn_rk2_5ms": {"cpu_s_as_driven": md_cpu, "wave_input_s": kin,
                                "cpu_s_cpp_only": core[1], "steps": n, "error_pct": md_err},
            "own_waves": own,
            "ratio_as_driven": md_cpu / cpu, "ratio_cpp_only": core[1] / cpu,
            "ratio_as_driven_less_wave_input": (md_cpu - kin) / cpu}


def own_waves_part(case: str, cdict: dict, work: Path, repeat: int, ga_sets, dp_sets) -> dict:
    """The same wave computed by each code itself: MoorDyn's WaveKin 7 (the regular
    wave summed at every node and evaluation, in C++; one Step call over the 400 s)
    against riserdyn's run of the same model (the kinematics stretched as MoorDyn's,
    `wheeler` over MoorDyn's water depth: common.moordyn_own_wave_file)."""
    model = ["waves.stretching=wheeler", f"sea.depth={common.moordyn_depth(cdict)!r}"]
    _, rt, ref, _ = run(case, work / "own-ref", dp_sets + model, 1)
    cpu, t, x, _ = run(case, work / "own-ga", ga_sets + model, repeat)
    own_case, _ = common.run_riserdyn(Path(case), work / "own-cdict", model, BINARY)
    core = min((compare.moordyn(own_case, "rk2", 0.005, work / "own-md-core", 400.0,
                                core=True, own_waves=True) for _ in range(repeat)),
               key=lambda c: c[1])
    # its accuracy from a run with a Step call every 5 ms (Python only between them)
    mt, mtop, *_ = compare.moordyn(own_case, "rk2", 0.005, work / "own-md", 400.0, own_waves=True)
    return {"riserdyn_cpu_s": cpu, "riserdyn_error_pct": rms_pct(t, x, rt, ref, 200.0),
            "moordyn_cpu_s_cpp": core[1], "moordyn_error_pct": rms_pct(mt, mtop, rt, ref, 200.0),
            "ratio": core[1] / cpu}


def mesh_part(work: Path, repeat: int) -> dict:
    """RK4 and generalized-alpha alternated `repeat` times: the ratio of the best CPU
    of each, and the spread of the paired ratios (the machine drifts within a run)."""
    sets = ["riser.elements=640", "simulation.duration=40"]
    pairs = []
    for _ in range(repeat):
        rk_cpu, rt, rk, rs = run(None, work / "rk4-640", sets + ["simulation.integrator=rk4"], 1)
        ga_cpu, t, x, s = run(None, work / "ga-640", sets, 1)
        pairs.append((rk_cpu, ga_cpu))
    rk_best, ga_best = min(p[0] for p in pairs), min(p[1] for p in pairs)
    paired = sorted(r / g for r, g in pairs)
    return {"rk4": {"cpu_s": rk_best, "step_s": rs["time_step_s"], "steps": rs["steps"]},
            "generalized_alpha": {"cpu_s": ga_best, "step_s": s["time_step_s"], "steps": s["steps"],
                                  "force_evaluations": s["force_evaluations"],
                                  "factorizations": s["factorizations"]},
            "ratio": rk_best / ga_best,
            "paired_ratios": {"min": paired[0], "median": float(np.median(paired)),
                              "max": paired[-1]},
            "rms_diff_pct_of_rk4_range": rms_pct(t, x, rt, rk, 10.0)}


def linear_part(work: Path, repeat: int) -> dict:
    out = {}
    for n in (80, 640):
        cpu, _, _, s = run(None, work / f"lin-{n}", [f"riser.elements={n}", "simulation.duration=40",
                                                    "simulation.time_step=0.02"], repeat)
        out[n] = {"cpu_s": cpu, "force_evaluations": s["force_evaluations"],
                  "newton_iterations": s["newton_iterations"], "factorizations": s["factorizations"]}
    out["ratio_640_over_80"] = out[640]["cpu_s"] / out[80]["cpu_s"]
    return out


def study_part(work: Path, repeat: int) -> dict:
    text = (REPO / "cases" / "studies" / "paper.toml").read_text()
    rk4 = re.sub(r'^set = \[', 'set = ["simulation.integrator=rk4", ', text, count=1, flags=re.M)
    assert rk4 != text
    path = work / "paper-rk4.toml"
    path.write_text(rk4)
    res = {}
    for label, study in (("generalized_alpha", "paper"), ("rk4", str(path))):
        args = [str(BINARY), "study", study, "--jobs", "1", "--out", str(work / f"study-{label}")]
        res[label] = {"cpu_s": min(timed(args) for _ in range(repeat))}
    res["ratio"] = res["rk4"]["cpu_s"] / res["generalized_alpha"]["cpu_s"]
    return res


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--only", default="moordyn,mesh,linear,study")
    p.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "riserdyn-implicit-speed")
    p.add_argument("--json", type=Path)
    a = p.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    parts = {"moordyn": moordyn_part, "mesh": mesh_part, "linear": linear_part, "study": study_part}
    results = {"machine": compare.machine(), "moordyn_version": compare.common_version()}
    for name in a.only.split(","):
        t = time.perf_counter()
        results[name] = parts[name](a.work, 1 if name == "study" else a.repeat)
        print(name, json.dumps(results[name], indent=1), f"({time.perf_counter() - t:.0f} s)", flush=True)
    if a.json:
        a.json.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
