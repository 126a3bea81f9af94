"""What a study of the cylinder in the uniform granular flow reports per
case (lengthStudy, nuMaxStudy): the geometry of Table 3, the wall stress and
upper-layer measures, and one row per continuum case or per DEM domain."""

import json
import math
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
PROJECT = HERE.parents[1]
TUTORIAL = PROJECT / "tutorialsDyM" / "2DCylinderUniformGranularFlow"
sys.path.insert(0, str(TUTORIAL / "bin"))
sys.path.insert(0, str(PROJECT / "python"))

import dem  # noqa: E402
from oversed.logs import cells, solver_cpu  # noqa: E402
from oversed.foam import latest_time, read_internal  # noqa: E402

G, D_GRAIN, RHO_S = 9.81, 1.5e-3, 2500.0
RADIUS = 3.3 * D_GRAIN / 2
AREA = math.pi * RADIUS**2                    # cylinder cross-section [m2]
DEPTH_BED, U0 = 39 * D_GRAIN, 0.01
Y_CYLINDER = DEPTH_BED - 5.8 * 2 * RADIUS     # centre above the bottom [m]
UPPER_LAYER = (Y_CYLINDER + RADIUS, DEPTH_BED - 2 * D_GRAIN)
FAR = 4 * RADIUS                              # |x - x_c| beyond 2 D
X_CYLINDER = 0.06375
TABLE3_LENGTH = 85
CONDITIONS = ("Slip", "NoSlip")
# The studies of this directory (channel length, nu_max, coupling) free the
# neutrally buoyant intruder (Allrun -rhoObject dry) from the static case, as
# the DEM's earlier freed phases (rhoCyl=bulk release=fixedEnd) did
NEUTRAL = "dry"
NEUTRAL_DEM = "fixedEnd_rhobulk"


def wall_stress(theta_deg, sigma_n, sigma_t):
    """Vertical force of the normal stress [N/m] (theta = 0 upstream, +90
    at the bottom: the outward normal is -(cos, sin)) and the ratio of the
    tangential to the normal stress integrated around the cylinder."""
    theta = np.radians(theta_deg)
    dtheta = np.gradient(theta)
    fy = RHO_S * G * D_GRAIN * RADIUS * np.sum(sigma_n * np.sin(theta) * dtheta)
    return float(fy), float(np.sum(np.abs(sigma_t) * dtheta) / np.sum(sigma_n * dtheta))


def upper_layer_velocity(static):
    """Mean U.a_x/u0 of the cells of the upper layer far from the cylinder
    (the side blocks: uniform cells) at the latest time of the static case."""
    time = latest_time(static)
    centres = read_internal(static / time / "C")
    ua = read_internal(static / time / "U.a")
    y = centres[:, 1]
    sel = ((y > UPPER_LAYER[0]) & (y < UPPER_LAYER[1])
           & (np.abs(centres[:, 0] - X_CYLINDER) > FAR))
    return float(ua[sel, 0].mean() / U0)


def dem_upper_layer_velocity(case):
    """The same from the DEM's far-field profile (|x - x_c| > 2 D, bins of
    d/2 in z)."""
    prof = dem.read_csv(case / "profile_fixed.csv")
    z = prof["z_d"] * D_GRAIN
    sel = (z > UPPER_LAYER[0]) & (z < UPPER_LAYER[1])
    return float(prof["ux_over_u0"][sel].mean())


def continuum_row(length, bc, static, freed):
    s = json.loads((static / "summary.json").read_text())
    f = json.loads((freed / "free_summary.json").read_text())
    rho = json.loads((static / "equilibrium.json").read_text())["rho_bulk_dry_at_cylinder"]
    weight = rho * G * AREA
    same = f["dem"].get(f"L{length:g}_W7", {})
    stress = dem.read_csv(static / "sigmaN_theta.csv")
    fy_normal, friction = wall_stress(stress["theta_deg"], stress["sigmaN_over_rhogd"],
                                      stress["tauT_over_rhogd"])
    return {
        "model": "overSedDyMFoam M0", "condition": bc, "L_d": length,
        "packings": "",
        "cells": cells(static),
        "cpu_static_s": solver_cpu(static), "cpu_free_s": solver_cpu(freed),
        "peak_sigmaN": s["peak_sigmaN_over_rhogd_bin10"],
        "peak_theta_deg": s["peak_theta_deg_bin10"],
        "Fx_Npm": s["Fx_Npm_mean"], "Fx_sd": "",
        "Fy_Npm": s["Fy_Npm_mean"], "Fy_sd": "",
        "lift_excess_Npm": s["Fy_Npm_mean"] - weight,
        "Fy_normal_Npm": fy_normal, "wall_friction_ratio": friction,
        "ux_upper_over_u0": upper_layer_velocity(static),
        "t_free_s": f["t_end"], "rise_d": f["rise_over_d_end"], "rise_sd": "",
        "rmse_vs_dem_same_L_d": same.get("rmse_over_d", float("nan")),
        "dem_rise_same_L_d": same.get("dem_rise_over_d_end", float("nan")),
    }


def dem_rows():
    rows = []
    for grp, cases in dem.groups().items():
        fixed = [json.loads((c / "summary_fixed.json").read_text()) for c in cases]
        fx = np.array([x["Fx_per_span"] for x in fixed])
        fz = np.array([x["Fz_per_span"] for x in fixed])
        excess = np.array([x["Fz_per_span"] - x["phiBulk"] * RHO_S * G * AREA
                           for x in fixed])
        heights = dem.heights(cases, NEUTRAL_DEM)
        rises = np.array([dz[-1] for _, _, dz in heights])
        peaks = np.array([x["peak_sigmaN_over_rhogd"] for x in fixed])
        walls = np.array([wall_stress(st["theta_deg"], st["sigmaN_over_rhogd"],
                                      st["sigmaT_over_rhogd"])
                          for st in (dem.read_csv(c / "stress_theta.csv") for c in cases)])
        sd = (lambda a: float(a.std(ddof=1)) if len(a) > 1 else float("nan"))
        rows.append({
            "model": "YADE", "condition": "DEM",
            "L_d": dem.group_length(grp),
            "packings": len(cases), "cells": "", "cpu_static_s": "", "cpu_free_s": "",
            "peak_sigmaN": float(peaks.mean()), "peak_theta_deg": "",
            "Fx_Npm": float(fx.mean()), "Fx_sd": sd(fx),
            "Fy_Npm": float(fz.mean()), "Fy_sd": sd(fz),
            "lift_excess_Npm": float(excess.mean()),
            "Fy_normal_Npm": float(walls[:, 0].mean()),
            "wall_friction_ratio": float(walls[:, 1].mean()),
            "ux_upper_over_u0": float(np.mean([dem_upper_layer_velocity(c) for c in cases])),
            "t_free_s": min(t[-1] for _, t, _ in heights) if heights else float("nan"),
            "rise_d": float(rises.mean()) if len(rises) else float("nan"),
            "rise_sd": sd(rises) if len(rises) else float("nan"),
            "rmse_vs_dem_same_L_d": "", "dem_rise_same_L_d": "",
        })
    return rows


def fmt(v, spec):
    """A number formatted with spec, '–' for a blank or nan."""
    return format(v, spec) if isinstance(v, (int, float)) and v == v else "–"


def write_csv(rows, path):
    """The rows (dicts with the keys of the first) as a CSV file."""
    keys = list(rows[0])
    with open(path, "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]}" for k in keys) + "\n")
