"""Central pattern generators: the Hopf network, gaits, the foot-trajectory planner."""

import utils.reproducibility  # noqa: F401  (before numpy: the same episode on every x86 CPU)
