"""Top pin surge 1.5 m, 10 s, free-hanging empty riser: riserdyn vs MoorDyn."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from suite import Case, main  # noqa: E402

CASE = Case(
    name="surge_free",
    kind="dynamic",
    file=Path(__file__).with_name("case.toml"),
    description="top pin surge 1.5 m, period 10 s, free hanging",
    transient=100.0,
    quick=True,
)

if __name__ == "__main__":
    sys.exit(main(CASE))
