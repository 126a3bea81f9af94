"""Fully developed open-channel flow: the profiles of a run and the
references they are measured against.

The runs are validation/turbulence/openChannel's: one cyclic cell along the
flow, NY cells over the depth h, a smooth bed at y = 0 and a slip surface at
y = h, driven by the gradient G, so that the bed shear velocity of the
steady flow is u* = sqrt(G h/rho) (the momentum balance of the column).
"""

import pathlib
import re

import numpy as np

from oversed.foam import (dictionary_value, latest_time, read_internal,
                         time_directories)

# OpenFOAM's wall functions: u+ = ln(E y+)/kappa
KAPPA_WALL_FUNCTION, E_WALL_FUNCTION = 0.41, 9.8
# Nezu & Rodi (1986), J. Hydraul. Eng. 112(5), 335-355: LDA in smooth open
# channels, u+ = ln(y+)/kappa + A with kappa 0.412, A 5.29
KAPPA_NEZU_RODI, A_NEZU_RODI = 0.412, 5.29
CMU = 0.09

FIELD_NAMES = {
    "ours": {"U": "U.b", "k": "k.b", "epsilon": "epsilon.b", "omega": "omega.b",
             "nut": "nut.b"},
    "stock": {"U": "U", "k": "k", "epsilon": "epsilon", "omega": "omega",
              "nut": "nut"},
}


def solver_of(case):
    """'ours' for an overSedDyMFoam case (U.b), 'stock' for pimpleFoam's."""
    time = latest_time(case)
    return "ours" if (pathlib.Path(case) / time / "U.b").exists() else "stock"


def channel_depth(case):
    """Depth h: the largest y of the mesh points (the bed is at y = 0)."""
    text = (pathlib.Path(case) / "constant/polyMesh/points").read_text()
    points = re.findall(r"\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)", text)
    return max(float(p[1]) for p in points)


def read_profiles(case, time=None):
    """y (cell centres), U_x, k, epsilon (Cmu k omega for k-omega), nu_t of
    a time (default the latest) of an open-channel run."""
    case = pathlib.Path(case)
    time = time or latest_time(case)
    names = FIELD_NAMES[solver_of(case)]
    u = read_internal(case / time / names["U"])[:, 0]
    ny = u.size
    depth = channel_depth(case)
    y = (np.arange(ny) + 0.5) * depth / ny
    k = read_internal(case / time / names["k"], ny)
    epsilon_file = case / time / names["epsilon"]
    if epsilon_file.exists():
        epsilon = read_internal(epsilon_file, ny)
    else:
        # a k-omega run: epsilon = Cmu k omega
        omega = read_internal(case / time / names["omega"], ny)
        epsilon = CMU * k * omega
    return {
        "y": y,
        "h": depth,
        "U": u,
        "k": k,
        "epsilon": epsilon,
        "nut": read_internal(case / time / names["nut"], ny),
    }


def previous_profiles(case):
    """The profiles of the time before the latest (the steadiness check)."""
    times = time_directories(case)
    return read_profiles(case, times[-2].name) if len(times) > 1 else None


def log_law(y, u_star, nu, kappa, additive):
    """u = u* (ln(y u*/nu)/kappa + A)"""
    return u_star * (np.log(y * u_star / nu) / kappa + additive)


def wall_function_law(y, u_star, nu):
    """The law of OpenFOAM's wall functions, u+ = ln(E y+)/kappa."""
    return log_law(y, u_star, nu, KAPPA_WALL_FUNCTION,
                   np.log(E_WALL_FUNCTION) / KAPPA_WALL_FUNCTION)


def nezu_rodi_law(y, u_star, nu):
    return log_law(y, u_star, nu, KAPPA_NEZU_RODI, A_NEZU_RODI)


def parabolic_eddy_viscosity(y, h, u_star, kappa=KAPPA_WALL_FUNCTION):
    """nu_t = kappa u* y (1 - y/h): the log law's mixing length with the
    linear total stress of a uniform open channel."""
    return kappa * u_star * y * (1 - y / h)


def log_layer(y, h, u_star, nu):
    """Cells of the log layer: y+ >= 30 and y/h <= 0.2."""
    return (y * u_star / nu >= 30) & (y / h <= 0.2)


def _last_number(text):
    """The value of a plain or sedFoam-dimensioned entry ('rho [..] 2650')."""
    return float(text.split()[-1])


def schiller_naumann_K(alpha, mag_ur, rho_b, nu_b, d, h_exp):
    """Drag coefficient K of GidaspowSchillerNaumann (dilute branch):
    0.75 rho_b Cd |Ur| beta^-hExp/d, Cd = 24/Re (1 + 0.15 Re^0.687),
    Re = beta |Ur| d/nu_b (Re < 1000)."""
    beta = 1 - alpha
    re = beta * mag_ur * d / nu_b
    return 0.75 * rho_b * 24 * nu_b / (beta * d) * (1 + 0.15 * re**0.687) \
        * beta**(-h_exp) / d


def suspension_balance(case, time=None):
    """The vertical balance of the grains of a dilute suspension (weight,
    drag, turbulent suspension; the pore-pressure force, O(alpha^2), and the
    inertia left out):

        alpha beta K Ur_y = alpha (rho_a - rho_b) |g| + SUS K beta nu_t dalpha/dy

    i.e. Ur_y = w_s + SUS nu_t (dalpha/dy)/alpha with w_s = (rho_a - rho_b)|g|
    /(beta K), Ur = U_b - U_a.  Returns the cell arrays y, alpha, Ur_y (of
    the run), w_s, the suspension part and their sum (the prediction), with
    dalpha/dy by central differences, and 'resolved': the inner cells where
    alpha changes by less than 20 % to either neighbour (where the central
    difference of the cells represents the face gradients)."""
    case = pathlib.Path(case)
    time = time or latest_time(case)
    transport = case / "constant/transportProperties"
    value = lambda e: _last_number(dictionary_value(transport, e))
    rho_a, rho_b = value("phasea.rho"), value("phaseb.rho")
    nu_b, d = value("phaseb.nu"), value("phasea.d")
    h_exp = value("phasea.hExp")
    sus = _last_number(dictionary_value(
        case / "constant/twophaseRASProperties", "SUS"))
    g = abs(_last_number(dictionary_value(case / "constant/g", "value")
                         .strip("()").replace(")", "").split()[1]))

    u_b = read_internal(case / time / "U.b")
    ny = u_b.shape[0]
    alpha = read_internal(case / time / "alpha.a", ny)
    u_a = read_internal(case / time / "U.a", ny)
    nut = read_internal(case / time / "nut.b", ny)
    y = (np.arange(ny) + 0.5) * channel_depth(case) / ny

    ur = u_b - u_a
    K = schiller_naumann_K(alpha, np.linalg.norm(ur, axis=1), rho_b, nu_b, d,
                           h_exp)
    w_s = (rho_a - rho_b) * g / ((1 - alpha) * K)
    suspension = sus * nut * np.gradient(alpha, y) / alpha
    change = np.ones(ny)
    change[1:-1] = np.maximum(np.abs(alpha[2:] / alpha[1:-1] - 1),
                              np.abs(alpha[:-2] / alpha[1:-1] - 1))
    return {"y": y, "alpha": alpha, "Ur_y": ur[:, 1], "w_s": w_s,
            "suspension": suspension, "predicted": w_s + suspension,
            "resolved": change < 0.2, "SUS": sus}


def mixing_length_increments(y, u_star, nu, h, kappa):
    """Velocity differences between neighbouring cell centres y of Prandtl's
    mixing-length solution of the uniform open channel, l_m = kappa y: the
    total stress (nu + l_m^2 |du/dy|) du/dy = u*^2 (1 - y/h) gives

        du/dy = (-nu + sqrt(nu^2 + 4 kappa^2 y^2 u*^2 (1 - y/h)))/(2 kappa^2 y^2),

    integrated between the centres (Simpson's rule on 200 intervals)."""
    def gradient(z):
        lm2 = (kappa * z)**2
        return (-nu + np.sqrt(nu**2 + 4 * lm2 * u_star**2 * (1 - z / h))) \
            / (2 * lm2)
    increments = []
    for lower, upper in zip(y[:-1], y[1:]):
        z = np.linspace(lower, upper, 201)
        w = np.ones(201)
        w[1:-1:2], w[2:-1:2] = 4, 2
        increments.append(np.sum(w * gradient(z)) * (upper - lower) / 600)
    return np.array(increments)
