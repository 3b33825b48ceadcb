"""Static equilibrium of the free-hanging empty riser: riserdyn vs MoorDyn."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from suite import Case, main  # noqa: E402

CASE = Case(
    name="statics_free",
    kind="static",
    file=Path(__file__).with_name("case.toml"),
    description="static equilibrium, free hanging, still water",
)

if __name__ == "__main__":
    sys.exit(main(CASE))
