from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

__version__: str

Value = Union[bool, int, float, str, List[Any], Tuple[Any, ...]]

class CaseError(ValueError):
    key: Optional[str]
    value: Optional[str]
    line: Optional[int]
    problems: List[Dict[str, Any]]

class SimulationError(RuntimeError):
    results: "Results"

class Case:
    @staticmethod
    def default() -> "Case": ...
    @staticmethod
    def load(path: str) -> "Case": ...
    @staticmethod
    def from_toml(text: str, origin: str = "<toml>") -> "Case": ...
    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "Case": ...
    def set(self, key: str, value: Value) -> None: ...
    def update(self, changes: Dict[str, Value]) -> None: ...
    def copy(self) -> "Case": ...
    def to_toml(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def overrides(self) -> List[str]: ...
    @property
    def origin(self) -> str: ...

class Results:
    timeseries: Dict[str, np.ndarray]
    timeseries_units: Dict[str, str]
    status: str
    error: Optional[str]
    end_time: float
    steps: int
    rejected_steps: int
    force_evaluations: int
    newton_iterations: int
    factorizations: int
    warnings: List[Dict[str, str]]
    case_name: str
    @property
    def time(self) -> np.ndarray: ...
    @property
    def fields(self) -> Any: ...
    def dataframe(self) -> Any: ...

def run(case: Case, progress: Optional[Callable[[float, float], Any]] = ...,
        force: bool = ...) -> Results: ...

def statics(case: Case) -> Dict[str, Any]: ...
def modes(case: Case, count: int = ...) -> Dict[str, Any]: ...
