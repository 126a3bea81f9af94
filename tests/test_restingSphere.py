# SPDX-License-Identifier: GPL-3.0-or-later
"""A sphere (D = 15 mm, 1141 kg/m3) released 0.84 D above a bed of 10 mm
grains in water comes to rest on it (paper Sec. 4.3, Table 2, Fig. 5),
on the coarsest morphing mesh (C0) of tutorialsDyM/RestingSphereMorphing.

Checks, from the body state and the forcesSed contributions:

- the sphere touches the bed: its lowest point (radius from the meshed
  volume) reaches the initial bed surface (system/setAlphaFieldDict);
- it stops: |w| < 1 % of its peak over the last 20 % of the run;
- at rest the particle-phase (particle pressure, frictional) and fluid
  (pressure, viscous) forces carry the submerged weight -(gravity +
  buoyancy) within 3 % (means over the last 20 % of the run);
- the final penetration below the initial bed surface is positive and less
  than D/2;
- no cell volume became non-positive (the solver stops on one) and the
  moved mesh of the last time passes checkMesh;
- the tutorial's CSV and PNG are written.

The run lasts 1.3 s (about 165 CPU s) with the real inertia and the
unrelaxed force (accelerationRelaxation 1, accelerationDamping 1, the
explicit update: the sphere is heavier than its added mass and the bed is
soft where it lands): the sphere touches the bed at 0.185 s, sinks to its
deepest point at 0.228 s and then bobs on the bed like a body floating in
the mixture of grains and water (which is denser than the sphere): up by
15 % of its peak velocity before 0.36 s, 3 % before 1.13 s, damped by the
friction; |w| stays below 1 % of the peak from 0.71 s (0.6 % over the last
20 %; with the relaxation 0.1 of earlier versions from 0.84 s).
"""

import re
import shutil

import numpy as np
import pytest

from conftest import PROJECT, run
from oversed.body import read_state
from oversed.foam import read_labelled_columns, run_products

TUTORIAL = PROJECT / "tutorialsDyM" / "RestingSphereMorphing"
END_TIME = "1.3"


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    target = tmp_path_factory.mktemp("restingSphere") / "RestingSphereMorphing"
    shutil.copytree(TUTORIAL, target, ignore=run_products)
    run(f"./Allrun -mesh C0 -endTime {END_TIME}", target, log="log.Allrun")
    return target


def geometry(case):
    """Sphere radius (meshed volume) and initial bed surface height."""
    log = (case / "log.overSedDyMFoam").read_text()
    volume = float(re.search(r"Body from the geometry of .*?volume (\S+),", log).group(1))
    text = (case / "system/setAlphaFieldDict").read_text()
    z_bed = float(re.search(r"origin\s*\(([^)]*)\)", text).group(1).split()[2])
    return (3 * volume / (4 * np.pi))**(1 / 3), z_bed


def forces(case):
    """Time and the vertical total and contributions of force.dat."""
    forces = read_labelled_columns(
        next(case.glob("postProcessing/forces/*/force.dat")))
    return forces["Time"], {name[:-2]: series for name, series in forces.items()
                            if name.endswith("_z")}


def late(t):
    return t >= t[0] + 0.8 * (t[-1] - t[0])


def test_sphere_touches_the_bed_and_stops(case):
    s = read_state(case)
    radius, z_bed = geometry(case)
    t, z, w = s["t"], s["z"], s["w"]
    peak = np.max(np.abs(w))
    touch = np.nonzero(z - radius <= z_bed)[0]
    moving = np.nonzero(np.abs(w) >= 0.01 * peak)[0]
    print(f"peak |w| {peak:.4f} m/s at {t[np.argmax(np.abs(w))]:.3f} s, touch at "
          f"{t[touch[0]] if touch.size else float('nan'):.3f} s, last |w| >= 1 % of "
          f"the peak at {t[moving[-1]]:.3f} s, max |w| over the last 20 %: "
          f"{np.max(np.abs(w[late(t)])):.2e} m/s")
    assert touch.size
    assert np.all(np.abs(w[late(t)]) < 0.01 * peak)


def test_forces_at_rest_carry_the_submerged_weight(case):
    t, f = forces(case)
    mean = {k: np.mean(v[late(t)]) for k, v in f.items()}
    weight = -(mean["gravity"] + mean["buoyancy"])
    carried = (mean["particlePressure"] + mean["frictional"]
               + mean["fluidPressure"] + mean["viscous"])
    error = carried / weight - 1
    print(f"submerged weight {weight:.4e} N; particle pressure "
          f"{mean['particlePressure']:.4e}, frictional {mean['frictional']:.4e}, "
          f"fluid pressure {mean['fluidPressure']:.4e}, viscous {mean['viscous']:.4e} N; "
          f"balance error {error * 100:+.2f} %")
    assert weight > 0
    assert abs(error) < 0.03


def test_penetration(case):
    s = read_state(case)
    radius, z_bed = geometry(case)
    penetration = z_bed - (s["z"][-1] - radius)
    print(f"final penetration {penetration * 1e3:.2f} mm = {penetration / (2 * radius):.3f} D")
    assert 0 < penetration < radius


def test_mesh_stays_valid(case):
    log = (case / "log.overSedDyMFoam").read_text()
    assert "non-positive" not in log
    assert "End" in log.splitlines()[-1] or "End" in log[-200:]
    final = (case / "log.checkMesh.final").read_text()
    volumes = re.search(r"Min volume = (\S+)\.", final)
    print(f"last time: min cell volume {volumes.group(1)} m3")
    assert float(volumes.group(1)) > 0
    assert "Mesh OK" in final


def test_outputs_written(case):
    csv = np.loadtxt(case / "restingSphere.csv", delimiter=",", skiprows=1)
    s = read_state(case)
    assert csv.shape == (s["t"].size, 10)
    assert np.allclose(csv[:, 2], s["w"])
    assert (case / "restingSphere.png").stat().st_size > 0
