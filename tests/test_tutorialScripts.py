# SPDX-License-Identifier: GPL-3.0-or-later
"""The tutorial scripts run from their own directory (OpenFOAM's
`cd "${0%/*}"`), but a relative -case or -from given on their command line
is a path from the directory the user called them in:

- FallingSphereMorphing/Allrun.pre -case DIR M0 and FallingSphereOverset/
  Allrun.pre -case DIR M0 M0 build the mesh in ./DIR;
- 2DCylinderUniformGranularFlow/Allrun -static -case DIR runs the fixed
  cylinder in ./DIR (0.1 s), and -free -from DIR -case DIR2 starts the
  freed cylinder from it.

Each check also asserts that nothing was created inside the tutorial.
"""

import shutil

from conftest import run
from smallCases import (CYLINDER_TUTORIAL, OVERSET_TUTORIAL, SPHERE_TUTORIAL,
                        time_dirs)


def tutorial_entries(tutorial):
    return sorted(p.name for p in tutorial.iterdir())


def test_sphere_mesh_in_a_relative_case(tmp_path):
    before = tutorial_entries(SPHERE_TUTORIAL)
    case = tmp_path / "rel"
    for sub in ("system", "constant"):
        shutil.copytree(SPHERE_TUTORIAL / sub, case / sub,
                        ignore=shutil.ignore_patterns("polyMesh"))
    run(f"'{SPHERE_TUTORIAL}/Allrun.pre' -case rel M0", tmp_path,
        log="log.Allrun.pre", timeout=300)
    assert (case / "constant" / "polyMesh" / "owner").is_file()
    assert tutorial_entries(SPHERE_TUTORIAL) == before


def test_overset_mesh_in_a_relative_case(tmp_path):
    before = tutorial_entries(OVERSET_TUTORIAL)
    case = tmp_path / "rel"
    (case / "system").mkdir(parents=True)
    for name in ("controlDict", "fvSchemes", "fvSolution"):
        shutil.copy(OVERSET_TUTORIAL / "system" / name, case / "system")
    run(f"'{OVERSET_TUTORIAL}/Allrun.pre' -case rel M0 M0", tmp_path,
        log="log.Allrun.pre", timeout=300)
    assert (case / "0" / "zoneID").is_file()
    assert tutorial_entries(OVERSET_TUTORIAL) == before


def test_cylinder_runs_in_relative_cases(tmp_path):
    before = tutorial_entries(CYLINDER_TUTORIAL)
    run(f"'{CYLINDER_TUTORIAL}/Allrun' -static -mesh M0 -case fixed "
        "-endTime 0.1", tmp_path, log="log.fixed", timeout=600)
    assert time_dirs(tmp_path / "fixed")[-1] == "0.1"
    assert (tmp_path / "fixed" / "sigmaN_theta.csv").is_file()
    run(f"'{CYLINDER_TUTORIAL}/Allrun' -free -mesh M0 -from fixed "
        "-case freed -endTime 0.008", tmp_path, log="log.freed", timeout=600)
    log = (tmp_path / "log.freed").read_text()
    assert "running it first" not in log, log
    # the run ends within half a (Courant-limited) step of endTime
    assert float(time_dirs(tmp_path / "freed")[-1]) > 0.9 * 0.008
    assert (tmp_path / "freed" / "cylinderHeight.csv").is_file()
    assert tutorial_entries(CYLINDER_TUTORIAL) == before
