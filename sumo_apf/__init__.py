"""SUMO co-simulation of the structured-road APF planner and MPC tracker of Zhang et al. 2021.

As a library: ``Fleet`` attaches the planner and tracker to vehicles of your own TraCI or
libsumo simulation (``Selection``: by id, by vType or a penetration share); see the
README's "Your own TraCI loop".
"""

__version__ = "0.1.0"

__all__ = ["Fleet", "Selection", "__version__"]


def __getattr__(name: str):
    # Lazy: ``import sumo_apf`` stays cheap (the CLI's --help, the batch parent).
    if name in ("Fleet", "Selection"):
        from sumo_apf import fleet

        return getattr(fleet, name)
    raise AttributeError(f"module 'sumo_apf' has no attribute {name!r}")
