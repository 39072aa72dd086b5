"""Shared pytest fixtures.

`train_track_bridge_fmu`: the path of target/fmu/TrainTrackBridge.fmu, freshly packaged by
scripts/build-fmu once per session (a no-op rebuild when nothing changed). Set RAILBRIDGE_FMU to
test another build of it.

Markers: `bench` for measurements that report a figure rather than assert a timing.
"""

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def pytest_configure(config):
    config.addinivalue_line("markers", "bench: a measurement that reports a figure (run with -s to see it)")


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def train_track_bridge_fmu() -> Path:
    override = os.environ.get("RAILBRIDGE_FMU")
    if override:
        return Path(override)
    built = subprocess.run(
        [str(REPO / "scripts" / "build-fmu")], cwd=REPO, capture_output=True, text=True, timeout=1800
    )
    assert built.returncode == 0, f"scripts/build-fmu failed:\n{built.stderr}"
    path = Path(built.stdout.strip().splitlines()[-1])
    assert path.is_file(), path
    return path
