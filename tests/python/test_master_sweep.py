"""`railbridge sweep` (issue 4): one row per point, in the order of the points, holding the
swept parameters' values and the chosen outputs' final values; each row equals the last row
of a separate `railbridge simulate` run with the same values (the reference)."""

import csv
from pathlib import Path

import numpy as np
import pytest

from fmus import RELATIVE_TOLERANCE, built_fmu, run_master, simulate


def read_sweep(path: Path) -> tuple[list[str], np.ndarray]:
    """The header (quotes stripped) and the rows of a sweep CSV, as floats."""
    with open(path, newline="") as table:
        rows = list(csv.reader(table))
    header = [name.strip().strip('"') for name in rows[0]]
    values = np.array([[float(literal) for literal in row] for row in rows[1:] if row])
    return header, values


def sweep(fmu, out: Path, *options) -> tuple[list[str], np.ndarray]:
    done = run_master("sweep", fmu, *options, "-o", out)
    assert done.returncode == 0, f"railbridge sweep failed:\n{done.stderr}"
    assert "panicked" not in done.stderr
    return read_sweep(out)


CASES = [
    pytest.param(
        "Dahlquist", "k", "k=-2:-1:0.5", [-2.0, -1.5, -1.0], ["--set", "x0=3"], ["x"], "2",
        id="real-range",
    ),
    pytest.param(
        "Dahlquist", "x0", "x0=0.5,2", [0.5, 2.0], ["--set", "k=-0.25"], ["x"], "1",
        id="real-list",
    ),
    pytest.param(
        "TypeMix", "shape", "shape=1,2,3", [1, 2, 3], ["--set", "gain=1.5"], ["y", "count"], "2",
        id="enumeration-list",
    ),
]


@pytest.mark.parametrize("model, name, param, points, sets, outputs, jobs", CASES)
def test_sweep_rows_equal_separate_runs(tmp_path, model, name, param, points, sets, outputs, jobs):
    fmu = built_fmu(model)
    header, rows = sweep(
        fmu, tmp_path / "sweep.csv", "--param", param, *sets, "--outputs", ",".join(outputs),
        "--jobs", jobs,
    )
    for column in [name, *outputs]:
        assert column in header, f"no column {column!r} in the sweep's header {header}"
    assert len(rows) == len(points), f"{len(rows)} rows for {len(points)} points"
    np.testing.assert_array_equal(rows[:, header.index(name)], points)
    for i, value in enumerate(points):
        run = simulate(fmu, tmp_path / f"run{i}.csv", *sets, "--set", f"{name}={value}")
        for output in outputs:
            np.testing.assert_allclose(
                rows[i, header.index(output)],
                run[output][-1],
                rtol=RELATIVE_TOLERANCE,
                atol=0.0,
                err_msg=f"point {name}={value}, output {output}",
            )


def test_sweep_of_two_points_in_parallel_equals_serial(tmp_path):
    fmu = built_fmu("MassSpringDamper")
    options = ["--param", "k=1,9", "--outputs", "x,v"]
    parallel = sweep(fmu, tmp_path / "parallel.csv", *options, "--jobs", "2")
    serial = sweep(fmu, tmp_path / "serial.csv", *options, "--jobs", "1")
    assert parallel[0] == serial[0]
    np.testing.assert_array_equal(parallel[1], serial[1])
    # Different stiffness, different final state: the parameter reached each instance.
    assert parallel[1][0, parallel[0].index("x")] != parallel[1][1, parallel[0].index("x")]
