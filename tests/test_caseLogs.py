"""CPU time of a case run in pieces (python/oversed/logs.py).

The mesh sequence (Table 9) reports the CPU a freed run cost. A long run is
continued from its last written time (startFrom latestTime), so the log of
the interrupted piece holds steps that the next piece redoes, and a piece
may run on several ranks. Synthetic logs with known ExecutionTimes check
that each redone step is paid once and every rank is counted.
"""

import pytest

from oversed import logs


def write_log(path, n_procs, start, dt, n_steps, cpu_per_step):
    """A solver log of n_steps steps of dt after start, CPU linear in steps."""
    lines = ["/*---------------------------------------------------------------------------*\\",
             "Build  : synthetic", f"nProcs : {n_procs}", "", "Starting time loop", ""]
    for k in range(1, n_steps + 1):
        lines += [f"deltaT = {dt:g}", f"Time = {start + k * dt:g}", "",
                  "GAMG:  Solving for p_rbgh, Initial residual = 1, Final residual = 1e-3",
                  f"ExecutionTime = {k * cpu_per_step:g} s  ClockTime = {k} s", ""]
    path.write_text("\n".join(lines))


def test_serial_log_gives_its_last_execution_time(tmp_path):
    write_log(tmp_path / "log.overSedDyMFoam", 1, 0.0, 0.01, 50, 2.0)
    assert logs.solver_cpu(tmp_path) == pytest.approx(100.0)


def test_restart_pays_redone_steps_once_and_counts_every_rank(tmp_path):
    # serial piece 0 -> 0.37 s (37 steps of 3 s), killed; the case wrote 0.3
    write_log(tmp_path / "log.overSedDyMFoam", 1, 0.0, 0.01, 37, 3.0)
    # serial restart from 0.3 to 0.55 (25 steps of 3 s), killed; 0.5 written
    write_log(tmp_path / "log.overSedDyMFoam.2", 1, 0.3, 0.01, 25, 3.0)
    # two ranks from 0.5 to 1.0 (50 steps of 1.7 s per rank)
    write_log(tmp_path / "log.overSedDyMFoam.10", 2, 0.5, 0.01, 50, 1.7)
    expected = 30 * 3.0 + 20 * 3.0 + 2 * 50 * 1.7
    assert logs.solver_cpu(tmp_path) == pytest.approx(expected)
    # the unclipped sum over-counts the 12 redone steps (and one rank)
    naive = 37 * 3.0 + 25 * 3.0 + 50 * 1.7
    assert abs(naive - expected) > 30


def test_logs_of_other_tools_are_ignored(tmp_path):
    write_log(tmp_path / "log.overSedDyMFoam", 1, 0.0, 0.01, 10, 1.0)
    (tmp_path / "log.overSedDyMFoam.old").write_text("ExecutionTime = 1e6 s\n")
    assert logs.solver_cpu(tmp_path) == pytest.approx(10.0)


def test_cpu_up_to_a_time_matches_a_running_case(tmp_path):
    # heights post-processed to 0.8 s while the log went on to 1.0 s
    write_log(tmp_path / "log.overSedDyMFoam", 1, 0.0, 0.01, 40, 3.0)
    write_log(tmp_path / "log.overSedDyMFoam.2", 2, 0.3, 0.01, 70, 1.0)
    assert logs.solver_cpu(tmp_path, until=0.8) == pytest.approx(
        30 * 3.0 + 2 * 50 * 1.0)
    assert logs.solver_cpu(tmp_path, until=0.2) == pytest.approx(20 * 3.0)
