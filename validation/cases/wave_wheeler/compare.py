"""The paper's wave computed by MoorDyn itself (WaveKin 7), Wheeler-stretched."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from suite import Case, main  # noqa: E402

CASE = Case(
    name="wave_wheeler",
    kind="dynamic",
    file=Path(__file__).with_name("case.toml"),
    description="the paper's wave computed by MoorDyn itself, Wheeler-stretched",
    # As wave_free: the start from the catenary needs the longer discard.
    transient=200.0,
    moordyn={"own_waves": True},
)

if __name__ == "__main__":
    sys.exit(main(CASE))
