# SPDX-License-Identifier: GPL-3.0-or-later
"""The two-phase path of the solver on the overset mesh (M0/M0, 21 846 cells)
of tutorialsDyM/FallingSphereSuspensionOverset, over the first 0.05 s of the
fall, against the fluid-only path (the one that agrees with
overPimpleDyMFoam):

- with a vanishing sediment fraction (alpha = 1e-6 everywhere, no effective
  viscosity) the two-phase equations are the fluid's: the pressure force on
  the sphere follows the fluid-only path within 0.1 % at every step;
- the alpha = 0.05 suspension of neutrally buoyant grains with the
  effective viscosity of Eq. 7 falls as the pure fluid of that viscosity,
  within 1 %.

Both failed (3.8 % and 2.4-3.3 %) while the cell velocities of the two-phase
path took the pore-pressure gradient from the least-squares reconstruction
of the face gradients: on the non-orthogonal cube O-grid of the component,
with its limited non-orthogonal correction, that reconstruction is biased
(pEqn.H, cellForce in createFields.H).  The fluid-only path is the reference
because the trajectories of the pure-fluid overset tutorial agree with
overPimpleDyMFoam within 0.72 % (validation/stockReference)."""

import shutil

import numpy as np
import pytest

from conftest import PROJECT, run
from oversed.body import read_state
from oversed.closures import boyer_viscosity_ratio
from oversed.foam import read_labelled_columns, run_products

TUTORIALS = PROJECT / "tutorialsDyM"
NU_F = 3.845e-4
END_TIME = 0.05


def edit(path, old, new):
    text = path.read_text()
    assert old in text, f"{path}: '{old}' not found"
    path.write_text(text.replace(old, new))


def overset_case(tmp_path_factory, name, alpha, viscosity_model, nu):
    """The suspension tutorial with the given sediment fraction, effective
    viscosity model and fluid viscosity, run over 0-END_TIME."""
    case = tmp_path_factory.mktemp(name) / "FallingSphereSuspensionOverset"
    shutil.copytree(TUTORIALS / "FallingSphereSuspensionOverset", case,
                    ignore=run_products)
    edit(case / "0.orig/alpha.a", "internalField   uniform 0.05;",
         f"internalField   uniform {alpha:g};")
    edit(case / "constant/granularRheologyProperties",
         "FluidViscosityModel BoyerEtAl;",
         f"FluidViscosityModel {viscosity_model};")
    edit(case / "constant/transportProperties", "nu      3.845e-4;",
         f"nu      {nu:.6g};")
    edit(case / "system/controlDict", "endTime         0.7;",
         f"endTime         {END_TIME};")
    run("./Allrun", case, log="log.Allrun")
    return case


@pytest.fixture(scope="module")
def fluid(tmp_path_factory):
    """No sediment (the fluid-only path), fluid of viscosity nu_eff."""
    return overset_case(tmp_path_factory, "fluid", 0, "none",
                        NU_F * boyer_viscosity_ratio(0.05))


@pytest.fixture(scope="module")
def vanishing(tmp_path_factory):
    """alpha = 1e-6 (the two-phase path), same fluid, no Eq. 7."""
    return overset_case(tmp_path_factory, "vanishing", 1e-6, "none",
                        NU_F * boyer_viscosity_ratio(0.05))


@pytest.fixture(scope="module")
def suspension(tmp_path_factory):
    """The tutorial: alpha = 0.05, Eq. 7 on the fluid of nu_f."""
    return overset_case(tmp_path_factory, "suspension", 0.05, "BoyerEtAl",
                        NU_F)


def pressure_force(case):
    forces = read_labelled_columns(
        next(case.glob("postProcessing/forces/*/force.dat")))
    return forces["Time"], forces["fluidPressure_z"]


def test_fluid_only_path_taken(fluid, vanishing):
    assert "solving the fluid phase only" in (fluid / "log.overSedDyMFoam").read_text()
    assert "solving the fluid phase only" not in (
        vanishing / "log.overSedDyMFoam").read_text()


def test_vanishing_sediment_gives_the_fluid_pressure_force(fluid, vanishing):
    t_f, p_f = pressure_force(fluid)
    t_v, p_v = pressure_force(vanishing)
    n = min(t_f.size, t_v.size)
    assert n > 20
    assert np.allclose(t_f[:n], t_v[:n], rtol=1e-9)
    difference = np.max(np.abs(p_v[:n] - p_f[:n])) / np.max(np.abs(p_f[:n]))
    print(f"{n} steps to {t_f[n - 1]:.4f} s: pressure force of the two-phase path "
          f"(alpha 1e-6) against the fluid-only path: max difference "
          f"{difference * 100:.4f} % of the largest")
    assert difference < 1e-3


def test_suspension_falls_like_the_fluid_of_its_viscosity(fluid, suspension):
    s_f, s_s = read_state(fluid), read_state(suspension)
    grid = np.linspace(0.005, END_TIME, 50)
    w_f = np.interp(grid, s_f["t"], s_f["w"])
    w_s = np.interp(grid, s_s["t"], s_s["w"])
    difference = np.max(np.abs(w_s - w_f)) / np.max(np.abs(w_f))
    print(f"w({END_TIME} s): suspension {w_s[-1]:.5f}, fluid of nu_eff {w_f[-1]:.5f} "
          f"m/s; max difference {difference * 100:.2f} % of max |w|")
    assert difference < 0.01
