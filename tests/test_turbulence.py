"""The turbulence of the fluid phase: sedFoam's twophasekEpsilon
(src/twoPhaseTurbulence) and the turbulent suspension force.

- Clear-water open channel (validation/turbulence/openChannel, NY 20, 300 s,
  h = 0.1 m, u* = 0.02 m/s): overSedDyMFoam with twophasekEpsilon gives
  the profiles of OpenFOAM's pimpleFoam with kEpsilon on the same mesh and
  time step (without sediment the two models are the same equations) to
  1e-9, and with twophasekOmega (popeCorrection off) those of kOmega (100 s); the velocity of the log layer (y+ >= 30, y/h <= 0.2) follows the
  law of the wall functions, ln(9.8 y+)/0.41, within 2 %; k at y/h = 0.1 is
  the equilibrium u*^2/sqrt(Cmu) within 5 %; and the bed shear stress,
  from the wall function's nu_t, balances the driving gradient,
  tau_w = G h, within 0.5 % (the flow is steady).
- Dilute suspension of fine sand in that channel
  (validation/turbulence/rouse, 60 s): the relative velocity of the phases
  is the balance of the drag with the submerged weight and the suspension
  force, Ur_y = w_s + SUS nu_t (dalpha/dy)/alpha, within 2 % of w_s where
  the alpha profile is resolved (the suspension part up to half of w_s
  there); with SUS 0 it is w_s within 0.2 %.
- simulationType laminar in turbulenceProperties.b changes nothing: the
  laminar channel of test_channel gives the same fields to the last digit as
  without the file.
"""

import re
import shutil

import numpy as np
import pytest

from conftest import PROJECT, copy_case, run
from oversed import openChannel as oc
from oversed.foam import read_internal, read_patch_value
from oversed.body import read_state
from smallCases import (build_sphere, edit, set_controls, time_dirs,
                        write_turbulence_field)

OPEN_CHANNEL = PROJECT / "validation/turbulence/openChannel"
ROUSE = PROJECT / "validation/turbulence/rouse"
U_STAR, NU, G, RHO = 0.02, 1e-6, 4.0, 1000.0


@pytest.fixture(scope="module")
def channel(tmp_path_factory):
    root = tmp_path_factory.mktemp("openChannel")
    study = root / "openChannel"
    shutil.copytree(OPEN_CHANNEL, study,
                    ignore=shutil.ignore_patterns("runs", "openChannel*.*"))
    run("./Allrun -model kEpsilon -ny 20 -endTime 300", study, log="log.Allrun",
        timeout=300)
    return study / "runs/kEpsilon"


@pytest.fixture(scope="module")
def channel_k_omega(tmp_path_factory):
    root = tmp_path_factory.mktemp("openChannelKOmega")
    study = root / "openChannel"
    shutil.copytree(OPEN_CHANNEL, study,
                    ignore=shutil.ignore_patterns("runs", "openChannel*.*"))
    run("./Allrun -model kOmega -ny 20 -endTime 100", study, log="log.Allrun",
        timeout=300)
    return study / "runs/kOmega"


@pytest.mark.parametrize("model", ["kEpsilon", "kOmega"])
def test_twophase_model_without_sediment_is_OpenFOAMs(channel, channel_k_omega,
                                                      model):
    runs = channel if model == "kEpsilon" else channel_k_omega
    ours = oc.read_profiles(runs / "ours_ny20")
    stock = oc.read_profiles(runs / "stock_ny20")
    for name in ("U", "k", "epsilon", "nut"):
        diff = np.max(np.abs(ours[name] / stock[name] - 1))
        assert diff < 1e-9, f"{name}: ours and stock differ by {diff:.2e}"


def test_open_channel_log_law_and_equilibrium(channel):
    p = oc.read_profiles(channel / "ours_ny20")
    y, h = p["y"], p["h"]
    layer = oc.log_layer(y, h, U_STAR, NU)
    assert layer.sum() >= 3
    error = p["U"][layer] / oc.wall_function_law(y[layer], U_STAR, NU) - 1
    assert np.max(np.abs(error)) < 0.02, error
    i = np.argmin(np.abs(y / h - 0.1))
    k_ratio = p["k"][i] * np.sqrt(oc.CMU) / U_STAR**2
    assert abs(k_ratio - 1) < 0.05, k_ratio


def test_open_channel_bed_stress_balances_the_drive(channel):
    case = channel / "ours_ny20"
    time = time_dirs(case)[-1]
    p = oc.read_profiles(case)
    nut_wall = read_patch_value(case / time / "nut.b", "bottom")
    tau_w = RHO * (NU + float(np.mean(nut_wall))) * p["U"][0] / p["y"][0]
    assert abs(tau_w / (G * p["h"]) - 1) < 0.005, tau_w


@pytest.mark.parametrize("sus", [1, 0])
def test_suspension_force_balances_settling(tmp_path, sus):
    study = tmp_path / "rouse"
    shutil.copytree(ROUSE, study, ignore=shutil.ignore_patterns("runs"))
    shutil.copytree(OPEN_CHANNEL, tmp_path / "openChannel",
                    ignore=shutil.ignore_patterns("runs", "openChannel.*"))
    run(f"./Allrun -endTime 60 -SUS {sus} -case runs/case", study,
        log="log.Allrun", timeout=300)
    # written by the study's checkSuspension (oversed.openChannel)
    table = np.genfromtxt(study / "runs/case/suspension.csv", delimiter=",",
                          names=True)
    b = {name: table[name] for name in table.dtype.names}
    r = b["resolved"] > 0
    assert r.sum() >= 8, r
    error = (b["Ur_y"][r] - b["predicted"][r]) / b["w_s"][r]
    if sus:
        assert np.max(np.abs(b["suspension"][r] / b["w_s"][r])) > 0.3
        assert np.max(np.abs(error)) < 0.02, error
    else:
        assert np.max(np.abs(error)) < 0.002, error


def test_laminar_turbulence_properties_is_bit_for_bit(tmp_path):
    results = []
    for name, text in (("none", None), ("laminar", "simulationType laminar;\n")):
        case = copy_case("channel", tmp_path / name)
        if text:
            (case / "constant/turbulenceProperties.b").write_text(
                "FoamFile { version 2.0; format ascii; class dictionary;"
                " object turbulenceProperties.b; }\n" + text)
        run("foamDictionary -entry endTime -set 0.05 system/controlDict",
            case)
        run("blockMesh", case, log="log.blockMesh")
        run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=120)
        last = time_dirs(case)[-1]
        results.append({f: (case / last / f).read_text().split("internalField")[1]
                        for f in ("U.b", "p_rbgh")})
    assert results[0] == results[1]


def rouse_case(tmp_path, name, controls):
    """The suspension of validation/turbulence/rouse (NY 20) with other
    controlDict entries, meshed."""
    case = tmp_path / name
    shutil.copytree(OPEN_CHANNEL / "case", case)
    shutil.copytree(ROUSE / "case", case, dirs_exist_ok=True)
    (case / "system/meshResolution").write_text("NY 20;\n")
    shutil.copytree(case / "0.orig", case / "0")
    sets = " && ".join(f"foamDictionary -entry {k} -set {v} system/controlDict"
                       for k, v in controls.items())
    run(sets + " && blockMesh", case, log="log.blockMesh")
    return case


def test_suspension_number_limits_the_time_step(tmp_path):
    """The explicit suspension force diffuses alpha with SUS nu_t: with the
    adjustable step (maxSuspensionNumber 0.5, from a first step of 0.1 s,
    three times the stable one) every step after the first keeps the
    suspension number <= 0.5 and the alpha profile falls monotonically from
    the bed; a fixed step of 0.1 s is reported with the step to use."""
    case = rouse_case(tmp_path, "adjusted",
                      {"deltaT": 0.1, "endTime": 20, "writeInterval": 20})
    out = run("overSedDyMFoam", case, log="log.overSedDyMFoam",
              timeout=300).stdout
    numbers = [float(v) for v in
               re.findall(r"Turbulent suspension number max: (\S+)", out)]
    # printed at the start of each step, with the step just taken: all but
    # the start's and the first step's (0.1 s) are limited, to the change of
    # nu_t over one step
    taken = numbers[2:]
    assert len(taken) > 100 and max(taken) <= 0.55, max(taken)
    assert max(numbers[:2]) > 1.5, numbers[:2]
    alpha = read_internal(case / "20/alpha.a", 20)
    assert np.all(np.diff(alpha) < 0), alpha

    fixed = rouse_case(tmp_path, "fixed",
                       {"deltaT": 0.1, "endTime": 0.3, "adjustTimeStep": "no"})
    out = run("overSedDyMFoam", fixed, log="log.overSedDyMFoam",
              timeout=120).stdout
    assert re.search(r"The turbulent suspension number \S+ is above 1 at the "
                     r"fixed deltaT 0\.1.*Lower deltaT to \S+ or less", out), \
        out[-2000:]


def test_turbulence_on_a_morphing_mesh(tmp_path):
    """The falling sphere of FallingSphereMorphing (M0, 0.02 s) with
    twophasekEpsilon: the model's fields move with the mesh (no failed
    step, k.b and nut.b written at the moved mesh's time) and, at the
    sphere's Reynolds number of about 1, the eddy viscosity stays below 2 %
    of the oil's, so the sphere falls as in the laminar run (within 1e-3 of
    its velocity)."""
    velocity = {}
    for name in ("laminar", "kEpsilon"):
        (tmp_path / name).mkdir()
        case = build_sphere(tmp_path / name)
        set_controls(case, endTime="0.02")
        if name == "kEpsilon":
            for field, dims, value, wall in (
                    ("k.b", "[0 2 -2 0 0 0 0]", 1e-6, "kqRWallFunction"),
                    ("epsilon.b", "[0 2 -3 0 0 0 0]", 1e-7,
                     "epsilonWallFunction"),
                    ("nut.b", "[0 2 -1 0 0 0 0]", 0, "nutkWallFunction")):
                write_turbulence_field(case, field, dims, value, wall)
            (case / "constant/turbulenceProperties.b").write_text(
                "FoamFile { version 2.0; format ascii; class dictionary; "
                "object turbulenceProperties.b; }\nsimulationType RAS;\n"
                "RAS { RASModel twophasekEpsilon; turbulence on; "
                "printCoeffs off; }\n")
            edit(case / "system/fvSchemes", "    div(phi.b,U.b)  Gauss linear;",
                 "    div(phi.b,U.b)  Gauss linear;\n"
                 "    div(phi.b,k.b)  Gauss upwind;\n"
                 "    div(phi.b,epsilon.b) Gauss upwind;")
            edit(case / "system/fvSolution", "solvers\n{",
                 "solvers\n{\n    \"(k.b|epsilon.b)(|Final)\" { solver "
                 "PBiCGStab; preconditioner DILU; tolerance 1e-10; relTol 0; }")
        run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=600)
        velocity[name] = read_state(case)["w"][-1]
        if name == "kEpsilon":
            last = time_dirs(case)[-1]
            nut = read_internal(case / last / "nut.b")
            assert (case / last / "k.b").exists()
            assert (case / last / "polyMesh/points").exists()
            nu = float(re.search(r"phaseb\s*\{[^}]*\bnu\s+([^;\s]+)",
                                 (case / "constant/transportProperties")
                                 .read_text()).group(1))
            assert np.all(np.isfinite(nut)) and nut.max() < 0.02 * nu, nut.max()
    assert velocity["laminar"] < 0
    assert abs(velocity["kEpsilon"] / velocity["laminar"] - 1) < 1e-3, velocity


def test_mixing_length_follows_prandtl(tmp_path):
    """twophaseMixingLength in the clear-water open channel (kappaLM 0.41,
    the wall stress from nutUWallFunction, NY 20, steady): between the cell
    centres away from the bed and the surface (y/h 0.15-0.85) the velocity
    rises as Prandtl's mixing-length solution of the uniform channel,
    (nu + kappa^2 y^2 |du/dy|) du/dy = u*^2 (1 - y/h), within 2 %."""
    study = tmp_path / "openChannel"
    shutil.copytree(OPEN_CHANNEL, study,
                    ignore=shutil.ignore_patterns("runs", "openChannel*.*"))
    run("./Allrun -model mixingLength -ny 20", study, log="log.Allrun",
        timeout=300)
    p = oc.read_profiles(study / "runs/mixingLength/ours_ny20")
    y, h = p["y"], p["h"]
    reference = oc.mixing_length_increments(y, U_STAR, NU, h, 0.41)
    inner = (y[:-1] / h >= 0.15) & (y[1:] / h <= 0.85)
    error = np.diff(p["U"])[inner] / reference[inner] - 1
    assert inner.sum() >= 12 and np.max(np.abs(error)) < 0.02, error


def test_mixing_length_needs_a_column(tmp_path):
    """The 2-D laminar channel (40 x 20 cells) with twophaseMixingLength
    stops at start-up: the model is for a 1-D column along gravity."""
    case = copy_case("channel", tmp_path)
    (case / "constant/turbulenceProperties.b").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object turbulenceProperties.b; }\nsimulationType RAS;\n"
        "RAS { RASModel twophaseMixingLength; turbulence on; }\n")
    (case / "0/nut.b").write_text(
        "FoamFile { version 2.0; format ascii; class volScalarField; "
        "object nut.b; }\ndimensions [0 2 -1 0 0 0 0];\ninternalField "
        "uniform 0;\nboundaryField { \".*\" { type calculated; value uniform "
        "0; } frontAndBack { type empty; } }\n")
    run("blockMesh", case, log="log.blockMesh")
    proc = run("overSedDyMFoam", case, log="log.overSedDyMFoam", check=False,
               timeout=120)
    assert proc.returncode != 0
    assert "twophaseMixingLength is for a 1-D column of cells along gravity" \
        in proc.stdout, proc.stdout[-2000:]
    assert time_dirs(case) == []
