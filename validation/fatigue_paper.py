#!/usr/bin/env python3
"""Fatigue along the paper's riser (issue 14): where the damage of T2, T3 and T6 (free
hanging) and TB2, TB3, TB6 (on the seabed) peaks, and what the slugs add over the
waves with steady contents (T2 and T3 against T6), on the paper's 80-element mesh and
on a 4 times finer one.

    cargo build --release -p riserdyn-cli
    python validation/fatigue_paper.py [--out DIR]

The cases are those of `riserdyn study paper` (its study-wide settings: Poisson's
ratio 0, the catenary start, no wave ramp) with `[fatigue]`: DNV-RP-C203 curve D in
seawater with cathodic protection, SCF 1, DFF 1, counted from 100 s (the paper's
start-up) to 400 s. Prints a table and writes fatigue_paper.json beside the runs.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"

STUDY = ["riser.poisson_ratio=0", "simulation.start=catenary", "waves.ramp=0",
         "fatigue.curve=D-seawater-cp", "fatigue.start_time=100"]
SLUGS = ["contents.in_inertia=false"]
CASES = {
    "T2": SLUGS + ["contents.slug_wavelength=5.12"],
    "T3": SLUGS + ["contents.slug_wavelength=7.80"],
    "T6": ["contents.model=steady", "contents.density=700", "contents.in_inertia=false"],
}
SEABED = ["seabed.depth=555"]


def run(out: Path, sets: list[str]) -> dict:
    args = [str(BINARY), "run", "--quiet", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    table = np.genfromtxt(out / "fatigue.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())["fatigue"]
    top = table[table["arc_length"] > 1300.0]["damage_max"].max()
    return {"damage_max": summary["damage_max"], "worst_arc_length_m": summary["worst_arc_length_m"],
            "worst_fibre": summary["worst_fibre"], "life_years_min": summary["life_years_min"],
            "top_100m_damage_max": float(top),
            "profile": [(float(s), float(d)) for s, d in zip(table["arc_length"], table["damage_max"])]}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=None)
    a = p.parse_args()
    out = a.out or Path(tempfile.mkdtemp(prefix="riserdyn-fatigue-"))
    results = {}
    for elements in (80, 320):
        for seabed in (False, True):
            for name, sets in CASES.items():
                label = ("TB" + name[1:] if seabed else name) + f"@{elements}"
                extra = STUDY + sets + [f"riser.elements={elements}"] + (SEABED if seabed else [])
                results[label] = run(out / label, extra)
    print(f"{'case':10} {'damage max':>11} {'at s (m)':>9} {'fibre':>6} {'life (years)':>13} "
          f"{'top 100 m':>11}")
    for label, r in results.items():
        print(f"{label:10} {r['damage_max']:11.3e} {r['worst_arc_length_m']:9.1f} "
              f"{r['worst_fibre']:>6} {r['life_years_min'] or float('inf'):13.3e} "
              f"{r['top_100m_damage_max']:11.3e}")
    for elements in (80, 320):
        for prefix in ("T", "TB"):
            base = results[f"{prefix}6@{elements}"]["damage_max"]
            for n in ("2", "3"):
                r = results[f"{prefix}{n}@{elements}"]["damage_max"]
                print(f"{prefix}{n} / {prefix}6 at {elements} elements: {r / base:.3g}")
    (out / "fatigue_paper.json").write_text(json.dumps(results, indent=1))
    print(f"results in {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
