"""Numbers read from the logs of a tutorial case run by meshStudy,
lengthStudy and nuMaxStudy: the cell count (checkMesh) and the solver's CPU
time (its last ExecutionTime, summed over the logs of restarts,
log.overSedDyMFoam.<n>)."""

import re


def last_float(path, pattern):
    """The last match of pattern's group in the file, nan if none (or no
    file)."""
    values = re.findall(pattern, path.read_text()) if path.is_file() else []
    return float(values[-1]) if values else float("nan")


def cells(case):
    return int(last_float(case / "log.checkMesh", r"\n\s*cells:\s+(\d+)"))


def solver_cpu(case):
    logs = [case / "log.overSedDyMFoam"] + sorted(case.glob("log.overSedDyMFoam.*"))
    return sum(last_float(log, r"ExecutionTime = ([0-9.eE+-]+) s") for log in logs)
