"""Acceptance 1 and 2 of issue 4: `railbridge simulate` writes the numbers that fmpy's
simulate_fmu computes with the same settings (same columns, relative 1e-12), on our FMU and on
FMUs the master did not make: three written in C (tests/fmus) and one exported by pythonfmu.
The independent reference is fmpy; the Dahlquist run is also checked against its closed form."""

import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.util import read_csv

from fmus import (
    PROJECT_FMU,
    RELATIVE_TOLERANCE,
    assert_same_results,
    built_fmu,
    env_with,
    fmpy_simulate,
    simulate,
)

REPO = Path(__file__).resolve().parents[2]


def write_input_csv(path: Path, name: str, table) -> Path:
    """An input table as `--input` reads it: a header `time,NAME`, then one row per sample."""
    lines = [f"time,{name}"] + [f"{t!r},{value!r}" for t, value in table]
    path.write_text("\n".join(lines) + "\n")
    return path


# --- acceptance 1: our FMU ---------------------------------------------------------------------


def test_train_track_bridge_matches_fmpy(tmp_path):
    assert PROJECT_FMU.is_file(), f"{PROJECT_FMU} is missing: scripts/build-fmu builds it"
    step = 0.01
    got = simulate(PROJECT_FMU, tmp_path / "out.csv", "--stop-time", 0.5, "--step", step)
    reference = fmpy_simulate(PROJECT_FMU, stop_time=0.5, output_interval=step)
    assert len(reference) == 51
    assert_same_results(got, reference)


# --- acceptance 2: FMUs the master did not make ------------------------------------------------


def test_dahlquist_defaults_match_fmpy_and_the_closed_form(tmp_path):
    """No time options: start, stop and step come from the DefaultExperiment (0, 1, 0.01)."""
    fmu = built_fmu("Dahlquist")
    got = simulate(fmu, tmp_path / "out.csv")
    reference = fmpy_simulate(fmu)
    assert_same_results(got, reference)
    # Explicit Euler on dx/dt = k x: x_n = x0 (1 + k h)^n, here k = -1, h = 0.01, x0 = 1.
    n = np.arange(101)
    np.testing.assert_allclose(got["time"], 0.01 * n, rtol=RELATIVE_TOLERANCE, atol=1e-15)
    np.testing.assert_allclose(got["x"], (1.0 - 0.01) ** n, rtol=1e-13, atol=0.0)


def test_dahlquist_with_set_values_and_a_shifted_start(tmp_path):
    fmu = built_fmu("Dahlquist")
    options = ["--start-time", 0.5, "--stop-time", 1.5, "--step", 0.05]
    options += ["--set", "k=-2.5", "--set", "x0=3"]
    got = simulate(fmu, tmp_path / "out.csv", *options)
    reference = fmpy_simulate(
        fmu, start_time=0.5, stop_time=1.5, output_interval=0.05, start_values={"k": -2.5, "x0": 3.0}
    )
    assert len(reference) == 21
    assert_same_results(got, reference)
    assert got["x"][0] == 3.0


def test_mass_spring_damper_with_a_force_input_matches_fmpy(tmp_path):
    """The force table ends before the stop time: both masters hold its last value."""
    fmu = built_fmu("MassSpringDamper")
    table = [(0.0, 0.0), (0.5, 2.0), (1.25, 2.0), (2.0, -1.5), (3.0, 0.75), (4.0, 0.25)]
    force = write_input_csv(tmp_path / "force.csv", "F", table)
    options = ["--stop-time", 5, "--step", 0.05, "--set", "c=0.1", "--set", "n_sub=4"]
    got = simulate(fmu, tmp_path / "out.csv", *options, "--input", force)
    reference = fmpy_simulate(
        fmu,
        stop_time=5.0,
        output_interval=0.05,
        start_values={"c": 0.1, "n_sub": 4},
        input=read_csv(force),
    )
    assert reference.dtype.names == ("time", "x", "v")
    assert_same_results(got, reference)
    # The input must have acted: without it the same run is a free decay.
    free = simulate(fmu, tmp_path / "free.csv", *options)
    assert np.max(np.abs(free["x"] - got["x"])) > 0.1


def test_last_step_is_shortened_to_the_stop_time(tmp_path):
    """h = 0.3 does not divide 1: an FMU that can handle a variable step gets a last step of
    0.1, as fmpy does (0, 0.3, 0.6, 0.9, 1)."""
    fmu = built_fmu("Dahlquist")
    got = simulate(fmu, tmp_path / "out.csv", "--stop-time", 1, "--step", 0.3)
    reference = fmpy_simulate(fmu, stop_time=1.0, output_interval=0.3)
    assert len(reference) == 5 and reference["time"][-1] == 1.0
    assert_same_results(got, reference)


def test_input_table_starting_late_holds_its_first_value(tmp_path):
    fmu = built_fmu("MassSpringDamper")
    force = write_input_csv(tmp_path / "late.csv", "F", [(0.5, 1.0), (1.0, 3.0)])
    options = ["--stop-time", 1.5, "--step", 0.25, "--input", force]
    got = simulate(fmu, tmp_path / "out.csv", *options)
    reference = fmpy_simulate(fmu, stop_time=1.5, output_interval=0.25, input=read_csv(force))
    assert_same_results(got, reference)


def test_mass_spring_damper_selected_outputs(tmp_path):
    fmu = built_fmu("MassSpringDamper")
    got = simulate(fmu, tmp_path / "out.csv", "--stop-time", 2, "--step", 0.1, "--outputs", "v")
    reference = fmpy_simulate(fmu, stop_time=2.0, output_interval=0.1, output=["v"])
    assert reference.dtype.names == ("time", "v")
    assert_same_results(got, reference)


def test_type_mix_defaults_in_fmpys_column_order(tmp_path):
    """TypeMix declares its outputs Boolean, Integer, Real, Integer; fmpy's layout groups the
    columns by type (Real, Integer, Boolean), each in declaration order."""
    fmu = built_fmu("TypeMix")
    got = simulate(fmu, tmp_path / "out.csv")
    reference = fmpy_simulate(fmu)
    assert reference.dtype.names == ("time", "y", "count", "label_length", "active")
    assert_same_results(got, reference)


SET_OF_EVERY_TYPE = [
    pytest.param(
        ["gain=1.25", "offset=-7", "enabled=true", "label=hello world", "shape=parabola"],
        {"gain": 1.25, "offset": -7, "enabled": True, "label": "hello world", "shape": 3},
        id="enumeration-by-item-name",
    ),
    pytest.param(
        ["gain=-0.5", "offset=4", "label=", "shape=1"],
        {"gain": -0.5, "offset": 4, "enabled": True, "label": "", "shape": 1},
        id="enumeration-by-value",
    ),
    pytest.param(
        ["enabled=false"],
        {"gain": 2.0, "offset": 3, "enabled": False, "label": "abc", "shape": 2},
        id="boolean-false",
    ),
]


@pytest.mark.parametrize("assignments, values", SET_OF_EVERY_TYPE)
def test_type_mix_set_of_every_type(tmp_path, assignments, values):
    fmu = built_fmu("TypeMix")
    options = ["--stop-time", 2, "--step", 0.125]
    for assignment in assignments:
        options += ["--set", assignment]
    got = simulate(fmu, tmp_path / "out.csv", *options)
    reference = fmpy_simulate(fmu, stop_time=2.0, output_interval=0.125, start_values=values)
    assert_same_results(got, reference)
    # Each value reached the FMU: the outputs follow the model's closed form (TypeMix/model.c).
    t = got["time"]
    signal = {1: np.ones_like(t), 2: t, 3: t**2}[values["shape"]]
    label_length = len(values["label"])
    y = values["gain"] * signal + values["offset"] + 0.5 * label_length
    if not values["enabled"]:
        y = np.zeros_like(t)
    np.testing.assert_allclose(got["y"], y, rtol=1e-12, atol=1e-12)
    assert np.all(got["label_length"] == label_length)
    assert np.array_equal(got["active"], values["enabled"] & (y > 0.0))
    assert np.array_equal(got["count"], np.arange(len(t)))


# --- acceptance 2: an FMU exported by another tool (pythonfmu) ---------------------------------


def libpython() -> Path:
    """The shared libpython of this interpreter. pythonfmu's Linux binary does not link it: its
    Python symbols must already be in the process (fmpy runs inside Python, a Rust master does
    not), so, as pythonfmu's README says for non-Python hosts on Linux, the master is started
    with LD_PRELOAD of this library."""
    libdir = Path(sysconfig.get_config_var("LIBDIR") or "")
    for name in (sysconfig.get_config_var("INSTSONAME"), sysconfig.get_config_var("LDLIBRARY")):
        if name and ".so" in name and (libdir / name).is_file():
            return libdir / name
    pytest.skip(f"this Python ({sys.executable}) has no shared libpython in {libdir} to preload")


def test_pythonfmu_export_matches_fmpy(tmp_path):
    pytest.importorskip("pythonfmu", reason="pythonfmu is not installed in this venv")
    script = REPO / "tests" / "fmus" / "pythonfmu" / "FirstOrderLag.py"
    subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", script, "-d", tmp_path],
        check=True,
        capture_output=True,
    )
    fmu = tmp_path / "FirstOrderLag.fmu"
    assert read_model_description(fmu).generationTool.startswith("PythonFMU")
    table = [(0.0, 0.0), (0.3, 1.0), (0.6, 1.0), (0.9, -0.5)]
    signal = write_input_csv(tmp_path / "u.csv", "u", table)
    env = env_with(LD_PRELOAD=libpython())
    options = ["--stop-time", 1.2, "--step", 0.05, "--set", "tau=0.3", "--input", signal]
    got = simulate(fmu, tmp_path / "out.csv", *options, env=env)
    reference = fmpy_simulate(
        fmu, stop_time=1.2, output_interval=0.05, start_values={"tau": 0.3}, input=read_csv(signal)
    )
    assert reference.dtype.names == ("time", "y", "steps")
    assert_same_results(got, reference)
    assert got["steps"][-1] == 24
