#!/usr/bin/env python3
"""The experiments behind validation/README.md's explanations of the differences.

    python validation/investigate.py [--only NAME] [--riserdyn PATH]

Each experiment runs one case with one effect changed, in BOTH codes (a riserdyn
--set; MoorDyn follows from riserdyn's resolved case) or in MoorDyn's input only, and
prints the top-tension comparison in one line: mean and range differences (% of
riserdyn's) and the RMS history difference (% of riserdyn's range). About 3 minutes.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import common  # noqa: E402
from common import MoorDynSettings  # noqa: E402

CASES = HERE / "cases"

# name, case, riserdyn overrides, MoorDyn settings, duration, window start, what it shows
EXPERIMENTS = [
    ("surge-1.5m", "surge_free", [], {}, 200, 100,
     "baseline: riser in tension everywhere"),
    ("surge-3m-slack", "surge_free", ["ends.top_motion.amplitude=[3.0,0.0]"], {}, 200, 100,
     "3 m surge: the lower riser goes into compression in riserdyn (a bar), "
     "MoorDyn's segments go slack (a cable: T = 0 in compression)"),
    ("heave-2m-slack", "heave_free", ["ends.top_motion.amplitude=[0.0,2.0]"], {}, 200, 100,
     "2 m heave: brief compression near the sag bend in riserdyn"),
    ("surge-md-dt-5e-4", "surge_free", [], {"dt": 5e-4, "coupling_dt": 0.005}, 200, 100,
     "MoorDyn dtM 0.0005 s (suite: 0.002): its time-step error is negligible"),
    ("surge-coupling-5ms", "surge_free", [], {"coupling_dt": 0.005}, 200, 100,
     "pin motion handed to MoorDyn every 0.005 s (suite: 0.02 s; MoorDyn moves a coupled "
     "point at constant velocity between Step calls)"),
    ("surge-rd-dopri-1e-9", "surge_free",
     ["simulation.integrator=dormand-prince", "simulation.rtol=1e-9", "simulation.atol=1e-9"],
     {}, 200, 100, "riserdyn converged (suite: RK4 at its default step)"),
    ("surge-no-bending", "surge_free", ["riser.bending_stiffness=0"], {}, 200, 100,
     "EI = 0 in both: the bending formulations' share of the residual"),
    ("surge-no-drag", "surge_free", ["riser.drag_coefficient=0"], {}, 200, 100,
     "Cd = 0 in both: without drag the 1.5 m surge drives the lower riser into "
     "compression, so the slack law differs again"),
    ("surge-0.5m-no-drag", "surge_free", ["riser.drag_coefficient=0",
                                          "ends.top_motion.amplitude=[0.5,0.0]"], {}, 200, 100,
     "Cd = 0 in both, 0.5 m surge"),
    ("still-no-drag", "wave_free", ["riser.drag_coefficient=0", "waves.height=0"], {}, 400, 200,
     "still water, Cd = 0 in both: riserdyn's start from the continuous catenary "
     "keeps oscillating (nothing damps the transverse modes), MoorDyn starts at rest "
     "in its equilibrium"),
    ("surge-no-added-mass", "surge_free", ["riser.added_mass_coefficient=0"], {}, 200, 100,
     "Ca = 0 in both: added-mass direction (node tangent vs element normals)"),
    ("surge-no-damping", "surge_free", ["riser.damping_ratio=0"], {}, 200, 100,
     "xi = 0 in both (MoorDyn BA = 0): the damping definitions' share"),
    ("wave", "wave_free", [], {}, 400, 200,
     "the paper's wave, as in the suite"),
    ("wave-no-axial-FK", "wave_free", [], {"tangential_wave_accel": False}, 400, 200,
     "MoorDyn fed only the water acceleration normal to its node tangent"),
    ("wave-no-inertia", "wave_free", ["riser.added_mass_coefficient=0"],
     {"tangential_wave_accel": False}, 400, 200,
     "...and Ca = 0 in both: the normal fluid inertia (1 + Ca) agrees too"),
    ("wave-no-drag", "wave_free", ["riser.drag_coefficient=0"],
     {"tangential_wave_accel": False}, 400, 200,
     "...and Cd = 0 in both: the residual is riserdyn's undamped start-up transient "
     "(see still-no-drag), not the drag formulation"),
    ("wave-coupling-2ms", "wave_free", [], {"tangential_wave_accel": False,
                                             "coupling_dt": 0.002}, 400, 200,
     "wave kinematics set every 0.002 s (suite: every 0.02 s, at mid-step)"),
    ("wave-window-100s", "wave_free", [], {"tangential_wave_accel": False}, 400, 100,
     "the no-axial-FK comparison from 100 s: riserdyn's start-up transient shows"),
    ("wave-seabed-no-axial-FK", "wave_seabed", [], {"tangential_wave_accel": False}, 400, 200,
     "on the seabed, MoorDyn without the axial Froude-Krylov force"),
]


def one_line(rd, md, t0):
    w = common.window(rd, t0)
    a, b = rd.top_tension[w], md.top_tension[common.window(md, t0)]
    rng = np.ptp(a)
    return (100 * (b.mean() - a.mean()) / a.mean(), 100 * (np.ptp(b) - rng) / rng,
            100 * np.sqrt(np.mean((a - b) ** 2)) / rng, a.min() / 1e3, rng / 1e3)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--only", action="append", default=[])
    p.add_argument("--riserdyn")
    args = p.parse_args(argv)
    binary = common.riserdyn_binary(args.riserdyn)
    print(f"{'experiment':<26}{'mean %':>8}{'range %':>9}{'RMS %':>8}{'min kN':>8}"
          f"{'range kN':>9}  what it shows")
    for name, case, sets, md_over, dur, t0, what in EXPERIMENTS:
        if args.only and name not in args.only:
            continue
        wd = Path(tempfile.mkdtemp(prefix=f"riserdyn-inv-{name}-"))
        cdict, rd = common.run_riserdyn(CASES / case / "case.toml", wd / "rd",
                                        sets + [f"simulation.duration={dur}"], binary,
                                        fields=True)
        s = MoorDynSettings(**md_over)
        md = common.run_moordyn(cdict, s, wd / "md")
        dm, dr, rms, tmin, rng = one_line(rd, md, t0)
        # riserdyn's least element tension over the window (compression < 0)
        import netCDF4

        with netCDF4.Dataset(wd / "rd" / "fields.nc") as nc:
            te = np.array(nc["tension_effective"][:])
        least = te[rd.time >= t0].min() / 1e3
        print(f"{name:<26}{dm:>+8.2f}{dr:>+9.2f}{rms:>8.2f}{tmin:>8.1f}{rng:>9.1f}  {what}"
              f" [window {t0}-{dur} s; riserdyn's least element tension {least:.1f} kN]",
              flush=True)
    print("mean, range: MoorDyn minus riserdyn, % of riserdyn's; RMS: of the top-tension "
          "difference, % of riserdyn's range; min, range: riserdyn's top tension")
    return 0


if __name__ == "__main__":
    sys.exit(main())
