"""Shared test settings: property tests draw the same examples on every run (stable CI);
a fresh interpreter's imports, for the tests of what a start loads."""

import subprocess
import sys

import pytest
from hypothesis import settings

settings.register_profile("project", derandomize=True, deadline=None)
settings.load_profile("project")


@pytest.fixture
def imports_of():
    """``imports_of(code)``: the modules a fresh interpreter holds after running ``code``."""

    def run(code: str) -> set[str]:
        probe = f"{code}\nimport sys\nprint(' '.join(sys.modules))"
        out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                             check=True)  # fmt: skip
        return set(out.stdout.split())

    return run
