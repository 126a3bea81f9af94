"""Steady granular layer on an incline (inertial mu(I), Eqs. 13-16): the
velocity profile against the analytic Bagnold profile.

A 3 cm layer of 1.5 mm grains (rho_s = 2500) in a light fluid (rho_f = 50)
on a 25 degree slope, periodic along the slope.  In uniform steady flow the
grains carry the submerged weight:

    p(y)   = (rho_s - rho_f) g cos(theta) int_y^h alpha dy'
    tau/p  = tan(theta)  =>  mu(I) = tan(theta)
    I      = I0 (tan(theta) - mu1)/(mu2 - tan(theta))
    du/dy  = I sqrt(p/rho_s)/d

which for uniform alpha is Bagnold's u = (2/3)(I/d) sqrt(alpha (rho_s -
rho_f) g cos(theta)/rho_s) (h^1.5 - (h - y)^1.5); here alpha is the
simulated one (it varies by a few per cent through the contact pressure of
Eq. 9).  The layer starts at rest in its equilibrium packing.  Checks: the
RMS difference from the analytic profile is below 5 % of the surface
velocity, the particle pressure is the lithostatic one within 1 %, and the
flow is steady (the surface velocity changes by < 0.5 % over the last
0.5 s)."""

import math

import numpy as np
import pytest

from conftest import copy_case, run
from oversed.foam import read_internal

RHO_S, RHO_F, D, G = 2500.0, 50.0, 1.5e-3, 9.81
THETA = math.radians(25.0)
MU1, MU2, I0 = 0.4, 0.7, 0.3
FR, ALPHA_RLP, ALPHA_RCP = 0.1, 0.56, 0.625
H_LAYER, H_TOTAL, NY = 0.03, 0.04, 80
DY = H_TOTAL / NY
Y = (np.arange(NY) + 0.5) * DY
END = "5"


def contact_pressure(alpha):
    return (FR * np.maximum(alpha - ALPHA_RLP, 0)**3
            / np.maximum(ALPHA_RCP - alpha, 1e-4)**5)


def equilibrium_alpha():
    """alpha per cell of a layer at rest: p_c(alpha) carries the weight of
    the grains above (integrated downwards from the surface)."""
    weight = (RHO_S - RHO_F) * G * math.cos(THETA)
    alpha = np.zeros(NY)
    p_top = 0.0                      # pressure at the top face of the cell
    for i in reversed(np.where(Y < H_LAYER)[0]):
        lo, hi = ALPHA_RLP, ALPHA_RCP - 1e-4
        for _ in range(100):         # p_c(a) = p_top + a weight dy/2
            mid = 0.5 * (lo + hi)
            if contact_pressure(mid) > p_top + mid * weight * DY / 2:
                hi = mid
            else:
                lo = mid
        alpha[i] = 0.5 * (lo + hi)
        p_top += alpha[i] * weight * DY
    return alpha


def write_alpha(case, alpha):
    path = case / "0/alpha.a"
    text = path.read_text()
    values = "\n".join(f"{a:.12g}" for a in alpha)
    path.write_text(text.replace(
        "internalField   uniform 0;",
        f"internalField   nonuniform List<scalar> {len(alpha)}\n(\n{values}\n);"))


@pytest.fixture(scope="module")
def incline(tmp_path_factory):
    case = copy_case("incline", tmp_path_factory.mktemp("incline"))
    run("blockMesh", case, log="log.blockMesh")
    write_alpha(case, equilibrium_alpha())
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


def bagnold(alpha):
    """Analytic steady profile for the given alpha(y) (cell values)."""
    weight = (RHO_S - RHO_F) * G * math.cos(THETA)
    p_faces = weight * np.concatenate(([0.0], np.cumsum(alpha[::-1]) * DY))[::-1]
    inumber = I0 * (math.tan(THETA) - MU1) / (MU2 - math.tan(THETA))
    shear = inumber * np.sqrt(p_faces / RHO_S) / D      # at the cell faces
    u_faces = np.concatenate(([0.0], np.cumsum(0.5 * (shear[:-1] + shear[1:]) * DY)))
    return 0.5 * (u_faces[:-1] + u_faces[1:]), p_faces


def test_velocity_profile_is_bagnold(incline):
    alpha = read_internal(incline / END / "alpha.a", NY)
    ua = read_internal(incline / END / "U.a", NY)[:, 0]
    expected, _ = bagnold(alpha)
    layer = alpha > 0.3
    surface = expected[layer][-1]
    rms = np.sqrt(np.mean((ua[layer] - expected[layer])**2))
    print(f"surface velocity {ua[layer][-1]:.4f} m/s (analytic {surface:.4f}); "
          f"RMS error {rms:.2e} m/s = {rms / surface * 100:.2f} % of the surface velocity")
    assert rms < 0.05 * surface


def test_particle_pressure_is_lithostatic(incline):
    alpha = read_internal(incline / END / "alpha.a", NY)
    ps = read_internal(incline / END / "pS", NY)
    _, p_faces = bagnold(alpha)
    p_cells = 0.5 * (p_faces[:-1] + p_faces[1:])
    deep = alpha > 0.3
    err = np.max(np.abs(ps[deep][:-3] - p_cells[deep][:-3])) / p_cells[0]
    print(f"max |pS - lithostatic| = {err * 100:.3f} % of the bottom pressure")
    assert err < 0.01


def test_flow_is_steady(incline):
    u_late = read_internal(incline / END / "U.a", NY)[:, 0]
    u_before = read_internal(incline / "4.5" / "U.a", NY)[:, 0]
    change = abs(u_late[55] - u_before[55]) / u_late[55]
    print(f"surface velocity change over the last 0.5 s: {change * 100:.3f} %")
    assert change < 0.005
