"""riserdyn from Python: the time-domain dynamics of a flexible marine riser (Pollio &
Mossa's 2-D lumped-mass model, with what riser engineers expect beyond it).

    import riserdyn
    case = riserdyn.Case.default()
    case.set("waves.height", 4.0)
    results = riserdyn.run(case)
    results.timeseries["top_tension_effective"]   # numpy array, N
    results.fields                                # xarray.Dataset, as fields.nc

Cases are validated by the same code as the command's case files: a bad key or value
raises `CaseError` with the key, the value and the line. SI units throughout; the model
is described in the repository's docs/model.md.

Studies run as `riserdyn study` runs them: `riserdyn.study("paper", out="study-paper")`
writes each case's results and the report; `riserdyn.dask.run_study` hands the cases to
a Dask cluster instead.
"""

from __future__ import annotations

from typing import Any, Callable, Dict, Optional

import numpy as np

from ._riserdyn import (Case, CaseError, SimulationError, __version__, keys, merge_study,
                        modes, rainflow_cycles, statics, study, study_cases)
from ._riserdyn import run as _run

__all__ = ["Case", "CaseError", "SimulationError", "Results", "run", "statics", "modes",
           "study", "merge_study", "study_cases", "rainflow_cycles", "keys", "__version__"]


class Results:
    """The results of a run: what `riserdyn run` writes to timeseries.csv and fields.nc.

    - `timeseries`: column name -> 1-D array, the columns of timeseries.csv (time, s;
      end tensions and pin reactions, N; wave elevation, m); `timeseries_units` their
      units.
    - `fields`: an `xarray.Dataset` with the variables, dimensions (`time`, `node`,
      `element`), coordinates (`arc_length_node`, `arc_length_element`) and `units`
      and `long_name` attributes of fields.nc (needs xarray).
    - `dataframe()`: the time series as a pandas DataFrame indexed by time (needs pandas).
    - `extremes`: column name -> 1-D array per element, the columns of extremes.csv (the
      largest and smallest effective and wall tension, N, and moment, N m, with their
      times, s); `fatigue`: the same of fatigue.csv (damage at either fibre, the
      larger, the life in years) when the case has `[fatigue]`, else None.
    - `status` ("completed", "interrupted", "failed"), `end_time` (s), `steps`,
      `force_evaluations`, `newton_iterations`, `factorizations`, `warnings` (dicts of
      `kind`, the `key` it concerns and `message`).
    """

    def __init__(self, raw: Dict[str, Any]):
        self._raw = raw
        self.timeseries: Dict[str, np.ndarray] = raw["timeseries"]
        self.timeseries_units: Dict[str, str] = raw["timeseries_units"]
        self.extremes: Dict[str, np.ndarray] = raw["extremes"]
        self.fatigue: Optional[Dict[str, np.ndarray]] = raw["fatigue"]
        for key in ("status", "error", "end_time", "steps", "rejected_steps",
                    "force_evaluations", "newton_iterations", "factorizations",
                    "warnings", "case_name"):
            setattr(self, key, raw[key])
        self._fields = None

    @property
    def time(self) -> np.ndarray:
        """Output times, s."""
        return self.timeseries["time"]

    def dataframe(self):
        """The time series as a pandas DataFrame indexed by `time` (s)."""
        import pandas as pd

        return pd.DataFrame(self.timeseries).set_index("time")

    @property
    def fields(self):
        """The fields along the riser as an xarray.Dataset laid out as fields.nc."""
        if self._fields is None:
            import xarray as xr

            raw = self._raw
            coords = {
                "time": ("time", self.time, {"units": "s", "long_name": "simulated time"}),
                "arc_length_node": ("node", raw["arc_length_node"], {
                    "units": "m",
                    "long_name": "unstretched arc length of the node from the lower pin"}),
                "arc_length_element": ("element", raw["arc_length_element"], {
                    "units": "m",
                    "long_name": "unstretched arc length of the element midpoint from the lower pin"}),
            }
            data = {
                name: (("time", dim), values, {"units": units, "long_name": long_name})
                for name, values in raw["fields"].items()
                for dim, units, long_name in [raw["field_attributes"][name]]
            }
            self._fields = xr.Dataset(data, coords=coords, attrs={"case_name": raw["case_name"]})
        return self._fields

    def __repr__(self) -> str:
        return (f"Results({self.case_name!r}, status={self.status!r}, end_time={self.end_time}, "
                f"{len(self.time)} samples)")


def run(case: Case, progress: Optional[Callable[[float, float], Any]] = None,
        force: bool = False) -> Results:
    """Runs `case` in Rust, the GIL released, and returns its `Results`.

    `progress(t, duration)` is called every 0.1 s of wall time with the simulated time
    reached (s); an exception it raises stops the run. Ctrl-C stops it at the next
    output time with KeyboardInterrupt, whose `results` holds what was computed. A case
    with unusual input (a JONSWAP gamma outside [1, 7]) raises CaseError unless
    `force`. A run that diverges raises SimulationError, whose `results` holds the
    samples up to the divergence.
    """
    try:
        return Results(_run(case, progress, force))
    except (SimulationError, KeyboardInterrupt) as e:
        raw = getattr(e, "results", None)
        if isinstance(raw, dict):
            e.results = Results(raw)
        raise
