"""Parallel runs and restarts of a moving body (FOAM_SIGFPE on, conftest).

The M0 falling sphere of tutorialsDyM/FallingSphereMorphing (768 cells,
6-DoF body), 0-0.12 s at maxCo 0.2, fields written with 17 significant
digits (exact round trip of a double), every 0.04 s:

- decomposePar + mpirun -np 2: the body trajectory equals the serial one.
  Not bit for bit: the parallel sums (gSum of the forces, the inner
  products of the linear solvers) add in another order and GAMG
  agglomerates each processor's part, so the pressure differs from the
  serial one within the solver tolerance (1e-8 absolute residual); the
  trajectories agree to about 4e-8 relative, the bound is the 1e-6 asked
  for.
- a serial run stopped at 0.04 s and restarted (startFrom latestTime, body
  state from 0.04/uniform) gives the uninterrupted trajectory to 1e-8
  relative; the same for the 2-rank run restarted from processor*/0.04.
  (OpenFOAM's sixDoFRigidBodyMotion leaves the first acceleration of a
  process unrelaxed; the motion solver compensates for it on a restart,
  without which the velocity jumps by 7e-4 relative in the first step.)
"""

import os
import pathlib
import re
import time

import numpy as np
import pytest

from conftest import run
from smallCases import CYLINDER_TUTORIAL, build_sphere, copy, set_controls

END = "0.12"
STOP = "0.04"


def trajectory(case):
    """(t, z, w) of the body from all state.dat files of the case."""
    rows = []
    for path in sorted((pathlib.Path(case) / "postProcessing"
                        / "sixDoFRigidBodyMotion").glob("*/state.dat"),
                       key=lambda p: float(p.parent.name)):
        data = np.loadtxt(path, comments="#", ndmin=2)
        rows.append(data[:, [0, 3, 6]])
    data = np.vstack(rows)
    # a restart's file starts after the stop time: keep the last value per t
    _, last = np.unique(data[::-1, 0], return_index=True)
    data = data[::-1][last]
    return data[:, 0], data[:, 1], data[:, 2]


def relative_difference(a, b):
    ta, za, wa = trajectory(a)
    tb, zb, wb = trajectory(b)
    assert ta.size == tb.size and np.allclose(ta, tb, rtol=0, atol=1e-12), \
        "different time steps"
    dz = np.max(np.abs((za - za[0]) - (zb - zb[0]))) / np.max(np.abs(za - za[0]))
    dw = np.max(np.abs(wa - wb)) / np.max(np.abs(wa))
    return dz, dw


@pytest.fixture(scope="module")
def sphere(tmp_path_factory):
    root = tmp_path_factory.mktemp("parallel")
    case = build_sphere(root)
    set_controls(case, endTime=END, writeControl="adjustableRunTime",
                 writeInterval=STOP, writePrecision="17", timePrecision="10")
    return case


@pytest.fixture(scope="module")
def serial(sphere, tmp_path_factory):
    case = copy(sphere, tmp_path_factory.mktemp("serial") / "case")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=600)
    return case


def run_parallel(case, log):
    run("mpirun -np 2 overSedDyMFoam -parallel", case, log=log, timeout=600)


@pytest.fixture(scope="module")
def parallel(sphere, tmp_path_factory):
    case = copy(sphere, tmp_path_factory.mktemp("parallel2") / "case")
    run("decomposePar", case, log="log.decomposePar")
    run_parallel(case, "log.overSedDyMFoam")
    return case


def test_two_ranks_follow_the_serial_trajectory(serial, parallel):
    dz, dw = relative_difference(serial, parallel)
    print(f"2 ranks against serial: displacement {dz:.2e}, velocity {dw:.2e}")
    assert dz < 1e-6 and dw < 1e-6


def test_parallel_run_writes_the_motion_state(parallel):
    for proc in ("processor0", "processor1"):
        state = pathlib.Path(parallel) / proc / END / "uniform" \
            / "sixDoFRigidBodyMotionState"
        assert state.is_file(), state


def test_case_files_newer_than_their_decomposed_copies_are_named(
        parallel, sphere, tmp_path):
    """A field of 0/ edited after decomposePar is ignored by a -parallel run
    (it reads processor*/0): the run warns, naming the file; a fresh
    decomposition does not warn."""
    warning = "newer than their decomposed copies"
    assert warning not in (parallel / "log.overSedDyMFoam").read_text()
    case = copy(sphere, tmp_path / "edited")
    set_controls(case, endTime="0")
    run("decomposePar", case, log="log.decomposePar")
    edited = case / "0" / "U.b"
    later = time.time() + 60
    os.utime(edited, (later, later))
    out = run("mpirun -np 2 overSedDyMFoam -parallel", case, timeout=120).stdout
    message = re.search(warning + r".*?: (\d+\(.*?\))", out, re.S)
    assert message, out[-3000:]
    assert message.group(1) == "1(0/U.b)"


def test_serial_restart_continues_exactly(serial, sphere, tmp_path):
    case = copy(sphere, tmp_path / "restart")
    set_controls(case, endTime=STOP)
    run("overSedDyMFoam", case, log="log.first")
    set_controls(case, endTime=END, startFrom="latestTime")
    run("overSedDyMFoam", case, log="log.restart")
    dz, dw = relative_difference(serial, case)
    print(f"serial restart: displacement {dz:.2e}, velocity {dw:.2e}")
    assert dz < 1e-8 and dw < 1e-8


def test_parallel_restart_continues_exactly(parallel, sphere, tmp_path):
    case = copy(sphere, tmp_path / "restart")
    set_controls(case, endTime=STOP)
    run("decomposePar", case, log="log.decomposePar")
    run_parallel(case, "log.first")
    set_controls(case, endTime=END, startFrom="latestTime")
    run_parallel(case, "log.restart")
    dz, dw = relative_difference(parallel, case)
    print(f"parallel restart: displacement {dz:.2e}, velocity {dw:.2e}")
    assert dz < 1e-8 and dw < 1e-8


def surface_stress(case):
    """Rows x y z nx ny nz pS sigmaN tauT p of the cylinder faces at 0.1 s,
    sorted by position."""
    path = next(pathlib.Path(case).glob(
        "postProcessing/forcesCylinder/*/surfaceStress_0.1.dat"))
    rows = np.loadtxt(path, comments="#", ndmin=2)
    return rows[np.lexsort((rows[:, 2], rows[:, 1], rows[:, 0]))]


def test_surface_stress_gathered_from_two_ranks(tmp_path):
    """forcesSed's writeSurfaceStress on 2 ranks writes every face of the
    body once, with the serial values: the fixed cylinder of
    2DCylinderUniformGranularFlow (M0, 0.1 s), whose faces are split
    between the two processors of its simple decomposition."""
    for name, option in (("serial", ""), ("parallel", "-parallel")):
        run(f"'{CYLINDER_TUTORIAL}/Allrun' -static -mesh M0 -endTime 0.1 "
            f"-case {name} {option}", tmp_path, log=f"log.{name}", timeout=600)
    faces = []
    for proc in ("processor0", "processor1"):
        boundary = (tmp_path / "parallel" / proc / "constant" / "polyMesh"
                    / "boundary").read_text()
        block = boundary[boundary.index("cylinder"):]
        faces.append(int(block.split("nFaces")[1].split(";")[0]))
    serial = surface_stress(tmp_path / "serial")
    parallel = surface_stress(tmp_path / "parallel")
    print(f"cylinder faces per processor {faces}, serial {len(serial)}")
    assert min(faces) > 0 and sum(faces) == len(serial)
    assert parallel.shape == serial.shape
    assert np.allclose(parallel[:, :6], serial[:, :6], rtol=0, atol=1e-12)
    # the pressure of the closed domain is defined up to a constant: its
    # level, pinned by setReference only to within the solver tolerance,
    # ends 1e-2 Pa apart (1.5 % of the largest |p| on the cylinder)
    for rows in (serial, parallel):
        rows[:, 9] -= rows[:, 9].mean()
    for column, name in ((6, "pS"), (7, "sigmaN"), (9, "p")):
        difference = np.max(np.abs(parallel[:, column] - serial[:, column]))
        scale = np.max(np.abs(serial[:, column]))
        print(f"{name}: max |parallel - serial| / max = {difference / scale:.1e}")
        # the contact pressure amplifies the solver-tolerance differences of
        # alpha by (dp/dalpha)/p ~ 250 in the packing (measured 1e-5)
        assert scale > 0 and difference < 1e-3 * scale, name
