"""The paper's wave (H 6 m, T 10 s, deep-water Airy), free-hanging empty riser."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from suite import Case, main  # noqa: E402

CASE = Case(
    name="wave_free",
    kind="dynamic",
    file=Path(__file__).with_name("case.toml"),
    description="the paper's wave H 6 m, T 10 s, free hanging",
    # The top tension's wave range is small (8 kN free, 3 kN on the seabed), so the
    # slow transverse transient of riserdyn's start from the continuous catenary
    # (about 1 kN, decaying over some 150 s; MoorDyn starts from its equilibrium)
    # needs a longer discard than the pin-motion cases.
    transient=200.0,
)

if __name__ == "__main__":
    sys.exit(main(CASE))
