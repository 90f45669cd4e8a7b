"""The one progress display of ``sumo-apf run`` and ``batch``: a tqdm bar on stderr.

Shown on a terminal only (tqdm's ``disable=None``: off when stderr is not a TTY, so logs
and pipes get no carriage-return noise), and never with ``quiet``. A run without a bar
does not import tqdm (~50 ms of a process start, its multiprocessing lock).
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from tqdm import tqdm


def progress_bar(total: float, unit: str, desc: str, initial: float = 0, quiet: bool = False,
                 stream=None) -> tqdm:  # fmt: skip
    """A bar of ``total`` ``unit``s on ``stream`` (default stderr), with elapsed time and ETA."""
    from tqdm import tqdm

    return tqdm(
        total=total,
        initial=initial,
        unit=unit,
        desc=desc,
        file=stream if stream is not None else sys.stderr,
        disable=True if quiet else None,
        dynamic_ncols=True,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} {unit} "
        "[{elapsed}<{remaining}{postfix}]",
    )


class RunProgress:
    """The ``progress`` callback of ``cosim.run``: distance along the route, and sim time."""

    def __init__(self, desc: str = "run", quiet: bool = False, stream=None) -> None:
        self.desc, self.quiet, self.stream = desc, quiet, stream
        self.bar: tqdm | None = None
        shown_on = stream if stream is not None else sys.stderr
        # tqdm's disable=None: off only on a stream that says it is no terminal
        self.shown = not quiet and (not hasattr(shown_on, "isatty") or shown_on.isatty())

    def __call__(self, t: float, s: float, length: float) -> None:
        """``t`` [s] simulation time, ``s`` [m] along the route of ``length`` [m]."""
        if not self.shown:
            return
        if self.bar is None:
            self.bar = progress_bar(length, "m", self.desc, quiet=self.quiet, stream=self.stream)
        self.bar.set_postfix_str(f"t = {t:.1f} s", refresh=False)
        # update() redraws at most every tqdm.mininterval (0.1 s), not every SUMO step
        self.bar.update(min(max(s, 0.0), length) - self.bar.n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
