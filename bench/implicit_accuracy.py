#!/usr/bin/env python3
"""Accuracy of the implicit generalised-alpha integrator against a tight reference.

    python bench/implicit_accuracy.py [--out DIR] [--set KEY=VALUE ...]

For the paper's riser in its 6 m, 10 s wave, 400 s, 80 elements, empty (T7) and with
T2's slug flow (the embedded default case), runs

* the reference: Dormand-Prince at rtol = atol = 1e-9;
* RK4 at its default step;
* generalized-alpha at its default step and at the steps and spectral radii given,

and reports, over 100-400 s of the top effective tension: the RMS difference to the
reference in % of the reference's range, the difference of the means in %, and (T2) the
amplitude of the slug line (Hann-windowed projection at U_m / L_s) against the
reference's. Extra `--set` overrides apply to every run (e.g. riser.elements=160).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"
T0 = 100.0

CASES = {
    "empty": ["contents.model=none"],
    "T2": [],
}
SLUG_FREQUENCY = {"T2": 6.0 / 5.12}


def run(out: Path, sets: list[str]) -> tuple[np.ndarray, np.ndarray, dict]:
    args = [str(BINARY), "run", "--quiet", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, stderr=subprocess.DEVNULL)
    data = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())
    return data["time"], data["top_tension_effective"], summary


def line_amplitude(t: np.ndarray, x: np.ndarray, f: float) -> float:
    w = np.hanning(len(x))
    return 2.0 * abs(np.sum(w * x * np.exp(-2j * np.pi * f * t))) / np.sum(w)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="/tmp/implicit_accuracy")
    p.add_argument("--set", action="append", default=[], dest="sets", help="override for every run")
    p.add_argument("--ga-set", action="append", default=[], dest="ga_sets",
                   help="override for the generalized-alpha runs only")
    p.add_argument("--steps", default="default,0.1,0.05", help="generalized-alpha steps (s), comma separated")
    p.add_argument("--radii", default="0.4,0.7,1.0", help="spectral radii, comma separated")
    a = p.parse_args()
    out = Path(a.out)
    rows = []
    for name, case_sets in CASES.items():
        sets = case_sets + a.sets
        ref_t, ref, ref_sum = run(out / name / "reference", sets + [
            "simulation.integrator=dormand-prince", "simulation.rtol=1e-9", "simulation.atol=1e-9"])
        win = ref_t >= T0
        rng = np.ptp(ref[win])
        f = SLUG_FREQUENCY.get(name)
        ref_line = line_amplitude(ref_t[win], ref[win], f) if f else None
        variants = [("rk4", "default", None, ["simulation.integrator=rk4"])]
        for step in a.steps.split(","):
            for rho in a.radii.split(","):
                extra = ["simulation.integrator=generalized-alpha", f"simulation.spectral_radius={rho}"] + a.ga_sets
                if step != "default":
                    extra.append(f"simulation.time_step={step}")
                variants.append(("generalized-alpha", step, rho, extra))
        for integrator, step, rho, extra in variants:
            label = f"{integrator}-{step}-{rho}"
            t, x, s = run(out / name / label, sets + extra)
            assert np.allclose(t, ref_t)
            d = x[win] - ref[win]
            row = {
                "case": name, "integrator": integrator, "step_s": s.get("time_step_s"), "rho_inf": rho,
                "rms_pct_range": 100 * np.sqrt(np.mean(d * d)) / rng,
                "mean_pct": 100 * (x[win].mean() - ref[win].mean()) / ref[win].mean(),
                "steps": s["steps"], "force_evaluations": s["force_evaluations"],
                "factorizations": s.get("factorizations"), "wall_time_s": s["wall_time_s"],
            }
            if f:
                row["slug_line_ratio"] = line_amplitude(t[win], x[win], f) / ref_line
            rows.append(row)
            print(json.dumps(row), flush=True)
        print(json.dumps({"case": name, "reference_range_kN": rng / 1e3,
                          "reference_steps": ref_sum["steps"],
                          "reference_slug_line_kN": ref_line / 1e3 if ref_line else None}), flush=True)
    (out / "accuracy.json").write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
