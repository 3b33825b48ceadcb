"""The Python package against the command (issue 13): the same case gives the same
numbers bit for bit; bad input raises CaseError with key, value and line; Ctrl-C stops
a run cleanly; the GIL is released while Rust runs; the stubs cover the package.

    pip install ./crates/riserdyn-py netCDF4 xarray pandas pytest
    cargo build --release -p riserdyn-cli
    pytest tests/python
"""

from __future__ import annotations

import ast
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import riserdyn

REPO = Path(__file__).resolve().parents[2]
BINARY = REPO / "target" / "release" / "riserdyn"


def cli_run(tmp_path: Path, sets: list[str]) -> Path:
    out = tmp_path / "cli"
    args = [str(BINARY), "run", "--quiet", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    return out


SHORT = ["simulation.duration=40"]


def test_run_equals_the_command_bit_for_bit(tmp_path):
    netCDF4 = pytest.importorskip("netCDF4")
    for sets in (SHORT, SHORT + ["waves.kind=jonswap", "waves.significant_height=6",
                                 "waves.peak_period=10", "contents.model=none"]):
        out = cli_run(tmp_path, sets)
        changes = {}
        for s in sets:
            key, value = s.split("=", 1)
            try:
                changes[key] = float(value)
            except ValueError:
                changes[key] = value
        case = riserdyn.Case.default()
        case.update(changes)
        r = riserdyn.run(case)
        assert r.status == "completed"
        csv = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
        assert list(csv.dtype.names) == list(r.timeseries)
        for name in csv.dtype.names:
            assert np.array_equal(csv[name], r.timeseries[name]), name
        with netCDF4.Dataset(out / "fields.nc") as nc:
            ds = r.fields
            assert set(ds.data_vars) == set(nc.variables) - {
                "time", "arc_length_node", "arc_length_element"}
            for name in ds.data_vars:
                v = nc.variables[name]
                assert np.array_equal(np.asarray(v[:]), ds[name].values), name
                assert ds[name].dims == v.dimensions
                assert ds[name].attrs["units"] == v.units
                assert ds[name].attrs["long_name"] == v.long_name
            for c in ("arc_length_node", "arc_length_element", "time"):
                assert np.array_equal(np.asarray(nc.variables[c][:]), ds[c].values), c


def test_the_default_case_s_last_top_tension(tmp_path):
    out = cli_run(tmp_path, [])
    last = float((out / "timeseries.csv").read_text().splitlines()[-1].split(",")[1])
    r = riserdyn.run(riserdyn.Case.default())
    assert r.timeseries["top_tension_effective"][-1] == last
    assert r.fatigue is None and len(r.extremes["moment_max"]) == 80
    df = pytest.importorskip("pandas") and r.dataframe()
    assert df.index.name == "time" and df["top_tension_effective"].iloc[-1] == last


def test_bad_input_raises_case_error_with_key_value_and_line():
    case = riserdyn.Case.default()
    before = case.to_toml()
    with pytest.raises(riserdyn.CaseError) as e:
        case.set("waves.height", -1.5)
    assert case.to_toml() == before  # left as it was
    assert e.value.key == "waves.height" and e.value.value == "-1.5"
    assert e.value.line is None  # set by an override, not in the text
    assert "waves.height" in str(e.value)
    text = riserdyn.Case.default().to_toml().replace("period = 10.0", "period = -10.0", 1)
    with pytest.raises(riserdyn.CaseError) as e:
        riserdyn.Case.from_toml(text)
    lines = text.splitlines()
    expected = next(i for i, l in enumerate(lines, 1) if l.startswith("period = -10.0"))
    assert (e.value.key, e.value.value, e.value.line) == ("waves.period", "-10", expected)
    with pytest.raises(riserdyn.CaseError) as e:
        riserdyn.Case.default().set("riser.no_such_key", 1)
    assert e.value.key == "riser.no_such_key"
    with pytest.raises(riserdyn.CaseError):
        riserdyn.Case.load("/no/such/case.toml")


def test_cases_round_trip():
    case = riserdyn.Case.default()
    case.set("waves.height", 4.5)
    copy = case.copy()
    copy.set("waves.height", 2.0)
    assert "height = 4.5" in case.to_toml() and "height = 2.0" in copy.to_toml()
    again = riserdyn.Case.from_toml(case.to_toml())
    assert again.to_toml() == case.to_toml()
    import json
    try:
        import tomllib
    except ImportError:
        pytest.skip("tomllib needs Python 3.11")
    d = tomllib.loads(case.to_toml())
    assert riserdyn.Case.from_dict(json.loads(json.dumps(d))).to_toml() == case.to_toml()


def test_ctrl_c_stops_a_run_cleanly():
    case = riserdyn.Case.default()
    case.update({"simulation.duration": 100000.0, "simulation.output_interval": 1.0})
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt) as e:
        riserdyn.run(case, force=True)
    timer.cancel()
    r = e.value.results
    assert r.status == "interrupted" and 0 < r.end_time < 100000.0
    assert len(r.time) == len(r.timeseries["top_tension_effective"]) > 1


def test_the_gil_is_released_and_progress_reported():
    count = 0
    stop = False

    def spin():
        nonlocal count
        while not stop:
            count += 1

    t = threading.Thread(target=spin)
    t.start()
    seen = []
    case = riserdyn.Case.default()
    case.set("simulation.duration", 2000.0)
    start = time.perf_counter()
    riserdyn.run(case, progress=lambda now, total: seen.append((now, total)))
    wall = time.perf_counter() - start
    stop = True
    t.join()
    # The other thread ran all along (with the GIL held it could not have).
    assert count > 10000, (count, wall)
    assert seen and all(total == 2000.0 for _, total in seen)


def test_the_stubs_cover_the_package():
    stub = Path(riserdyn.__file__).with_suffix(".pyi")
    assert stub.exists() and (stub.parent / "py.typed").exists()
    tree = ast.parse(stub.read_text())
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    names |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    assert set(riserdyn.__all__) <= names, set(riserdyn.__all__) - names
    case_methods = {n.name for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Case"
                    for n in n.body if isinstance(n, ast.FunctionDef)}
    public = {m for m in dir(riserdyn.Case) if not m.startswith("_")}
    assert public <= case_methods, public - case_methods


def test_statics_and_modes_equal_the_command(tmp_path):
    import json

    out = tmp_path / "modes"
    subprocess.run([str(BINARY), "modes", "--count", "5", "--out", str(out)], check=True,
                   capture_output=True)
    cli = json.loads((out / "modes.json").read_text())
    m = riserdyn.modes(riserdyn.Case.default(), count=5)
    frequencies = cli["frequencies_hz"]
    assert np.array_equal(m["frequencies"], frequencies)
    assert m["shapes"].shape == (5, 81, 2)
    s = riserdyn.statics(riserdyn.Case.default())
    assert s["residual"] < 1e-3 and s["positions"].shape == (81, 2)
    assert np.array_equal(s["positions"], m["positions"])


def test_warnings_are_typed_with_their_key():
    case = riserdyn.Case.default()
    case.set("simulation.duration", 1.0)
    r = riserdyn.run(case)
    kinds = {(w["kind"], w["key"]) for w in r.warnings}
    # The paper's 5.12 m slugs on 17.5 m elements; its riser dips below the sea floor.
    assert ("aliased-slugs", "contents.slug_wavelength") in kinds
    assert ("below-sea-floor", "riser.length") in kinds
    assert all(w["message"] for w in r.warnings)


def test_keys_are_the_schema_the_loader_fills_in():
    import tomllib
    keys = {k["key"]: k for k in riserdyn.keys()}
    assert keys["riser.length"]["required"] and keys["riser.length"]["default"] is None
    assert keys["riser.length"]["range"][1] == 20000.0
    assert keys["riser"]["section"]
    assert keys["seabed.depth"]["derived"] == "sea.depth"
    # A case that gives only what is required gets the listed defaults.
    minimal = """
[riser]
length = 1400
elements = 80
outer_diameter = 0.396
inner_diameter = 0.305
mass_per_length = 165
axial_stiffness = 5e8
bending_stiffness = 1.208e5
[ends]
bottom = [0, -555]
top = [1200, -5]
[seabed]
[waves]
height = 6
period = 10
[simulation]
duration = 400
output_interval = 0.1
"""
    resolved = tomllib.loads(riserdyn.Case.from_toml(minimal).to_toml())
    compared = 0
    for key, k in keys.items():
        value = resolved
        for leaf in key.split("."):
            value = value.get(leaf) if isinstance(value, dict) else None
        if k["default"] is not None and value is not None:
            assert value == k["default"], key
            compared += 1
    assert compared >= 15, compared


def test_extremes_and_fatigue_equal_the_command_s_tables(tmp_path):
    sets = SHORT + ["fatigue.curve=\"D-seawater-cp\"", "fatigue.start_time=10"]
    out = cli_run(tmp_path, sets)
    case = riserdyn.Case.default()
    case.update({"simulation.duration": 40.0, "fatigue.curve": "D-seawater-cp",
                 "fatigue.start_time": 10.0})
    r = riserdyn.run(case)
    for name, table in (("extremes.csv", r.extremes), ("fatigue.csv", r.fatigue)):
        csv = np.genfromtxt(out / name, delimiter=",", names=True)
        assert list(csv.dtype.names) == list(table), name
        for column in csv.dtype.names:
            assert np.array_equal(csv[column], table[column]), (name, column)
    assert r.extremes["tension_effective_max"].shape == (80,)
    assert r.fatigue["damage_max"].max() > 0
