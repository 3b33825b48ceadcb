"""Fatigue (issue 14) against independent references: riserdyn's rainflow counting
gives the Python `rainflow` package's cycles (ASTM E1049-85) exactly, on random and on
adversarial signals; a run's fatigue.csv equals the damage computed here from its
fields.nc with that package and DNV-RP-C203's curve.

    pip install ./crates/riserdyn-py rainflow netCDF4 pytest
    cargo build --release -p riserdyn-cli
    pytest tests/python/test_fatigue.py
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

import riserdyn

rainflow = pytest.importorskip("rainflow")

REPO = Path(__file__).resolve().parents[2]
BINARY = REPO / "target" / "release" / "riserdyn"


def reference(series):
    return [(r, m, c) for r, m, c, _, _ in rainflow.extract_cycles(list(series))]


def signals():
    rng = np.random.default_rng(20261217)
    yield "gaussian noise", rng.normal(size=5000)
    yield "two sines", [math.sin(0.1 * k) + 0.3 * math.sin(1.7 * k) for k in range(3000)]
    yield "integers with repeats", rng.integers(-3, 4, size=3000).astype(float)
    yield "plateaus", np.repeat(rng.normal(size=400), rng.integers(1, 5, size=400))
    yield "random walk", np.cumsum(rng.normal(size=4000))
    yield "single cycle", [0.0, 1.0, -1.0, 0.0]
    yield "monotonic", np.linspace(-2.0, 5.0, 50)
    yield "constant", [3.0] * 20
    yield "two points", [1.0, 2.0]
    yield "one point", [1.0]
    yield "empty", []
    yield "flat then up", [1.0, 1.0, 1.0, 2.0, 2.0, 0.0, 0.0]
    yield "ties", [0.0, 2.0, 0.0, 2.0, 0.0, 2.0, 0.0]
    yield "growing", [(-1.0) ** k * k for k in range(60)]
    yield "shrinking", [(-1.0) ** k * (60 - k) for k in range(60)]


@pytest.mark.parametrize("name,series", list(signals()), ids=[n for n, _ in signals()])
def test_rainflow_equals_the_astm_reference(name, series):
    ours = riserdyn.rainflow_cycles([float(x) for x in series])
    assert ours == reference(series), name


def dnv_d_seawater_cp(range_mpa):
    """DNV-RP-C203 (2016) Table 2-2, curve D in seawater with cathodic protection."""
    if range_mpa <= 0:
        return math.inf
    log_n = 11.764 - 3.0 * math.log10(range_mpa)
    if log_n > 6.0:
        log_n = 15.606 - 5.0 * math.log10(range_mpa)
    return 10.0 ** log_n


def test_fatigue_csv_equals_the_damage_of_the_fields(tmp_path):
    netCDF4 = pytest.importorskip("netCDF4")
    scf, start = 1.3, 20.0
    out = tmp_path / "run"
    subprocess.run([str(BINARY), "run", "--quiet", "--out", str(out),
                    "--set", "simulation.duration=100",
                    "--set", "fatigue.curve=D-seawater-cp", "--set", f"fatigue.scf={scf}",
                    "--set", f"fatigue.start_time={start}"], check=True, capture_output=True)
    with netCDF4.Dataset(out / "fields.nc") as nc:
        t = nc["time"][:].data
        tension = nc["tension_wall"][:].data
        moment = nc["bending_moment"][:].data
    do, di = 0.396, 0.305
    area = math.pi / 4 * (do**2 - di**2)
    modulus = 2 * (math.pi / 64 * (do**4 - di**4)) / do
    thickness = ((do - di) / 2 / 0.025) ** 0.2
    counted = t >= start
    table = np.genfromtxt(out / "fatigue.csv", delimiter=",", names=True)
    assert len(table) == tension.shape[1]
    worst = 0.0
    for j in range(tension.shape[1]):
        m = 0.5 * (moment[counted, j] + moment[counted, j + 1])
        for sign, column in ((1.0, "damage_plus"), (-1.0, "damage_minus")):
            stress = scf * (tension[counted, j] / area + sign * m / modulus)
            damage = sum(c / dnv_d_seawater_cp(r * 1e-6 * thickness)
                         for r, _, c, _, _ in rainflow.extract_cycles(stress))
            assert table[column][j] == pytest.approx(damage, rel=1e-9, abs=1e-300), (j, column)
            worst = max(worst, damage)
    assert worst > 0
