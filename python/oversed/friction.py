"""The effective friction of a granular flow from its coarse-grained fields.

In a dense flow the local rheology of the continuum model is tau = mu(I) p
(paper Eqs. 13-16): the ratio of the shear stress to the pressure depends on
the inertial number I = gamma_dot d / sqrt(p / rho_s) only.  The DEM's
time-averaged fields (validation/yade, fields_fixed.csv: Eqs. 32-33) give
both sides of that law cell by cell, so the friction the grains develop can
be set against the mu(I) the continuum is given.

Invariants (plane flow in x-z, no shear stress or rate out of the plane):
    p         = tr(sigma) / 3
    tau       = sqrt(s:s / 2), s = sigma - p 1    (= sigma_xz in simple shear)
    gamma_dot = sqrt(2 D':D'), D' = D - tr(D) 1/3 (= du_x/dz in simple shear)
"""

import numpy as np


def mu_of_I(inertial_number, mu_s=0.4, mu_2=0.7, I_0=0.3):
    """Inertial mu(I) of the continuum (Eq. 14): mu_s + (mu_2 - mu_s)/(I_0/I + 1)."""
    I = np.asarray(inertial_number, dtype=float)
    return mu_s + (mu_2 - mu_s) * I / (I_0 + I)


def fields_grid(table):
    """The columns of a fields table (numpy structured array on a regular
    x_rel_d, z_d grid, rows in any order) as 2-D arrays indexed [z, x]; also
    returns the grid spacing in grain diameters."""
    xs = np.unique(table["x_rel_d"])
    zs = np.unique(table["z_d"])
    ix = np.searchsorted(xs, table["x_rel_d"])
    iz = np.searchsorted(zs, table["z_d"])
    grids = {}
    for name in table.dtype.names:
        grid = np.full((len(zs), len(xs)), np.nan)
        grid[iz, ix] = table[name]
        grids[name] = grid
    return grids, xs[1] - xs[0]


def effective_friction(table, d, u0, g=9.81):
    """mu = tau/p, the inertial number I and the solid fraction phi of every
    cell of a fields table (columns x_rel_d, z_d [d], phi, ux_over_u0,
    uz_over_u0 [u0], p_over_rhogd, sxx_over_rhogd, szz_over_rhogd,
    sxz_over_rhogd [rho_s g d], compression positive) of grains of diameter
    d [m] and a velocity scale u0 [m/s].  Flat arrays over the cells with
    p > 0."""
    grids, spacing = fields_grid(table)
    p = grids["p_over_rhogd"]
    sxx, szz, sxz = (grids[k] for k in ("sxx_over_rhogd", "szz_over_rhogd",
                                        "sxz_over_rhogd"))
    syy = 3 * p - sxx - szz
    tau = np.sqrt(0.5 * ((sxx - p) ** 2 + (syy - p) ** 2 + (szz - p) ** 2)
                  + sxz ** 2)
    h = spacing * d
    dux_dz, dux_dx = np.gradient(grids["ux_over_u0"] * u0, h, h)
    duz_dz, duz_dx = np.gradient(grids["uz_over_u0"] * u0, h, h)
    third_div = (dux_dx + duz_dz) / 3
    shear_rate = np.sqrt(2 * ((dux_dx - third_div) ** 2 + third_div ** 2
                              + (duz_dz - third_div) ** 2
                              + 0.5 * (dux_dz + duz_dx) ** 2))
    valid = np.isfinite(tau) & np.isfinite(shear_rate) & (p > 0)
    p = p[valid]
    # I = gamma_dot d / sqrt(p / rho_s) with p = p_hat rho_s g d
    inertial = shear_rate[valid] * d / np.sqrt(p * g * d)
    return tau[valid] / p, inertial, grids["phi"][valid]


def friction_by_inertial_number(mu, inertial, edges):
    """Median and quartiles of mu in bins of I: rows (I_low, I_high, cells,
    median I, median mu, 25 % mu, 75 % mu) of the non-empty bins."""
    rows = []
    for low, high in zip(edges[:-1], edges[1:]):
        inside = (inertial >= low) & (inertial < high)
        if inside.any():
            rows.append((low, high, int(inside.sum()),
                         float(np.median(inertial[inside])),
                         float(np.median(mu[inside])),
                         float(np.percentile(mu[inside], 25)),
                         float(np.percentile(mu[inside], 75))))
    return rows
