"""Top pin heave 1.0 m, 10 s, empty riser on the seabed: riserdyn vs MoorDyn."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from suite import Case, main  # noqa: E402

CASE = Case(
    name="heave_seabed",
    kind="dynamic",
    file=Path(__file__).with_name("case.toml"),
    description="top pin heave 1.0 m, period 10 s, seabed at 555 m (no friction)",
    transient=100.0,
)

if __name__ == "__main__":
    sys.exit(main(CASE))
