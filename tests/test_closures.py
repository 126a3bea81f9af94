"""Every closure of the sediment model against its closed form (paper Eqs.
3-4, 7, 9-11, 14, 16), at several states including the limits alpha -> 0,
alpha -> alpha_rcp and |S| -> 0.  The values are those overSedDyMFoam
evaluates (utility sedClosureTable, same library); the closed forms below
are written independently from the equations."""

import itertools
import math

import numpy as np
import pytest

from conftest import copy_case, run
from oversed.foam import write_dict

RHO_A, RHO_B = 2650.0, 1000.0
NU_A, NU_B = 0.0, 1e-6
D, SF, HEXP = 2e-4, 1.0, 3.15
FR, ALPHA_RLP, ALPHA_RCP, ETA0, ETA1 = 0.1, 0.56, 0.625, 3.0, 5.0
ALPHA_MAX_G, BPHI, DSMALL = 0.625, 0.31, 1e-6
RESIDUAL_ALPHA, GAP_MIN, PSMALL = 1e-6, 1e-4, 1e-10

ALPHAS = [0.0, 1e-9, 0.05, 0.3, 0.56, 0.58, 0.6, 0.62, 0.6249, 0.625]
MAGUR = [0.0, 1e-6, 0.01, 20.0]          # 20 m/s: Re > 1000 branch
MAGS = [0.0, 1e-9, 1.0, 200.0]
PS = [0.0, 1e-12, 1.0, 500.0]


def states():
    """All combinations, as four equally long lists."""
    combos = list(itertools.product(ALPHAS, MAGUR, MAGS, PS))
    return [np.array(c) for c in zip(*combos)]


def gidaspow_schiller_naumann(alpha, ur):
    beta = np.maximum(1 - alpha, RESIDUAL_ALPHA)
    dd = SF * D
    re = beta * ur * dd / NU_B
    cd_ur = np.where(re < 1000,
                     24 * NU_B / (beta * dd) * (1 + 0.15 * re**0.687),
                     0.44 * ur)
    return 0.75 * RHO_B * cd_ur * beta**(-HEXP) / dd


def ergun(alpha, ur):
    beta = np.maximum(1 - alpha, RESIDUAL_ALPHA)
    dd = SF * D
    return (150 * alpha * RHO_B * NU_B / (beta**2 * dd**2)
            + 1.75 * RHO_B * ur / (beta * dd))


def contact_pressure(alpha):                       # Eq. 9
    return (FR * np.maximum(alpha - ALPHA_RLP, 0)**ETA0
            / np.maximum(ALPHA_RCP - alpha, GAP_MIN)**ETA1)


def mu_of_I(inumber, mus, mu2, i0):                 # Eq. 14 as printed
    with np.errstate(divide="ignore"):
        return np.where(inumber > 0,
                        mus + (mu2 - mus) / (i0 / inumber + 1), mus)


def nu_fra(mu, ps, mags):                           # Eq. 16
    return mu * ps / (RHO_A * np.sqrt(mags**2 + DSMALL**2))


def write_case(case, drag, friction, ppressure, viscosity, n):
    write_dict(case / "system/blockMeshDict", "blockMeshDict", f"""
scale 1;
vertices ((0 0 0) ({n} 0 0) ({n} 1 0) (0 1 0) (0 0 1) ({n} 0 1) ({n} 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ({n} 1 1) simpleGrading (1 1 1));
boundary (walls {{ type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }});
""")
    write_dict(case / "constant/transportProperties", "transportProperties", f"""
phasea {{ rho {RHO_A}; nu {NU_A}; d {D}; sF {SF}; hExp {HEXP}; }}
phaseb {{ rho {RHO_B}; nu {NU_B}; d {D}; }}
""")
    write_dict(case / "constant/interfacialProperties", "interfacialProperties",
               f"dragModela {drag}; dragModelb {drag}; dragPhase a;")
    write_dict(case / "constant/ppProperties", "ppProperties", f"""
ppModel JohnsonJackson; alphaMax {ALPHA_RCP}; alphaMinFriction {ALPHA_RLP};
Fr {FR}; eta0 {ETA0}; eta1 {ETA1};
""")
    write_dict(case / "constant/granularRheologyProperties",
               "granularRheologyProperties", f"""
granularRheology on; FrictionModel {friction}; PPressureModel {ppressure};
FluidViscosityModel {viscosity}; alphaMaxG {ALPHA_MAX_G}; Bphi {BPHI};
Dsmall {DSMALL};
""")


def write_states(case):
    """system/closureStates: all states() to full precision."""
    alpha, ur, mags, ps = states()
    def fmt(values):
        return "(" + " ".join(repr(float(v)) for v in values) + ")"
    write_dict(case / "system/closureStates", "closureStates",
               f"alpha {fmt(alpha)};\nmagUr {fmt(ur)};\nmagS {fmt(mags)};\n"
               f"pS {fmt(ps)};")


def closure_table(tmp_path, drag, friction, ppressure, viscosity):
    alpha = states()[0]
    case = copy_case("closureTable", tmp_path)
    write_case(case, drag, friction, ppressure, viscosity, len(alpha))
    write_states(case)
    run("blockMesh", case, log="log.blockMesh")
    out = run("sedClosureTable", case, log="log.sedClosureTable").stdout
    header = next(l for l in out.splitlines() if l.startswith("# closureTable"))
    names = header.split()[2:]
    rows = [l.split()[1:] for l in out.splitlines() if l.startswith("closureRow")]
    table = np.array(rows, dtype=float)
    assert table.shape == (len(alpha), len(names))
    return {name: table[:, i] for i, name in enumerate(names)}


def assert_close(actual, expected, rtol=1e-12, what=""):
    expected = np.asarray(expected, dtype=float)
    scale = np.maximum(np.abs(expected), 1e-300)
    err = np.abs(actual - expected) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= rtol, (
        f"{what}: relative error {err[worst]:.3e} at state {worst}: "
        f"{actual[worst]!r} vs {expected[worst]!r}")


@pytest.fixture(scope="module")
def inertial(tmp_path_factory):
    return closure_table(tmp_path_factory.mktemp("inertial"),
                         "GidaspowSchillerNaumann", "MuI", "MuIPPressure",
                         "BoyerEtAl")


@pytest.fixture(scope="module")
def viscous(tmp_path_factory):
    return closure_table(tmp_path_factory.mktemp("viscous"),
                         "Ergun", "MuIv", "MuIvPPressure", "Einstein")


def test_gidaspow_schiller_naumann_drag(inertial):
    t = inertial
    assert_close(t["K"], gidaspow_schiller_naumann(t["alpha"], t["magUr"]),
                 what="K GSN")
    # Stokes limit: the force on one isolated grain is 3 pi mu d U
    dilute = (t["alpha"] == 1e-9) & (t["magUr"] == 1e-6)
    grain_volume = math.pi * D**3 / 6
    # drag per unit volume alpha beta K U over the grains per unit volume
    force = ((1 - t["alpha"]) * t["K"] * t["magUr"] * grain_volume)[dilute]
    stokes = 3 * math.pi * RHO_B * NU_B * D * 1e-6
    assert np.allclose(force, stokes, rtol=1e-6)


def test_ergun_drag(viscous):
    t = viscous
    assert_close(t["K"], ergun(t["alpha"], t["magUr"]), what="K Ergun")
    # alpha -> 0 keeps only the inertial term 1.75 rho |Ur|/d
    zero = t["alpha"] == 0
    assert_close(t["K"][zero], 1.75 * RHO_B * t["magUr"][zero] / D,
                 what="Ergun alpha=0")


def test_contact_pressure_eq9(inertial):
    t = inertial
    assert_close(t["pff"], contact_pressure(t["alpha"]), what="pff")
    assert np.all(t["pff"][t["alpha"] < ALPHA_RLP] == 0)
    # finite at alpha_rcp: the gap is floored at 1e-4
    at_rcp = t["alpha"] == ALPHA_RCP
    assert_close(t["pff"][at_rcp],
                 FR * (ALPHA_RCP - ALPHA_RLP)**ETA0 / GAP_MIN**ETA1,
                 what="pff(alpha_rcp)")


def test_contact_pressure_derivative(inertial):
    t = inertial
    # central differences of the closed form where it is smooth
    smooth = ((t["alpha"] > ALPHA_RLP + 1e-3)
              & (t["alpha"] < ALPHA_RCP - GAP_MIN - 1e-3))
    a = t["alpha"][smooth]
    h = 1e-7
    numeric = (contact_pressure(a + h) - contact_pressure(a - h)) / (2 * h)
    assert_close(t["pffPrime"][smooth], numeric, rtol=1e-6, what="pff'")
    assert np.all(t["pffPrime"][t["alpha"] < ALPHA_RLP] == 0)


def test_fluid_viscosity_eq7(inertial, viscous):
    a = inertial["alpha"]
    boyer = NU_B * (1 + 2.5 * a / np.maximum(1 - a / ALPHA_MAX_G, 1e-3))
    assert_close(inertial["nuEff"], boyer, what="nuEff BoyerEtAl")
    assert_close(viscous["nuEff"], NU_B * (1 + 2.5 * viscous["alpha"]),
                 what="nuEff Einstein")
    assert np.all(inertial["nuEff"][a == 0] == NU_B)


def test_inertial_mu_of_I(inertial):
    t = inertial
    inumber = D * t["magS"] * np.sqrt(RHO_A / np.maximum(t["pS"], PSMALL))
    assert_close(t["I"], inumber, what="I")
    mu = mu_of_I(inumber, 0.4, 0.7, 0.3)
    assert_close(t["muI"], mu, what="mu(I)")
    # |S| -> 0: static friction mus
    assert np.all(t["muI"][t["magS"] == 0] == 0.4)
    assert_close(t["nuFra"], nu_fra(mu, t["pS"], t["magS"]), what="nu_s")
    # |S| -> 0: the regularised viscosity mus pS/(rho_a Dsmall) stays finite
    still = (t["magS"] == 0) & (t["pS"] == 500.0)
    assert_close(t["nuFra"][still], 0.4 * 500 / (RHO_A * DSMALL),
                 what="nu_s(|S|=0)")


def test_viscous_mu_of_Iv(viscous):
    t = viscous
    iv = RHO_B * NU_B * t["magS"] / np.maximum(t["pS"], PSMALL)
    assert_close(t["I"], iv, what="Iv")
    mu = mu_of_I(iv, 0.24, 0.39, 0.01)
    assert_close(t["muI"], mu, what="mu(Iv)")
    assert_close(t["nuFra"], nu_fra(mu, t["pS"], t["magS"]), what="nu_s")


def test_shear_induced_pressure_eq10(inertial):
    t = inertial
    gap = np.maximum(ALPHA_MAX_G - t["alpha"], GAP_MIN)
    expected = RHO_A * (BPHI * D * t["magS"] * t["alpha"] / gap)**2
    assert_close(t["pInf"], expected, what="pInf Eq. 10")
    assert np.all(t["pInf"][t["alpha"] == 0] == 0)


def test_shear_induced_pressure_eq11(viscous):
    t = viscous
    gap = np.maximum(ALPHA_MAX_G - t["alpha"], GAP_MIN)
    expected = RHO_B * NU_B * t["magS"] * (t["alpha"] / gap)**2
    assert_close(t["pInf"], expected, what="pInf Eq. 11")


def test_unknown_model_lists_valid_ones(tmp_path):
    alpha, ur, mags, ps = [np.zeros(2)] * 4
    case = copy_case("closureTable", tmp_path)
    write_case(case, "Ergun", "MuJ", "none", "none", 2)
    write_dict(case / "system/closureStates", "closureStates",
               "alpha (0 0); magUr (0 0); magS (0 0); pS (0 0);")
    run("blockMesh", case)
    proc = run("sedClosureTable", case, check=False)
    assert proc.returncode != 0
    assert "Unknown FrictionModel type MuJ" in proc.stdout
    assert "MuI" in proc.stdout and "MuIv" in proc.stdout
    assert "granularRheologyProperties" in proc.stdout
