"""sedFoam's constant/forceProperties (sediment::forceProperties).

- gradPMEAN drives the pure-fluid channel of test_channel (made periodic,
  without its pressure drop) to the same Poiseuille profile as the
  pressure drop of the same G: the driving force is a force per unit
  volume along the flow.
- tilt: a uniform suspension (alpha 0.1, no gravity, periodic, slip walls)
  driven from rest gains the momentum G t per unit volume (to 1e-6) with
  tilt 0 (a pressure gradient: G/rho_a and G/rho_b per unit mass); with
  tilt 1 both phases get G/rho_b and move together at G t/rho_b.
- ClipUa 1 on a dry column (grains of 2500 kg/m3 in a gas of 50 kg/m3,
  sedFoam's Case1D fluid): the column collapses onto its packing and the
  nearly empty cells above the bed surface no longer set the time step
  (five times fewer steps to 0.1 s than without the clip), the sediment
  volume is kept to 1e-5, U.a = U.b where alpha < alphaSmall, and after 1 s
  the bed is at rest on its contact pressure.
- Keys of models this solver does not have are FatalIOErrors at any
  other value than their default; bad values and an unknown key too.
"""

import re

import numpy as np
import pytest

from conftest import copy_case, run
from oversed.foam import read_internal, write_dict
from smallCases import edit, set_controls

G, MU, RHO_B, H, NY = 80.0, 0.1, 1000.0, 0.01, 20
UMAX = G * H**2 / (8 * MU)
DY = H / NY
Y = (np.arange(NY) + 0.5) * DY

PERIODIC = """
    inlet  { type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }
    outlet { type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }"""


def periodic_channel(root, nx, walls_bc, extra_force):
    """The channel of test_channel with cyclic inlet/outlet, nx cells along
    the flow, the velocity condition walls_bc at its walls and the
    forceProperties entries extra_force."""
    case = copy_case("channel", root)
    mesh = case / "system/blockMeshDict"
    text = mesh.read_text()
    text = re.sub(r"\n\s*inlet\s*\{[^}]*\}\s*\n\s*outlet\s*\{[^}]*\}",
                  PERIODIC, text)
    mesh.write_text(text.replace("(40 20 1)", f"({nx} {NY} 1)"))
    for field in ("U.a", "U.b", "alpha.a", "p_rbgh"):
        path = case / "0" / field
        text = path.read_text()
        text = re.sub(r"(?m)^\s*inlet\s.*$", "    inlet { type cyclic; }", text)
        text = re.sub(r"(?m)^\s*outlet\s.*$", "    outlet { type cyclic; }",
                      text)
        if field.startswith("U."):
            text = re.sub(r"(?m)^\s*walls\s.*$",
                          f"    walls {{ {walls_bc} }}", text)
        path.write_text(text)
    edit(case / "system/fvSolution", "nNonOrthogonalCorrectors 0;",
         "nNonOrthogonalCorrectors 0;\n    p_rbghRefCell 0;\n"
         "    p_rbghRefValue 0;")
    write_dict(case / "constant/forceProperties", "forceProperties",
               extra_force)
    return case


@pytest.fixture(scope="module")
def driven_channel(tmp_path_factory):
    case = periodic_channel(tmp_path_factory.mktemp("driven"), 4, "type noSlip;",
                            f"gradPMEAN gradPMEAN [1 -2 -2 0 0 0 0] ({G:g} 0 0);")
    run("blockMesh", case, log="log.blockMesh")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


def test_gradPMEAN_drives_the_poiseuille_profile(driven_channel):
    log = (driven_channel / "log.overSedDyMFoam").read_text()
    assert re.search(r"Driving force gradPMEAN \(80 0 0\) Pa/m .*"
                     r"acceleration of the fluid \(0\.08 0 0\)", log), log[:3000]
    u = read_internal(driven_channel / "1/U.b")[:, 0].reshape(NY, 4)
    mid = u[:, 2]
    exact = G * Y * (H - Y) / (2 * MU)
    fv_offset = G * DY**2 / (8 * MU)
    err = np.max(np.abs(mid - exact - fv_offset)) / UMAX
    print(f"max |u - u_Poiseuille - FV offset|/U_max = {err:.3e}")
    assert err < 1e-4
    assert np.max(np.abs(u - mid[:, None])) / UMAX < 1e-6


@pytest.mark.parametrize("tilt", [0, 1])
def test_tilt_sets_the_driven_momentum(tmp_path, tilt):
    rho_a, alpha, t_end = 2650.0, 0.1, 0.1
    case = periodic_channel(tmp_path, 2, "type slip;",
                            f"gradPMEAN ({G:g} 0 0);\ntilt {tilt};")
    edit(case / "0/alpha.a", "internalField   uniform 0;",
         f"internalField   uniform {alpha};")
    edit(case / "constant/g", "-9.81", "0")
    # grains of 10 mm: a weak drag, so that the phases slip with tilt 0 and
    # the explicit drag of the momentum predictor is converged by the
    # pressure correctors (with 0.1 mm grains 3 correctors leave 1.4 % of
    # the momentum at this step)
    transport = case / "constant/transportProperties"
    transport.write_text(transport.read_text().replace("d       1e-4;",
                                                       "d       1e-2;"))
    edit(case / "system/fvSchemes", "div(phi.b,U.b)  Gauss linear;",
         "div(phi.b,U.b)  Gauss linear;\n    div(phi.a,U.a) Gauss linear;\n"
         "    div(phi,alpha) Gauss upwind;\n    div(phir,alpha) Gauss upwind;")
    edit(case / "system/fvSolution", '"U.*"', '"(U|alpha).*"')
    set_controls(case, endTime=t_end, writeInterval=t_end)
    run("blockMesh", case, log="log.blockMesh")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    ua = read_internal(case / f"{t_end:g}/U.a")[:, 0]
    ub = read_internal(case / f"{t_end:g}/U.b")[:, 0]
    momentum = alpha * rho_a * ua + (1 - alpha) * RHO_B * ub
    if tilt == 0:
        expected = G * t_end
        print(f"momentum {momentum.mean():.12e}, G t {expected:.12e}, "
              f"slip {ua.mean() - ub.mean():.3e} m/s")
        assert np.allclose(momentum, expected, rtol=1e-6)
        # the fluid is pushed harder per unit mass: it leads the grains
        assert np.all(ub > ua)
    else:
        expected = G * t_end / RHO_B
        print(f"U.a {ua.mean():.12e}, U.b {ub.mean():.12e}, "
              f"G t/rho_b {expected:.12e}")
        assert np.allclose(ua, expected, rtol=1e-6)
        assert np.allclose(ub, expected, rtol=1e-6)


# Dry column: 30 mm of grains at 0.58 below 20 mm of gas, closed ends
DRY = {
    "transportProperties": """phasea { rho 2500; nu 0; d 1.5e-3; }
phaseb { rho 50; nu 1.5e-5; d 1.5e-3; }
nuMax 10;
alphaSmall 1e-5;""",
    "ppProperties": "ppModel JohnsonJackson; alphaMax 0.625; "
                    "alphaMinFriction 0.56; Fr 0.1; eta0 3; eta1 5; "
                    "packingLimiter no;",
    "granularRheologyProperties": "granularRheology on; FrictionModel MuI; "
                                  "PPressureModel none; "
                                  "FluidViscosityModel none; mus 0.38; "
                                  "mu2 0.64; I0 0.3; Dsmall 1e-6;",
    "interfacialProperties": "dragModela Ergun; dragModelb Ergun; "
                             "dragPhase a;",
}
DZ, NZ, BED = 5e-4, 100, 0.03
RHO_S, RHO_GAS, ALPHA_SMALL = 2500.0, 50.0, 1e-5


def dry_column(root, name, clip, end_time):
    case = copy_case("settlingColumn", root / name)
    for fname, body in DRY.items():
        write_dict(case / "constant" / fname, fname, body)
    if clip:
        write_dict(case / "constant/forceProperties", "forceProperties",
                   "ClipUa ClipUa [0 0 0 0 0] 1;\ntilt tilt [0 0 0 0 0] 1;")
    z = (np.arange(NZ) + 0.5) * DZ
    values = "\n".join("0.58" if zc < BED else "0" for zc in z)
    edit(case / "0/alpha.a", "internalField uniform 0.1;",
         f"internalField nonuniform List<scalar> {NZ}\n(\n{values}\n);")
    edit(case / "system/fvSchemes", "default none;", "default Gauss linear;")
    set_controls(case, endTime=end_time, writeInterval=end_time, deltaT=1e-4,
                 maxDeltaT=1e-3, maxCo=0.01, maxAlphaCo=0.01)
    run("blockMesh", case, log="log.blockMesh")
    run("overSedDyMFoam", case, log="log.overSedDyMFoam")
    return case


def steps(case):
    return len(re.findall(r"(?m)^Time = ",
                          (case / "log.overSedDyMFoam").read_text()))


@pytest.fixture(scope="module")
def dry_columns(tmp_path_factory):
    root = tmp_path_factory.mktemp("dry")
    return {"clip": dry_column(root, "clip", True, 1.0),
            "noclip": dry_column(root, "noclip", False, 0.1)}


def test_clipUa_frees_the_time_step_of_a_dry_column(dry_columns):
    clip, noclip = dry_columns["clip"], dry_columns["noclip"]
    log = (clip / "log.overSedDyMFoam").read_text()
    assert "ClipUa 1 (" in log and "alpha < 1e-05 (alphaSmall)" in log
    times = np.array([float(t) for t in
                      re.findall(r"(?m)^Time = (\S+)", log)])
    clipped, unclipped = np.count_nonzero(times <= 0.1), steps(noclip)
    print(f"time steps to 0.1 s: {clipped} with ClipUa 1, {unclipped} "
          f"without; {len(times)} to 1 s with it")
    assert unclipped > 5 * clipped


def test_clipUa_column_comes_to_rest_on_its_packing(dry_columns):
    case = dry_columns["clip"]
    alpha = read_internal(case / "1/alpha.a")
    ua = read_internal(case / "1/U.a")[:, 2]
    ub = read_internal(case / "1/U.b")[:, 2]
    ps = np.ravel(read_internal(case / "1/pS"))
    volume = alpha.sum() * DZ
    print(f"sediment volume {volume:.15e} m (per unit area), "
          f"initial {0.58 * BED:.15e}")
    # 5.4e-6 is gained in the first steps of the collapse, with or without
    # the clip (alpha is floored at 0 above the falling surface)
    assert abs(volume / (0.58 * BED) - 1) < 1e-5
    dilute = alpha < ALPHA_SMALL
    assert dilute.any() and np.array_equal(ua[dilute], ub[dilute])
    bed = alpha > 0.59      # below the surface cells, which still adjust
    weight = (RHO_S - RHO_GAS) * 9.81 * (alpha.sum() - 0.5 * alpha[0]) * DZ
    print(f"bottom contact pressure {ps[0]:.2f} Pa against the weight above "
          f"it {weight:.2f} Pa; max |U.a| in the bed {np.abs(ua[bed]).max():.2e}"
          f" m/s")
    assert 0.95 < ps[0] / weight < 1.0
    assert np.abs(ua[bed]).max() < 1e-5


@pytest.mark.parametrize("entry, key, message", [
    ("Cvm Cvm [0 0 0 0 0] 0.5;", "Cvm",
     "the added mass between the phases is not implemented"),
    ("gradPAMP1 gradPAMP1 [1 -2 -2 0 0 0 0] (10 0 0);", "gradPAMP1",
     "an oscillating pressure gradient is not implemented"),
    ("spongeLayer true;", "spongeLayer", "the sponge layer is not implemented"),
    ("tilt 2;", "tilt", "0 <= tilt <= 1"),
    ("ClipUa 0.5;", "ClipUa", "0 or 1"),
    ("gradPMEAN gradPMEAN [1 -1 -2 0 0 0 0] (80 0 0);", "gradPMEAN",
     "expected: [1 -2 -2 0 0 0 0]"),
    ("gradPMEAN 80;", "gradPMEAN", "a vector, as 'gradPMEAN (x y z);'"),
    ("ClipU 1;", "ClipU", "ClipUa"),
])
def test_bad_forceProperties(tmp_path, entry, key, message):
    case = periodic_channel(tmp_path, 2, "type noSlip;", entry)
    set_controls(case, endTime=1e-3)
    run("blockMesh", case, log="log.blockMesh")
    proc = run("overSedDyMFoam", case, check=False)
    out = proc.stdout
    assert proc.returncode != 0, "accepted"
    fatal = out[out.find("FOAM FATAL"):]
    assert "FOAM FATAL IO ERROR" in fatal, out[-2000:]
    assert "forceProperties" in fatal and key in fatal, fatal
    assert message in fatal, fatal
