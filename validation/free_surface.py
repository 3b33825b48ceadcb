"""A riser piercing the water surface (project issue 12, item 1), through the command.

    python validation/free_surface.py [--riserdyn BIN] [--work DIR] [--plot PNG]

1. Heave through the surface: the paper's riser, empty, still water, its top pin at the
   mean water level heaving +-4 m over 60 s; and the same riser and motion 100 m deeper,
   always submerged. With Poisson's ratio 0.5 the effective tension does not see the
   depth, so the two differ only by the top's dry length l_dry, which weighs
   rho_w g A_e more per metre out of the water than under it. Over the last cycle:
   the mean extra vertical top reaction within 1 % of the mean of rho_w g A_e l_dry
   (l_dry from the top element's end elevations in fields.nc), and at every output
   within 1 % of the largest dry weight.
2. A wave washing over the top: the top pin 1 m above the mean water level in the
   paper's wave (H 6 m, T 10 s, Wheeler stretching), so that the surface runs up and
   down the top element and crosses the top node twice a period. The top reaction's
   history does not jump where the surface crosses the node: quadratics fitted to the
   0.4 s on either side of each crossing meet there within 1 % of the reaction's range
   (a kink remains, and is physical: the wet length stops growing when the surface
   passes the top end).

Writes a figure of both (matplotlib, when installed) to --plot (default
WORK/free_surface.png). Exit status 0 when every check passes. Needs ``pip install -r
validation/requirements.txt``.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
BINARY = REPO / "target" / "release" / "riserdyn"

RHO, G = 1024.0, 9.81
OUTER_AREA = np.pi * 0.396**2 / 4.0


def run(binary: Path, out: Path, settings: list[str]) -> Path:
    cmd = [str(binary), "run", "--quiet", "--out", str(out)]
    for s in settings:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    return out


def series(directory: Path) -> dict[str, np.ndarray]:
    data = np.genfromtxt(directory / "timeseries.csv", delimiter=",", names=True)
    return {name: data[name] for name in data.dtype.names}


def node_elevations(directory: Path) -> np.ndarray:
    import netCDF4

    with netCDF4.Dataset(directory / "fields.nc") as nc:
        return np.array(nc.variables["y"][:])


HEAVE = [
    "contents.model=none",
    "waves.height=0",
    "sea.depth=800",
    "ends.top=[1200, 0]",
    "ends.top_motion.amplitude=[0, 4]",
    "ends.top_motion.period=60",
    "ends.top_motion.ramp=60",
    "simulation.duration=240",
    "simulation.output_interval=0.5",
]


def heave_check(binary: Path, work: Path):
    piercing = run(binary, work / "heave", HEAVE)
    deep = run(
        binary,
        work / "heave_deep",
        HEAVE + ["ends.top=[1200, -100]", "ends.bottom=[0, -655]"],
    )
    a, b = series(piercing), series(deep)
    y = node_elevations(piercing)
    elements = y.shape[1] - 1
    l0 = 1400.0 / elements
    top, below = y[:, -1], y[:, -2]
    dry_weight = RHO * G * OUTER_AREA * l0 * np.maximum(top, 0.0) / (top - below)
    extra = a["top_reaction_y"] - b["top_reaction_y"]
    last = a["time"] >= 180.0
    mean_ratio = extra[last].mean() / dry_weight[last].mean()
    worst = np.abs(extra - dry_weight)[last].max() / dry_weight[last].max()
    print(
        f"heave: mean extra top reaction {extra[last].mean():.1f} N, mean dry weight "
        f"{dry_weight[last].mean():.1f} N (ratio {mean_ratio:.4f}); largest difference "
        f"{100 * worst:.2f} % of the largest dry weight"
    )
    ok = abs(mean_ratio - 1.0) < 0.01 and worst < 0.01
    return ok, (a["time"], extra, dry_weight, top)


def wave_check(binary: Path, work: Path):
    out = run(
        binary,
        work / "wave",
        [
            "contents.model=none",
            "ends.top=[1200, 1]",
            "waves.stretching=wheeler",
            "waves.ramp=20",
            "simulation.duration=200",
            "simulation.output_interval=0.05",
        ],
    )
    s = series(out)
    t, reaction, eta = s["time"], s["top_reaction_y"], s["wave_elevation"]
    settled = t >= 100.0
    # Where the surface crosses the top node (1 m up): 1 - eta changes sign, at a time
    # interpolated linearly between the samples.
    h = 1.0 - eta
    k = np.where((np.sign(h[1:]) != np.sign(h[:-1])) & settled[1:])[0]
    crossings = t[k] + (t[k + 1] - t[k]) * h[k] / (h[k] - h[k + 1])
    # On each side of a crossing, a quadratic through the 0.4 s of samples there,
    # extrapolated to the crossing: a jump in the reaction shows as their difference.
    # (A kink does not: where the surface passes the top end the wet length stops
    # changing, so the reaction's rate changes there.)
    jumps, kinks = [], []
    for c in crossings:
        sides = []
        for side in (t < c) & (t >= c - 0.4), (t > c) & (t <= c + 0.4):
            fit = np.polyfit(t[side] - c, reaction[side], 2)
            sides.append((fit[2], fit[1]))
        jumps.append(abs(sides[0][0] - sides[1][0]))
        kinks.append(abs(sides[0][1] - sides[1][1]))
    span = np.ptp(reaction[settled])
    largest = max(jumps)
    print(
        f"wave: {len(crossings)} crossings of the top node in 100-200 s; largest jump of "
        f"the top reaction at one {largest:.1f} N ({100 * largest / span:.3f} % of its "
        f"range {span:.0f} N); its rate changes there by up to {max(kinks):.0f} N/s "
        f"(the wet length stops growing)"
    )
    ok = len(crossings) >= 10 and largest < 0.01 * span
    return ok, (t, reaction, eta, crossings)


def plot(path: Path, heave, wave) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no figure")
        return
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), constrained_layout=True)
    t, extra, dry, top = heave
    ax1.plot(t, extra / 1e3, label="extra top reaction (piercing - submerged)")
    ax1.plot(t, dry / 1e3, "--", label=r"$\rho_w g A_e\,l_{dry}$")
    ax1.set_xlabel("time, s")
    ax1.set_ylabel("kN")
    ax1.set_title("Top pin heaving +-4 m through the surface (60 s)")
    twin = ax1.twinx()
    twin.plot(t, top, color="0.7", lw=0.8)
    twin.set_ylabel("top pin elevation, m", color="0.5")
    ax1.legend(loc="upper left")
    t, reaction, eta, crossings = wave
    window = (t >= 150) & (t <= 200)
    ax2.plot(t[window], reaction[window] / 1e3, label="top reaction, vertical")
    for c in crossings[(crossings >= 150) & (crossings <= 200)]:
        ax2.axvline(c, color="0.8", lw=0.8)
    ax2.set_xlabel("time, s")
    ax2.set_ylabel("kN")
    ax2.set_title("Top pin 1 m above the mean level in the paper's wave (grey: surface crosses the top node)")
    twin = ax2.twinx()
    twin.plot(t[window], eta[window], color="0.6", lw=0.8)
    twin.set_ylabel("surface elevation at the top, m", color="0.5")
    fig.savefig(path, dpi=120)
    print(f"figure: {path}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--riserdyn", type=Path, default=BINARY)
    parser.add_argument("--work", type=Path, default=None)
    parser.add_argument("--plot", type=Path, default=None)
    args = parser.parse_args()
    work = args.work or Path(tempfile.mkdtemp(prefix="riserdyn-free-surface-"))
    work.mkdir(parents=True, exist_ok=True)
    heave_ok, heave = heave_check(args.riserdyn, work)
    wave_ok, wave = wave_check(args.riserdyn, work)
    plot(args.plot or work / "free_surface.png", heave, wave)
    ok = heave_ok and wave_ok
    print("free surface:", "all checks pass" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
