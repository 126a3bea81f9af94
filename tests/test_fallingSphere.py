"""The falling sphere of ten Cate et al. (2002), case E1, on the coarse
morphing mesh (M1, 3840 cells) of tutorialsDyM/FallingSphereMorphing:

- against the experiment: RMSE of w over 0-0.7 s at most 0.0028 m/s (the
  paper's coarsest mesh, Table 5);
- side by side with OpenFOAM's own pimpleFoam and stock sixDoFRigidBodyMotion
  on the same mesh, time-step control and correctors, with the same body
  (mass and inertia of the meshed sphere, weight minus buoyancy through a
  reduced gravity since pimpleFoam has no hydrostatic pressure): the
  trajectories agree within 1 % over 0-0.7 s;
- the sphere in the 5 % suspension (FallingSphereSuspensionMorphing) falls
  slower, by the ratio that the effective viscosity of Eq. 7 implies, and
  like the same sphere in a pure fluid of that viscosity (the suspended
  grains are neutrally buoyant: the suspension must act as that fluid).

The terminal velocity on the paper's 6.66 D spherical domain is 11-13 %
below the tank's measured u_max (stock pimpleFoam on the same meshes gives
the same): the spherical wall confines the sphere more than the
experiment's tank.  There it is checked against the stock solver (1 %) and
against u_max with that confinement allowance (12 %); on a domain twice as
large (13.3 D, M0 mesh with the same cells near the body) it is checked
against u_max within 6 %.

Another of ten Cate's fluids, E4 (Allrun -fluid E4), over a fall of 0.11 m
(Allrun -travel, a larger morphing zone): the plateau against the standard
drag curve."""

import re
import shutil

import numpy as np
import pytest

from conftest import PROJECT, run
from oversed import tencate
from oversed.body import read_state
from oversed.closures import boyer_viscosity_ratio
from oversed.foam import read_columns, run_products, write_dict
from oversed.logs import execution_time

TUTORIALS = PROJECT / "tutorialsDyM"
RHO_F, RHO_OBJ, NU_F, G = 970.0, 1120.0, 3.845e-4, 9.81


def tutorial(name, tmp_path_factory, mesh="M1", options="", edit=None):
    case = tmp_path_factory.mktemp(name) / name
    shutil.copytree(TUTORIALS / name, case, ignore=run_products)
    if edit:
        edit(case)
    run(f"./Allrun -mesh {mesh} {options}", case, log="log.Allrun")
    return case


@pytest.fixture(scope="module")
def pure(tmp_path_factory):
    return tutorial("FallingSphereMorphing", tmp_path_factory)


@pytest.fixture(scope="module")
def suspension(tmp_path_factory):
    return tutorial("FallingSphereSuspensionMorphing", tmp_path_factory)


@pytest.fixture(scope="module")
def viscous(tmp_path_factory):
    """The pure-fluid case with the fluid viscosity of the suspension."""
    def thicken(case):
        path = case / "constant/transportProperties"
        text = path.read_text()
        assert "nu      3.845e-4;" in text
        path.write_text(text.replace(
            "nu      3.845e-4;",
            f"nu      {NU_F * boyer_viscosity_ratio(0.05):.6g};"))
    return tutorial("FallingSphereMorphing", tmp_path_factory, edit=thicken)


@pytest.fixture(scope="module")
def wide(tmp_path_factory):
    return tutorial("FallingSphereMorphing", tmp_path_factory, mesh="M0",
                    options="-domain 13.3")


@pytest.fixture(scope="module")
def fastest(tmp_path_factory):
    """Fluid E4 on M0, 0-1.2 s, with the morphing zone set for 0.15 m of
    travel (outerDistance 0.267 m, domain 36.6 D)."""
    def longer(case):
        path = case / "system/controlDict"
        text = path.read_text()
        assert "endTime         0.7;" in text
        path.write_text(text.replace("endTime         0.7;", "endTime         1.2;"))
    return tutorial("FallingSphereMorphing", tmp_path_factory, mesh="M0",
                    options="-travel 0.15 -fluid E4", edit=longer)


def body_from_log(case):
    """Mass, centre of mass and moments of inertia that overSedDyMFoam took
    from the sphere patch (rhoObject), as written in its log."""
    text = (case / "log.overSedDyMFoam").read_text()
    m = re.search(r"Body from the geometry of .*?volume (\S+), mass (\S+), "
                  r"centre of mass \(([^)]*)\), moment of inertia \(([^)]*)\)",
                  text)
    return float(m.group(2)), m.group(3), m.group(4)


@pytest.fixture(scope="module")
def stock(pure, tmp_path_factory):
    """The same case for pimpleFoam with the stock 6-DoF motion solver."""
    case = tmp_path_factory.mktemp("stock") / "stock"
    case.mkdir()
    shutil.copytree(pure / "constant/polyMesh", case / "constant/polyMesh")
    shutil.copytree(pure / "system", case / "system")
    (case / "0").mkdir()
    shutil.copy(pure / "0.orig/pointDisplacement", case / "0")
    text = (pure / "0.orig/U.b").read_text().replace("U.b;", "U;")
    (case / "0/U").write_text(text)
    write_dict(case / "0/p", "p", """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    sphere          { type zeroGradient; }
    walls           { type zeroGradient; }
}""", cls="volScalarField")
    write_dict(case / "constant/transportProperties", "transportProperties",
               f"transportModel Newtonian;\nnu {NU_F};")
    write_dict(case / "constant/turbulenceProperties", "turbulenceProperties",
               "simulationType laminar;")
    mass, centre, inertia = body_from_log(pure)
    dyn = (pure / "constant/dynamicMeshDict").read_text()
    dyn = dyn.replace("motionSolverLibs    (sixDoFRigidBodyMotionSedFoam);",
                      'motionSolverLibs    ("libsixDoFRigidBodyMotion.so");')
    dyn = dyn.replace("    rhoObject       1120;", f"""
    mass            {mass};
    centreOfMass    ({centre});
    momentOfInertia ({inertia});
    rho             rhoInf;
    rhoInf          {RHO_F};
    g               (0 0 {-G * (1 - RHO_F / RHO_OBJ)});""")
    (case / "constant/dynamicMeshDict").write_text(dyn)
    ctrl = (case / "system/controlDict").read_text()
    ctrl = ctrl.replace("application     overSedDyMFoam;", "application     pimpleFoam;")
    ctrl = re.sub(r"functions\s*\{.*\}\s*$", """functions
{
    sphereState
    {
        type            sixDoFRigidBodyState;
        libs            ("libsixDoFRigidBodyState.so");
        angleFormat     radians;
    }
}
""", ctrl, flags=re.S)
    (case / "system/controlDict").write_text(ctrl)
    schemes = (case / "system/fvSchemes").read_text()
    schemes = schemes.replace("div(phi.b,U.b)", "div(phi,U)").replace(
        "div((nuEff.b*dev2(T(grad(U.b)))))", "div((nuEff*dev2(T(grad(U)))))")
    (case / "system/fvSchemes").write_text(schemes)
    sol = (case / "system/fvSolution").read_text()
    sol = sol.replace("p_rbgh", "p")
    (case / "system/fvSolution").write_text(sol)
    run("pimpleFoam", case, log="log.pimpleFoam")
    return case


def stock_state(case):
    data = read_columns(next(case.glob("postProcessing/sphereState/*/sixDoFRigidBodyState.dat")))
    # Time, centreOfRotation (3), centreOfMass (3), rotation (3), velocity (3), ...
    return data[:, 0], data[:, 6], data[:, 12]


def cpu_time(case, log):
    return execution_time(case / log)[0]


def test_pure_fluid_against_experiment(pure):
    s = read_state(pure)
    err = tencate.errors(s["t"], s["w"], s["z"] - s["z"][0])
    print(f"M1: RMSE_w {err['RMSE_w']:.5f} m/s, Eq. 36 "
          + ", ".join(f"{k} s {v:.1f} %" for k, v in err["Eq36"].items())
          + f", max|w| {err['w_max']:.5f} m/s ({err['w_max_error_percent']:+.1f} % of u_max),"
          f" CPU {cpu_time(pure, 'log.overSedDyMFoam'):.1f} s")
    assert err["RMSE_w"] <= 0.0028
    assert abs(err["w_max_error_percent"]) < 12
    assert (pure / "fallingSphere.csv").is_file()
    assert (pure / "fallingSphere.png").is_file()


def test_same_trajectory_as_stock_pimpleFoam(pure, stock):
    s = read_state(pure)
    t_stock, z_stock, w_stock = stock_state(stock)
    grid = np.linspace(0.01, 0.7, 200)
    w_ours = np.interp(grid, s["t"], s["w"])
    w_ref = np.interp(grid, t_stock, w_stock)
    dz_ours = np.interp(grid, s["t"], s["z"] - s["z"][0])
    dz_ref = np.interp(grid, t_stock, z_stock - z_stock[0])
    dw = np.max(np.abs(w_ours - w_ref)) / np.max(np.abs(w_ref))
    ddz = np.max(np.abs(dz_ours - dz_ref)) / np.max(np.abs(dz_ref))
    ratio = cpu_time(pure, "log.overSedDyMFoam") / cpu_time(stock, "log.pimpleFoam")
    print(f"max |w - w_stock|/max|w_stock| = {dw * 100:.3f} %, "
          f"max |dz - dz_stock|/max|dz_stock| = {ddz * 100:.3f} %, "
          f"CPU overSedDyMFoam/pimpleFoam = {ratio:.2f}")
    assert dw < 0.01
    assert ddz < 0.01


def test_suspension_falls_slower_by_effective_viscosity(pure, suspension):
    """Eq. 7 with alpha = 0.05: nu_eff/nu_f = 1 + 2.5 alpha/(1 - alpha/0.625).
    In Stokes flow the velocity ratio would be nu_f/nu_eff = 0.880; at the
    sphere's Re ~ 1.2 the Schiller-Naumann correction (1 + 0.15 Re^0.687)
    makes the drag depend less on viscosity: solving U mu (1 + 0.15
    (U D/nu)^0.687) = const for the two viscosities gives 0.90.  At 0.7 s
    both spheres are still about 3 % below their terminal velocity and
    approach the outer wall alike; the ratio is compared at that time with a
    5 % tolerance (it is 1.0 without Eq. 7, 0.80 with it applied twice)."""
    visc_ratio = boyer_viscosity_ratio(0.05)
    s_pure, s_susp = read_state(pure), read_state(suspension)
    w_pure = np.interp(0.7, s_pure["t"], s_pure["w"])
    w_susp = np.interp(0.7, s_susp["t"], s_susp["w"])
    re = abs(w_pure) * 0.015 / NU_F

    def drag(u, nu):
        return u * nu * (1 + 0.15 * (u * 0.015 / nu)**0.687)

    lo, hi = 0.5, 1.0            # solve drag(x U, nu_eff) = drag(U, nu)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if drag(mid * abs(w_pure), NU_F * visc_ratio) > drag(abs(w_pure), NU_F):
            hi = mid
        else:
            lo = mid
    expected = 0.5 * (lo + hi)
    ratio = w_susp / w_pure
    print(f"w(0.7 s): pure {w_pure:.5f}, suspension {w_susp:.5f} m/s, ratio "
          f"{ratio:.4f}; Stokes {1 / visc_ratio:.4f}, Schiller-Naumann at Re "
          f"{re:.2f}: {expected:.4f}")
    assert abs(ratio / expected - 1) < 0.05


def test_suspension_falls_like_the_fluid_of_its_viscosity(suspension, viscous):
    """Neutrally buoyant grains at alpha = 0.05 with Eq. 7 and no friction
    or particle pressure: the mixture is a fluid of viscosity nu_eff, so the
    sphere must fall as in that pure fluid, on the same mesh and time-step
    control (measured: 0.7 % of max |w| at most).  The tolerance, 1.5 %,
    is a seventh of the effect of Eq. 7 itself (10.6 %); the velocity
    correction of the whole mixture that once made this suspension fall 8 %
    too fast would fail it."""
    s_susp, s_visc = read_state(suspension), read_state(viscous)
    grid = np.linspace(0.05, 0.7, 100)
    w_susp = np.interp(grid, s_susp["t"], s_susp["w"])
    w_visc = np.interp(grid, s_visc["t"], s_visc["w"])
    difference = np.max(np.abs(w_susp - w_visc)) / np.max(np.abs(w_visc))
    print(f"nu_eff/nu_f {boyer_viscosity_ratio(0.05):.4f}: w(0.7 s) suspension "
          f"{w_susp[-1]:.5f}, pure fluid of nu_eff {w_visc[-1]:.5f} m/s; max "
          f"difference {difference * 100:.2f} % of max |w|")
    assert difference < 0.015


def test_terminal_velocity_on_a_wider_domain(wide):
    """Twice the paper's domain diameter (13.3 D): the outer wall no longer
    holds the sphere back, and its largest velocity over 0-0.7 s is within
    6 % of the experiment's u_max (measured +0.4 %; on the 6.66 D domain
    -12.8 % on this mesh).  The RMSE bound of the paper's coarsest mesh
    still holds."""
    s = read_state(wide)
    err = tencate.errors(s["t"], s["w"], s["z"] - s["z"][0])
    log = (wide / "log.Allrun").read_text()
    cells = re.search(r"= (\d+) cells", log).group(1)
    print(f"M0 on 13.3 D ({cells} cells): RMSE_w {err['RMSE_w']:.5f} m/s, max|w| "
          f"{err['w_max']:.5f} m/s ({err['w_max_error_percent']:+.1f} % of u_max)")
    assert "domain 13.3 D" in log
    assert abs(err["w_max_error_percent"]) < 6
    assert err["RMSE_w"] <= 0.0028


def test_fastest_fluid_reaches_the_standard_drag_plateau(fastest):
    """ten Cate's E4 oil (rho 960 kg/m3, mu 0.058 Pa s, Allrun -fluid E4):
    over a 0.11 m fall (-travel 0.15 widens the morphing zone and the
    domain, 36.6 D) the sphere reaches its plateau (w changes by < 0.5 %
    over the last 0.1 s) within 3 % of the unbounded terminal velocity of
    the standard drag curve (Clift et al. 1978), 0.1256 m/s at Re 31.2;
    measured 0.1257 m/s (+0.0 %).  Allowance: the wall of a 36.6 D container
    slows a sphere at Re 30 by about 2.5 % (Di Felice 1996's tube factor
    ((1 - l)/(1 - 0.33 l))^a, l = 1/36.6, a = (3.3 + 0.085 Re)/(1 + 0.1 Re);
    a spherical wall confines less) and M0 has 8 cells across the boundary
    layer's scale D/sqrt(Re).  The plot and error file compare with E4's
    terminal velocities, never with E1's series."""
    s = read_state(fastest)
    t, w = s["t"], -s["w"]
    e4 = tencate.FLUIDS["E4"]
    u_corr = tencate.terminal_velocity(e4["rho"], e4["mu"])
    w_end, w_before = np.interp([1.2, 1.1], t, w)
    print(f"E4 M0 36.6 D: w(1.1) {w_before:.5f}, w(1.2) {w_end:.5f} m/s, standard drag "
          f"{u_corr:.5f} ({(w_end / u_corr - 1) * 100:+.2f} %), fall "
          f"{s['z'][0] - s['z'][-1]:.4f} m")
    assert u_corr == pytest.approx(0.1256, abs=5e-4)
    assert abs(w_end - w_before) < 0.005 * w_end
    assert w_end == pytest.approx(u_corr, rel=0.03)
    assert s["z"][0] - s["z"][-1] > 0.1
    errors = (fastest / "fallingSphere.errors").read_text()
    assert errors.startswith("fluid E4") and "RMSE" not in errors, errors
    log = (fastest / "log.Allrun").read_text()
    assert "setFluid: E4" in log and "domain 36.58 D" in log, log[-3000:]
