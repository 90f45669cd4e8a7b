"""The paper's speed planners under their former module name: the lane-change QP
(``lane_change_speed``, eqs 15-20), the car-following MPC (``car_following``, eqs
21-23) and what they share (``speed_qp``). Import from those modules."""

from sumo_apf.planning.car_following import (
    CarFollowingMpc,
    car_following_matrices,
    leader_disturbance,
)
from sumo_apf.planning.lane_change_speed import (
    LaneChangeSpeedPlanner,
    OtherVehicles,
    nominal_positions,
)
from sumo_apf.planning.speed_qp import (
    SpeedPlan,
    predict_constant_accel,
    solver_settings,
    speed_along,
)

__all__ = [
    "CarFollowingMpc",
    "LaneChangeSpeedPlanner",
    "OtherVehicles",
    "SpeedPlan",
    "car_following_matrices",
    "leader_disturbance",
    "nominal_positions",
    "predict_constant_accel",
    "solver_settings",
    "speed_along",
]
