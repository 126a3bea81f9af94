"""A light sphere (rho_obj = 0.25 rho_f) rising in the silicone oil of the
falling-sphere case (M0 mesh), 0-0.086 s (about one diameter of travel):

- explicit coupling (accelerationRelaxation 1, the body updated once per
  step with the forces of the step start) is unstable: the added mass of
  the sphere, 0.5 rho_f V, is twice the body's mass, and the velocity
  oscillates with a sign change of the acceleration nearly every step;
- with addedMassCoefficient 0.5, moveMeshOuterCorrectors and 3 outer
  correctors the rise is monotonic and its final velocity agrees within 2 %
  with a run at a 20 times smaller Courant number (time-step converged), and
  within 2 % with the relaxed coupling of the tutorial at that small step.

Validation/stability/matrix gives the whole matrix (MATRIX_*.md).
"""

import pytest

from conftest import run
from smallCases import build_sphere, copy, set_controls

from oversed.body import acceleration_sign_changes, read_state

RHO_FLUID = 970.0
END = "0.086"


@pytest.fixture(scope="module")
def template(tmp_path_factory):
    case = build_sphere(tmp_path_factory.mktemp("light"))
    set_controls(case, endTime=END, maxDeltaT="1", writeInterval=END)
    run("foamDictionary -entry sixDoFRigidBodyMotionCoeffs.rhoObject "
        f"-set {0.25 * RHO_FLUID} constant/dynamicMeshDict", case)
    return case


def rise(template, root, coupling, max_co):
    case = copy(template, root / f"{coupling}_{max_co}")
    set_controls(case, maxCo=str(max_co), maxAlphaCo=str(max_co))
    coeffs = "sixDoFRigidBodyMotionCoeffs"
    if coupling in ("explicit", "addedMass"):
        run(f"foamDictionary -entry {coeffs}.accelerationRelaxation -set 1 "
            "constant/dynamicMeshDict", case)
    if coupling == "addedMass":
        run(f"foamDictionary -entry {coeffs}.addedMassCoefficient -set 0.5 "
            "constant/dynamicMeshDict", case)
        run("foamDictionary -entry PIMPLE.moveMeshOuterCorrectors -set yes "
            "system/fvSolution && foamDictionary -entry "
            "PIMPLE.nOuterCorrectors -set 3 system/fvSolution", case)
    proc = run("overSedDyMFoam", case, log="log.overSedDyMFoam", check=False,
               timeout=300)
    state = read_state(case)
    return proc.returncode, state["t"], state["w"]


def test_explicit_coupling_oscillates(template, tmp_path):
    """The explicit run ends normally (the oscillation stays bounded over
    this travel) with the acceleration changing sign in more than a fifth
    of its steps (measured: 23 changes in 70 steps); the added-mass run of
    the same step changes sign at most twice."""
    rc, t, w = rise(template, tmp_path, "explicit", 0.2)
    changes = acceleration_sign_changes(t, w)
    print(f"explicit: exit {rc}, {changes} acceleration sign changes in {len(t)} steps")
    assert rc == 0 and abs(t[-1] - float(END)) < 1e-3
    assert changes > 0.2 * len(t)


def test_added_mass_coupling_rises_steadily(template, tmp_path):
    rc, t, w = rise(template, tmp_path, "addedMass", 0.2)
    assert rc == 0
    assert abs(t[-1] - float(END)) < 1e-3
    changes = acceleration_sign_changes(t, w)
    assert changes <= 2, changes

    rc_fine, t_fine, w_fine = rise(template, tmp_path, "addedMass", 0.01)
    rc_relaxed, t_relaxed, w_relaxed = rise(template, tmp_path, "relaxed",
                                            0.01)
    assert rc_fine == 0 and rc_relaxed == 0
    print(f"w_end: added mass {w[-1]:.5f} (maxCo 0.2), {w_fine[-1]:.5f} "
          f"(maxCo 0.01); relaxed {w_relaxed[-1]:.5f} (maxCo 0.01)")
    assert w[-1] > 0
    assert abs(w[-1] / w_fine[-1] - 1) < 0.02
    assert abs(w_fine[-1] / w_relaxed[-1] - 1) < 0.02
