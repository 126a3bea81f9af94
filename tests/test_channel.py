"""Pure-fluid plane channel (alpha = 0): the steady laminar profile against
the exact Poiseuille solution, and the same case on a mesh whose interior
points move back and forth (walls, inlet and outlet fixed), which must give
the same steady profile when the mesh is back in its original position: the
relative (mesh-motion) fluxes of the phases are handled consistently.

Poiseuille: u(y) = G y (h - y)/(2 mu), G = 80 Pa/m, mu = 0.1 Pa s,
h = 0.01 m, U_max = 0.01 m/s (Re = 1).  The second-order finite-volume solution on
a uniform mesh is u(y) + G dy^2/(8 mu) (the wall-flux error of the
one-sided wall gradient), i.e. 1/N^2 of U_max."""

import numpy as np
import pytest

from conftest import copy_case, run
from oversed.foam import read_internal, write_dict

G, MU, H, NX, NY, UMAX = 80.0, 0.1, 0.01, 40, 20, 0.01
DY = H / NY
Y = (np.arange(NY) + 0.5) * DY


def poiseuille(y):
    return G * y * (H - y) / (2 * MU)


def profile(case, time):
    """Streamwise velocity as a (NY, NX) array."""
    return read_internal(case / time / "U.b")[:, 0].reshape(NY, NX)


@pytest.fixture(scope="module")
def static_channel(tmp_path_factory):
    case = copy_case("channel", tmp_path_factory.mktemp("static"))
    run("blockMesh", case, log="log.blockMesh")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


@pytest.fixture(scope="module")
def moving_channel(tmp_path_factory):
    case = copy_case("channel", tmp_path_factory.mktemp("moving"))
    # A block of interior cells oscillates rigidly with period 0.5 s and
    # amplitude (5e-5, 1e-5) m, up to 6 % of U_max in mesh speed; the cells
    # around it shear by up to 6 degrees.  At t = 0.5 s and 1 s (whole
    # periods) the mesh is the original one.  OpenFOAM's moving-mesh
    # discretisation is first order in time (pimpleFoam shows the same):
    # at deltaT = 5e-4 s that error is ~4e-5 U_max here.
    write_dict(case / "system/topoSetDict", "topoSetDict", """
actions
(
    { name oscillating; type cellSet; action new; source boxToCell;
      box (0.03 0.002 -1) (0.07 0.008 1); }
    { name oscillating; type cellZoneSet; action new; source setToCellZone;
      set oscillating; }
);""")
    write_dict(case / "constant/dynamicMeshDict", "dynamicMeshDict", """
dynamicFvMesh   dynamicMotionSolverFvMesh;
motionSolver    solidBody;
cellZone        oscillating;
solidBodyMotionFunction oscillatingLinearMotion;
amplitude       (5e-5 1e-5 0);
omega           12.566370614359172;""")
    run("blockMesh", case, log="log.blockMesh")
    run("topoSet", case, log="log.topoSet")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


def test_static_channel_matches_poiseuille(static_channel):
    u = profile(static_channel, "1")
    mid = u[:, NX // 2]
    fv_offset = G * DY**2 / (8 * MU)
    err_exact = np.max(np.abs(mid - poiseuille(Y))) / UMAX
    err_fv = np.max(np.abs(mid - poiseuille(Y) - fv_offset)) / UMAX
    print(f"max |u - u_exact|/U_max = {err_exact:.3e} "
          f"(second-order FV offset {fv_offset / UMAX:.3e}); "
          f"after the offset {err_fv:.3e}")
    assert err_exact < 2.0 / NY**2
    assert err_fv < 1e-4
    # fully developed: no streamwise variation
    assert np.max(np.abs(u - mid[:, None])) / UMAX < 1e-3


def test_moving_mesh_gives_the_static_profile(static_channel, moving_channel):
    for time in ("0.5", "1"):
        us = profile(static_channel, time)
        um = profile(moving_channel, time)
        diff = np.max(np.abs(um - us)) / UMAX
        print(f"t = {time}: max |u_moving - u_static|/U_max = {diff:.3e}")
        assert diff < 1e-4
