"""The falling sphere of ten Cate et al. (2002): case E1 (Re = 1.5), its
digitised series and the error measures of the paper's Appendix B, and the
four fluids E1-E4 with their unbounded terminal velocities (the paper's
Table 1 and the standard drag curve).

The digitised series are kept in data/tenCate2002 of the project (a copy of
the shared reference data; see PROVENANCE.md there for their known
inconsistency: the velocity series peaks about 5 % above the measured
u_max = 0.947 u_inf = 0.036 m/s, the position series is consistent with it).
"""

import pathlib

import numpy as np

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "tenCate2002"

Z0 = 0.1275                 # initial centre height above the floor [m]
U_MAX = 0.947 * 0.038       # measured maximum velocity (Table II) [m/s]
D = 0.015                   # sphere diameter [m]
RHO_SPHERE = 1120.0         # nylon sphere [kg/m3]
G = 9.81

# The four silicone oils of ten Cate et al. (2002), Table 1: density [kg/m3],
# dynamic viscosity [Pa s], and the terminal velocity in an unbounded fluid
# that the paper gives with its Reynolds number [m/s]
FLUIDS = {
    "E1": {"rho": 970.0, "mu": 0.373, "u_inf": 0.038, "Re": 1.5},
    "E2": {"rho": 965.0, "mu": 0.212, "u_inf": 0.060, "Re": 4.1},
    "E3": {"rho": 962.0, "mu": 0.113, "u_inf": 0.091, "Re": 11.6},
    "E4": {"rho": 960.0, "mu": 0.058, "u_inf": 0.128, "Re": 31.9},
}


def fluid_of(rho, nu, tolerance=1e-3):
    """The name of ten Cate's fluid of density rho [kg/m3] and kinematic
    viscosity nu [m2/s] (relative tolerance), None for any other fluid."""
    for name, fluid in FLUIDS.items():
        if (abs(rho / fluid["rho"] - 1) < tolerance
                and abs(nu * rho / fluid["mu"] - 1) < tolerance):
            return name
    return None


def standard_drag(Re):
    """Drag coefficient of a sphere, the standard drag curve of Clift, Grace
    and Weber (1978, Table 5.2): 24/Re (1 + 0.1315 Re^(0.82 - 0.05 log10 Re))
    for 0.01 < Re <= 20, 24/Re (1 + 0.1935 Re^0.6305) for 20 < Re <= 260."""
    Re = np.asarray(Re, dtype=float)
    low = 24 / Re * (1 + 0.1315 * Re**(0.82 - 0.05 * np.log10(Re)))
    high = 24 / Re * (1 + 0.1935 * Re**0.6305)
    return np.where(Re <= 20, low, high)


def terminal_velocity(rho_f, mu, rho_s=RHO_SPHERE, d=D, g=G):
    """Unbounded terminal velocity [m/s] where the standard drag balances
    weight minus buoyancy, Cd(Re) rho_f u^2 pi d^2/8 = (rho_s - rho_f) g pi
    d^3/6 (bisection; the balance is monotonic in u)."""
    weight = (rho_s - rho_f) * g * np.pi * d**3 / 6
    lower, upper = 1e-9, 10.0
    for _ in range(200):
        u = 0.5 * (lower + upper)
        Re = rho_f * u * d / mu
        if standard_drag(Re) * rho_f * u**2 * np.pi * d**2 / 8 > weight:
            upper = u
        else:
            lower = u
    return float(0.5 * (lower + upper))
T_WINDOW = 0.7              # comparison window of the paper [s]
T_EQ36 = (0.125, 0.27, 0.54)


def _read(name):
    path = DATA / name
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def velocity_series():
    """(t, w): sphere velocity [m/s], negative downwards."""
    d = _read("tenCate2002_E1_Re1.5_velocity.csv")
    return d["t_s"], d["w_m_per_s"]


def position_series():
    """(t, dz): displacement of the centre from its start [m]."""
    d = _read("tenCate2002_E1_Re1.5_position.csv")
    return d["t_s"], d["zc_m"] - Z0


def errors(t, w, dz, window=T_WINDOW):
    """Error measures of a simulated trajectory (t, w, dz = z - z(0)):

    RMSE_w     RMS of w_sim - w_exp at the experimental velocity times in
               [0, window] (the simulation interpolated there);
    RMSE_dz    the same for the displacement against the position series;
    Eq36       |w_exp - w_sim|/|w_exp| 100 at t = 0.125, 0.27, 0.54 s, the
               experiment interpolated there;
    w_max      the largest |w| of the simulation (terminal velocity) and its
               error against U_MAX in per cent;
    RMSE_w_shifted, shift
               RMSE_w of the simulation shifted in time by the shift (in
               [-0.1, 0.1] s, 1 ms steps) that minimises it: the paper's
               "RMSE corrected" (initial-time correction, Appendix B.1).
    """
    tv, wv = velocity_series()
    tp, dzp = position_series()
    inside_v = tv <= window + 1e-12
    inside_p = tp <= window + 1e-12
    rmse_w = np.sqrt(np.mean((np.interp(tv[inside_v], t, w) - wv[inside_v])**2))
    rmse_dz = np.sqrt(np.mean((np.interp(tp[inside_p], t, dz) - dzp[inside_p])**2))
    eq36 = {}
    for time in T_EQ36:
        w_exp = np.interp(time, tv, wv)
        eq36[time] = abs(w_exp - np.interp(time, t, w)) / abs(w_exp) * 100
    shifts = np.arange(-0.1, 0.1 + 1e-9, 1e-3)
    shifted = [np.sqrt(np.mean((np.interp(tv[inside_v] - s, t, w, left=0.0)
                                - wv[inside_v])**2)) for s in shifts]
    best = int(np.argmin(shifted))
    w_max = float(np.max(np.abs(w)))
    return {
        "RMSE_w_shifted": float(shifted[best]),
        "shift": float(shifts[best]),
        "RMSE_w": float(rmse_w),
        "RMSE_dz": float(rmse_dz),
        "Eq36": eq36,
        "w_max": w_max,
        "w_max_error_percent": (w_max / U_MAX - 1) * 100,
    }
