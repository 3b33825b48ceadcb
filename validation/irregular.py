"""Irregular seas (project issue 12): riserdyn's generated sea against an independent
implementation of the JONSWAP spectrum (MHKiT, PyPI ``mhkit``: ``mhkit.wave.resource.
jonswap_spectrum``, its default gamma from Tp and Hs) and the seed's reproducibility.

    python validation/irregular.py [--riserdyn BIN] [--work DIR]

1. JONSWAP Hs 6 m, Tp 10 s, gamma left to its default, 3 h, the wave elevation at the
   top pin written every 0.5 s (a 20-element riser: the elevation does not depend on
   the riser). From the elevation record:
   - the Welch spectrum (scipy, Hann windows of 2048 s, half overlapping) against
     MHKiT's JONSWAP at the same Hs, Tp and default gamma: the cumulative energy
     between 0.5 and 2 times the peak frequency within 3 % of the target's over the
     same band; the energy of each 0.02 Hz band between 0.7 and 1.5 times the peak
     frequency within 15 %;
   - 4 sqrt(m0) of the record (its variance) within 2 % of Hs;
   - the default gamma riserdyn resolved (summary.json) equal to MHKiT's.
2. The same case run twice gives byte-identical timeseries.csv and fields.nc; another
   seed gives another sea.

Exit status 0 when every check passes. Needs ``pip install -r validation/requirements.txt
-r validation/requirements-waves.txt``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"

HS, TP = 6.0, 10.0
DURATION = 3 * 3600.0
DT = 0.5
SEGMENT = 2048.0  # s, Welch segment


def run(binary: Path, out: Path, seed: int) -> tuple[np.ndarray, np.ndarray, dict]:
    args = [str(binary), "run", "--quiet", "--out", str(out)]
    for s in ["riser.elements=20", f"simulation.duration={DURATION}",
              f"simulation.output_interval={DT}", "waves.kind=jonswap",
              f"waves.significant_height={HS}", f"waves.peak_period={TP}", "waves.ramp=0",
              f"waves.seed={seed}", "contents.model=none"]:
        args += ["--set", s]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    d = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())
    return d["time"], d["wave_elevation"], summary


def band(f: np.ndarray, s: np.ndarray, lo: float, hi: float) -> float:
    """∫ S df over [lo, hi] of a spectrum sampled at f (trapezoid on the bins inside)."""
    w = (f >= lo) & (f <= hi)
    return float(np.trapezoid(s[w], f[w]))


def main() -> int:
    from scipy.signal import welch
    import mhkit.wave.resource as resource

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--riserdyn", type=Path, default=BINARY)
    p.add_argument("--work", type=Path, default=None)
    a = p.parse_args()
    work = a.work or Path(tempfile.mkdtemp(prefix="riserdyn-irregular-"))
    failures = []

    def check(name: str, ok: bool, detail: str) -> None:
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {detail}")
        if not ok:
            failures.append(name)

    t, eta, summary = run(a.riserdyn, work / "a", 1)
    fs = 1.0 / DT
    f, s = welch(eta, fs=fs, window="hann", nperseg=int(SEGMENT * fs), noverlap=int(SEGMENT * fs / 2),
                 detrend=False, scaling="density")
    target = resource.jonswap_spectrum(f, TP, HS, to_pandas=False)
    target = np.asarray(target[list(target.data_vars)[0]].values)
    fp = 1.0 / TP

    got, want = band(f, s, 0.5 * fp, 2.0 * fp), band(f, target, 0.5 * fp, 2.0 * fp)
    check("energy over [0.5, 2] fp", abs(got / want - 1) <= 0.03,
          f"{got:.4f} m2 against MHKiT's {want:.4f} m2 ({100 * (got / want - 1):+.2f} %, within 3 %)")
    worst = 0.0
    edges = np.arange(0.7 * fp, 1.5 * fp - 1e-12, 0.02)
    for lo in edges:
        hi = min(lo + 0.02, 1.5 * fp)
        g, w = band(f, s, lo, hi), band(f, target, lo, hi)
        worst = max(worst, abs(g / w - 1))
        print(f"      band [{lo:.3f}, {hi:.3f}] Hz: {g:.4f} against {w:.4f} m2 ({100 * (g / w - 1):+.1f} %)")
    check("0.02 Hz bands over [0.7, 1.5] fp", worst <= 0.15, f"worst {100 * worst:.1f} % (within 15 %)")
    hs = 4.0 * float(np.std(eta))
    check("4 sqrt(m0) of the record", abs(hs / HS - 1) <= 0.02,
          f"{hs:.3f} m against Hs {HS} m ({100 * (hs / HS - 1):+.2f} %, within 2 %)")
    r = TP / np.sqrt(HS)
    gamma_mhkit = 5.0 if r <= 3.6 else (1.0 if r > 5 else float(np.exp(5.75 - 1.15 * r)))
    gamma = summary["case"]["waves"]["gamma"]
    check("default gamma", abs(gamma - gamma_mhkit) < 1e-12,
          f"riserdyn {gamma:.6f}, MHKiT's rule {gamma_mhkit:.6f}")

    run(a.riserdyn, work / "b", 1)
    same = all((work / "a" / n).read_bytes() == (work / "b" / n).read_bytes()
               for n in ("timeseries.csv", "fields.nc"))
    check("same seed, same bytes", same, "timeseries.csv and fields.nc of two runs")
    _, eta_c, _ = run(a.riserdyn, work / "c", 2)
    check("another seed, another sea", not np.array_equal(eta, eta_c),
          f"RMS difference {float(np.std(eta - eta_c)):.3f} m")
    print("irregular seas:", "all checks pass" if not failures else f"{len(failures)} failed: {failures}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
