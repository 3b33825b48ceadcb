"""Shared machinery of the riserdyn-vs-MoorDyn validation suite (project issue 5).

riserdyn is run through its command line; MoorDyn v2 (PyPI ``moordyn``) through its
Python API on an input file written here from riserdyn's *resolved* case (the
``case`` of ``summary.json``, every default filled in), so that the two models are
built from the same numbers. The parameter mapping is in README.md and in
:func:`moordyn_input`.

Conventions: riserdyn's plane is (x, y), y up from the mean water level; MoorDyn's
space is (x, y, z), z up; riserdyn's y is MoorDyn's z and MoorDyn's y is 0.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
VALIDATION = Path(__file__).resolve().parent
DEFAULT_RISERDYN = REPO / "target" / "release" / "riserdyn"

# Targets of issue 5.
STATIC_TOL = 0.001  # 0.1 %
DYN_MEAN_TOL = 0.02  # 2 %
DYN_RANGE_TOL = 0.02  # 2 %
DYN_RMS_TOL = 0.03  # 3 % of the range


# --------------------------------------------------------------------------- riserdyn


def riserdyn_binary(explicit: str | None = None) -> Path:
    """The riserdyn executable: --riserdyn, $RISERDYN, or target/release/riserdyn."""
    path = Path(explicit or os.environ.get("RISERDYN") or DEFAULT_RISERDYN)
    if not path.exists():
        sys.exit(
            f"riserdyn binary not found at {path}: build it with "
            "`cargo build --release -p riserdyn-cli` (or pass --riserdyn PATH)"
        )
    return path


@dataclass
class Results:
    """Time histories of one code, SI units, sampled at the same output times."""

    code: str
    time: np.ndarray
    top_tension: np.ndarray  # effective tension of the top element, N
    bottom_tension: np.ndarray  # effective tension of the bottom element, N
    top_force: np.ndarray  # force of the top pin on the riser, (n, 2), N
    bottom_force: np.ndarray  # force of the bottom pin on the riser, (n, 2), N
    wall_time: float  # s, the simulation proper
    x: np.ndarray | None = None  # node positions (n, N+1), m, if read
    y: np.ndarray | None = None
    info: dict = field(default_factory=dict)


def run_riserdyn(
    case: Path,
    out: Path,
    sets: list[str] = (),
    binary: Path | None = None,
    fields: bool = False,
) -> tuple[dict, Results]:
    """Runs ``riserdyn run CASE --out OUT --quiet --set ...``; returns the resolved
    case and the results."""
    binary = binary or riserdyn_binary()
    cmd = [str(binary), "run", str(case), "--out", str(out), "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(
            f"riserdyn failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr}"
        )
    summary = json.loads((out / "summary.json").read_text())
    d = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    res = Results(
        code="riserdyn",
        time=d["time"],
        top_tension=d["top_tension_effective"],
        bottom_tension=d["bottom_tension_effective"],
        top_force=np.column_stack([d["top_reaction_x"], d["top_reaction_y"]]),
        bottom_force=np.column_stack([d["bottom_reaction_x"], d["bottom_reaction_y"]]),
        wall_time=float(summary["wall_time_s"]),
        info={
            "steps": summary.get("steps"),
            "force_evaluations": summary.get("force_evaluations"),
            "time_step_s": summary.get("time_step_s"),
            "command": " ".join(cmd),
        },
    )
    if fields:
        import netCDF4

        with netCDF4.Dataset(out / "fields.nc") as nc:
            res.x = np.array(nc["x"][:])
            res.y = np.array(nc["y"][:])
    return summary["case"], res


# ----------------------------------------------------------- kinematics (riserdyn's)


def ramp_factor(t: float, ramp: float) -> tuple[float, float, float]:
    """riserdyn's (1 - cos)/2 build-up and its first two derivatives."""
    if ramp <= 0.0 or t >= ramp:
        return 1.0, 0.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    w = math.pi / ramp
    return 0.5 * (1 - math.cos(w * t)), 0.5 * w * math.sin(w * t), 0.5 * w * w * math.cos(w * t)


class PinPath:
    """riserdyn's prescribed pin path r0 + ramp(t) A sin(2 pi t / T + phase)."""

    def __init__(self, mean, motion: dict | None):
        self.mean = np.asarray(mean, float)
        self.motion = motion

    def at(self, t: float):
        """Position, velocity, acceleration (each a 2-vector)."""
        if not self.motion:
            z = np.zeros(2)
            return self.mean.copy(), z, z
        m = self.motion
        a = np.asarray(m["amplitude"], float)
        w = 2 * math.pi / m["period"]
        r, dr, ddr = ramp_factor(t, m.get("ramp", m["period"]))
        s, c = math.sin(w * t + m.get("phase", 0.0)), math.cos(w * t + m.get("phase", 0.0))
        return (
            self.mean + a * (r * s),
            a * (dr * s + r * w * c),
            a * (ddr * s + 2 * dr * w * c - r * w * w * s),
        )


class AiryWave:
    """riserdyn's regular Airy wave (environment/waves.rs), vectorised over points."""

    def __init__(self, waves: dict, gravity: float, depth: float):
        self.a = 0.5 * waves["height"]
        self.w = 2 * math.pi / waves["period"]
        self.phase = waves.get("phase", 0.0)
        self.ramp = waves.get("ramp", 0.0)
        if waves.get("theory", "deep") == "deep":
            self.k = self.w**2 / gravity
            self.depth = None
        else:
            k = max(self.w**2 / gravity, self.w / math.sqrt(gravity * depth))
            for _ in range(100):
                th = math.tanh(k * depth)
                f = gravity * k * th - self.w**2
                dk = f / (gravity * th + gravity * k * depth * (1 - th * th))
                k -= dk
                if abs(dk) <= 1e-15 * k:
                    break
            self.k, self.depth = k, depth

    def kinematics(self, x: np.ndarray, y: np.ndarray, t: float):
        """Velocity (ux, uy) and acceleration (ax, ay) at points (x, y) and time t."""
        k = self.k
        if self.depth is None:
            fx = fy = np.exp(k * y)
        else:
            e_up = np.exp(k * y)
            e_dn = np.exp(-k * (y + 2 * self.depth))
            den = 1 - math.exp(-2 * k * self.depth)
            fx, fy = (e_up + e_dn) / den, (e_up - e_dn) / den
        theta = k * x - self.w * t + self.phase
        c, s = np.cos(theta), np.sin(theta)
        aw = self.a * self.w
        r, dr, _ = ramp_factor(t, self.ramp)
        ux, uy = aw * fx * c, aw * fy * s
        ax, ay = aw * self.w * fx * s, -aw * self.w * fy * c
        return (ux * r, uy * r), (ax * r + ux * dr, ay * r + uy * dr)


def wave_of(case: dict) -> AiryWave | None:
    w = case.get("waves")
    if not w or w.get("height", 0.0) <= 0.0:
        return None
    return AiryWave(w, case["sea"]["gravity"], case["sea"]["depth"])


# ------------------------------------------------------------------------- MoorDyn

# MoorDyn water depth when riserdyn has no seabed: far below anything the riser reaches.
NO_SEABED_DEPTH = 10000.0


@dataclass
class MoorDynSettings:
    """How MoorDyn is run (not the physics, which comes from the case)."""

    dt: float = 0.002  # internal step dtM, s
    scheme: str = "rk4"  # tScheme
    coupling_dt: float = 0.02  # interval between Step calls (pin motion, wave input), s
    ic_tmax: float = 300.0  # TmaxIC, s
    ic_thresh: float = 1e-6  # threshIC
    tangential_wave_accel: bool = True  # False: feed only the normal part (diagnostic)
    # True: MoorDyn computes the regular wave itself at every node and evaluation
    # (WaveKin 7, wave_frequencies.txt) instead of being fed riserdyn's kinematics once
    # per Step call (WaveKin 1). Its own waves are always stretched to the surface as
    # riserdyn's `wheeler` over MoorDyn's water depth and have no build-up, so the case
    # must say so (moordyn_own_wave_file checks).
    own_waves: bool = False


def moordyn_input(case: dict, s: MoorDynSettings) -> str:
    """The MoorDyn v2 input file equivalent to riserdyn's resolved ``case``.

    Mapping (README.md has the table):
    * Diam = outer diameter D_e (MoorDyn uses it for buoyancy, drag and added mass,
      as riserdyn uses D_e and A_e); Mass/m = structural mass per length (no contents);
    * EA = axial stiffness; EI = bending stiffness;
    * BA/-zeta = -2 * damping_ratio (damping = "element-ratio"): MoorDyn's damping
      ratio zeta gives the element dashpot c = zeta * sqrt(EA * m') (its BA = zeta * l0
      * sqrt(EA m') in N s, on the strain rate), riserdyn's c = 2 xi sqrt(k m) =
      2 xi sqrt(EA m') with k = EA / L0 and m = m' L0; BA = axial_damping (c_a, N s)
      for damping = "material", BA = rayleigh_stiffness * EA for "rayleigh"
      (docs/model.md, "Structural damping");
    * the mesh: riser.elements equal segments (MoorDyn's NumSegs; riser.sections has
      no MoorDyn equivalent here);
    * Cd = drag_coefficient, Ca = added_mass_coefficient (normal); CdAx = CaAx = 0;
    * seabed: WtrDpth = seabed depth, kBot = normal_stiffness (N/m^3 = Pa/m), cBot =
      normal_damping, FrictionCoefficient = friction_coefficient (the suite's cases use
      0: MoorDyn-C's friction law differs, see README); no seabed: WtrDpth far below;
    * rho = sea density, g = gravity;
    * bottom pin: a Fixed point, or Coupled if it moves; top pin: a Coupled point.
    """
    r = case["riser"]
    if "elements" not in r:
        raise ValueError("the MoorDyn comparison needs riser.elements equal segments")
    damping = r.get("damping", "element-ratio")
    ba = {
        "element-ratio": lambda: -2.0 * r["damping_ratio"],
        "material": lambda: r["axial_damping"],
        "rayleigh": lambda: r["rayleigh_stiffness"] * r["axial_stiffness"],
    }[damping]()
    if case.get("contents", {}).get("model", "none") != "none":
        raise ValueError("the MoorDyn comparison is for the riser without contents")
    if abs(r.get("poisson_ratio", 0.5) - 0.5) > 1e-12:
        raise ValueError("MoorDyn's tension is EA strain: riserdyn needs poisson_ratio 0.5")
    bed = case.get("seabed")
    depth = moordyn_depth(case)
    if bed:
        kbot, cbot, mu = (
            bed["normal_stiffness"],
            bed["normal_damping"],
            bed["friction_coefficient"],
        )
    else:
        kbot, cbot, mu = 0.0, 0.0, 0.0
    ends = case["ends"]
    bx, by = ends["bottom"]
    tx, ty = ends["top"]
    bottom_type = "Coupled" if ends.get("bottom_motion") else "Fixed"
    wavekin = (7 if s.own_waves else 1) if wave_of(case) else 0
    return f"""--------------------- MoorDyn Input File ------------------------------------
riserdyn validation: {case.get('name', 'case')} (written by validation/common.py)
---------------------- LINE TYPES ----------------------------------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
riser  {r['outer_diameter']!r}  {r['mass_per_length']!r}  {r['axial_stiffness']!r}  {ba!r}  {r['bending_stiffness']!r}  {r['drag_coefficient']!r}  {r['added_mass_coefficient']!r}  0.0  0.0
---------------------- POINTS ---------------------------------------
ID   Attachment  X       Y     Z      Mass   Volume  CdA    Ca
(#)   (word/ID) (m)     (m)   (m)    (kg)   (m^3)   (m^2)  (-)
1  {bottom_type}  {bx!r}  0.0  {by!r}  0  0  0  0
2  Coupled  {tx!r}  0.0  {ty!r}  0  0  0  0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (ID)     (ID)      (m)       (-)      (-)
1  riser  1  2  {r['length']!r}  {r['elements']}  -
---------------------- OPTIONS -----------------------------------------
0  writeLog
{s.dt!r}  dtM
{s.scheme}  tScheme
{case['sea']['gravity']!r}  g
{case['sea']['density']!r}  rho
{depth!r}  WtrDpth
{kbot!r}  kBot
{cbot!r}  cBot
{mu!r}  FrictionCoefficient
{wavekin}  WaveKin
0  Currents
1.0  dtIC
{s.ic_tmax!r}  TmaxIC
{s.ic_thresh!r}  threshIC
---------------------- OUTPUTS -----------------------------------------
------------------------- need this line -------------------------------------
"""


def moordyn_depth(case: dict) -> float:
    """MoorDyn's WtrDpth for the case: the seabed's depth, or far below the riser."""
    bed = case.get("seabed")
    return bed["depth"] if bed else NO_SEABED_DEPTH


def moordyn_own_wave_file(case: dict) -> str:
    """wave_frequencies.txt of the case's regular wave for MoorDyn's WaveKin 7.

    MoorDyn's elevation is sum A_j sin(w_j t - k_j x + p_j) (waves/SpectrumKin.cpp),
    riserdyn's a cos(k x - w t + phi) = a sin(w t - k x - phi + pi/2): one component
    of complex amplitude a exp(i (pi/2 - phi)), after the zero-frequency line MoorDyn
    requires. Its kinematics are stretched as riserdyn's `wheeler` over WtrDpth and
    start at full height, so the case must use stretching "wheeler", sea.depth equal to
    moordyn_depth(case) and no ramp; the wave number follows from its dispersion
    relation at that depth, which a deep-water case equals."""
    w = case["waves"]
    checks = {
        "waves.stretching": (w.get("stretching"), "wheeler"),
        "waves.ramp": (w.get("ramp", 0.0), 0.0),
        "sea.depth": (case["sea"]["depth"], moordyn_depth(case)),
    }
    for key, (value, needed) in checks.items():
        if value != needed:
            raise ValueError(f"MoorDyn's own waves need {key} = {needed!r}, not {value!r}")
    a, omega = 0.5 * w["height"], 2 * math.pi / w["period"]
    p = 0.5 * math.pi - w.get("phase", 0.0)
    return f"0.0 0.0 0.0\n{omega!r} {a * math.cos(p)!r} {a * math.sin(p)!r}\n"


@contextmanager
def quiet_stdout(log_path: Path):
    """Sends the C library's stdout (fd 1) to a log file for the duration."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(log_path, "ab") as log:
        os.dup2(log.fileno(), 1)
        try:
            yield
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)


class MoorDynRiser:
    """A MoorDyn system of the riser, initialised to its static equilibrium."""

    def __init__(self, case: dict, settings: MoorDynSettings, workdir: Path):
        import moordyn

        self.md = moordyn
        self.case, self.s = case, settings
        workdir.mkdir(parents=True, exist_ok=True)
        self.workdir = workdir
        self.file = workdir / "riser.dat"
        self.file.write_text(moordyn_input(case, settings))
        own_waves = settings.own_waves and wave_of(case) is not None
        if own_waves:
            (workdir / "wave_frequencies.txt").write_text(moordyn_own_wave_file(case))
        self.log = workdir / "moordyn.log"
        ends = case["ends"]
        self.top = PinPath(ends["top"], ends.get("top_motion"))
        self.bottom = PinPath(ends["bottom"], ends.get("bottom_motion"))
        self.bottom_coupled = bool(ends.get("bottom_motion"))
        # the wave this driver feeds MoorDyn (None when MoorDyn computes its own)
        self.wave = None if own_waves else wave_of(case)
        self.n = case["riser"]["elements"]
        self.l0 = case["riser"]["length"] / self.n
        self.ea = case["riser"]["axial_stiffness"]
        t0 = time.perf_counter()
        with quiet_stdout(self.log):
            self.sys = moordyn.Create(str(self.file))
            # Messages (the damping it set, the IC solver's residual) to the log
            # during the set-up, errors only while stepping.
            moordyn.SetVerbosity(self.sys, moordyn.LEVEL_MSG)
            x, v = self._coupled(0.0, 0.0)
            err = moordyn.Init(self.sys, x, v)
            moordyn.SetVerbosity(self.sys, moordyn.LEVEL_ERR)
        if err != 0:
            raise RuntimeError(f"MoorDyn Init failed ({err}); see {self.log}")
        self.init_time = time.perf_counter() - t0
        self.line = moordyn.GetLine(self.sys, 1)
        if self.wave is not None:
            with quiet_stdout(self.log):
                moordyn.ExternalWaveKinInit(self.sys)

    def _coupled(self, t: float, h: float):
        """Coupled DOFs for the step [t, t + h]: the positions at t and the mean
        velocity over the step, so that MoorDyn's linear extrapolation r(t) + v tau
        reaches the exact position at t + h."""
        pins = ([self.bottom] if self.bottom_coupled else []) + [self.top]
        x, v = [], []
        for p in pins:
            r0, v0, _ = p.at(t)
            if h > 0:
                r1, _, _ = p.at(t + h)
                v0 = (r1 - r0) / h
            x += [r0[0], 0.0, r0[1]]
            v += [v0[0], 0.0, v0[1]]
        return x, v

    def positions(self) -> np.ndarray:
        """Node positions (N+1, 3)."""
        return np.array([self.md.GetLineNodePos(self.line, i) for i in range(self.n + 1)])

    def end_tensions(self) -> tuple[float, float]:
        """EA strain of the bottom and top segments (MoorDyn's segment tension T,
        zero in compression), from the current node positions."""
        g = self.md.GetLineNodePos
        r0, r1 = np.array(g(self.line, 0)), np.array(g(self.line, 1))
        rn1, rn = np.array(g(self.line, self.n - 1)), np.array(g(self.line, self.n))
        lb, lt = np.linalg.norm(r1 - r0), np.linalg.norm(rn - rn1)
        return (
            max(self.ea * (lb / self.l0 - 1), 0.0),
            max(self.ea * (lt / self.l0 - 1), 0.0),
        )

    def pin_forces(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Forces of the pins on the riser, riserdyn's definition R = M a_pin - F with F
        the net load MoorDyn computed on the end node (its last evaluation) and M the
        end node's mass matrix."""
        out = []
        for i, pin in ((0, self.bottom), (self.n, self.top)):
            f = np.array(self.md.GetLineNodeForce(self.line, i))
            _, _, a = pin.at(t)
            m = np.array(self.md.GetLineNodeM(self.line, i)).reshape(3, 3)
            a3 = np.array([a[0], 0.0, a[1]])
            r = m @ a3 - f
            out.append(np.array([r[0], r[2]]))
        return out[0], out[1]

    def _set_waves(self, t: float, h: float):
        """External wave kinematics at the nodes' current positions, evaluated at the
        middle of the coming step (MoorDyn holds them constant until set again)."""
        md = self.md
        c = np.array(md.ExternalWaveKinGetCoordinates(self.sys))
        if not np.all(np.isfinite(c)) or np.abs(c).max() > 1e6:
            # a blown-up state: stop before MoorDyn throws where nothing catches it
            raise FloatingPointError("MoorDyn's node positions are not finite")
        (ux, uy), (ax, ay) = self.wave.kinematics(c[:, 0], c[:, 2], t + 0.5 * h)
        zeros = np.zeros_like(ux)
        u = np.column_stack([ux, zeros, uy])
        a = np.column_stack([ax, zeros, ay])
        if not self.s.tangential_wave_accel:
            # Remove the component along MoorDyn's node tangent (diagnostic: MoorDyn
            # applies rho V (1 + CaAx) a_t along the line, riserdyn nothing).
            r = c[: self.n + 1]
            q = np.empty_like(r)
            q[1:-1] = r[2:] - r[:-2]
            q[0], q[-1] = r[1] - r[0], r[-1] - r[-2]
            q /= np.linalg.norm(q, axis=1)[:, None]
            a[: self.n + 1] -= np.sum(a[: self.n + 1] * q, axis=1)[:, None] * q
        md.ExternalWaveKinSet(self.sys, u.tolist(), a.tolist(), t)

    def run(self, duration: float, output_interval: float) -> Results:
        md, s = self.md, self.s
        per_out = max(1, round(output_interval / s.coupling_dt))
        h = output_interval / per_out
        n_out = int(round(duration / output_interval))
        times = np.arange(n_out + 1) * output_interval
        top_t = np.empty(n_out + 1)
        bot_t = np.empty(n_out + 1)
        top_f = np.empty((n_out + 1, 2))
        bot_f = np.empty((n_out + 1, 2))
        bot_t[0], top_t[0] = self.end_tensions()
        bot_f[0], top_f[0] = self.pin_forces(0.0)
        t = 0.0
        kin_time = 0.0
        t0 = time.perf_counter()
        with quiet_stdout(self.log):
            for k in range(1, n_out + 1):
                for j in range(per_out):
                    tk = (k - 1) * output_interval + j * h
                    if self.wave is not None:
                        tw = time.perf_counter()
                        self._set_waves(tk, h)
                        kin_time += time.perf_counter() - tw
                    x, v = self._coupled(tk, h)
                    md.Step(self.sys, x, v, tk, h)
                t = k * output_interval
                bot_t[k], top_t[k] = self.end_tensions()
                bot_f[k], top_f[k] = self.pin_forces(t)
        wall = time.perf_counter() - t0
        return Results(
            code="MoorDyn",
            time=times,
            top_tension=top_t,
            bottom_tension=bot_t,
            top_force=top_f,
            bottom_force=bot_f,
            wall_time=wall,
            info={
                "init_time_s": self.init_time,
                "wave_input_time_s": kin_time,
                "dt": s.dt,
                "scheme": s.scheme,
                "coupling_dt": h,
            },
        )

    def close(self):
        with quiet_stdout(self.log):
            self.md.Close(self.sys)


def run_moordyn(case: dict, settings: MoorDynSettings, workdir: Path,
                duration: float | None = None) -> Results:
    sim = case["simulation"]
    m = MoorDynRiser(case, settings, workdir)
    try:
        return m.run(duration or sim["duration"], sim["output_interval"])
    finally:
        m.close()


def moordyn_statics(case: dict, settings: MoorDynSettings, workdir: Path) -> dict:
    """MoorDyn's initial (static) equilibrium: end tensions, pin forces, shape."""
    m = MoorDynRiser(case, settings, workdir)
    try:
        b, t = m.end_tensions()
        fb, ft = m.pin_forces(0.0)
        r = m.positions()
        fair = float(m.md.GetLineFairTen(m.line))
        node_ten = np.linalg.norm(m.md.GetLineNodeTen(m.line, m.n))
        return {"bottom": b, "top": t, "bottom_force": fb, "top_force": ft,
                "fairten": fair, "node_ten_top": float(node_ten),
                "x": r[:, 0], "y": r[:, 2], "init_time_s": m.init_time}
    finally:
        m.close()


# ---------------------------------------------------------------------- comparison


def window(res: Results, t0: float, t1: float | None = None):
    t1 = res.time[-1] if t1 is None else t1
    return (res.time >= t0 - 1e-9) & (res.time <= t1 + 1e-9)


def stats(v: np.ndarray) -> dict:
    return {"mean": float(np.mean(v)), "min": float(np.min(v)), "max": float(np.max(v)),
            "range": float(np.ptp(v))}


def _kn(x: float) -> str:
    return f"{x / 1e3:10.2f}"


def _pct(d: float, ref: float) -> str:
    return f"{100 * d / ref:+8.2f}%" if ref != 0 else "      n/a"


def dynamic_table(rd: Results, md: Results, t0: float, t1: float | None = None) -> tuple[str, dict]:
    """The comparison table (kN) over [t0, t1] and the checked numbers."""
    wr, wm = window(rd, t0, t1), window(md, t0, t1)
    if not np.allclose(rd.time[wr], md.time[wm], atol=1e-6):
        raise ValueError("the two codes' output times differ")
    series = {
        "top tension": (rd.top_tension[wr], md.top_tension[wm]),
        "bottom tension": (rd.bottom_tension[wr], md.bottom_tension[wm]),
        "top pin force |R|": (np.linalg.norm(rd.top_force[wr], axis=1),
                              np.linalg.norm(md.top_force[wm], axis=1)),
        "bottom pin force |R|": (np.linalg.norm(rd.bottom_force[wr], axis=1),
                                 np.linalg.norm(md.bottom_force[wm], axis=1)),
    }
    lines = [
        f"  window {rd.time[wr][0]:.1f}-{rd.time[wr][-1]:.1f} s (kN; diff = MoorDyn - riserdyn,"
        " % of riserdyn's value)",
        f"  {'quantity':<22}{'code':<10}{'mean':>10}{'min':>10}{'max':>10}{'range':>10}"
        f"{'RMS diff':>10}",
    ]
    checks = {}
    for name, (a, b) in series.items():
        sa, sb = stats(a), stats(b)
        rms = float(np.sqrt(np.mean((a - b) ** 2)))
        lines.append(f"  {name:<22}{'riserdyn':<10}" + "".join(_kn(sa[k]) for k in sa))
        lines.append(f"  {'':<22}{'MoorDyn':<10}" + "".join(_kn(sb[k]) for k in sb)
                     + _kn(rms))
        lines.append(f"  {'':<22}{'diff':<10}" + "".join(_kn(sb[k] - sa[k]) for k in sa))
        lines.append(f"  {'':<22}{'diff %':<10}"
                     + "".join(f"{_pct(sb[k] - sa[k], sa[k]):>10}" for k in sa)
                     + f"{_pct(rms, sa['range']):>10}")
        checks[name] = {"rd": sa, "md": sb, "rms": rms,
                        "rms_rel": rms / sa["range"] if sa["range"] else float("nan")}
    c = checks["top tension"]
    verdict = {
        "top tension mean within 2 %": abs(c["md"]["mean"] - c["rd"]["mean"])
        <= DYN_MEAN_TOL * abs(c["rd"]["mean"]),
        "top tension range within 2 %": abs(c["md"]["range"] - c["rd"]["range"])
        <= DYN_RANGE_TOL * c["rd"]["range"],
        "top tension RMS difference under 3 % of range": c["rms_rel"] <= DYN_RMS_TOL,
    }
    lines.append(
        f"  top-tension RMS difference: {c['rms'] / 1e3:.2f} kN = "
        f"{100 * c['rms_rel']:.2f} % of riserdyn's range"
    )
    for k, ok in verdict.items():
        lines.append(f"  [{'PASS' if ok else 'FAIL'}] {k}")
    return "\n".join(lines), {"checks": checks, "verdict": verdict}


def static_table(rd: dict, md: dict) -> tuple[str, dict]:
    lines = [
        "  static equilibrium (kN; diff = MoorDyn - riserdyn)",
        f"  {'quantity':<22}{'riserdyn':>12}{'MoorDyn':>12}{'diff':>10}{'diff %':>10}",
    ]
    verdict = {}
    for name in ("top tension", "bottom tension", "top pin force |R|", "bottom pin force |R|"):
        a, b = rd[name], md[name]
        lines.append(f"  {name:<22}{a / 1e3:12.3f}{b / 1e3:12.3f}{(b - a) / 1e3:10.3f}"
                     f"{100 * (b - a) / a:+9.3f}%")
        verdict[f"{name} within 0.1 %"] = abs(b - a) <= STATIC_TOL * abs(a)
    lines.append(f"  largest node position difference: {rd['shape_diff']:.3f} m"
                 f" (lowest point: riserdyn {rd['y_min']:.2f} m, MoorDyn {md['y_min']:.2f} m)")
    for k, ok in verdict.items():
        lines.append(f"  [{'PASS' if ok else 'FAIL'}] {k}")
    return "\n".join(lines), {"verdict": verdict}


def workdir(name: str, keep: Path | None = None) -> Path:
    if keep is not None:
        d = keep / name
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
        return d
    return Path(tempfile.mkdtemp(prefix=f"riserdyn-val-{name}-"))
