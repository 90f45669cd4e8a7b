"""Road geometry: reference lines, lane layouts, corridors, footprints, smoothing."""

import numpy as np

# [-] up to this many vehicles or points (a tick's neighbours), the per-tick geometry loops
# in plain floats: numpy's per-call overhead dominates on a few elements
PLAIN_FLOAT_MAX = 16


def clamp(x, lo, hi):
    """``np.clip(x, lo, hi)`` as two ufuncs: np.clip's Python wrapper dominates its cost
    on the scalars and short arrays of a tick, where it is called thousands of times."""
    return np.minimum(np.maximum(x, lo), hi)
