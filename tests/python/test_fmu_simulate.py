"""Acceptance 2 of issue 3: fmpy's simulate_fmu with default values runs the whole Wouri
crossing, and its outputs equal those of the physics core called directly on the same parameters
and the same communication points (relative 1e-12 of each output's range): the FMI layer adds
nothing. The direct run is fmu/tests/fmi2_direct.rs::write_direct_reference (Rust, no FMI)."""

import os
import subprocess

import numpy as np
from fmpy import read_model_description, simulate_fmu

RELATIVE = 1e-12


def direct_reference(repo_root, times, tmp_path):
    times_file = tmp_path / "times.txt"
    times_file.write_text("".join(f"{float(t)!r}\n" for t in times))
    out = tmp_path / "direct.csv"
    env = dict(os.environ, RAILBRIDGE_DIRECT_TIMES=str(times_file), RAILBRIDGE_DIRECT_OUT=str(out))
    run = subprocess.run(
        # --workspace: the same feature resolution as scripts/test's cargo test, so nothing rebuilds
        ["cargo", "test", "--release", "--quiet", "--workspace", "--test", "fmi2_direct", "--",
         "--ignored", "--exact", "write_direct_reference"],
        cwd=repo_root, env=env, capture_output=True, text=True, timeout=1800,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def test_default_crossing_equals_the_physics_called_directly(train_track_bridge_fmu, repo_root, tmp_path):
    md = read_model_description(str(train_track_bridge_fmu))
    result = simulate_fmu(str(train_track_bridge_fmu))
    stop = float(md.defaultExperiment.stopTime)
    assert result["time"][0] == 0.0
    assert abs(result["time"][-1] - stop) < 1e-9

    # The whole crossing: the last axle ends past the far approach.
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    bridge = sum(float(s) for s in start["spans"].split())
    train = 2 * (float(start["l_c"]) + float(start["l_b"]))
    assert result["front_x"][0] == -float(start["approach_length"])
    assert result["front_x"][-1] - train >= bridge + float(start["approach_length"]) - 1e-6

    direct = direct_reference(repo_root, result["time"], tmp_path)
    assert len(direct) == len(result)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    for name in outputs:
        fmu, ref = result[name], direct[name]
        scale = np.max(np.abs(ref))
        worst = np.max(np.abs(fmu - ref))
        assert worst <= RELATIVE * scale, f"{name}: off by {worst:.3g} with range {scale:.3g}"
    # Not a vacuous comparison: the deck and the contact forces did move.
    assert np.max(np.abs(result["deck_w[1]"])) > 1e-3
    assert np.max(result["contact_force[1]"]) > 1e4
