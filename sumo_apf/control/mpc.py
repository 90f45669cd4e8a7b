"""Lateral MPC of the paper's eqs 28-30 on the Euler-discretised 2-DOF model.

Formulation (condensed). The decision vector is z = [Du_0 .. Du_{Nc-1} | eps]: the
input increments the paper optimises over and one slack eps >= 0. The road-wheel angle
is delta_k = delta_{-1} + Du_0 + .. + Du_k, held after N_c, so the predicted outputs
y_k = [psi_k, Y_k] of the steps k = 1..N_p are affine in the increments. Stacked output
by output, y = [psi_1 .. psi_Np, Y_1 .. Y_Np]:

    y = Theta Du + c,    c = C A_d^k x_0 (free response) + (effect of holding delta_{-1})

Theta gathers C A_d^m B_d (m = 0..N_p-1) into its Toeplitz structure
(``horizon.held_input_map``, one product); the powers of A_d come from repeated doubling,
~log2 N_p batched matrix products, never a loop over the horizon. With the weights
W = [q_psi .. q_psi, q_Y .. q_Y] the cost

    sum_k q_psi (psi_k - psi_ref,k)^2 + q_Y (Y_k - Y_ref,k)^2 + R sum_k Du_k^2 + rho eps^2

is 1/2 z'Hz + f'z with H = 2 (Theta' W Theta + R I) and 2 rho on eps, f = 2 Theta' W
(c - y_ref); H's block is G'G with G = sqrt(2W) Theta, symmetric to the last bit.
Rows: |y_k - y_ref,k| <= [e_psi, e_Y] + eps (4 N_p), |delta_k| <= delta_max (2 N_c),
|Du_k| <= delta_rate_max dt (2 N_c), eps >= 0. delta_max is the tick's
``LateralProblem.steer_limit`` (the tracker's friction limit at the speed) within the
actuator's ``max_steer``, widened to |u_{-1}| - (k+1) delta_rate_max dt where u_{-1} lies
beyond it, so the rows are always feasible.

Why condensed: it is the same QP as the sparse form with the states as variables
(``tests/test_mpc.py`` solves both and compares the optimum), with N_c + 1 instead of
4 N_p + 2 N_c + 1 variables: small and dense, the shape DAQP (``qp.solver = "daqp"``,
the default) is made for; it warm-starts from the previous tick's active set and hands
a tick it fails to clarabel. H and Theta change with the speed every tick; their
patterns (dense blocks, structural zeros kept) never do.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp

from sumo_apf.config import LateralMpcParams, QpParams, VehicleParams
from sumo_apf.control import bicycle
from sumo_apf.control.bicycle import IDX_PSI, IDX_Y
from sumo_apf.control.horizon import held_input_map, matrix_powers
from sumo_apf.qp import ClarabelQp, QpResult, RowBlocks, default_settings, make_qp

# rows of C, the outputs [psi, Y] of the state, as a slice (a view, not a gather)
_OUTPUTS = slice(IDX_PSI, IDX_Y + 1, IDX_Y - IDX_PSI)


# [-] clarabel's gap and feasibility tolerances for the MPC (its default: 1e-8)
SOLVER_TOLERANCE = 1e-7


def solver_settings() -> clarabel.DefaultSettings:
    """clarabel settings of the MPC: ``qp.default_settings`` without equilibration and
    without iterative refinement, tolerances ``SOLVER_TOLERANCE``.

    The condensed QP is small and well scaled. Equilibration is redone on every data
    update and refinement nearly doubles each solve. On the recorded QPs of
    ``tests/data/qps_LateralMpc.npz`` (checked by ``tests/test_qp_settings.py``) these
    settings take 6 iterations where the defaults take 16, and their minimiser is within
    3.2e-7 of the defaults' (clarabel's 1e-8 tolerances: 8 iterations, 1.5e-7; 1e-6:
    5 iterations but 9.6e-7, too close to the 1e-6 the test allows).

    Without equilibration a badly scaled problem (e.g. full opposite yaw rate at 34 m/s)
    could run out of iterations; ``LateralMpc`` then re-solves that tick with
    ``qp.default_settings``.
    """
    s = default_settings()
    s.equilibrate_enable = False
    s.iterative_refinement_enable = False
    s.tol_gap_abs = s.tol_gap_rel = s.tol_feas = SOLVER_TOLERANCE
    return s


@dataclass(frozen=True)
class LateralProblem:
    speed: float  # [m/s] u, longitudinal speed
    vy: float  # [m/s] body lateral velocity
    yaw_rate: float  # [rad/s]
    heading: float  # [rad] ego yaw in the local road-aligned frame
    lateral: float  # [m] ego lateral position Y in the local frame
    steer: float  # [rad] steering command applied at the previous tick (u_{-1})
    y_ref: np.ndarray  # [m] (N_p,) reference Y at prediction steps 1..N_p, local frame
    psi_ref: np.ndarray  # [rad] (N_p,) reference heading at steps 1..N_p, local frame
    # [rad] |delta| bound of this tick (e.g. the friction limit at the speed, see
    # ``bicycle.friction_steer_limit``); the actuator's ``max_steer`` bounds it in any case
    steer_limit: float = math.inf


@dataclass(frozen=True)
class LateralCommand:
    steer: float  # [rad] command to apply now (within limits always)
    status: str  # solver status ("Solved", ..., "NonFinite", "BadShape")
    solve_time: float  # [s] wall-clock time of the QP update + solve
    iterations: int  # [-] solver iterations (active-set or interior-point)
    ok: bool  # False -> this is the documented fallback (previous command held)
    solver: str = "clarabel"  # the solver that answered ("daqp" or "clarabel")
    qp_fallback: bool = False  # DAQP failed this tick and clarabel solved it


class LateralMpc:
    """One persistent QP; ``step`` relinearises at the current speed and solves it."""

    def __init__(
        self,
        vehicle: VehicleParams,
        params: LateralMpcParams,
        dt: float,
        qp: QpParams | None = None,
    ) -> None:
        if not dt > 0:
            raise ValueError(f"dt = {dt} s: expected > 0")
        if not 1 <= params.control_horizon <= params.horizon:
            raise ValueError("expected 1 <= control_horizon <= horizon")
        self.vehicle = vehicle
        self.params = params
        self.dt = float(dt)
        self.failures = 0
        self.qp_fallbacks = 0  # [-] ticks DAQP failed and clarabel answered
        self._last_steer = 0.0  # [rad] last command returned, for a non-finite u_{-1}
        self._rate_step = vehicle.max_steer_rate * self.dt  # [rad] |Du| bound per tick
        # [rad] what k + 1 ticks at the rate limit take off |delta|, k = 0..N_c-1
        self._rate_ramp = self._rate_step * np.arange(1, params.control_horizon + 1)

        npred, nc = params.horizon, params.control_horizon
        self.n_pred, self.n_ctrl = npred, nc
        n_out = 2 * npred  # rows of y = [psi_1 .. psi_Np, Y_1 .. Y_Np]

        # pulse response' (2, Np) @ these maps -> each output's response to the moves
        # (Np x Nc, step-major: Theta row by row) and to the held delta_{-1}
        held = held_input_map(npred, nc)  # (Np, Nc, Np): response to each delta_j
        lower = np.tril(np.ones((nc, nc)))  # delta = delta_{-1} + lower @ Du
        self._move_map = np.einsum("kjm,ji->mki", held, lower).reshape(npred, npred * nc)
        self._held_map = np.ascontiguousarray(held.sum(axis=1).T)
        weights = np.repeat([params.q_heading, params.q_lateral], npred)
        self._twice_weights = 2.0 * weights  # f = Theta' 2W e
        self._root_weights = np.sqrt(2.0 * weights)[:, None]  # G = sqrt(2W) Theta
        self._tol = np.repeat([params.max_heading_error, params.max_lateral_error], npred)

        # Dense H, A, q and b, refilled every tick (the constant entries set once): the
        # solver takes them as they are and keeps none of them.
        H = np.ones((nc + 1, nc + 1))
        H[:nc, nc] = H[nc, :nc] = 0.0  # eps is decoupled
        self._H = np.zeros_like(H)
        self._H[nc, nc] = 2.0 * params.slack_weight
        self._move_cost = 2.0 * params.r_steer_rate * np.eye(nc)  # the R sum Du^2 block of H
        rows = self._rows = _constraint_rows(n_out, nc)
        self._row_slices = tuple(rows[k] for k in ("y_up", "y_down", "steer_up", "steer_down"))
        A = rows.matrix().toarray()
        self._A = A.copy()
        solver = (qp or QpParams()).solver
        self._qp = make_qp(solver, sp.csc_matrix(H), sp.csc_matrix(A), settings=solver_settings())
        self._inputs = np.empty((bicycle.N_STATES, 2))  # predict's [B | x0]
        self._q = np.zeros(nc + 1)  # no linear cost on eps
        self._b = np.zeros(rows.m)  # the Du boxes constant (the delta boxes set every tick)
        self._b[rows["rate_up"]] = self._b[rows["rate_down"]] = self._rate_step

    # ------------------------------------------------------------------ public API

    def step(self, problem: LateralProblem) -> LateralCommand:
        """Solve eqs 28-30 for ``problem`` and return the first input (or the fallback)."""
        n = self.n_pred
        if np.shape(problem.y_ref) != (n,) or np.shape(problem.psi_ref) != (n,):
            return self._fallback(problem.steer, "BadShape", 0.0)
        ref = np.concatenate((problem.psi_ref, problem.y_ref), dtype=float)  # as y stacks
        state = (problem.vy, problem.heading, problem.yaw_rate, problem.lateral)
        # the reference by its sum (a NaN or an infinity makes it non-finite; angles and
        # metres cannot overflow it), as the QP layer checks its data
        finite = (
            all(map(math.isfinite, state))
            and math.isfinite(problem.speed)
            and math.isfinite(problem.steer)
            and math.isfinite(np.add.reduce(ref))
        )
        if not finite or math.isnan(problem.steer_limit):
            return self._fallback(problem.steer, "NonFinite", 0.0, problem.steer_limit)
        prev = min(max(problem.steer, -self.vehicle.max_steer), self.vehicle.max_steer)
        # |delta_k| <= the tick's bound, or |u_{-1}| less k+1 rate steps if u_{-1} lies
        # beyond it (the bound fell with a rising speed): the box rows stay feasible.
        limit = self._limit(problem.steer_limit)
        first = max(limit, abs(prev) - self._rate_step)  # the bound on delta_0
        bounds = limit if first == limit else np.maximum(limit, abs(prev) - self._rate_ramp)

        Ad, Bd = bicycle.euler_matrices(self.vehicle, problem.speed, self.dt, self.params)
        H, q, A, b = self._fill(Ad, Bd, np.array(state, dtype=float), prev, ref, bounds)
        res = self._qp.solve_dense(H, q, A, b)
        self.qp_fallbacks += res.fallback
        ok = res.ok
        if not ok and res.status != "NonFinite":
            retry = self._default_solver(H, A).solve(q, b)
            res = QpResult(
                retry.x, retry.status, res.solve_time + retry.solve_time,
                res.iterations + retry.iterations, retry.solver, None, res.fallback,
            )  # fmt: skip
            ok = res.ok
        if not ok:
            return self._fallback(
                problem.steer, res.status, res.solve_time, problem.steer_limit, res.iterations
            )

        cmd = prev + float(res.x[0])  # delta_0 = delta_{-1} + Du_0
        cmd = min(max(cmd, prev - self._rate_step), prev + self._rate_step)
        cmd = min(max(cmd, -first), first)
        self._last_steer = cmd
        return LateralCommand(
            cmd, res.status, res.solve_time, res.iterations, True, res.solver, res.fallback
        )

    def predict(
        self, Ad: np.ndarray, Bd: np.ndarray, x0: np.ndarray, prev: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """(Theta (2 N_p, N_c), c (2 N_p,)): outputs [psi_1 .. psi_Np, Y_1 .. Y_Np] =
        Theta Du + c for the model (Ad, Bd) from x0 with u_{-1} = ``prev``."""
        n, nc = self.n_pred, self.n_ctrl
        inputs = self._inputs  # [B | x0]
        inputs[:, :1], inputs[:, 1] = Bd, x0
        # A^k B and A^k x0, k = 0..Np, in one product with the powers (2-D np.dot: half
        # the cost of a batched matmul)
        response = np.dot(matrix_powers(Ad, n), inputs)
        pulse = response[:-1, _OUTPUTS, 0].T  # (2, Np): C A^m B
        theta = np.dot(pulse, self._move_map).reshape(2 * n, nc)
        free = response[1:, _OUTPUTS, 1].T.ravel()
        return theta, free + np.dot(pulse, self._held_map).ravel() * prev

    # ---------------------------------------------------------------- internals

    def _limit(self, steer_limit: float) -> float:
        """[rad] the |delta| bound of a tick: the requested one within the actuator's."""
        return min(max(steer_limit, 0.0), self.vehicle.max_steer)

    def _fill(
        self,
        Ad: np.ndarray,
        Bd: np.ndarray,
        x0: np.ndarray,
        prev: float,
        ref: np.ndarray,
        bounds: np.ndarray | float | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Dense (H, q, A, b) for the linearisation (Ad, Bd), state x0, the previous
        command, the reference ``ref`` (stacked as y) and the |delta_k| bounds (k =
        0..N_c-1; the actuator's ``max_steer`` if None). The MPC's own arrays: the next
        tick overwrites them."""
        nc = self.n_ctrl
        theta, c = self.predict(Ad, Bd, x0, prev)
        G = theta * self._root_weights
        H = self._H
        np.add(np.dot(G.T, G), self._move_cost, out=H[:nc, :nc])
        y_up, y_down, steer_up, steer_down = self._row_slices
        A = self._A
        A[y_up, :nc] = theta
        np.negative(theta, out=A[y_down, :nc])

        error = c - ref  # of the free response
        q, b = self._q, self._b
        np.dot(theta.T, self._twice_weights * error, out=q[:nc])
        np.subtract(self._tol, error, out=b[y_up])  # Theta Du - eps <= ref + tol - c
        np.add(self._tol, error, out=b[y_down])  # -Theta Du - eps <= tol - ref + c
        if bounds is None:
            bounds = self.vehicle.max_steer
        b[steer_up] = bounds - prev  # prev + lower Du <= delta_max,k
        b[steer_down] = bounds + prev  # -(prev + lower Du) <= delta_max,k
        return H, q, A, b

    def _default_solver(self, H: np.ndarray, A: np.ndarray) -> ClarabelQp:
        """A solver with clarabel's defaults built from this tick's (dense) H and A:
        clarabel equilibrates once, at construction, so a solver built for other data
        would carry a scaling that fits this problem no better than none."""
        P, A_sparse = self._qp.P_pattern.copy(), self._qp.A_pattern.copy()
        P.data, A_sparse.data = self._qp.dense_data(H, A)
        return ClarabelQp(P, A_sparse)

    def _fallback(
        self,
        previous: float,
        status: str,
        solve_time: float,
        steer_limit: float = math.inf,
        iterations: int = 0,
    ) -> LateralCommand:
        """Hold the previous command (clipped to the limits); count the failure."""
        self.failures += 1
        held = previous if math.isfinite(previous) else self._last_steer
        limit = self.vehicle.max_steer if math.isnan(steer_limit) else self._limit(steer_limit)
        held = min(max(held, -limit), limit)
        self._last_steer = held
        return LateralCommand(held, status, solve_time, iterations, False, self._qp.solver)


def _constraint_rows(n_out: int, nc: int) -> RowBlocks:
    """The MPC's rows on z = [Du | eps]: ones where Theta goes (filled every tick)."""
    rows = RowBlocks(nc + 1)
    lower = np.tril(np.ones((nc, nc)))  # delta = delta_{-1} + lower @ Du
    theta = np.hstack([np.ones((n_out, nc)), -np.ones((n_out, 1))])  # y - eps, slack
    no_eps = np.zeros((nc, 1))
    rows.below("y_up", theta)  # Theta Du - eps <= ref + tol - c
    rows.below("y_down", theta)  # -Theta Du - eps <= tol - ref + c
    rows.below("steer_up", np.hstack([lower, no_eps]))
    rows.below("steer_down", np.hstack([-lower, no_eps]))
    rows.below("rate_up", np.hstack([np.eye(nc), no_eps]))
    rows.below("rate_down", np.hstack([-np.eye(nc), no_eps]))
    rows.below("eps", np.r_[np.zeros(nc), -1.0][None, :])  # -eps <= 0
    return rows
