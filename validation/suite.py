"""The validation cases' common driver: one case = a riserdyn case file plus a short
``compare.py`` that declares a :class:`Case` and calls :func:`main`.

A static case runs riserdyn in still water long enough for the start from the
continuous catenary to die out and averages the second half (riserdyn has no static
solver yet), and compares with MoorDyn's initial static equilibrium. A dynamic case
runs both codes over the case's duration and compares the histories after the
start-up transient.
"""

from __future__ import annotations

import argparse
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

import common
from common import MoorDynSettings


@dataclass
class Variant:
    """A diagnostic rerun of MoorDyn (and optionally riserdyn) with one effect changed,
    printed after the main comparison; its checks must pass."""

    name: str
    description: str
    moordyn: dict = field(default_factory=dict)  # MoorDynSettings overrides
    riserdyn_sets: list[str] = field(default_factory=list)


@dataclass
class Case:
    name: str
    kind: str  # "static" or "dynamic"
    file: Path
    description: str = ""
    transient: float = 100.0  # s discarded at the start (dynamic)
    quick: bool = False  # part of the --quick subset
    quick_duration: float = 60.0  # s, with --quick
    quick_transient: float = 30.0  # s, with --quick
    # verdicts expected to fail, with the reason (explained in README.md)
    expected_failures: dict[str, str] = field(default_factory=dict)
    variants: list[Variant] = field(default_factory=list)
    moordyn: dict = field(default_factory=dict)  # MoorDynSettings overrides


@dataclass
class Outcome:
    case: str
    passed: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    xfailed: list[str] = field(default_factory=list)  # expected failures
    xpassed: list[str] = field(default_factory=list)  # expected to fail, passed
    text: str = ""


def parser(description: str = "") -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--quick", action="store_true",
                   help="the short variant (CI): shorter dynamic runs")
    p.add_argument("--riserdyn", help="riserdyn binary (default $RISERDYN or "
                   "target/release/riserdyn)")
    p.add_argument("--keep", type=Path, help="keep every run's files under this folder")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="extra riserdyn override (MoorDyn follows the resolved case)")
    p.add_argument("--md-dt", type=float, help="MoorDyn's dtM, s")
    p.add_argument("--md-scheme", help="MoorDyn's tScheme")
    p.add_argument("--coupling-dt", type=float, help="interval between MoorDyn Step calls, s")
    p.add_argument("--no-variants", action="store_true", help="skip the diagnostic reruns")
    return p


def _settings(case: Case, args, extra: dict | None = None) -> MoorDynSettings:
    s = replace(MoorDynSettings(), **case.moordyn)
    if args.md_dt:
        s.dt = args.md_dt
    if args.md_scheme:
        s.scheme = args.md_scheme
    if args.coupling_dt:
        s.coupling_dt = args.coupling_dt
    if extra:
        s = replace(s, **extra)
    return s


def _record(out: Outcome, verdict: dict[str, bool], expected: dict[str, str], prefix=""):
    for k, ok in verdict.items():
        name = f"{out.case}{prefix}: {k}"
        if k in expected:
            (out.xpassed if ok else out.xfailed).append(name)
        else:
            (out.passed if ok else out.failed).append(name)


def _damping_note(case_dict: dict, log: Path) -> str:
    """MoorDyn's element damping from its log, next to riserdyn's."""
    r = case_dict["riser"]
    l0 = r["length"] / r["elements"]
    c_rd = 2 * r["damping_ratio"] * np.sqrt(r["axial_stiffness"] / l0 * r["mass_per_length"] * l0)
    m = re.search(r"damping set to \S+ Ns = (\S+) Ns", log.read_text(errors="replace")) \
        if log.exists() else None
    if not m:
        m = re.search(r"= ([0-9.e+-]+) Ns", log.read_text(errors="replace")) if log.exists() else None
    if not m:
        return f"  riserdyn element dashpot c = {c_rd:.6g} N s/m (MoorDyn's not found in its log)"
    ba = float(m.group(1))
    return (f"  element dashpot: riserdyn c = 2 xi sqrt(EA m') = {c_rd:.6g} N s/m; MoorDyn "
            f"BA = {ba:.6g} N s (log), BA / L0 = {ba / l0:.6g} N s/m")


def run_static(case: Case, args, binary, keep) -> Outcome:
    out = Outcome(case.name)
    wd = common.workdir(case.name, keep)
    cdict, rd = common.run_riserdyn(case.file, wd / "riserdyn", args.sets, binary, fields=True)
    t = rd.time
    w = t >= 0.5 * t[-1]
    xm, ym = rd.x[w].mean(axis=0), rd.y[w].mean(axis=0)
    rdv = {
        "top tension": rd.top_tension[w].mean(),
        "bottom tension": rd.bottom_tension[w].mean(),
        "top pin force |R|": np.linalg.norm(rd.top_force[w].mean(axis=0)),
        "bottom pin force |R|": np.linalg.norm(rd.bottom_force[w].mean(axis=0)),
    }
    s = _settings(case, args)
    md = common.moordyn_statics(cdict, s, wd / "moordyn")
    mdv = {
        "top tension": md["top"],
        "bottom tension": md["bottom"],
        "top pin force |R|": np.linalg.norm(md["top_force"]),
        "bottom pin force |R|": np.linalg.norm(md["bottom_force"]),
    }
    rdv["shape_diff"] = float(np.max(np.hypot(xm - md["x"], ym - md["y"])))
    rdv["y_min"], mdv["y_min"] = float(ym.min()), float(md["y"].min())
    table, res = common.static_table(rdv, mdv)
    std = rd.top_tension[w].std()
    start = cdict["simulation"].get("start", "catenary")
    lines = [
        f"== {case.name}: {case.description}",
        f"  riserdyn: still-water run of {t[-1]:.0f} s from the {start} start, mean of "
        f"{t[w][0]:.0f}-{t[-1]:.0f} s (residual oscillation of the top tension: "
        f"std {std / 1e3:.3f} kN); MoorDyn: its initial equilibrium (stationary solver, "
        f"threshIC {s.ic_thresh:g}, TmaxIC {s.ic_tmax:g} s)",
        table,
        _damping_note(cdict, wd / "moordyn" / "moordyn.log"),
        f"  MoorDyn's own top readings: GetLineFairTen {md['fairten'] / 1e3:.3f} kN, "
        f"|GetLineNodeTen(N)| {md['node_ten_top'] / 1e3:.3f} kN: the top segment's tension "
        f"(compared above), not the pin force ({mdv['top pin force |R|'] / 1e3:.3f} kN)",
    ]
    cat = None
    try:
        import json
        cat = json.loads((wd / "riserdyn" / "summary.json").read_text()).get("initial_catenary")
    except Exception:
        pass
    if cat:
        lines.append(
            f"  continuous elastic catenary (riserdyn's initial shape): top "
            f"{cat['top_tension_n'] / 1e3:.1f} kN, bottom {cat['bottom_tension_n'] / 1e3:.1f} kN, "
            f"laid {cat['laid_length_m']:.1f} m (the 80-element chords make both codes' "
            "discrete equilibria slightly lower)")
    out.text = "\n".join(lines)
    _record(out, res["verdict"], case.expected_failures)
    return out


def _step(dt) -> str:
    return f"{dt:.5f} s" if dt else "adaptive"


def run_dynamic(case: Case, args, binary, keep) -> Outcome:
    out = Outcome(case.name)
    wd = common.workdir(case.name, keep)
    sets = list(args.sets)
    transient = case.transient
    if args.quick:
        sets.append(f"simulation.duration={case.quick_duration}")
        transient = case.quick_transient
    cdict, rd = common.run_riserdyn(case.file, wd / "riserdyn", sets, binary)
    s = _settings(case, args)
    md = common.run_moordyn(cdict, s, wd / "moordyn")
    table, res = common.dynamic_table(rd, md, transient)
    lines = [
        f"== {case.name}: {case.description}",
        f"  riserdyn: {cdict['simulation']['integrator']}, step "
        f"{_step(rd.info.get('time_step_s'))}, "
        f"{cdict['simulation'].get('start', 'catenary')} start, {rd.wall_time:.2f} s wall; MoorDyn: "
        f"{s.scheme}, dtM {s.dt:g} s, Step every {md.info['coupling_dt']:g} s, "
        f"{md.wall_time:.2f} s wall; start-up transient discarded: first {transient:g} s",
        table,
    ]
    _record(out, res["verdict"], case.expected_failures)
    for k, why in case.expected_failures.items():
        lines.append(f"  expected failure '{k}': {why}")
    if not args.no_variants:
        for v in case.variants:
            vs = _settings(case, args, v.moordyn)
            if v.riserdyn_sets:
                cd2, rd2 = common.run_riserdyn(case.file, wd / f"riserdyn-{v.name}",
                                               sets + v.riserdyn_sets, binary)
            else:
                cd2, rd2 = cdict, rd
            md2 = common.run_moordyn(cd2, vs, wd / f"moordyn-{v.name}")
            t2, r2 = common.dynamic_table(rd2, md2, transient)
            lines += [f"  -- diagnostic '{v.name}': {v.description}", t2]
            _record(out, r2["verdict"], {}, prefix=f" [{v.name}]")
    out.text = "\n".join(lines)
    return out


def run_case(case: Case, args, binary=None, keep=None) -> Outcome:
    binary = binary or common.riserdyn_binary(args.riserdyn)
    keep = keep if keep is not None else args.keep
    if case.kind == "static":
        return run_static(case, args, binary, keep)
    return run_dynamic(case, args, binary, keep)


def summarize(outcomes: list[Outcome]) -> int:
    passed = sum(len(o.passed) for o in outcomes)
    failed = [f for o in outcomes for f in o.failed]
    xfailed = [f for o in outcomes for f in o.xfailed]
    xpassed = [f for o in outcomes for f in o.xpassed]
    print()
    for f in failed:
        print(f"FAILED {f}")
    for f in xfailed:
        print(f"expected failure (explained in validation/README.md): {f}")
    for f in xpassed:
        print(f"unexpectedly passed (update the case's expected_failures): {f}")
    print(f"({len(xfailed)} expected failures, {len(xpassed)} unexpected passes)")
    print(f"{passed} passed, {len(failed)} failed")
    return 1 if failed else 0


def main(case: Case, argv=None) -> int:
    args = parser(case.description).parse_args(argv)
    o = run_case(case, args)
    print(o.text, flush=True)
    return summarize([o])
