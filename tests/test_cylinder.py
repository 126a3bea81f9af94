"""Fixed cylinder in a dense granular layer (tutorial
tutorialsDyM/2DCylinderUniformGranularFlow, paper Sec. 4.4, Table 3), on the
M0 mesh (3685 cells), run through the tutorial's Allrun -static.

Two short runs:

- at rest (-u0 0, 0.2 s): the packing is the equilibrium profile of Eq. 9
  (bin/equilibriumAlpha), so that the particle pressure is lithostatic,
  p(y) = p_c + alpha (rho_s - rho_f) |g| (y_c - y), and its integral over
  the cylinder is the granular "Archimedes" force alpha_c (rho_s - rho_f)
  |g| A (alpha_c the packing at the centre, A the cross-section).  The wall
  values of pS are those of the wall cells (zeroGradient alpha), whose
  centres lie at r_P ~ 1.07 R: for a linear pressure the integral is then
  the Archimedes force times r_P/R.  At the first step this must hold
  within 1 % (alpha varies by 1.5 % across the cylinder, the polygon of
  52 faces differs from the circle by 0.25 %).  After 0.2 s the packing
  has crept (the regularised mu(I) of Dsmall has no yield stress) and the
  force changed by a few per cent: within 8 %, and the frictional force of
  that creep decays.  The drag is zero (< 1 % of the force), the grains
  stay at rest (< 1 % of u0), and the fluid part is the fluid buoyancy
  rho_f |g| A (within 6 %).
- in the flow (u0 = 0.01 m/s, 0.6 s, slip for the grains on the
  cylinder): the stress of Fig. 9 (sigmaN_theta.csv of bin/plotStatic).
  Against the lithostatic pressure p_lith of the packing at the depth of
  the centre (Table 3: 5.8 D of grains, p_lith/(rho_s g d) = 11.2):
  * the normal stress on the lower half (0 < theta < 180 deg) is
    compressive and, away from the stagnation region (60 < theta < 120,
    the bottom), between 0.3 and 3 p_lith: the weight of the layer is
    carried around the cylinder, and the flow changes it by an O(1) factor;
  * the upstream stagnation region (|theta| < 30) carries more than twice
    the downstream one (|theta| > 150): the cylinder holds the flow back;
  * the peak lies in the front half, and is several times p_lith (between
    2 and 15 p_lith; the paper's peaks are 66-78 rho_s g d, 6-7 p_lith);
  * the drag F_x is positive and between 1 and 20 p_lith D (the drag of a
    plastic material on a cylinder is a bearing-capacity factor, O(1-10)
    for a friction coefficient 0.4, times p D);
  * the vertical particle force exceeds the granular Archimedes force: the
    flow lifts the cylinder (the asymmetric stress of Figs. 8-9, the
    mechanism of Sec. 4.4).
- freed (Allrun -free from the flow run, 0.25 s, Slip and NoSlip): since
  that lift exceeds the weight of the body (density alpha_c rho_s,
  neutrally buoyant in the packing at rest), the cylinder rises (by more
  than 0.05 d), and slowly (|v| < u0/2 after the release transient of
  0.05 s: a quasi-static motion through the yielding packing, no elastic
  oscillation (+-0.1 m/s at ~300 Hz with the real mass and the explicit
  update) nor runaway).
- freed with the real inertia, no damper and the unrelaxed force, at the
  freed stage's default maxCo 0.2 (implicit coupling of the packing's
  stiffness and damping, dynamicMeshDict.free): no oscillation (max |v|
  after the release transient of 0.05 s within 20 % of the mean rise
  velocity) and the rise after that transient within 3 % of the same run
  at maxCo 0.02 (time-step convergence).  Both fail without the coupling
  (K = C = 0: the explicit update oscillates against the packing) or
  without its convergence in the outer correctors (one body update per
  step: the mean rise velocity 15 % low at maxCo 0.2).
- a fresh granular run evaluates the closures of its start fields: the
  first body update of the released cylinder carries the particle pressure
  of the second within 1 % (zero before, a free fall in the first update).
- NoSlip freed with the outer correctors ended by the body's convergence
  (PIMPLE bodyCouplingControl, Allrun -converged, maxDeltaT 1 s): each step
  ends one corrector after the first two consecutive coupling residuals
  within tolerance, or at the maximum of 20; the rise after the release at
  maxCo 0.5 within 3 % of maxCo 0.1, where the fixed 3 correctors are more
  than 10 % off.
- Slip freed with the converged loop (Allrun -converged: also the friction
  once per step and the stabilised transposed stress): the steps after the
  release transient end on the body's convergence, without oscillation, and
  maxCo 0.5 rises within 3 % of maxCo 0.1; the plain loop's steps do not
  converge.
- with a free rigid lid on top (-top lid, the DEM's glued top layer; 20 d
  channel, NoSlip, 0.3 s): the lid moves as one body between rest and u0
  and the grains exert no net force on it.
None of these bounds are fitted to the results: each one fails if gravity,
the contact pressure, the friction or the slip condition are broken
(e.g. sigma_N ~ 0, or symmetric front/back, or no lift).
"""

import json
import math
import re
import shutil

import numpy as np
import pytest

from conftest import run
from oversed.body import read_state
from oversed.foam import (latest_time, read_internal, read_labelled_columns,
                          read_patch_value)
from smallCases import CYLINDER_TUTORIAL, copy, set_controls, time_dirs

TUTORIAL = CYLINDER_TUTORIAL
RHO_S, RHO_F, G, D_GRAIN, U0 = 2500.0, 50.0, 9.81, 1.5e-3, 0.01
D_CYL = 3.3 * D_GRAIN
AREA = math.pi * D_CYL**2 / 4
DEPTH = 1.5e-3
SCALE = RHO_S * G * D_GRAIN
XC, YC = 0.06375, 0.02979          # cylinder axis


def allrun(case, *options):
    run(f"./Allrun -static -mesh M0 -case '{case}' " + " ".join(options),
        TUTORIAL, log=None, timeout=600)
    return case


@pytest.fixture(scope="module")
def rest(tmp_path_factory):
    return allrun(tmp_path_factory.mktemp("cylinder") / "rest",
                  "-u0 0", "-endTime 0.2")


@pytest.fixture(scope="module")
def flow(tmp_path_factory):
    return allrun(tmp_path_factory.mktemp("cylinder") / "flow",
                  "-cylinderBC Slip", "-endTime 0.6")


def allrun_free(static, case, bc, *options):
    """The neutrally buoyant cylinder freed from the static case."""
    run(f"./Allrun -free -mesh M0 -cylinderBC {bc} -from '{static}' "
        f"-case '{case}' -endTime 0.25 -rhoObject dry " + " ".join(options),
        TUTORIAL, timeout=900)
    return case


def allrun_released(case, *options):
    """The cylinder free from t = 0 (Allrun -free's default release, the
    paper's case), Slip, 0.3 s."""
    run(f"./Allrun -free -mesh M0 -cylinderBC Slip -case '{case}' "
        "-endTime 0.3 " + " ".join(options), TUTORIAL, timeout=900)
    return case


@pytest.fixture(scope="module")
def released(tmp_path_factory):
    root = tmp_path_factory.mktemp("cylinder")
    return {"heavy": allrun_released(root / "heavy"),
            "neutral": allrun_released(root / "neutral", "-rhoObject dry")}


@pytest.fixture(scope="module")
def free(flow, tmp_path_factory):
    return allrun_free(flow, tmp_path_factory.mktemp("cylinder") / "free",
                       "Slip")


@pytest.fixture(scope="module")
def free_fine(flow, tmp_path_factory):
    """The freed cylinder of `free` at a ten times smaller Courant number."""
    return allrun_free(flow, tmp_path_factory.mktemp("cylinder") / "freeFine",
                       "Slip", "-maxCo 0.02")


@pytest.fixture(scope="module")
def flow_noslip(tmp_path_factory):
    return allrun(tmp_path_factory.mktemp("cylinder") / "flowNoSlip",
                  "-cylinderBC NoSlip", "-endTime 0.6")


@pytest.fixture(scope="module")
def free_noslip(flow_noslip):
    return allrun_free(flow_noslip, flow_noslip.parent / "freeNoSlip",
                       "NoSlip")


@pytest.fixture(scope="module")
def noslip_large_steps(flow_noslip):
    """NoSlip freed with maxDeltaT 1 s (the Courant number alone sets the
    step): at maxCo 0.5 with the outer correctors ended by the body's
    convergence (-converged: at most 20) and with the tutorial's fixed 3,
    and at maxCo 0.1 converged as the reference."""
    root = flow_noslip.parent
    return {name: allrun_free(flow_noslip, root / f"noslip_{name}", "NoSlip",
                              "-maxDeltaT 1", *options)
            for name, options in (("converged", ("-maxCo 0.5", "-converged")),
                                  ("fixed", ("-maxCo 0.5",)),
                                  ("reference", ("-maxCo 0.1", "-converged")))}


@pytest.fixture(scope="module")
def slip_large_steps(flow):
    """Slip freed with maxDeltaT 1 s: converged outer loop (-converged: the
    friction once per step and the stabilised transposed stress) at maxCo
    0.5 and, as the reference, at maxCo 0.1; and the converged loop at
    maxCo 0.5 without them (the outer loop of earlier versions)."""
    root = flow.parent
    return {name: allrun_free(flow, root / f"slip_{name}", "Slip",
                              "-maxDeltaT 1", *options)
            for name, options in (("converged", ("-maxCo 0.5", "-converged")),
                                  ("reference", ("-maxCo 0.1", "-converged")),
                                  ("plain", ("-maxCo 0.5", "-converged",
                                             "-plainStress")))}


def force_rows(case):
    """force.dat as {column: time series}, forces per unit length [N/m]
    (Time in s)."""
    forces = read_labelled_columns(
        next(case.glob("postProcessing/forcesCylinder/0/force.dat")))
    return {name: series if name == "Time" else series / DEPTH
            for name, series in forces.items()}


def equilibrium(case):
    return json.loads((case / "equilibrium.json").read_text())


def lithostatic(case):
    """Particle pressure of the packing at rest at the depth of the centre."""
    return equilibrium(case)["p_at_cylinder_centre"]


def sigma(case):
    data = np.loadtxt(case / "sigmaN_theta.csv", delimiter=",", skiprows=1)
    return data[:, 0], data[:, 1] * SCALE


def wall_cell_radius(case):
    """Mean distance from the cylinder axis of the centres of the cells on
    the cylinder, weighted by n_y^2 as in the vertical force (the faces of
    the O-grid have equal sizes)."""
    mesh = case / "constant" / "polyMesh"
    boundary = mesh.joinpath("boundary").read_text()
    block = re.search(r"\bcylinder\s*\{([^}]*)\}", boundary).group(1)
    start = int(re.search(r"startFace\s+(\d+)", block).group(1))
    size = int(re.search(r"nFaces\s+(\d+)", block).group(1))
    text = mesh.joinpath("owner").read_text()
    body = text[text.index("(", text.index("}")) + 1:]
    owner = np.array(body.split(None, start + size)[start:start + size], dtype=int)
    centres = read_internal(case / latest_time(case) / "C")[owner]
    r = np.hypot(centres[:, 0] - XC, centres[:, 1] - YC)
    n = np.arctan2(centres[:, 1] - YC, centres[:, 0] - XC)
    w = np.sin(n)**2
    return float(np.sum(r * w) / np.sum(w))


def test_rest_particle_force_is_granular_buoyancy(rest):
    f = force_rows(rest)
    alpha_c = equilibrium(rest)["alpha_at_cylinder_centre"]
    archimedes = alpha_c * (RHO_S - RHO_F) * G * AREA
    # face values of pS are those of the wall cells, at r_P > R
    r_p = wall_cell_radius(rest)
    expected = archimedes * r_p / (D_CYL / 2)
    first, last = f["particlePressure_y"][0], f["particlePressure_y"][-1]
    print(f"at rest: particle-pressure F_y = {first:.4f} N/m (first step), "
          f"{last:.4f} N/m (0.2 s); alpha_c (rho_s - rho_f) g A = {archimedes:.4f} N/m, "
          f"x r_P/R ({r_p / (D_CYL / 2):.4f}) = {expected:.4f} N/m; frictional "
          f"{f['frictional_y'][0]:.4f} -> {f['frictional_y'][-1]:.4f} N/m")
    assert abs(first / expected - 1) < 0.01
    assert abs(last / expected - 1) < 0.08
    assert abs(f["frictional_y"][-1]) < abs(f["frictional_y"][0])
    fx = f["total_x"][-1]
    print(f"at rest: F_x = {fx:.2e} N/m")
    assert abs(fx) < 0.01 * archimedes


def test_rest_fluid_force_is_buoyancy(rest):
    f = force_rows(rest)
    fluid = f["fluidPressure_y"][-1] + f["viscous_y"][-1] + f["buoyancy_y"][-1]
    expected = RHO_F * G * AREA
    print(f"at rest: fluid F_y = {fluid:.5f} N/m, rho_f g A = {expected:.5f} N/m")
    assert abs(fluid / expected - 1) < 0.06


def test_rest_grains_stay_at_rest(rest):
    ua = read_internal(rest / latest_time(rest) / "U.a")
    umax = np.abs(ua).max()
    print(f"at rest: max |U.a| = {umax:.2e} m/s after 0.2 s")
    assert umax < 0.01 * U0


def test_lower_half_carries_the_lithostatic_load(flow):
    theta, sig = sigma(flow)
    p = lithostatic(flow)
    lower = (theta > 0) & (theta < 180)
    bottom = (theta > 60) & (theta < 120)
    ratio = sig[bottom].mean() / p
    print(f"p_lith = {p:.1f} Pa = {p / SCALE:.2f} rho_s g d; lower half "
          f"min sigma_N = {sig[lower].min():.1f} Pa; bottom mean / p_lith = {ratio:.2f}")
    assert sig[lower].min() > 0
    assert 0.3 < ratio < 3


def test_upstream_stagnation_above_downstream(flow):
    theta, sig = sigma(flow)
    front = sig[np.abs(theta) < 30].mean()
    back = sig[np.abs(theta) > 150].mean()
    print(f"sigma_N/(rho_s g d): front {front / SCALE:.1f}, back {back / SCALE:.1f}")
    assert front > 2 * back


def test_peak_in_front_and_several_times_lithostatic(flow):
    theta, sig = sigma(flow)
    p = lithostatic(flow)
    k = int(np.argmax(sig))
    print(f"peak sigma_N/(rho_s g d) = {sig[k] / SCALE:.1f} at theta = {theta[k]:.1f} deg "
          f"({sig[k] / p:.1f} p_lith)")
    assert abs(theta[k]) < 90
    assert 2 < sig[k] / p < 15


def test_drag_and_lift(flow):
    f = force_rows(flow)
    p = lithostatic(flow)
    fx = f["total_x"][-1]
    fy = f["particlePressure_y"][-1] + f["frictional_y"][-1]
    alpha_c = equilibrium(flow)["alpha_at_cylinder_centre"]
    archimedes = alpha_c * (RHO_S - RHO_F) * G * AREA
    print(f"drag F_x = {fx:.3f} N/m = {fx / (p * D_CYL):.2f} p_lith D; particle "
          f"F_y = {fy:.3f} N/m against the granular Archimedes force {archimedes:.3f} N/m")
    assert 1 < fx / (p * D_CYL) < 20
    assert fy > archimedes


@pytest.mark.parametrize("bc", ["Slip", "NoSlip"])
def test_freed_cylinder_rises_slowly(bc, request):
    s = read_state(request.getfixturevalue("free" if bc == "Slip"
                                           else "free_noslip"))
    rise = (s["y"][-1] - s["y"][0]) / D_GRAIN
    late = s["t"] - s["t"][0] > 0.05
    vmax = np.abs(s["v"][late]).max()
    print(f"freed {bc}: rise {rise:+.3f} d in {s['t'][-1] - s['t'][0]:.3f} s, max |v| after "
          f"0.05 s = {vmax:.2e} m/s")
    assert rise > 0.05
    assert vmax < 0.5 * U0


def body_update_forces(log):
    """The forcesSed contributions of every body update in a log written
    with DebugSwitches { sixDoFRigidBodyMotionSed 1; }: a list of dicts
    {contribution: (Fx, Fy, Fz)}."""
    updates = []
    for block in log.read_text().split("    Sum of forces\n")[1:]:
        forces = {}
        for line in block.split("    Sum of moments")[0].splitlines():
            m = re.match(r"\s+(\w+)\s+: \((\S+) (\S+) (\S+)\)", line)
            if m:
                forces[m.group(1)] = tuple(float(v) for v in m.groups()[1:])
        updates.append(forces)
    return updates


def test_first_body_update_has_the_granular_forces(released, tmp_path):
    """A fresh granular run (the released cylinder's t = 0, no closure
    fields written) evaluates the closures of its start fields before the
    first step: the first body update already carries the particle
    pressure, within 1 % of the second update's (without it the pressure is
    zero and the body falls freely in its first update; the frictional
    stress of the packing moving as a whole at u0 is zero at t = 0)."""
    case = tmp_path / "firstUpdate"
    for part in ("0", "constant", "system"):
        shutil.copytree(released["heavy"] / part, case / part)
    set_controls(case, endTime=1e-5, deltaT=1e-5, adjustTimeStep="no")
    with open(case / "system" / "controlDict", "a") as control:
        control.write("\nDebugSwitches { sixDoFRigidBodyMotionSed 1; }\n")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    updates = body_update_forces(case / "log.overSedDyMFoam")
    assert len(updates) >= 2
    first, second = updates[0], updates[1]
    print(f"particle pressure force of the first update "
          f"{first['particlePressure'][1]:.4e} N, of the second "
          f"{second['particlePressure'][1]:.4e} N")
    assert abs(second["particlePressure"][1]) > 0
    assert abs(first["particlePressure"][1]
               / second["particlePressure"][1] - 1) < 0.01
    assert "Closures evaluated from the start fields" in \
        (case / "log.overSedDyMFoam").read_text()


def rise_velocity(case, window):
    """Mean rise velocity [m/s] over a time window (least squares)."""
    s = read_state(case)
    inside = (s["t"] >= window[0]) & (s["t"] <= window[1])
    return np.polyfit(s["t"][inside], s["y"][inside], 1)[0]


def test_heavy_intruder_rises_slower_by_its_extra_weight(flow, released):
    """The paper's intruder (2500 kg/m3, Allrun -free's default) against the
    neutrally buoyant one (-rhoObject dry, 1496 kg/m3), both free from t = 0
    in the same flow.  After a release transient of < 0.05 s each rises at
    a steady velocity v, where the vertical force of the medium balances the
    weight W = rho g A (per unit length).  Through the yielding packing
    that force falls with the rise velocity, F(v) = L0 - k v: L0 the lift
    on the fixed cylinder in the same flow (the `flow` run, which starts
    from the same state, averaged over the same window 0.1-0.3 s) and k the
    vertical resistance (lift excess per rise velocity), measured on the
    neutral run, k = (L0 - W_n)/v_n.  The heavy one then rises at

        v_h = (L0 - W_h)/k = v_n (L0 - W_h)/(L0 - W_n).

    Measured: L0 = 1.91 N/m, W_n = 0.282, W_h = 0.472 N/m, so v_h/v_n =
    0.883 is predicted and v_h lies within 0.7 % of it.  The bound, 4 %,
    fails if the body's weight does not enter the update (v_h = v_n, 12 %
    off) or enters with another mass (e.g. buoyancy counted twice: 13 %
    off), or if the default intruder is not the heavy one."""
    window = (0.1, 0.3)
    heavy, neutral = released["heavy"], released["neutral"]
    rho = {k: float(run("foamDictionary -entry sixDoFRigidBodyMotionCoeffs."
                        "rhoObject -value constant/dynamicMeshDict", c).stdout)
           for k, c in released.items()}
    assert rho["heavy"] == 2500.0
    assert abs(rho["neutral"] / equilibrium(neutral)["rho_bulk_dry_at_cylinder"]
               - 1) < 1e-3
    f = force_rows(flow)
    inside = (f["Time"] >= window[0]) & (f["Time"] <= window[1])
    lift = f["total_y"][inside].mean()
    weight = {k: rho[k] * G * AREA for k in rho}
    v_h, v_n = rise_velocity(heavy, window), rise_velocity(neutral, window)
    predicted = v_n * (lift - weight["heavy"]) / (lift - weight["neutral"])
    print(f"lift of the fixed cylinder {lift:.3f} N/m, weights {weight['neutral']:.3f} / "
          f"{weight['heavy']:.3f} N/m; rise velocity neutral {v_n:.4e}, heavy {v_h:.4e} "
          f"m/s, predicted {predicted:.4e} m/s ({v_h / predicted - 1:+.2%})")
    assert v_n > 0 and v_h > 0
    assert abs(v_h / predicted - 1) < 0.04


def rise_after_release(case, after=0.05):
    """Rise [d] after the release transient, mean rise velocity over that
    window and max |v| in it."""
    s = read_state(case)
    t = s["t"] - s["t"][0]
    late = t >= after
    rise = (s["y"][late][-1] - s["y"][late][0]) / D_GRAIN
    mean_v = (s["y"][late][-1] - s["y"][late][0]) / (t[late][-1] - t[late][0])
    return rise, mean_v, np.abs(s["v"][late]).max()


def test_freed_cylinder_real_inertia_time_step_converged(free, free_fine):
    rise, mean_v, vmax = rise_after_release(free)
    rise_fine, mean_v_fine, vmax_fine = rise_after_release(free_fine)
    print(f"maxCo 0.2: rise {rise:+.4f} d after 0.05 s, mean v {mean_v:.3e}, max |v| "
          f"{vmax:.3e} m/s; maxCo 0.02: {rise_fine:+.4f} d, {mean_v_fine:.3e}, "
          f"{vmax_fine:.3e} m/s")
    assert mean_v > 0 and mean_v_fine > 0
    assert vmax < 1.2 * mean_v
    assert vmax_fine < 1.2 * mean_v_fine
    assert abs(rise / rise_fine - 1) < 0.03


def outer_loops(case):
    """Per time step: its time, the number of outer correctors, the coupling
    residuals in them, and whether the step ended on the body's
    convergence."""
    text = (case / "log.overSedDyMFoam").read_text()
    steps = []
    for step in text.split("\nTime = ")[1:]:
        steps.append((float(step.split(None, 1)[0]),
                      len(re.findall(r"^PIMPLE: iteration", step, re.M)),
                      [float(r) for r in re.findall(
                          r"^Implicit coupling cylinder: outer corrector \d+,"
                          r" residual (\S+)", step, re.M)],
                      "PIMPLE: bodies converged" in step))
    return steps


def check_outer_loops(case, tolerance=1e-3, maximum=20):
    """Every step ends one corrector after the first pair of consecutive
    coupling residuals within tolerance, or at the maximum; the number of
    steps that ended on the convergence and the mean correctors per step."""
    steps = outer_loops(case)
    assert steps and all(n == maximum for _, n, _, converged in steps
                         if not converged)
    ended = [residuals for _, _, residuals, converged in steps if converged]
    for residuals in ended:
        assert max(residuals[-3:-1]) <= tolerance
        assert all(max(pair) > tolerance
                   for pair in zip(residuals[:-3], residuals[1:-2]))
    return len(ended), len(steps), np.mean([n for _, n, _, _ in steps])


def test_outer_loop_ends_on_the_body_convergence(noslip_large_steps):
    """PIMPLE bodyCouplingControl (Allrun -converged): the steps end once
    the body's last two coupling residuals are within its tolerance (1e-3),
    at most after 20 correctors.  The rise after the release transient at
    maxCo 0.5 is then within 3 % of maxCo 0.1 (time-step convergence of the
    converged coupling), where the tutorial's fixed 3 correctors leave the
    coupling unconverged and the rise more than 10 % off (measured: +26 %;
    still +6 % at maxCo 0.05)."""
    counts = {name: check_outer_loops(noslip_large_steps[name])
              for name in ("converged", "reference")}
    rise = {name: rise_after_release(case)[0]
            for name, case in noslip_large_steps.items()}
    print("; ".join(f"{name}: {ended} of {n} steps converged, mean {mean:.1f} "
                    f"correctors" for name, (ended, n, mean) in counts.items())
          + "; rise after 0.05 s: "
          + ", ".join(f"{name} {value:+.4f} d" for name, value in rise.items()))
    assert counts["converged"][0] > 0
    ended, n, mean = counts["reference"]
    assert ended > n // 4 and mean < 20
    assert abs(rise["converged"] / rise["reference"] - 1) < 0.03
    assert abs(rise["fixed"] / rise["reference"] - 1) > 0.1


def test_slip_outer_loop_converges(slip_large_steps):
    """Slip freed, converged loop: after the release transient (0.1 s)
    the steps end on the body's convergence (at least 90 % of them, at
    maxCo 0.5 and 0.1; measured 94 and 100 %), the body does not oscillate
    (max |v| after 0.05 s within 20 % of the mean rise velocity) and the
    rise at maxCo 0.5 is within 3 % of maxCo 0.1 (measured 0.4 %).  With
    the friction evaluated in every corrector and the transposed stress
    unstabilised (-plainStress) the sub-iterations of the same steps do not
    converge: fewer than half of them end before the maximum of 20
    (measured: none, and max |v| 3.6 times the mean)."""
    def converged_after_release(case):
        late = [converged for t, _, _, converged in outer_loops(case)
                if t > 0.1]
        return sum(late) / len(late)

    for name in ("converged", "reference"):
        check_outer_loops(slip_large_steps[name])
    share = {name: converged_after_release(case)
             for name, case in slip_large_steps.items()}
    motion = {name: rise_after_release(case)
              for name, case in slip_large_steps.items()}
    print("; ".join(f"{name}: {100*share[name]:.0f} % of the steps after 0.1 s"
                    f" converged, rise {rise:+.4f} d, mean v {mean_v:.3e},"
                    f" max |v| {vmax:.3e} m/s"
                    for name, (rise, mean_v, vmax) in motion.items()))
    for name in ("converged", "reference"):
        rise, mean_v, vmax = motion[name]
        assert share[name] >= 0.9
        assert mean_v > 0 and vmax < 1.2 * mean_v
    assert abs(motion["converged"][0] / motion["reference"][0] - 1) < 0.03
    assert share["plain"] < 0.5


def restart_at(free, case, keep_coupling_state=True):
    """Restart a copy of the freed case from its written time 0.1 s to its
    end; the end height's difference from the uninterrupted run, relative
    to its rise."""
    case = copy(free, case)
    for name in time_dirs(case):
        if float(name) > 0.1 + 1e-9:
            shutil.rmtree(case / name)
    shutil.rmtree(case / "postProcessing")
    if not keep_coupling_state:
        state = case / "0.1" / "uniform" / "sixDoFRigidBodyMotionState"
        state.write_text(re.sub(r"\ncouplingFlowVelocity[^;]*;", "",
                                state.read_text()))
    set_controls(case, startFrom="latestTime")
    run("overSedDyMFoam", case, log="log.restart")
    s, r = read_state(free), read_state(case)
    assert abs(r["t"][-1] - s["t"][-1]) < 1e-9
    return abs((r["y"][-1] - s["y"][-1]) / (s["y"][-1] - s["y"][0]))


def test_freed_cylinder_restart_keeps_the_coupling_state(free, tmp_path):
    """A restart from 0.1 s with the tutorial's own controlDict
    (writePrecision 17) ends where the uninterrupted run does.  It needs,
    besides the fields: the coupling's state with the
    body's (the last acceleration and the slow flow velocity of the medium,
    in uniform/sixDoFRigidBodyMotionState), the closure fields of the
    written time (pS, muFra, muEff: the first body update of a step takes
    its force from them), and the normal wall velocity of the slip
    condition on the cylinder (refValue of movingSlipWallVelocity, which
    the frictional stress at the wall uses before its first update; without
    the last two the end height was off by 7.9e-4 of the rise).  What
    remains, 3.4e-7 of the rise (measured), is GAMG's: the restart
    agglomerates the pressure matrix of the moved mesh differently from the
    uninterrupted run (level 1: 2.08 against 2.078 faces per cell), and
    with PCG for p_rbgh and pcorr the restart is bit-identical (measured).
    Without the coupling's flow velocity the stiffness acts on the whole
    body velocity at the first step, K v dt = 1.3 times the weight: the end
    height then differs by 2.2e-3 of the rise (measured)."""
    kept = restart_at(free, tmp_path / "kept")
    lost = restart_at(free, tmp_path / "lost", keep_coupling_state=False)
    print(f"restart at 0.1 s: end height off by {kept:.2e} of the rise with the "
          f"coupling state, {lost:.2e} without it")
    assert kept < 1e-6
    assert lost > 1e-3


@pytest.fixture(scope="module")
def lid(tmp_path_factory):
    """The DEM's 20 d channel with a free rigid lid on top (0.3 s, NoSlip:
    the cylinder holds the upper layer back the most)."""
    return allrun(tmp_path_factory.mktemp("cylinder") / "lid", "-length 20",
                  "-top lid", "-cylinderBC NoSlip", "-endTime 0.3")


def test_free_lid_carries_no_net_force(lid):
    """freeLidVelocity: the top moves as one body, tangentially, at a speed
    between rest and u0 (driven by the grains below, held back by the
    cylinder), and the frictional traction of the grains on it sums to zero:
    sum of muFra (U_lid - U_P) / dy dx over the top faces, below 1 % of the
    drag on the cylinder (a lid at rest would carry about the drag, one at
    u0 30 times it)."""
    t = latest_time(lid)
    # one velocity for every face (to the round-off of the face normals of
    # the mesh, written with 17 digits), tangential
    lid_velocity = read_patch_value(lid / t / "U.a", "top")
    u_lid = lid_velocity[0]
    assert np.all(np.abs(lid_velocity[:, 0] - u_lid[0]) <= 1e-12 * abs(u_lid[0]))
    assert np.all(np.abs(lid_velocity[:, 1:]) <= 1e-12 * abs(u_lid[0]))
    assert 0 < u_lid[0] < U0
    mu = read_patch_value(lid / t / "muFra", "top")
    faces = read_patch_value(lid / t / "C", "top")
    centres = read_internal(lid / t / "C")
    ua = read_internal(lid / t / "U.a")
    wall_cell = [np.argmin(np.hypot(*(centres[:, :2] - f[:2]).T)) for f in faces]
    dy = faces[:, 1] - centres[wall_cell, 1]
    # face widths: the square's nT = 13 faces over 4 D, nX = 4 on each side
    near = np.abs(faces[:, 0] - XC) < 2 * D_CYL
    dx = np.where(near, 4 * D_CYL / 13, (10 * D_GRAIN - 2 * D_CYL) / 4)
    assert dx.sum() == pytest.approx(20 * D_GRAIN)

    def lid_force(u):
        return np.sum(mu * (u - ua[wall_cell, 0]) / dy * dx)

    drag = force_rows(lid)["total_x"][-1]
    print(f"lid: U = {u_lid[0] / U0:.3f} u0, net force {lid_force(u_lid[0]):.2e} N/m "
          f"(at rest {lid_force(0.0):.2e}, at u0 {lid_force(U0):.2e}), drag {drag:.3f} N/m")
    assert abs(lid_force(u_lid[0])) < 0.01 * drag
