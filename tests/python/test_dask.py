"""Studies from Python and on Dask (issue 13): `riserdyn.study` gives the command's
files and report; `riserdyn.dask.run_study` on a LocalCluster of 2 workers runs a
6-case sweep whose gathered results equal `riserdyn study`'s bit for bit, and a worker
killed mid-sweep has its case rerun with nothing lost.

    pip install ./crates/riserdyn-py "dask[distributed]" xarray pytest
    cargo build --release -p riserdyn-cli
    pytest tests/python/test_dask.py
"""

from __future__ import annotations

import json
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

# Six cases of the paper's riser with T2's slugs, in three wave heights and two
# periods, on a mesh fine enough (640 elements) for a case to take about a second:
# long enough to kill a worker in the middle of one.
SWEEP = """
name = "dask-sweep"
title = "A 6-case sweep for the Dask tests"
base = "default"
set = ["riser.elements=640", "simulation.duration=120"]
start_up = 20.0
modes = 0
fields = false

[[sweep]]
name = "sea"
description = "wave height and period"
parameters = [
  { key = "waves.height", values = [2.0, 4.0, 6.0] },
  { key = "waves.period", values = [8.0, 10.0] },
]
"""


@pytest.fixture(scope="module")
def sweep(tmp_path_factory) -> Path:
    """The study file and the command's run of it (`riserdyn study`, 2 threads)."""
    d = tmp_path_factory.mktemp("sweep")
    (d / "sweep.toml").write_text(SWEEP)
    subprocess.run([str(BINARY), "study", str(d / "sweep.toml"), "--out", str(d / "cli"),
                    "--jobs", "2", "--quiet"], check=True, capture_output=True)
    return d


def report_data(out: Path) -> dict:
    """The study's summary.json without its timings (wall times, the speed finding)."""
    s = json.loads((out / "study" / "summary.json").read_text())
    for c in s["cases"]:
        c.pop("wall_time_s")
    s["findings"] = [f for f in s["findings"] if "of wall time" not in f["why"]]
    return {k: s[k] for k in ("cases", "findings", "study", "start_up_s")}


def cli_timeseries(out: Path, case: str) -> np.ndarray:
    return np.genfromtxt(out / case / "timeseries.csv", delimiter=",", names=True)


def test_study_from_python_equals_the_command(sweep, tmp_path):
    r = riserdyn.study(str(sweep / "sweep.toml"), out=str(tmp_path / "py"), jobs=2)
    assert r["name"] == "dask-sweep" and not r["interrupted"]
    assert r["cases"] == riserdyn.study_cases(str(sweep / "sweep.toml"))
    assert len(r["cases"]) == 6 and r["report"] == tmp_path / "py" / "study"
    for case in r["cases"]:
        a = (sweep / "cli" / case / "timeseries.csv").read_bytes()
        b = (tmp_path / "py" / case / "timeseries.csv").read_bytes()
        assert a == b, case
    assert report_data(sweep / "cli") == report_data(tmp_path / "py")


def test_study_errors():
    with pytest.raises(riserdyn.CaseError, match="no-such-study"):
        riserdyn.study("no-such-study")
    with pytest.raises(riserdyn.CaseError, match="shard"):
        riserdyn.study("paper", shard=(4, 3))


def check_against_the_command(ds, sweep: Path, out: Path):
    cases = riserdyn.study_cases(str(sweep / "sweep.toml"))
    assert list(ds["case"].values) == cases
    for case in cases:
        cli = cli_timeseries(sweep / "cli", case)
        assert np.array_equal(ds["time"].values, cli["time"])
        for column in cli.dtype.names:
            if column != "time":
                got = ds[column].sel(case=case).values
                assert np.array_equal(got, cli[column]), (case, column)
        # The per-case files are the command's too.
        assert ((out / case / "timeseries.csv").read_bytes()
                == (sweep / "cli" / case / "timeseries.csv").read_bytes()), case
    assert report_data(sweep / "cli") == report_data(out)
    assert ds.attrs["report"] == str(out / "study")


def test_dask_sweep_equals_the_command_bit_for_bit(sweep, tmp_path):
    distributed = pytest.importorskip("distributed")
    import riserdyn.dask

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        out = tmp_path / "dask"
        ds = riserdyn.dask.run_study(str(sweep / "sweep.toml"), client, str(out))
    check_against_the_command(ds, sweep, out)


def test_a_worker_killed_mid_sweep_loses_nothing(sweep, tmp_path):
    distributed = pytest.importorskip("distributed")
    import riserdyn.dask

    out = tmp_path / "dask"
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        pids = client.run(os.getpid)
        result: dict = {}

        def sweep_thread():
            try:
                result["ds"] = riserdyn.dask.run_study(str(sweep / "sweep.toml"), client,
                                                       str(out))
            except BaseException as e:  # noqa: BLE001 - reported below
                result["error"] = e

        t = threading.Thread(target=sweep_thread)
        t.start()
        # Wait until a case is running on a worker (its results directory being
        # written), then kill that worker's process outright.
        deadline = time.monotonic() + 60
        victim, victim_keys = None, []
        while victim is None and time.monotonic() < deadline:
            for worker, keys in client.processing().items():
                ours = [k for k in keys if str(k).startswith("riserdyn-case-")]
                if ours:
                    victim, victim_keys = worker, ours
                    break
            time.sleep(0.05)
        assert victim is not None, "no case was seen running"
        time.sleep(0.3)  # into the case's run
        done_before = sum((out / c / "summary.json").exists()
                          for c in riserdyn.study_cases(str(sweep / "sweep.toml")))
        os.kill(pids[victim], signal.SIGKILL)
        t.join(timeout=300)
        assert not t.is_alive(), "the sweep did not finish"
        assert "error" not in result, result.get("error")

        # The scheduler's story of the killed worker's cases: some went to a worker
        # ("processing") a second time, after the first one died.
        def story(dask_scheduler, keys=tuple(victim_keys)):
            return [tuple(str(x) for x in t[:3]) for t in dask_scheduler.story(*keys)]

        transitions = client.run_on_scheduler(story)
        starts = {k: sum(1 for key, _, finish in transitions if key == k and finish == "processing")
                  for k in map(str, victim_keys)}
        assert max(starts.values()) >= 2, starts
    assert done_before < 6, "the kill came after the sweep"
    check_against_the_command(result["ds"], sweep, out)
