# SPDX-License-Identifier: GPL-3.0-or-later
"""The effective friction mu = tau/p and inertial number I measured from
coarse-grained granular fields (oversed.friction, used on the DEM's fields by
validation/yade/post.py), against flows whose invariants are known in closed
form: simple shear and pure shear (the same invariants in rotated axes), and
the continuum's mu(I) law (Eq. 14)."""

import numpy as np
import pytest

from oversed.friction import (effective_friction, friction_by_inertial_number,
                              mu_of_I)

D_GRAIN = 1.5e-3     # m
U0 = 0.01            # m/s
G = 9.81
COLUMNS = ["x_rel_d", "z_d", "phi", "ux_over_u0", "uz_over_u0",
           "p_over_rhogd", "sxx_over_rhogd", "szz_over_rhogd",
           "sxz_over_rhogd"]


def fields_table(ux, uz, sxx, szz, sxz, p):
    """A shuffled fields table on a 0.5 d grid; the arguments are functions
    of (x, z) in metres giving velocities in m/s and stresses / (rho_s g d)."""
    x_d, z_d = np.meshgrid(np.arange(-5, 5, 0.5) + 0.25, np.arange(0.25, 10, 0.5))
    x, z = x_d.ravel() * D_GRAIN, z_d.ravel() * D_GRAIN
    one = np.ones_like(x)
    data = [x_d.ravel(), z_d.ravel(), 0.6 * one, ux(x, z) / U0 * one,
            uz(x, z) / U0 * one, p(x, z) * one, sxx(x, z) * one,
            szz(x, z) * one, sxz(x, z) * one]
    table = np.rec.fromarrays(data, names=COLUMNS)
    return table[np.random.default_rng(1).permutation(len(table))]


GAMMA_DOT = 2.0      # 1/s
PRESSURE = 40.0      # p / (rho_s g d)
MU = 0.37


def expected_inertial_number():
    return GAMMA_DOT * D_GRAIN / np.sqrt(PRESSURE * G * D_GRAIN)


def test_simple_shear():
    table = fields_table(ux=lambda x, z: GAMMA_DOT * z, uz=lambda x, z: 0 * x,
                         sxx=lambda x, z: PRESSURE, szz=lambda x, z: PRESSURE,
                         sxz=lambda x, z: MU * PRESSURE,
                         p=lambda x, z: PRESSURE)
    mu, inertial, phi = effective_friction(table, D_GRAIN, U0)
    assert mu.size == table.size
    assert mu == pytest.approx(MU, rel=1e-9)
    assert inertial == pytest.approx(expected_inertial_number(), rel=1e-9)
    assert phi == pytest.approx(0.6)


def test_pure_shear_has_the_invariants_of_simple_shear():
    # simple shear rotated by 45 degrees: the same mu and I
    table = fields_table(ux=lambda x, z: 0.5 * GAMMA_DOT * x,
                         uz=lambda x, z: -0.5 * GAMMA_DOT * z,
                         sxx=lambda x, z: PRESSURE * (1 - MU),
                         szz=lambda x, z: PRESSURE * (1 + MU),
                         sxz=lambda x, z: 0 * x, p=lambda x, z: PRESSURE)
    mu, inertial, _ = effective_friction(table, D_GRAIN, U0)
    assert mu == pytest.approx(MU, rel=1e-9)
    assert inertial == pytest.approx(expected_inertial_number(), rel=1e-9)


def test_cells_without_pressure_are_left_out():
    table = fields_table(ux=lambda x, z: GAMMA_DOT * z, uz=lambda x, z: 0 * x,
                         sxx=lambda x, z: PRESSURE, szz=lambda x, z: PRESSURE,
                         sxz=lambda x, z: MU * PRESSURE,
                         p=lambda x, z: np.where(z > 5 * D_GRAIN, PRESSURE, 0.0))
    mu, _, _ = effective_friction(table, D_GRAIN, U0)
    assert mu.size == np.count_nonzero(table["z_d"] > 5)


def test_mu_of_I_limits_and_midpoint():
    assert mu_of_I(0.0) == pytest.approx(0.4)
    assert mu_of_I(0.3) == pytest.approx(0.55)     # I = I0: halfway to mu2
    assert mu_of_I(1e6) == pytest.approx(0.7, rel=1e-5)
    assert mu_of_I(0.01, mu_s=0.3, mu_2=0.5, I_0=0.1) == pytest.approx(
        0.3 + 0.2 / 11)


def test_bins_of_inertial_number():
    inertial = np.array([1e-4, 2e-4, 2e-3, 3e-3, 4e-3])
    mu = np.array([0.1, 0.3, 0.30, 0.34, 0.50])
    rows = friction_by_inertial_number(mu, inertial, [0, 1e-3, 1e-2, 1])
    assert len(rows) == 2                          # the empty bin is dropped
    low, high, cells, median_I, median_mu, q25, q75 = rows[1]
    assert (low, high, cells) == (1e-3, 1e-2, 3)
    assert median_I == pytest.approx(3e-3)
    assert median_mu == pytest.approx(0.34)
    assert q25 == pytest.approx(0.32) and q75 == pytest.approx(0.42)
    assert rows[0][4] == pytest.approx(0.2)
