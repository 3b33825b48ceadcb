"""A riserdyn study's cases as tasks on a Dask distributed cluster.

    from dask.distributed import Client
    import riserdyn.dask
    client = Client("tcp://scheduler:8786")          # or Client(LocalCluster(...))
    tensions = riserdyn.dask.run_study("my-study.toml", client, out="/shared/my-study")

Each case is one task: a worker runs it in Rust (`riserdyn.study` with the shard k/N of
that one case) into `out/<case>/`, the same files as `riserdyn study` writes, plus what
the report needs of it; `out` must be a directory every worker and the caller share.
When every task is done the report is built into `out/study/` as `riserdyn study`
builds it. A worker that dies mid-case has its task rerun by Dask elsewhere: a case's
files are replaced only when its run ends, and its directory's lock dies with the
worker's process.

Needs `dask[distributed]` and `xarray`.
"""

from __future__ import annotations

import os
from typing import Any, List, Optional

import numpy as np

from . import _riserdyn


def _reference(study: str) -> str:
    """The study as every worker finds it: a file's absolute path, or a built-in name."""
    return os.path.abspath(study) if os.path.isfile(study) else study


def _run_case(study: str, index: int, count: int, out: str, force: bool) -> str:
    """The task: case `index` (1-based) of the study's `count`, into `out/<case>/`."""
    done = _riserdyn.study(study, out=out, jobs=1, shard=(index, count), force=force)
    (name,) = done["cases"]
    return name


def gather_timeseries(out: str, cases: List[str]):
    """The time series of `cases` (timeseries.csv in `out/<case>/`) as one
    xarray.Dataset with dimensions (`case`, `time`): every column of timeseries.csv (end
    tensions and pin reactions, N; wave elevation, m), NaN where a case has no sample at
    a time (cases of different durations or output intervals)."""
    import xarray as xr

    per_case = []
    for name in cases:
        path = os.path.join(out, name, "timeseries.csv")
        table = np.genfromtxt(path, delimiter=",", names=True)
        columns = [c for c in table.dtype.names if c != "time"]
        per_case.append(xr.Dataset(
            {c: ("time", np.asarray(table[c], dtype=float)) for c in columns},
            coords={"time": ("time", np.asarray(table["time"], dtype=float), {"units": "s"})},
        ).expand_dims(case=[name]))
    ds = xr.concat(per_case, dim="case", join="outer")
    for c in ds.data_vars:
        ds[c].attrs["units"] = "m" if c == "wave_elevation" else "N"
    return ds


def run_study(study: str, client: Any, out: str, force: bool = False,
              retries: Optional[int] = 1):
    """Runs the study `study` (a built-in name or a study file) on the Dask `client`,
    one task per case, into the shared directory `out`, then writes its report into
    `out/study/`; returns the cases' time series gathered by `gather_timeseries`, with
    the report's directory in `attrs["report"]`.

    `force` runs cases with unusual input and studies past the case cap, as `riserdyn
    study --force`. `retries` is how many times Dask reruns a task that raised (a case
    that diverges does not raise: its results are kept up to the divergence, as the
    command keeps them); a task whose worker died is rerun without counting."""
    reference = _reference(study)
    cases = _riserdyn.study_cases(reference, force)
    os.makedirs(out, exist_ok=True)
    count = len(cases)
    futures = [
        client.submit(_run_case, reference, k + 1, count, out, force, pure=False,
                      retries=retries, key=f"riserdyn-case-{name}-{os.urandom(4).hex()}")
        for k, name in enumerate(cases)
    ]
    ran = client.gather(futures)
    if ran != cases:
        raise RuntimeError(f"the tasks ran {ran}, not the study's cases {cases}")
    merged = _riserdyn.merge_study([out], out)
    ds = gather_timeseries(out, cases)
    ds.attrs.update({"study": merged["name"], "title": merged["title"],
                     "report": str(merged["report"])})
    return ds
