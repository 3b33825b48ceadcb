#!/usr/bin/env python3
"""Side-by-side speed of riserdyn and MoorDyn v2 on the same riser and 400 s.

    python bench/compare.py [--case surge|heave|wave] [--repeat 3] [--quick] [--json F]

The riser is the paper's without contents (validation/cases/<case>_free/case.toml:
80 elements; by default the top pin surges 1.5 m at 10 s). Steps:

1. Reference: riserdyn with Dormand-Prince at rtol = atol = 1e-9.
2. Error of a run: RMS of its top-tension history minus the reference's over
   100-400 s, in % of the reference's range (and the largest difference, kN).
3. Largest stable step of each code and scheme, by bisection on 400 s runs: a step is
   "stable" when the run finishes with finite tensions and its error is below 1 %
   (an unstable explicit step blows up far beyond that). riserdyn: RK4's
   simulation.time_step; MoorDyn: dtM for RK2 (its default) and RK4.
4. Timing at 0.9 x each largest stable step (the margin riserdyn's own default,
   courant 0.9, keeps), best of --repeat runs; riserdyn also at its default step.
   riserdyn: `wall_time_s` of summary.json (the time loop, results written) and the
   whole process. MoorDyn: the Python loop that calls moordyn.Step once per internal
   step with precomputed pin states (the same pin path as riserdyn, exact at every
   step end), reading the end tensions every 0.1 s; its initial-equilibrium solver is
   not timed. With waves the loop also sets the external wave kinematics every step
   (timed separately and reported).
5. MoorDyn's own converged solution (RK4, dtM 2.5e-4) separates its time-step error
   from the model differences to riserdyn (validation/README.md).

Installs nothing: needs validation/requirements.txt and the release binary.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "validation"))
import common  # noqa: E402

T0 = 100.0  # start of the error window, s (200 s for the wave, validation/README.md)
STABLE_ERROR = 0.01  # error (fraction of range) above which a step counts as unstable


def machine() -> str:
    model = "?"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return f"{os.cpu_count()} cores (nproc {len(os.sched_getaffinity(0))}), {model}, " \
           f"{platform.system()} {platform.release()}, Python {platform.python_version()}"


def error(t, v, ref_t, ref_v):
    w = ref_t >= T0 - 1e-9
    wv = t >= T0 - 1e-9
    a, b = v[wv], ref_v[w]
    if len(a) != len(b) or not np.all(np.isfinite(a)):
        return math.inf, math.inf
    d = a - b
    return float(np.sqrt(np.mean(d * d)) / np.ptp(b)), float(np.max(np.abs(d)))


# ------------------------------------------------------------------------- riserdyn


def _child_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def riserdyn(binary, case, sets, out):
    t, c = time.perf_counter(), _child_cpu()
    try:
        cdict, res = common.run_riserdyn(case, out, sets, binary)
    except RuntimeError:
        return None
    res.info["process_wall_s"] = time.perf_counter() - t
    res.info["process_cpu_s"] = _child_cpu() - c
    return cdict, res


# -------------------------------------------------------------------------- MoorDyn


class MoorDynBench(common.MoorDynRiser):
    """Steps MoorDyn once per internal step dtM with precomputed pin states; reads the
    end tensions only at the two step ends around each output time and interpolates
    linearly onto the output times (error ~ (w dt)^2 / 8 of the swing: below 10 N)."""

    def run_timed(self, duration: float, output_interval: float):
        md, dt = self.md, self.s.dt
        n = int(math.ceil(duration / dt - 1e-9))
        h = duration / n
        out_t = np.arange(int(round(duration / output_interval)) + 1) * output_interval
        # step ends needed: those bracketing each output time
        need = np.zeros(n + 1, bool)
        idx = np.minimum((out_t / h).astype(int), n - 1)
        need[idx] = need[idx + 1] = True
        steps = [(i * h, *self._coupled(i * h, h)) for i in range(n)]
        vals = np.full(n + 1, np.nan)
        _, vals[0] = self.end_tensions()
        kin = 0.0
        step, sysm, wave = md.Step, self.sys, self.wave is not None
        t0, c0 = time.perf_counter(), time.process_time()
        with common.quiet_stdout(self.log):
            try:
                for i in range(n):
                    tk, x, v = steps[i]
                    if wave:
                        tw = time.perf_counter()
                        self._set_waves(tk, h)
                        kin += time.perf_counter() - tw
                    step(sysm, x, v, tk, h)
                    if need[i + 1]:
                        _, vals[i + 1] = self.end_tensions()
                        if not math.isfinite(vals[i + 1]) or vals[i + 1] > 1e9:
                            raise FloatingPointError
            except Exception:  # MoorDyn's NaN error, or a blow-up
                vals[:] = np.nan
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        frac = out_t / h - idx
        top = vals[idx] * (1 - frac) + vals[idx + 1] * frac
        return out_t, top, wall, kin, h, n, cpu

    def run_core(self, duration: float):
        """One Step call over the whole duration with the pins still (no coupling, no
        Python in the loop): MoorDyn's own cost per internal step, in still water
        unless MoorDyn computes its own waves (MoorDynSettings.own_waves)."""
        x, v = self._coupled(0.0, 0.0)
        v = [0.0] * len(v)
        t0, c0 = time.perf_counter(), time.process_time()
        with common.quiet_stdout(self.log):
            self.md.Step(self.sys, x, v, 0.0, duration)
        return time.perf_counter() - t0, time.process_time() - c0


def moordyn(cdict, scheme, dt, workdir, duration, ic_tmax=100.0, core=False, own_waves=False):
    # The full water acceleration, normal and axial, as riserdyn applies it since its
    # axial Froude-Krylov force (docs/model.md); own_waves: MoorDyn computes the wave.
    s = common.MoorDynSettings(dt=dt, scheme=scheme, coupling_dt=dt, ic_tmax=ic_tmax,
                               own_waves=own_waves)
    try:
        m = MoorDynBench(cdict, s, workdir)
    except Exception:
        return None
    try:
        if core:
            return m.run_core(duration)
        return m.run_timed(duration, cdict["simulation"]["output_interval"])
    finally:
        try:
            m.close()
        except Exception:
            pass


# -------------------------------------------------------------------------- search


def bisect(stable, lo, hi, rel=0.01, log=None):
    """Largest step in [lo, hi] with stable(step) true, to rel; lo must be stable."""
    if not stable(lo):
        raise RuntimeError(f"the lower bracket {lo} is not stable")
    while stable(hi):
        lo, hi = hi, 2 * hi
    while hi / lo - 1 > rel:
        mid = math.sqrt(lo * hi)
        if stable(mid):
            lo = mid
        else:
            hi = mid
    return lo


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", default="surge", choices=["surge", "heave", "wave"])
    p.add_argument("--repeat", type=int, default=3, help="timed runs per configuration")
    p.add_argument("--riserdyn", help="riserdyn binary (default target/release/riserdyn)")
    p.add_argument("--quick", action="store_true",
                   help="skip the searches: use the step limits recorded in BENCHMARKS.md")
    p.add_argument("--no-md-reference", action="store_true",
                   help="skip MoorDyn's own converged run (saves about a minute)")
    p.add_argument("--json", type=Path, help="write the results here")
    p.add_argument("--work", type=Path, default=Path("/tmp/riserdyn-bench"))
    args = p.parse_args(argv)
    binary = common.riserdyn_binary(args.riserdyn)
    case = REPO / "validation" / "cases" / f"{args.case}_free" / "case.toml"
    global T0
    if args.case == "wave":
        T0 = 200.0
    work = args.work
    work.mkdir(parents=True, exist_ok=True)
    print(f"machine: {machine()}")
    print(f"case: {case.relative_to(REPO)} (400 s), riserdyn {binary}, "
          f"moordyn {common_version()}")

    # 1. reference
    ref_sets = ["simulation.integrator=dormand-prince", "simulation.rtol=1e-9",
                "simulation.atol=1e-9"]
    cdict, ref = riserdyn(binary, case, ref_sets, work / "ref")
    duration = cdict["simulation"]["duration"]
    print(f"reference: riserdyn {' '.join('--set ' + s for s in ref_sets)}: "
          f"{ref.info['steps']} steps, {ref.wall_time:.2f} s; top tension range "
          f"{np.ptp(ref.top_tension[ref.time >= T0]) / 1e3:.1f} kN over {T0:.0f}-{duration:.0f} s")

    def rd_err(res):
        return error(res.time, res.top_tension, ref.time, ref.top_tension)

    # 3. stability limits
    n_try = {"n": 0}

    def rd_stable(dt):
        n_try["n"] += 1
        r = riserdyn(binary, case, [f"simulation.time_step={dt!r}"], work / "rd-search")
        return r is not None and rd_err(r[1])[0] < STABLE_ERROR

    def md_stable_for(scheme):
        def f(dt):
            r = moordyn(cdict, scheme, dt, work / f"md-search-{scheme}", duration)
            if r is None:
                return False
            t, top = r[0], r[1]
            e = error(t, top, ref.time, ref.top_tension)[0]
            print(f"    MoorDyn {scheme} dtM {r[4]:.6f} s: error "
                  f"{'unstable' if not math.isfinite(e) else f'{100 * e:.3f} %'}", flush=True)
            return e < STABLE_ERROR
        return f

    _, rd_default = riserdyn(binary, case, [], work / "rd-default")
    rd_default_dt = rd_default.info["time_step_s"]
    limits = RECORDED.get(args.case, {}) if args.quick else {}
    if "riserdyn" in limits:
        rd_limit = limits["riserdyn"]
    else:
        print("searching riserdyn's largest stable RK4 step ...", flush=True)
        rd_limit = bisect(rd_stable, rd_default_dt, 1.5 * rd_default_dt)
    print(f"  riserdyn RK4: largest stable step {rd_limit:.5f} s (its automatic default "
          f"{rd_default_dt:.5f} s = 0.9 x its computed limit {rd_default_dt / 0.9:.5f} s)")
    md_limit = {}
    for scheme in ("rk2", "rk4"):
        if scheme in limits:
            md_limit[scheme] = limits[scheme]
        else:
            print(f"searching MoorDyn's largest stable {scheme} dtM ...", flush=True)
            md_limit[scheme] = bisect(md_stable_for(scheme), 0.004, 0.008)
        print(f"  MoorDyn {scheme}: largest stable dtM {md_limit[scheme]:.5f} s")

    # 4. timing: best (least CPU) of --repeat runs of each configuration
    rows = []
    best = None
    for i in range(args.repeat):
        _, r = riserdyn(binary, case, [], work / "rd-timed")
        if best is None or r.info["process_cpu_s"] < best.info["process_cpu_s"]:
            best = r
    e, emax = rd_err(best)
    rows.append({"code": "riserdyn", "config": "RK4, default step (courant 0.9)",
                 "dt": best.info["time_step_s"], "evaluations": best.info["force_evaluations"],
                 "wall_s": best.wall_time, "cpu_s": best.info["process_cpu_s"],
                 "error_pct": 100 * e, "error_max_kN": emax / 1e3})

    md_ref = None
    if not args.no_md_reference:
        r = moordyn(cdict, "rk4", 2.5e-4, work / "md-ref", duration, ic_tmax=300.0)
        md_ref = (r[0], r[1])
        e, emax = error(r[0], r[1], ref.time, ref.top_tension)
        print(f"MoorDyn converged (RK4, dtM 2.5e-4 s) vs riserdyn's reference: "
              f"{100 * e:.3f} % of range RMS, {emax / 1e3:.2f} kN max (the model difference)")

    def time_md(scheme, dt, label):
        best = None
        for i in range(args.repeat):
            r = moordyn(cdict, scheme, dt, work / f"md-timed-{scheme}", duration)
            if best is None or r[6] < best[6]:
                best = r
        t, top, wall, kin, h, nsteps, cpu = best
        e, emax = error(t, top, ref.time, ref.top_tension)
        evals = nsteps * (2 if scheme == "rk2" else 4)
        row = {"code": "MoorDyn", "config": f"{scheme.upper()}, {label}",
               "dt": h, "evaluations": evals, "wall_s": wall, "cpu_s": cpu,
               "wave_input_s": kin, "error_pct": 100 * e, "error_max_kN": emax / 1e3}
        if md_ref is not None:
            row["error_vs_own_pct"] = 100 * error(t, top, md_ref[0], md_ref[1])[0]
        rows.append(row)
        # the same steps in one Step call, pins still: MoorDyn without the Python loop
        core = min((moordyn(cdict, scheme, h, work / f"md-core-{scheme}", duration, core=True)
                    for _ in range(args.repeat)), key=lambda c: c[1])
        rows.append({"code": "MoorDyn", "config": f"{scheme.upper()}, same step, C++ only*",
                     "dt": h, "evaluations": evals, "wall_s": core[0], "cpu_s": core[1],
                     "error_pct": math.nan, "error_max_kN": math.nan})

    for scheme in ("rk2", "rk4"):
        time_md(scheme, 0.9 * md_limit[scheme], "0.9 x largest stable")

    # accuracy-matched: MoorDyn's largest step whose error is at most riserdyn's
    target = rows[0]["error_pct"] / 100
    matched = RECORDED.get(args.case, {}).get("matched", {}) if args.quick else {}
    for scheme in ("rk2", "rk4"):
        if scheme not in matched:
            print(f"searching MoorDyn's {scheme} dtM matching riserdyn's error "
                  f"{100 * target:.4f} % ...", flush=True)

            def accurate(dt, scheme=scheme):
                r = moordyn(cdict, scheme, dt, work / f"md-acc-{scheme}", duration)
                return r is not None and error(r[0], r[1], ref.time, ref.top_tension)[0] <= target

            matched[scheme] = bisect(accurate, 5e-4, 0.9 * md_limit[scheme], rel=0.05)
        print(f"  MoorDyn {scheme}: dtM {matched[scheme]:.5f} s matches riserdyn's accuracy")
        time_md(scheme, matched[scheme], "accuracy-matched")

    # report
    print()
    print(f"{'code':<9}{'configuration':<34}{'step s':>9}{'RHS evals':>10}{'CPU s':>8}"
          f"{'wall s':>8}{'us/eval':>8}{'error %':>9}{'max kN':>8}")
    for r in rows:
        print(f"{r['code']:<9}{r['config']:<34}{r['dt']:>9.5f}{r['evaluations']:>10}"
              f"{r['cpu_s']:>8.3f}{r['wall_s']:>8.3f}{1e6 * r['cpu_s'] / r['evaluations']:>8.2f}"
              f"{r['error_pct']:>9.3f}{r['error_max_kN']:>8.2f}")
    print("error: RMS of the top-tension difference to the reference over "
          f"{T0:.0f}-{duration:.0f} s, % of its range; max: largest difference")
    print("riserdyn CPU: the whole process (start, catenary, results files); wall: its "
          "time loop (summary.json)")
    print("* one moordyn.Step call over the 400 s with the pins still (still water): its "
          "cost per internal step without the Python loop the pin motion needs")
    for r in rows:
        if "error_vs_own_pct" in r:
            print(f"MoorDyn {r['config']}: error against its own converged run "
                  f"{r['error_vs_own_pct']:.3f} %")
    rd_best = rows[0]
    md_runs = [r for r in rows if r["code"] == "MoorDyn" and math.isfinite(r["error_pct"])]
    md_cores = [r for r in rows if r["code"] == "MoorDyn" and not math.isfinite(r["error_pct"])]
    md_best = min(md_runs, key=lambda r: r["cpu_s"])
    md_core = min(md_cores, key=lambda r: r["cpu_s"])
    ratio = md_best["cpu_s"] / rd_best["cpu_s"]
    ratio_core = md_core["cpu_s"] / rd_best["cpu_s"]
    print(f"\nspeed ratio MoorDyn / riserdyn (CPU, each at its fastest stable "
          f"configuration): {ratio:.1f}x as driven from Python [{md_best['config']}]; "
          f"{ratio_core:.1f}x against MoorDyn's C++ stepping alone [{md_core['config']}]")
    acc = [i for i, r in enumerate(rows) if "accuracy-matched" in r["config"]]
    if acc:
        i = min(acc, key=lambda i: rows[i + 1]["cpu_s"])
        print(f"at riserdyn's accuracy ({rows[0]['error_pct']:.4f} %): "
              f"{rows[i]['cpu_s'] / rd_best['cpu_s']:.1f}x as driven, "
              f"{rows[i + 1]['cpu_s'] / rd_best['cpu_s']:.1f}x against the C++ alone "
              f"[{rows[i]['config']}, dtM {rows[i]['dt']:.5f} s]")
    if any(r.get("wave_input_s") for r in rows):
        print("MoorDyn wave input (Python, inside its times): "
              + ", ".join(f"{r['config']}: {r['wave_input_s']:.2f} s" for r in md_runs))
    if args.json:
        args.json.write_text(json.dumps({
            "machine": machine(), "case": str(case.relative_to(REPO)),
            "limits": {"riserdyn": rd_limit, **md_limit}, "matched": matched,
            "rows": rows, "ratio": ratio,
            "ratio_core": ratio_core,
        }, indent=1))
    return 0


# Step limits found by the searches (BENCHMARKS.md), used by --quick.
RECORDED: dict = {
    # bench/compare.py --case surge, 2 cores Intel Xeon (BENCHMARKS.md)
    "surge": {"riserdyn": 0.01352, "rk2": 0.00926, "rk4": 0.01353,
              "matched": {"rk2": 0.00331, "rk4": 0.00606}},
    "wave": {"riserdyn": 0.01352, "rk2": 0.00926, "rk4": 0.01353},
}


def common_version() -> str:
    try:
        from importlib.metadata import version

        return version("moordyn")
    except Exception:
        return "?"


if __name__ == "__main__":
    sys.exit(main())
