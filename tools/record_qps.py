"""Record the project's own QPs along the paper scenarios, for tests/test_qp_settings.py.

    python tools/record_qps.py            # writes tests/data/qps_<Owner>.npz

Runs S1 and S3 with the paper's planner and S5-2 with the standard method, and keeps
solves of each persistent QP (at most ``--keep``, evenly spaced) by the class that owns
it (the lateral MPC, the car-following MPC, the lane-change speed QP, eq 34's optimal
velocity planner), whichever solver (``qp.ClarabelQp`` or ``qp.DaqpQp``) it runs on: the
sparse pattern, P and A data, q and b. Re-run it whenever a QP's formulation changes
(``--owners X`` rewrites only X's set); the test then checks the tuned clarabel settings
against the defaults, and DAQP against clarabel, on the new set.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

import numpy as np

from sumo_apf import qp
from sumo_apf.cosim import RunRequest, run
from sumo_apf.scenario import load_scenario, write_sumo_files

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = (("paper_s1", "apf"), ("paper_s3", "apf"), ("paper_s5_2", "standard"))
# owners whose tuned settings tests/test_qp_settings.py checks
KEPT_OWNERS = ("LateralMpc", "CarFollowingMpc", "LaneChangeSpeedPlanner",
               "OptimalVelocityPlanner")  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keep", type=int, default=60, help="QPs kept per owner, evenly spaced")
    ap.add_argument("--out", type=Path, default=ROOT / "tests" / "data")
    ap.add_argument("--owners", nargs="+", default=KEPT_OWNERS, choices=KEPT_OWNERS,
                    help="write only these owners' sets (default: all)")  # fmt: skip
    args = ap.parse_args()

    owners: dict[int, str] = {}
    built: dict[int, tuple] = {}  # the P and A data each solver was built with
    seen: dict[str, int] = defaultdict(int)
    kept: dict[str, list] = defaultdict(list)
    classes = (qp.ClarabelQp, qp.DaqpQp)
    originals = {cls: (cls.__init__, cls.solve) for cls in classes}
    current: dict[int, tuple] = {}  # the P and A data each solver holds now

    def recording(cls):
        init, solve = originals[cls]

        def recording_init(self, *a, **kw):
            init(self, *a, **kw)
            built[id(self)] = (self.P_pattern.data.copy(), self.A_pattern.data.copy())
            current[id(self)] = built[id(self)]
            owners[id(self)] = _owner(sys._getframe(1))

        def recording_solve(self, q, b, P_data=None, A_data=None):
            record(self, q, b, P_data, A_data)
            return solve(self, q, b, P_data, A_data)

        return recording_init, recording_solve

    def record(self, q, b, P_data, A_data) -> None:
        name = owners[id(self)]
        P, A = current[id(self)]
        P = P if P_data is None else np.array(P_data)
        A = A if A_data is None else np.array(A_data)
        current[id(self)] = (P, A)
        kept[name].append((self, P, A, np.array(q), np.array(b)))
        seen[name] += 1

    dense_solve = qp.DaqpQp.solve_dense

    def recording_dense(self, H, q, A, b):
        """DAQP's dense route, recorded as sparse data (clarabel's ``solve_dense`` goes
        through its ``solve``, recorded there)."""
        record(self, q, b, *self.dense_data(H, A))
        return dense_solve(self, H, q, A, b)

    for cls in classes:
        cls.__init__, cls.solve = recording(cls)
    qp.DaqpQp.solve_dense = recording_dense
    with tempfile.TemporaryDirectory() as tmp:
        for name, planner in SCENARIOS:
            sc = load_scenario(ROOT / "scenarios" / f"{name}.toml")
            folder = Path(tmp) / f"{name}-{planner}"
            run(RunRequest(sumocfg=write_sumo_files(sc, folder / "scenario"), out_dir=folder,
                           end=sc.end, seed=sc.seed, planner=planner, config=sc.config,
                           scripted=sc.obstacles))  # fmt: skip

    for name, rows in kept.items():
        if name not in KEPT_OWNERS or name not in args.owners:
            continue
        first = rows[0][0]
        # one pattern per file: the QPs of the first instance's shape
        rows = [r for r in rows if (r[0].n, r[0].m) == (first.n, first.m)]
        rows = [rows[i] for i in np.unique(np.linspace(0, len(rows) - 1, args.keep).astype(int))]
        path = args.out / f"qps_{name}.npz"
        np.savez_compressed(
            path,
            P_indptr=first.P_pattern.indptr, P_indices=first.P_pattern.indices,
            A_indptr=first.A_pattern.indptr, A_indices=first.A_pattern.indices,
            shape_P=first.P_pattern.shape, shape_A=first.A_pattern.shape, n_eq=first.n_eq,
            P_built=built[id(first)][0], A_built=built[id(first)][1],
            P_data=np.stack([r[1] for r in rows]), A_data=np.stack([r[2] for r in rows]),
            q=np.stack([r[3] for r in rows]), b=np.stack([r[4] for r in rows]),
        )  # fmt: skip
        print(f"{path}: {len(rows)} QPs of {seen[name]} solves")


def _owner(frame) -> str:
    """The class (or function) outside sumo_apf/qp.py that builds a QP."""
    while frame is not None and frame.f_code.co_filename == qp.__file__:
        frame = frame.f_back
    owner = frame.f_locals.get("self")
    return type(owner).__name__ if owner is not None else frame.f_code.co_name


if __name__ == "__main__":
    main()
