# SPDX-License-Identifier: GPL-3.0-or-later
"""Numbers read from the logs of a case: the cell count (checkMesh), the
solver's CPU and clock time (ExecutionTime, ClockTime of its time steps).

solver_cpu sums the logs of a run made in pieces (log.overSedDyMFoam and the
logs of its restarts, log.overSedDyMFoam.<n>).  A restart goes back to the
last written time, so of each log but the last only the CPU up to the start
of the next one counts (the steps it redoes are paid once); a piece run in
parallel counts every rank: its ExecutionTime is the master's CPU and each
of the nProcs ranks of the log header runs as long."""

import pathlib
import re

_TIMES = re.compile(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s")


def last_float(path, pattern):
    """The last match of pattern's group in the file, nan if none (or no
    file)."""
    path = pathlib.Path(path)
    values = re.findall(pattern, path.read_text()) if path.is_file() else []
    return float(values[-1]) if values else float("nan")


def cells(case):
    """Number of cells in the case's log.checkMesh."""
    return int(last_float(pathlib.Path(case) / "log.checkMesh",
                          r"\n\s*cells:\s+(\d+)"))


def execution_time(log):
    """(ExecutionTime, ClockTime) [s] at the end of a solver log, (nan, nan)
    without one."""
    log = pathlib.Path(log)
    found = _TIMES.findall(log.read_text()) if log.is_file() else []
    return tuple(map(float, found[-1])) if found else (float("nan"),) * 2


def piece(log):
    """(ranks, steps) of one solver log, read once: nProcs of its header (1
    without one) and (time, deltaT, ExecutionTime) of every time step."""
    log = pathlib.Path(log)
    text = log.read_text() if log.is_file() else ""
    n_procs = re.search(r"\nnProcs\s*:\s*(\d+)", text)
    steps = [(float(t), float(dt or 0), float(cpu)) for dt, t, cpu in re.findall(
        r"\n(?:deltaT = (\S+)\n)?Time = (\S+)\n.*?\nExecutionTime = (\S+) s",
        text, re.S)]
    return (int(n_procs.group(1)) if n_procs else 1), steps


def solver_cpu(case, until=float("inf"), application="overSedDyMFoam"):
    """CPU seconds the solver spent on the case up to simulated time until
    (all of it by default): the CPU of a run still going matches the time of
    its last post-processed result, whatever the log reached since."""
    case = pathlib.Path(case)
    logs = [case / f"log.{application}"] + sorted(
        (p for p in case.glob(f"log.{application}.*") if p.suffix[1:].isdigit()),
        key=lambda p: int(p.suffix[1:]))
    pieces = [pc for pc in map(piece, logs) if pc[1]]
    total = 0.0
    for k, (n_ranks, history) in enumerate(pieces):
        end = until
        if k + 1 < len(pieces):
            t, dt, _ = pieces[k + 1][1][0]
            end = min(end, t - dt)
        done = [s for s in history if s[0] <= end * (1 + 1e-9)]
        if done:
            total += n_ranks * done[-1][2]
    return total
