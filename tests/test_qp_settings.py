"""Each QP's tuned clarabel settings reproduce the default settings' optimum.

``tests/data/qps_<owner>.npz`` hold QPs recorded along the paper scenarios S1 and S3
by ``tools/record_qps.py`` (evenly spaced over the run; one sparsity pattern per file).
Each is solved by a fresh solver with ``qp.default_settings`` and by one persistent
solver with the owner's tuned settings, built from the data the run's solver was built
with (clarabel equilibrates once, then keeps that scaling) and updated in place as in
the run: the same status,
the same optimal objective (relative 1e-6) and, for the lateral MPC, the same
minimiser (1e-6). The speed QPs' end-of-horizon states are ill-conditioned in the
solver's sense: clarabel's own defaults, updated in place, differ from a fresh solve
by up to 1.8e-3 m there and 5e-4 m/s in the planned speeds. For them the planned
speeds (the odd entries of the state block) are held to 1e-3 m/s.
"""

from pathlib import Path

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp

from sumo_apf.config import SpeedPlanParams
from sumo_apf.control import mpc
from sumo_apf.planning import speed
from sumo_apf.qp import PersistentQp, default_settings

DATA = Path(__file__).parent / "data"
TUNED = {
    "LateralMpc": mpc.solver_settings,
    "CarFollowingMpc": speed.solver_settings,
    "LaneChangeSpeedPlanner": speed.solver_settings,
}
TOLERANCE = 1e-6  # [-] on the relative objective and the MPC's minimiser
SPEED_TOLERANCE = 1e-3  # [m/s] on the speed QPs' planned speeds
STATES = 2 * SpeedPlanParams().horizon  # [-] speed QPs: [s_k or Dds_k, v_k or Dv_k] first


def _load(owner: str):
    """The recorded QPs, with P and A holding the data the run's solver was built with:
    clarabel equilibrates once, from those, and keeps that scaling through updates."""
    z = np.load(DATA / f"qps_{owner}.npz")
    P = sp.csc_matrix((z["P_built"], z["P_indices"], z["P_indptr"]), shape=tuple(z["shape_P"]))
    A = sp.csc_matrix((z["A_built"], z["A_indices"], z["A_indptr"]), shape=tuple(z["shape_A"]))
    return P, A, int(z["n_eq"]), z["P_data"], z["A_data"], z["q"], z["b"]


def _cones(n_eq: int, m: int) -> list:
    return [clarabel.ZeroConeT(n_eq)] * bool(n_eq) + [clarabel.NonnegativeConeT(m - n_eq)]


def _objective(P: sp.csc_matrix, q: np.ndarray, x: np.ndarray) -> float:
    full = P + sp.triu(P, k=1).T  # P holds the upper triangle only
    return 0.5 * x @ (full @ x) + q @ x


def test_every_owner_has_a_recorded_set():
    assert set(TUNED) <= {p.name[4:-4] for p in DATA.glob("qps_*.npz")}


@pytest.mark.parametrize("owner", sorted(TUNED))
def test_tuned_settings_reproduce_the_default_optimum(owner):
    P, A, n_eq, P_data, A_data, q, b = _load(owner)
    tuned = PersistentQp(P, A, n_eq=n_eq, settings=TUNED[owner]())
    solved = 0
    for k in range(len(q)):
        P.data, A.data = P_data[k].copy(), A_data[k].copy()
        ref = clarabel.DefaultSolver(P, q[k], A, b[k], _cones(n_eq, A.shape[0]), default_settings())
        sol = ref.solve()
        res = tuned.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        assert res.status == str(sol.status), (owner, k)
        if res.status != "Solved":
            continue
        solved += 1
        x_ref = np.array(sol.x)
        obj = _objective(P, q[k], res.x)
        assert abs(obj - sol.obj_val) <= TOLERANCE * max(1.0, abs(sol.obj_val)), (owner, k)
        if owner == "LateralMpc":
            assert np.max(np.abs(res.x - x_ref)) <= TOLERANCE, (owner, k)
        else:
            speeds = slice(1, STATES, 2)
            assert np.max(np.abs(res.x[speeds] - x_ref[speeds])) <= SPEED_TOLERANCE, (owner, k)
    assert solved >= len(q) // 2
