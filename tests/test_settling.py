"""Closed column of a uniform suspension settling into a bed (sedimentation
in the viscous regime, Gidaspow-Schiller-Naumann drag, contact pressure of
Eq. 9).

Checks
- the upper interface descends at the hindered-settling velocity implied by
  the drag law (Kynch: the interface is a shock moving at the settling
  velocity of the suspension), within 2 %;
- the sediment volume is conserved to 1e-8 relative over the run;
- at rest the particle pressure at the bottom carries the submerged weight
  (rho_s - rho_f) g int(alpha dz), within 1 %.
"""

import numpy as np
import pytest

from conftest import copy_case, run
from oversed.foam import read_columns, read_internal

RHO_S, RHO_F, NU, D, HEXP, G = 2650.0, 1000.0, 1e-6, 1e-4, 2.65, 9.81
ALPHA0, HEIGHT, NCELLS = 0.1, 0.05, 100


def hindered_settling_velocity(alpha):
    """Steady settling velocity of a uniform suspension in a closed column:
    submerged weight alpha beta (rho_s - rho_f) g balances the drag
    alpha beta K |U_r| with |U_r| = w/beta (zero mixture flux)."""
    beta = 1 - alpha

    def residual(w):
        re = w * D / NU                     # beta |U_r| D/nu
        cd_ur = 24 * NU / (beta * D) * (1 + 0.15 * re**0.687)
        k = 0.75 * RHO_F * cd_ur * beta**(-HEXP) / D
        return w - beta * (RHO_S - RHO_F) * G / k

    lo, hi = 1e-12, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if residual(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)


@pytest.fixture(scope="module")
def column(tmp_path_factory):
    case = copy_case("settlingColumn", tmp_path_factory.mktemp("settling"))
    run("blockMesh", case, log="log.blockMesh")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


def interface_height(alpha, z, level):
    """Highest z where alpha crosses level (linear between cell centres)."""
    above = np.where(alpha >= level)[0]
    i = above.max()
    return z[i] + (alpha[i] - level) / (alpha[i] - alpha[i + 1]) * (z[i + 1] - z[i])


def test_interface_descends_at_hindered_settling_velocity(column):
    dz = HEIGHT / NCELLS
    z = (np.arange(NCELLS) + 0.5) * dz
    times = np.arange(1.0, 6.01, 0.5)
    heights = [interface_height(read_internal(column / f"{t:g}/alpha.a"), z,
                                0.5 * ALPHA0) for t in times]
    slope = np.polyfit(times, heights, 1)[0]
    expected = hindered_settling_velocity(ALPHA0)
    print(f"interface velocity {-slope:.6e} m/s, hindered settling "
          f"{expected:.6e} m/s, error {(-slope / expected - 1) * 100:.3f} %")
    assert abs(-slope / expected - 1) < 0.02


def test_sediment_volume_is_conserved(column):
    data = read_columns(next(column.glob("postProcessing/sedimentVolume/0/*.dat")))
    volume = data[:, 1]
    initial = ALPHA0 * HEIGHT * 0.01 * 0.01
    drift = np.max(np.abs(volume - initial)) / initial
    print(f"max relative drift of the sediment volume {drift:.3e} over "
          f"{len(volume)} steps")
    assert drift < 1e-8


def test_bed_particle_pressure_carries_submerged_weight(column):
    ps = read_internal(column / "12/pS", NCELLS)
    ua = read_internal(column / "12/U.a", NCELLS)
    alpha = read_internal(column / "12/alpha.a", NCELLS)
    # at rest: grains in the bed move at < 1 % of the settling velocity
    bed_speed = np.max(np.abs(ua[:, 2])[alpha > 0.5])
    assert bed_speed < 0.01 * hindered_settling_velocity(ALPHA0), bed_speed
    # value at the bottom wall, extrapolated from the first two cells
    p_wall = 1.5 * ps[0] - 0.5 * ps[1]
    weight = (RHO_S - RHO_F) * G * alpha.sum() * HEIGHT / NCELLS
    print(f"pS(bottom) {p_wall:.4f} Pa, submerged weight {weight:.4f} Pa, "
          f"error {(p_wall / weight - 1) * 100:.3f} %")
    assert abs(p_wall / weight - 1) < 0.01
    assert alpha.max() < 0.625
