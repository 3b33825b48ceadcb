#!/usr/bin/env python3
"""TB3's sensitivity to the Newton iteration: its time history against its statistics.

    python bench/tb3_sensitivity.py

The paper's TB3 (slug flow, L_s = 7.80 m, on the seabed, from the catenary: study
`paper`'s settings) run 400 s with the default integrator at Newton tolerances 10 (the
default), 1 and 0.1 N, and with Dormand-Prince at rtol = atol = 1e-8. Prints for each the
largest top- and bottom-tension difference to the 0.1 N run over the first 60 s (the
baseline test's window), and the mean, standard deviation, range and 0.77 Hz (slug
frequency) line amplitude of both tensions over 100-400 s (the study's window).
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"
TB3 = ["riser.poisson_ratio=0", "simulation.start=catenary", "waves.ramp=0",
       "contents.slug_wavelength=7.80", "contents.in_inertia=false", "seabed.depth=555",
       "simulation.duration=400", "simulation.output_interval=0.1"]
RUNS = {
    "tolerance 10 N": ["simulation.newton_tolerance=10"],
    "tolerance 1 N": ["simulation.newton_tolerance=1"],
    "tolerance 0.1 N": ["simulation.newton_tolerance=0.1"],
    "dormand-prince 1e-8": ["simulation.integrator=dormand-prince", "simulation.rtol=1e-8",
                            "simulation.atol=1e-8"],
}
COLUMNS = ("top_tension_effective", "bottom_tension_effective")


def run(out: Path, sets: list[str]) -> np.ndarray:
    args = [str(BINARY), "run", "--quiet", "--out", str(out)]
    for s in TB3 + sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    return np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)


def line(x: np.ndarray, dt: float, f: float) -> float:
    spectrum = np.fft.rfft(x - x.mean())
    freq = np.fft.rfftfreq(len(x), dt)
    i = int(np.argmin(abs(freq - f)))
    return float(2 * abs(spectrum[i - 2:i + 3]).max() / len(x))


def main() -> None:
    with tempfile.TemporaryDirectory() as work:
        data = {name: run(Path(work) / str(k), sets) for k, (name, sets) in enumerate(RUNS.items())}
    ref = data["tolerance 0.1 N"]
    early = ref["time"] <= 60.0
    for name, d in data.items():
        late = d["time"] >= 100.0
        parts = []
        for c in COLUMNS:
            x = d[c][late]
            first = np.max(np.abs(d[c][early] - ref[c][early]))
            parts.append(f"{c.split('_')[0]}: 0-60 s max diff {first:7.1f} N, 100-400 s mean "
                         f"{x.mean():.1f} std {x.std():.1f} range {np.ptp(x):.1f} "
                         f"0.77 Hz line {line(x, 0.1, 6.0 / 7.80):.1f} N")
        print(f"{name}:\n  " + "\n  ".join(parts))


if __name__ == "__main__":
    main()
