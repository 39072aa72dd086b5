"""`railbridge-dask sweep` (issue 13) on a real Dask cluster: a `dask scheduler` and two
single-threaded `dask worker` processes on localhost, started and stopped here (ports chosen
by the OS, every process killed at the end, with its children). The reference is
`railbridge sweep` of the same description: the files must be byte-identical.

The sweeps are 2 × 3 runs on a 20 m span at 80 and 100 km/h, 1.5 s of simulated time each:
cheap, yet long enough (about half a second of wall time) to be caught in flight."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fmus import REPO, master, run_master

DASK = Path(sys.executable).with_name("dask")
SWEEP = [
    "--param", "speed=80:100:20",
    "--param", "seed=1,2,3",
    "--set", "roughness=german_high",
    "--set", "spans=20",
    "--set", "approach_length=10",
    "--stop-time", "1.5",
    "--step", "0.05",
]
RUNS = 6
TIMEOUT = 120  # seconds: any wait of these tests


class Cluster:
    """A scheduler and `workers` single-threaded workers, each in a process group of its own
    (so that stopping it also stops the master processes it started). With `own_sessions`
    false they stay in this process's session, where the kernel's autogroup scheduling gives
    them the CPU share of one program, as for `railbridge sweep` (the measurement needs that)."""

    def __init__(self, directory: Path, workers: int = 2, own_sessions: bool = True):
        self.directory = directory
        self.own_sessions = own_sessions
        self.scheduler_file = directory / "scheduler.json"
        self.processes: list[subprocess.Popen] = []
        self.scheduler = self._start(
            "scheduler", "scheduler", "--scheduler-file", self.scheduler_file, "--host", "127.0.0.1",
            "--port", "0", "--no-dashboard",
        )
        deadline = time.monotonic() + TIMEOUT
        while not self.scheduler_file.exists():
            self._check_alive(deadline)
            time.sleep(0.05)
        self.address = json.loads(self.scheduler_file.read_text())["address"]
        self.workers = [self._start_worker(n) for n in range(workers)]
        self.wait_for_workers(workers)

    def _start_worker(self, n: int) -> subprocess.Popen:
        # No nanny: the pid is the worker's own, and a killed worker stays dead.
        return self._start(
            f"worker{n}", "worker", "--scheduler-file", self.scheduler_file, "--nthreads", "1",
            "--no-nanny", "--no-dashboard", "--host", "127.0.0.1", "--name", f"worker{n}",
        )

    def replace_worker(self, n: int):
        """A new worker in place of worker `n` (after a test killed it)."""
        self.workers[n] = self._start_worker(n)
        self.wait_for_workers(len(self.workers))

    def _start(self, name: str, *args) -> subprocess.Popen:
        log = open(self.directory / f"{name}.log", "w")
        process = subprocess.Popen(
            [str(DASK), *map(str, args)], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=self.own_sessions, process_group=None if self.own_sessions else 0, cwd=self.directory,
        )
        log.close()
        self.processes.append(process)
        return process

    def _check_alive(self, deadline: float):
        for process in self.processes:
            if process.poll() is not None:
                raise AssertionError(f"a Dask process exited ({process.args}):\n{self.logs()}")
        if time.monotonic() > deadline:
            raise AssertionError(f"the Dask cluster did not start in {TIMEOUT} s:\n{self.logs()}")

    def wait_for_workers(self, count: int):
        from distributed import Client

        with Client(self.address, timeout="30s") as client:
            client.wait_for_workers(count, timeout=TIMEOUT)

    def logs(self) -> str:
        return "\n".join(f"--- {log.name}\n{log.read_text()[-3000:]}" for log in sorted(self.directory.glob("*.log")))

    def stop(self):
        for process in reversed(self.processes):
            _kill_group(process, signal.SIGTERM)
        for process in reversed(self.processes):
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
            _kill_group(process, signal.SIGKILL)  # and every master process it left behind
            process.wait(timeout=10)


def _kill_group(process: subprocess.Popen, sig: int):
    try:
        os.killpg(process.pid, sig)
    except ProcessLookupError:
        pass


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    started = Cluster(tmp_path_factory.mktemp("dask"))
    try:
        yield started
    finally:
        started.stop()


@pytest.fixture(scope="module")
def fmu(train_track_bridge_fmu) -> Path:
    return train_track_bridge_fmu


@pytest.fixture(scope="module")
def reference(fmu, tmp_path_factory) -> str:
    """The results file of `railbridge sweep` on this machine."""
    out = tmp_path_factory.mktemp("reference") / "sweep.csv"
    done = run_master("sweep", fmu, *SWEEP, "--jobs", "2", "-o", out)
    assert done.returncode == 0, done.stderr
    return out.read_text()


def counting_master(directory: Path, name: str) -> tuple[Path, Path]:
    """A wrapper of the master that logs each run it starts (one line per process, written
    before the run begins) into its own log file: an independent count of computed runs."""
    log = directory / f"{name}.runs"
    wrapper = directory / f"{name}.sh"
    wrapper.write_text(f'#!/bin/sh\necho "$$" >> "{log}"\nexec "{Path(master()).resolve()}" "$@"\n')
    wrapper.chmod(0o755)
    return wrapper, log


def runs_in(log: Path) -> int:
    return len(log.read_text().splitlines()) if log.exists() else 0


def dask_sweep(*args, timeout=TIMEOUT, **popen) -> subprocess.Popen:
    # Ctrl-C must reach the sweep even where these tests run as a background job, whose shell
    # ignores SIGINT, an ignorance every child inherits (and Python then keeps).
    return subprocess.Popen(
        [sys.executable, "-m", "railbridge_dask.cli", "sweep", *map(str, args)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True, cwd=REPO,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **popen,
    )


def finish(process: subprocess.Popen) -> tuple[int, str, str]:
    try:
        out, err = process.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        process.kill()
        out, err = process.communicate()
        raise AssertionError(f"railbridge-dask did not finish in {TIMEOUT} s:\n{err}")
    return process.returncode, out, err


def data_rows(path: Path) -> int:
    """Complete rows (ended by a newline) below the header."""
    if not path.exists():
        return 0
    return max(path.read_text().count("\n") - 1, 0)


def test_sweep_on_a_cluster_gives_the_masters_file(cluster, fmu, reference, tmp_path):
    """Test 1: a 2 × 3 sweep (a range and a list, every output of the FMU) on two workers."""
    wrapper, log = counting_master(tmp_path, "master")
    out = tmp_path / "dask.csv"
    code, _, err = finish(dask_sweep(fmu, *SWEEP, "--scheduler", cluster.address, "--master", wrapper, "-o", out))
    assert code == 0, err
    assert out.read_text() == reference
    assert runs_in(log) == RUNS


def test_a_killed_worker_costs_a_retry(cluster, fmu, reference, tmp_path):
    """Test 2: one worker killed by its pid while it runs a point: the sweep completes, the file
    is identical, and exactly one run more than the sweep's was started (the lost one)."""
    wrapper, log = counting_master(tmp_path, "master")
    out = tmp_path / "dask.csv"
    sweep = dask_sweep(fmu, *SWEEP, "--scheduler", cluster.address, "--master", wrapper, "-o", out)
    victim = cluster.workers[0]
    deadline = time.monotonic() + TIMEOUT
    while not _running_master(victim.pid):
        assert sweep.poll() is None, f"the sweep ended before worker0 ran a point:\n{sweep.communicate()[1]}"
        assert time.monotonic() < deadline, "worker0 never started a run"
        time.sleep(0.01)
    started_before_kill = runs_in(log)
    os.kill(victim.pid, signal.SIGKILL)
    try:
        code, _, err = finish(sweep)
    finally:
        victim.wait(timeout=10)
        cluster.replace_worker(0)
    assert code == 0, err
    assert out.read_text() == reference
    assert started_before_kill < RUNS, "the kill came after every run had started"
    assert runs_in(log) == RUNS + 1, f"{runs_in(log)} runs started for {RUNS} points and one lost run"


def _running_master(pid: int) -> bool:
    """Whether the process `pid` has a child running a point (the master, or its wrapper):
    children are listed per thread, and runs start from the worker's task threads."""
    for children in Path(f"/proc/{pid}/task").glob("*/children"):
        try:
            for child in children.read_text().split():
                if b"sweep" in Path(f"/proc/{child}/cmdline").read_bytes().split(b"\0"):
                    return True
        except (FileNotFoundError, ProcessLookupError):
            continue
    return False


@pytest.mark.parametrize("how", [signal.SIGINT, signal.SIGKILL], ids=["interrupted", "killed"])
def test_a_rerun_computes_only_the_missing_runs(cluster, fmu, reference, tmp_path, how):
    """Test 3: the sweep stopped after its first rows (Ctrl-C, or killed outright), then run
    again: the second run starts exactly the runs missing from the file, and the file ends
    identical to the master's."""
    first, first_log = counting_master(tmp_path, "first")
    out = tmp_path / "dask.csv"
    sweep = dask_sweep(fmu, *SWEEP, "--scheduler", cluster.address, "--master", first, "-o", out)
    deadline = time.monotonic() + TIMEOUT
    while data_rows(out) < 1:
        assert sweep.poll() is None, f"the sweep ended early:\n{sweep.communicate()[1]}"
        assert time.monotonic() < deadline, "no row arrived"
        time.sleep(0.01)
    sweep.send_signal(how)
    code, _, err = finish(sweep)
    assert code != 0, "the stopped sweep reported success"
    if how == signal.SIGINT:
        assert "the same command computes the rest" in err, err
    kept = data_rows(out)
    assert 1 <= kept < RUNS, f"{kept} rows kept: the stop came too late to test a rerun"
    # Every row kept is a row of the reference.
    reference_rows = set(reference.splitlines()[1:])
    assert set(out.read_text().splitlines()[1:]) <= reference_rows

    second, second_log = counting_master(tmp_path, "second")
    code, _, err = finish(dask_sweep(fmu, *SWEEP, "--scheduler", cluster.address, "--master", second, "-o", out))
    assert code == 0, err
    assert runs_in(second_log) == RUNS - kept, err
    assert f"{kept} already in" in err
    assert out.read_text() == reference


def test_a_bad_value_fails_its_rows_only(cluster, fmu, tmp_path):
    """Test 4: one value the FMU refuses (seed = -3, below its minimum): its rows carry the
    parameters and the FMU's message, and every other row is the master's own row."""
    runs = [a if a != "seed=1,2,3" else "seed=1,-3,3" for a in SWEEP]
    good = [a if a != "seed=1,2,3" else "seed=1,3" for a in SWEEP]
    reference_out = tmp_path / "reference.csv"
    done = run_master("sweep", fmu, *good, "--jobs", "2", "-o", reference_out)
    assert done.returncode == 0, done.stderr
    reference = reference_out.read_text().splitlines()

    out = tmp_path / "dask.csv"
    code, _, err = finish(dask_sweep(fmu, *runs, "--scheduler", cluster.address, "-o", out))
    assert code == 1, err
    assert "2 of 6 runs failed" in err, err
    assert "run 2 (speed=80 seed=-3) failed" in err, err
    lines = out.read_text().splitlines()
    assert lines[0] == reference[0] + ',"error"'
    assert [lines[i] for i in (1, 3, 4, 6)] == [row + "," for row in reference[1:]]
    outputs = reference[0].count(",") - 1
    for line, speed in ((lines[2], 80), (lines[5], 100)):
        fields = next(csv.reader([line]))
        assert fields[:2 + outputs] == [str(speed), "-3"] + [""] * outputs, line
        assert "seed = -3 is outside its range" in fields[-1], line
