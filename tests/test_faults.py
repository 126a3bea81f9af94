"""Run-time faults: each case provokes one fault that the solution guard
(applications/solvers/overSedDyMFoam/solutionGuard.H, stopOnFault.H) must
catch, and checks that the solver stops cleanly:

- non-zero exit status with a FOAM FATAL ERROR that says what failed and
  where (field, cell, value; or the reason), no crash (stack trace);
- the last good time (the start of the failed step) is written, marked by
  <time>/uniform/lastGood (fault, failedAtTime), and nothing after it;
- the time directories written before are intact and readable (finite
  fields; for the column byte-identical to an uninterrupted run).

Faults (FOAM_SIGFPE=true, as conftest sets it):
- diverging velocity: the settling column with deltaT 0.2 s (adjustTimeStep
  off) blows up after five steps (U.a > maxVelocity, default 1e3 m/s);
- cell volume <= 0: the M0 falling sphere pushed into the outer wall by an
  initial velocity of 5 m/s (fixed deltaT 1e-3 s); on a morphing mesh the
  cells invert long before the body could leave the domain;
- body leaving the domain: the same sphere with a motion that only moves a
  cell zone far from the body (innerDistance 0, outerDistance 2 mm): the
  mesh stays where it is and the body's centre leaves the mesh bounds;
- linear solvers at maxIter: p_rbgh with maxIter 1 and tolerance 1e-30,
  solutionChecks { maxNonConvergedSteps 2; }.

Known defect (xfail, strict: it fails as soon as the solver is fixed, so
that the marker is removed; README "Troubleshooting", "Faults during a
run"):
- an impulsive body start (10 m/s in the first step of 1e-3 s) makes the
  GAMG p_rbgh solve produce NaN: SIGFPE before the guard can check.
"""

import pathlib
import re

import numpy as np
import pytest

from conftest import run
from oversed.foam import read_internal
from smallCases import (add_to_control, build_column, build_sphere, copy,
                        edit, set_controls, time_dirs)

NCELLS_COLUMN, NCELLS_SPHERE = 100, 768
R_OUTER, R_BODY = 0.04995, 0.0075

LAST_GOOD = re.compile(r'the last good time (\S+) is written \(marked by '
                       r'"(\S+)/uniform/lastGood"\)')


@pytest.fixture(scope="module")
def templates(tmp_path_factory):
    root = tmp_path_factory.mktemp("faultTemplates")
    return {"column": build_column(root), "sphere": build_sphere(root)}


def run_to_fault(case):
    proc = run("overSedDyMFoam", case, log="log.overSedDyMFoam", check=False,
               timeout=120)
    out = proc.stdout
    fatal = out[out.find("FOAM FATAL"):] if "FOAM FATAL" in out \
        else out[-3000:]
    print(fatal)
    return proc.returncode, out, fatal


def read_last_good(case, time):
    text = (pathlib.Path(case) / time / "uniform" / "lastGood").read_text()
    fault = re.search(r'fault\s+"([^"]*)";', text).group(1)
    failed = float(re.search(r"failedAtTime\s+([^;\s]+);", text).group(1))
    return fault, failed


def check_finite(case, time, fields, ncells):
    for name in fields:
        values = read_internal(pathlib.Path(case) / time / name, ncells)
        assert len(values) == ncells, (time, name)
        assert np.all(np.isfinite(values)), (time, name)


def check_stopped(case, returncode, out, fatal, pattern, fields, ncells):
    """The common checks of a clean stop; returns the last good time."""
    assert returncode == 1, f"exit status {returncode}:\n{out[-3000:]}"
    assert "FOAM FATAL ERROR" in out, out[-3000:]
    assert "printStack" not in out, fatal
    assert re.search(pattern, fatal), f"{pattern!r} not in:\n{fatal}"

    match = LAST_GOOD.search(fatal)
    assert match, fatal
    good = match.group(1)
    assert match.group(2) == good
    fault, failed = read_last_good(case, good)
    assert re.search(pattern, fault), fault
    assert failed > float(good)

    # nothing after the last good time; every time directory readable
    times = time_dirs(case)
    assert times and times[-1] == good, times
    for time in times:
        check_finite(case, time, fields, ncells)
        assert (time == good) == \
            (pathlib.Path(case) / time / "uniform" / "lastGood").is_file()
    return good


def body_centre(case, time):
    """Centre of rotation (= centre of mass here) of the 6-DoF state."""
    text = (pathlib.Path(case) / time / "uniform" /
            "sixDoFRigidBodyMotionState").read_text()
    values = re.search(r"centreOfRotation\s+\(([^)]*)\)", text).group(1)
    return np.array([float(v) for v in values.split()])


# Diverging velocity ------------------------------------------------------

# The column with deltaT 0.2 s blows up in the sixth step (at 1.2 s): the
# last good time is 1 s
COLUMN_LAST_GOOD = "1"
COLUMN_RESTART_END = "1.15"


def diverging_column(template, dest, endTime="4", writeInterval="0.6"):
    case = copy(template, dest)
    set_controls(case, deltaT="0.2", adjustTimeStep="no", endTime=endTime,
                 writeControl="runTime", writeInterval=writeInterval)
    return case


@pytest.fixture(scope="module")
def diverged(templates, tmp_path_factory):
    """The diverging column and the same case stopped cleanly at the last
    good time (COLUMN_LAST_GOOD), with every step written."""
    root = tmp_path_factory.mktemp("diverged")
    case = diverging_column(templates["column"], root / "case")
    result = run_to_fault(case)
    clean = diverging_column(templates["column"], root / "clean",
                             endTime=COLUMN_LAST_GOOD, writeInterval="0.2")
    run("overSedDyMFoam", clean, log="log.overSedDyMFoam")
    return case, result, clean


def test_diverging_velocity(diverged):
    case, (returncode, out, fatal), clean = diverged
    good = check_stopped(
        case, returncode, out, fatal,
        r"Field U\.[ab] above maxVelocity 1000 in cell \d+ at \([^)]*\): "
        r"\([^)]*\)",
        ["alpha.a", "U.a", "U.b"], NCELLS_COLUMN)
    assert good == COLUMN_LAST_GOOD and time_dirs(case) == ["0.6", COLUMN_LAST_GOOD]
    # the state written before the fault is that of an uninterrupted run
    for name in ("alpha.a", "U.a", "U.b", "p_rbgh", "phi.a", "phi.b"):
        assert (case / "0.6" / name).read_bytes() == \
            (clean / "0.6" / name).read_bytes(), name
    # the restored fields are those before the blow-up
    for name in ("U.a", "U.b"):
        assert np.max(np.abs(read_internal(case / good / name,
                                           NCELLS_COLUMN))) < 1e3
    alpha = read_internal(case / good / "alpha.a", NCELLS_COLUMN)
    assert alpha.min() >= 0 and alpha.max() <= 0.625


def test_last_good_time_is_the_state_of_that_time(diverged):
    case, _, clean = diverged
    for name in ("alpha.a", "U.a", "U.b", "p_rbgh", "phi.a", "phi.b"):
        assert (case / COLUMN_LAST_GOOD / name).read_bytes() == \
            (clean / COLUMN_LAST_GOOD / name).read_bytes(), name


def test_restart_from_last_good_time(diverged, tmp_path):
    """What the message tells the user to do: restart from the last good
    time with a small time step."""
    case = copy(diverged[0], tmp_path / "restart")
    set_controls(case, startFrom="latestTime", adjustTimeStep="yes",
                 maxDeltaT="1e-3", endTime=COLUMN_RESTART_END,
                 writeControl="adjustableRunTime", writeInterval="0.05")
    run("overSedDyMFoam", case, log="log.restart")
    assert time_dirs(case)[-1] == COLUMN_RESTART_END


def test_diverging_without_last_good_state(templates, tmp_path):
    """solutionChecks { writeLastGood no; }: no copy of the step start is
    kept, so the failed step is reported and nothing is written; the time
    directories written before (0.6 s) are those of the run with the last
    good state, byte for byte, and a restart starts from them."""
    case = diverging_column(templates["column"], tmp_path / "case")
    add_to_control(case, "solutionChecks { writeLastGood no; }")
    returncode, out, fatal = run_to_fault(case)
    assert returncode == 1 and "printStack" not in out, out[-3000:]
    assert re.search(r"Field U\.[ab] above maxVelocity 1000", fatal), fatal
    assert "no last good time kept (solutionChecks writeLastGood no)" in fatal
    assert time_dirs(case) == ["0.6"], time_dirs(case)
    assert not (case / "0.6" / "uniform" / "lastGood").exists()
    reference = diverging_column(templates["column"], tmp_path / "reference",
                                 endTime="0.6")
    run("overSedDyMFoam", reference, log="log.overSedDyMFoam")
    for name in ("alpha.a", "U.a", "U.b", "p_rbgh"):
        assert (case / "0.6" / name).read_bytes() == \
            (reference / "0.6" / name).read_bytes(), name


def test_restart_from_clean_state(diverged, tmp_path):
    """Control of the test above: the same restart from the true state at
    last good time runs to the end."""
    case = copy(diverged[2], tmp_path / "restart")
    set_controls(case, startFrom="latestTime", adjustTimeStep="yes",
                 maxDeltaT="1e-3", endTime=COLUMN_RESTART_END,
                 writeControl="adjustableRunTime", writeInterval="0.05")
    run("overSedDyMFoam", case, log="log.restart")
    assert time_dirs(case)[-1] == COLUMN_RESTART_END


# Mesh motion inverting cells -----------------------------------------------

def pushed_sphere(template, dest, speed):
    case = copy(template, dest)
    set_controls(case, deltaT="1e-3", adjustTimeStep="no", endTime="0.05",
                 writeControl="timeStep", writeInterval="4")
    edit(case / "constant" / "dynamicMeshDict", "    rhoObject       1120;",
         f"    rhoObject 1120; velocity (0 0 -{speed});")
    return case


def test_mesh_motion_inverting_cells(templates, tmp_path):
    case = pushed_sphere(templates["sphere"], tmp_path / "case", 5)
    # the travel limit at the fold itself, so that the cells do invert
    edit(case / "constant" / "dynamicMeshDict", "    outerDistance   0.049;",
         "    outerDistance   0.049; maxTravelFraction 1;")
    good = check_stopped(
        case, *run_to_fault(case),
        r"Mesh motion made a cell volume non-positive in cell \d+ at "
        r"\([^)]*\): V = -\d",
        ["U.b", "p_rbgh"], NCELLS_SPHERE)
    assert float(good) > 0.01
    # the body is still well inside: on a morphing mesh the cells between
    # body and wall invert long before the body could leave the domain
    centre = body_centre(case, good)
    assert -R_OUTER + R_BODY < centre[2] < 0
    # the mesh of the last good time is valid
    proc = run(f"checkMesh -time {good}", case, log="log.checkMesh",
               check=False)
    assert "Mesh OK" in proc.stdout or \
        "Zero or negative cell volume" not in proc.stdout, proc.stdout[-2000:]


@pytest.mark.xfail(strict=True, reason=(
    "an impulsive start (1 cm in the first step, several cells) makes GAMG's "
    "coarsest-level PCG produce NaN in p_rbgh: SIGFPE (stack trace) before "
    "the guard checks; nothing is written"))
def test_impulsive_body_start(templates, tmp_path):
    case = pushed_sphere(templates["sphere"], tmp_path / "case", 10)
    returncode, out, fatal = run_to_fault(case)
    assert returncode == 1 and "printStack" not in out, out[-3000:]
    assert LAST_GOOD.search(fatal), fatal


# Body leaving the domain -------------------------------------------------

TOPOSET = """FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name far; type cellSet; action new; source boxToCell;
      box (-1 -1 0.035) (1 1 1); }
    { name far; type cellZoneSet; action new; source setToCellZone;
      set far; }
);
"""


def test_body_leaving_the_domain(templates, tmp_path):
    case = pushed_sphere(templates["sphere"], tmp_path / "case", 5)
    dynamic = case / "constant" / "dynamicMeshDict"
    edit(dynamic, "motionSolver        sixDoFRigidBodyMotion;",
         "motionSolver sixDoFRigidBodyMotion;\ncellZone far;")
    edit(dynamic, "innerDistance   0.005;", "innerDistance 0;")
    edit(dynamic, "outerDistance   0.049;", "outerDistance 0.002;")
    (case / "system" / "topoSetDict").write_text(TOPOSET)
    run("topoSet", case, log="log.topoSet")

    good = check_stopped(
        case, *run_to_fault(case),
        r"The body has left the domain: its centre \([^)]*\) outside "
        r"the mesh bounds \(-0\.04995 -0\.04995 -0\.04995\) "
        r"\(0\.04995 0\.04995 0\.04995\)",
        ["U.b", "p_rbgh"], NCELLS_SPHERE)
    # the restored body state is the one before it left
    centre = body_centre(case, good)
    assert -R_OUTER <= centre[2] < -0.03, centre


# Linear solvers at maxIter -----------------------------------------------

def test_linear_solver_at_maxIter(templates, tmp_path):
    case = copy(templates["column"], tmp_path / "case")
    set_controls(case, deltaT="1e-3", adjustTimeStep="no", endTime="0.02",
                 writeControl="timeStep", writeInterval="1")
    add_to_control(case, "solutionChecks { maxNonConvergedSteps 2; }")
    edit(case / "system" / "fvSolution",
         "preconditioner  DIC;\n        tolerance       1e-12;",
         "preconditioner  DIC;\n        maxIter 1;\n        tolerance 1e-30;")

    returncode, out, fatal = run_to_fault(case)
    good = check_stopped(
        case, returncode, out, fatal,
        r"Linear solvers did not converge \(maximum iterations reached\) in "
        r"3 consecutive time steps, up to time 0\.003 "
        r"\(maxNonConvergedSteps 2\)",
        ["alpha.a", "U.a", "U.b", "p_rbgh"], NCELLS_COLUMN)
    assert good == "0.002" and time_dirs(case) == ["0.001", "0.002"]
    assert re.search(r"Solving for p_rbgh.*No Iterations 1\n", out)


# A fault in the first step -----------------------------------------------

def test_first_step_fault_keeps_initial_conditions(templates, tmp_path):
    case = copy(templates["column"], tmp_path / "case")
    set_controls(case, deltaT="1e-3", adjustTimeStep="no", endTime="0.01")
    add_to_control(case, "solutionChecks { maxVelocity 1e-6; }")
    before = {p.name: p.read_bytes() for p in (case / "0").iterdir()}

    returncode, out, fatal = run_to_fault(case)
    assert returncode == 1 and "above maxVelocity 1e-06" in fatal, fatal
    assert (case / "0" / "uniform" / "lastGood").is_file()
    after = {p.name: p.read_bytes() for p in (case / "0").iterdir()
             if p.is_file()}
    assert after == before
