"""Helpers for the acceptance tests of the master `railbridge` (tests/python/test_master_*.py):
building the test FMUs of tests/fmus, running the release binary, and comparing its results
CSV with fmpy's simulate_fmu column by column."""

import functools
import importlib.util
import os
import subprocess
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu
from fmpy.util import read_csv

REPO = Path(__file__).resolve().parents[2]
RAILBRIDGE = REPO / "target" / "release" / "railbridge"
PROJECT_FMU = REPO / "target" / "fmu" / "TrainTrackBridge.fmu"

# The master and fmpy run the same FMU with the same settings: the same doubles, up to rounding.
RELATIVE_TOLERANCE = 1e-12


def _load_builder():
    spec = importlib.util.spec_from_file_location("fmu_builder", REPO / "tests" / "fmus" / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


builder = _load_builder()


@functools.cache
def master() -> Path:
    """The release binary, built once per test session (a no-op when it is up to date), or
    the binary named by the environment variable RAILBRIDGE_BIN, if set."""
    if os.environ.get("RAILBRIDGE_BIN"):
        return Path(os.environ["RAILBRIDGE_BIN"])
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "-p", "railbridge", "--bin", "railbridge"],
        cwd=REPO,
        check=True,
    )
    assert RAILBRIDGE.is_file(), f"cargo build did not produce {RAILBRIDGE}"
    return RAILBRIDGE


@functools.cache
def built_fmu(name: str) -> Path:
    """target/test-fmus/NAME.fmu, built from tests/fmus once per test session."""
    return builder.build_fmu(name)


def run_master(*args, cwd=None, env=None, timeout=120) -> subprocess.CompletedProcess:
    """Runs `railbridge ARGS...` and returns the finished process (text stdout/stderr)."""
    return subprocess.run(
        [str(master()), *map(str, args)],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def simulate(fmu, out_csv: Path, *options, env=None) -> np.ndarray:
    """`railbridge simulate FMU OPTIONS... -o OUT_CSV`, which must succeed; returns the CSV as
    fmpy's read_csv reads it."""
    done = run_master("simulate", fmu, *options, "-o", out_csv, env=env)
    assert done.returncode == 0, f"railbridge simulate failed:\n{done.stderr}"
    assert "panicked" not in done.stderr
    return read_csv(out_csv)


def fmpy_simulate(fmu, **settings) -> np.ndarray:
    """fmpy's simulate_fmu with the given settings; the independent reference."""
    return simulate_fmu(str(fmu), **settings)


def assert_same_results(got: np.ndarray, reference: np.ndarray):
    """Same columns in the same order, same number of rows, every value equal to the
    reference's within RELATIVE_TOLERANCE (Booleans and Integers compared as numbers)."""
    assert got.dtype.names == reference.dtype.names, (
        f"columns differ: railbridge {got.dtype.names}, fmpy {reference.dtype.names}"
    )
    assert len(got) == len(reference), f"rows differ: railbridge {len(got)}, fmpy {len(reference)}"
    for name in reference.dtype.names:
        np.testing.assert_allclose(
            got[name],
            reference[name].astype(np.float64),
            rtol=RELATIVE_TOLERANCE,
            atol=0.0,
            err_msg=f"column {name!r}",
        )


def env_with(**variables) -> dict:
    """This process's environment plus VARIABLES."""
    env = dict(os.environ)
    env.update({key: str(value) for key, value in variables.items()})
    return env
