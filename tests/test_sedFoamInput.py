"""sedFoam's case conventions.

Read by the closures (utility sedClosureTable, the same library as
overSedDyMFoam):

- dimensioned entries 'key [dims] value;' and 'key name [dims] value;' give
  the same closures, bit for bit, as plain numbers; a wrong dimension set is
  a FatalIOError naming the file, the keyword, the given and the expected
  dimensions;
- FrictionModel Coulomb is mu(I) with mu2 = mus (a log line says so);
- a sedFoam model that this solver does not have is reported as such, with
  the nearest valid model.

Read by overSedDyMFoam:

- the mass of sedFoam's dynamicMeshDict, the buoyancy-reduced
  (rho_s - rho_f) V with 'rho rhoInf', falls as the same body given by its
  density (rhoObject), on the falling sphere M0 of smallCases; 'mass'
  without 'rho rhoInf', or with massConvention real, is the real mass; a
  bad massConvention, or buoyancyReduced on patches that do not enclose a
  body, is a FatalIOError; sedFoam's cylinder mass gives 2500 kg/m3 on a
  0.01 m deep mesh;
- sedFoam's spellings of the falling sphere (dimensioned nuMax, alphaSmall,
  alphaDiffusion; reportToFile; timeInterval; libforcesSedFoam.so) run bit
  for bit; a body whose patches are not in the mesh (sedFoam's Case1D
  precursors) stops with the staticFvMesh fix; a centreOfMass away from
  the body is a warning and moves the body the same;
- system/fvSchemes with 'default none': every missing term of the solver
  is reported in one FatalIOError; the list is that of the terms OpenFOAM
  looks up in the runs of the templates (with the fvSchemes debug switch),
  a case with exactly the listed terms runs, and README.md documents them.
"""

import re
import shutil

import numpy as np
import pytest

from conftest import PROJECT, copy_case, run
from oversed.body import read_state
from smallCases import (CYLINDER_TUTORIAL, build_sphere, build_templates,
                        copy, edit, set_controls, time_dirs)
from test_closures import states, write_case, write_states

# The plain entries of test_closures.write_case and sedFoam's dimensioned
# forms of the same values (file, plain, dimensioned)
DIMENSIONED = [
    ("transportProperties", "rho 2650.0;", "rho rho [1 -3 0 0 0] 2650.0;"),
    ("transportProperties", "nu 0.0;", "nu nu [0 2 -1 0 0 0 0] 0.0;"),
    ("transportProperties", "d 0.0002;", "d [0 1 0 0 0 0 0] 0.0002;"),
    ("transportProperties", "sF 1.0;", "sF sF [0 0 0 0 0] 1.0;"),
    ("transportProperties", "hExp 3.15;", "hExp hExp [0 0 0 0 0 0 0] 3.15;"),
    ("transportProperties", "rho 1000.0;", "rho rho [1 -3 0 0 0] 1000.0;"),
    ("transportProperties", "nu 1e-06;", "nu nu [0 2 -1 0 0] 1e-06;"),
    ("ppProperties", "alphaMax 0.625;",
     "alphaMax alphaRcp [0 0 0 0 0 0 0] 0.625;"),
    ("ppProperties", "alphaMinFriction 0.56;",
     "alphaMinFriction alphaMinFriction [0 0 0 0 0 0 0] 0.56;"),
    ("ppProperties", "Fr 0.1;", "Fr Fr [1 -1 -2 0 0 0 0] 0.1;"),
    ("ppProperties", "eta0 3.0;", "eta0 eta0 [0 0 0 0 0 0 0] 3.0;"),
    ("ppProperties", "eta1 5.0;", "eta1 eta1 [0 0 0 0 0 0 0] 5.0;"),
    ("granularRheologyProperties", "alphaMaxG 0.625;",
     "alphaMaxG alphaMaxG [0 0 0 0 0 0 0] 0.625;"),
    ("granularRheologyProperties", "Bphi 0.31;", "Bphi Bphi [0 0 0 0 0] 0.31;"),
    ("granularRheologyProperties", "Dsmall 1e-06;",
     "Dsmall Dsmall [0 0 -1 0 0 0 0] 1e-06;"),
]

# The mu(I) parameters (not written by write_case: defaults otherwise)
MUI = "mus 0.38; mu2 0.68; I0 0.004;"
MUI_DIMENSIONED = ("mus mus [0 0 0 0 0 0 0] 0.38; mu2 mu2 [0 0 0 0 0] 0.68; "
                   "I0 I0 [0 0 0 0 0 0 0] 0.004;")


def make_case(tmp_path, name, friction="MuI", drag="GidaspowSchillerNaumann",
              viscosity="BoyerEtAl", extra=MUI, edits=()):
    """A closure-table case (all states of test_closures) with the files
    edited by (file, old, new)."""
    case = copy_case("closureTable", tmp_path / name)
    write_case(case, drag, friction, "MuIPPressure", viscosity,
               len(states()[0]))
    rheology = case / "constant" / "granularRheologyProperties"
    rheology.write_text(rheology.read_text().replace(
        "Dsmall", extra + "\nDsmall", 1))
    for fname, old, new in edits:
        path = case / "constant" / fname
        text = path.read_text()
        assert old in text, (old, fname)
        path.write_text(text.replace(old, new, 1))
    write_states(case)
    run("blockMesh", case, log="log.blockMesh")
    return case


def table(case):
    """The closure rows as printed (17 digits) and the whole log."""
    out = run("sedClosureTable", case, log="log.sedClosureTable").stdout
    header = next(l for l in out.splitlines() if l.startswith("# closureTable"))
    rows = [l for l in out.splitlines() if l.startswith("closureRow")]
    assert len(rows) == len(states()[0])
    return header, rows, out


def refused(case):
    proc = run("sedClosureTable", case, check=False)
    out = proc.stdout
    assert proc.returncode != 0, "accepted"
    assert "FOAM FATAL IO ERROR" in out, out[-2000:]
    assert "printStack" not in out, out[-2000:]
    return out[out.find("FOAM FATAL"):]


@pytest.fixture(scope="module")
def plain(tmp_path_factory):
    return table(make_case(tmp_path_factory.mktemp("plain"), "plain"))


def test_dimensioned_entries_bit_for_bit(plain, tmp_path):
    """Every scalar of the four files in sedFoam's dimensioned forms
    (with and without the name, 5 and 7 exponents, another name): the same
    closures to the last bit."""
    case = make_case(tmp_path, "dimensioned", extra=MUI_DIMENSIONED,
                     edits=DIMENSIONED)
    text = (case / "constant" / "transportProperties").read_text()
    assert "[1 -3 0 0 0] 2650.0" in text and "[1 -3 0 0 0] 1000.0" in text
    header, rows, _ = table(case)
    assert header == plain[0]
    assert rows == plain[1]


def test_dimension_units(plain, tmp_path):
    """Units in the brackets ([kg/m^3], [m^2/s]) are read as dimensions."""
    case = make_case(tmp_path, "units", edits=[
        ("transportProperties", "rho 1000.0;", "rho rho [kg/m^3] 1000.0;"),
        ("transportProperties", "nu 1e-06;", "nu [m^2/s] 1e-06;")])
    _, rows, _ = table(case)
    assert rows == plain[1]


WRONG = [
    ("transportProperties", "rho 2650.0;", "rho rho [0 2 -1 0 0] 2650.0;",
     "'rho'", "[0 2 -1 0 0 0 0]", "[1 -3 0 0 0 0 0]"),
    ("transportProperties", "d 0.0002;", "d d [0 0 0 0 0 0 0] 0.0002;",
     "'d'", "[0 0 0 0 0 0 0]", "[0 1 0 0 0 0 0]"),
    ("ppProperties", "Fr 0.1;", "Fr Fr [0 0 0 0 0 0 0] 0.1;",
     "'Fr'", "[0 0 0 0 0 0 0]", "[1 -1 -2 0 0 0 0]"),
    ("granularRheologyProperties", "Dsmall 1e-06;",
     "Dsmall Dsmall [0 0 1 0 0 0 0] 1e-06;",
     "'Dsmall'", "[0 0 1 0 0 0 0]", "[0 0 -1 0 0 0 0]"),
    ("granularRheologyProperties", "mus 0.38;", "mus [0 1 0 0 0] 0.38;",
     "'mus'", "[0 1 0 0 0 0 0]", "[0 0 0 0 0 0 0]"),
]


@pytest.mark.parametrize("fname,old,new,key,given,expected", WRONG,
                         ids=[w[3].strip("'") for w in WRONG])
def test_wrong_dimensions(tmp_path, fname, old, new, key, given, expected):
    fatal = refused(make_case(tmp_path, "wrong", edits=[(fname, old, new)]))
    print(fatal)
    assert "Wrong dimensions for keyword " + key in fatal
    assert fname in fatal
    assert re.search(r"given: +" + re.escape(given), fatal), fatal
    assert re.search(r"expected: +" + re.escape(expected), fatal), fatal


def test_malformed_dimensioned_entry(tmp_path):
    """A value missing after the dimensions: the accepted forms are listed."""
    fatal = refused(make_case(tmp_path, "malformed", edits=[
        ("ppProperties", "Fr 0.1;", "Fr Fr [1 -1 -2 0 0 0 0];")]))
    print(fatal)
    assert "'Fr'" in fatal and "ppProperties" in fatal
    assert "'Fr Fr [1 -1 -2 0 0 0 0] <value>;'" in fatal


# Keywords of sedFoam's cases that this solver does not use (file, entries)
SEDFOAM_IGNORED = [
    ("transportProperties", "phasea { d_l 2e-4; ", ["d_l"]),
    ("ppProperties", "eta 3; p 5; ", ["eta", "p"]),
    ("granularRheologyProperties",
     "n 2.5; BulkFactor 0; alpha_c 0.585; K_dila 0; PaMin 1e-6; "
     "tau_inv_min 1e-12; granularCohesion off; ",
     ["n", "BulkFactor", "alpha_c", "K_dila", "PaMin", "tau_inv_min",
      "granularCohesion"]),
]


def test_sedfoam_keywords_are_listed_as_ignored(tmp_path, plain):
    """The keywords that sedFoam's cases give and this solver does not use
    change nothing (bit for bit) and are listed once per file in the log as
    ignored; a keyword unknown to both is refused with the nearest one."""
    case = make_case(tmp_path, "sedfoam", edits=[
        ("transportProperties", "phasea {", SEDFOAM_IGNORED[0][1])])
    for fname, entries, _ in SEDFOAM_IGNORED[1:]:
        path = case / "constant" / fname
        path.write_text(path.read_text() + "\n" + entries + "\n")
    _, rows, out = table(case)
    assert rows == plain[1]
    for fname, _, keys in SEDFOAM_IGNORED:
        found = re.findall(r"Keywords of \S*" + fname + r"(?:\.phasea)?\"? not "
                           r"used with the models selected \(ignored\): "
                           r"\d+\((.*)\)", out)
        assert len(found) == 1, (fname, found)
        assert set(keys) <= set(found[0].split()), (fname, found)

    fatal = refused(make_case(tmp_path, "unknown", edits=[
        ("granularRheologyProperties", "Dsmall", "BulkFactr 0; Dsmall")]))
    assert "Unknown keyword 'BulkFactr'" in fatal
    assert "granularRheologyProperties" in fatal
    assert "did you mean 'BulkFactor'?" in fatal


def test_coulomb_is_mu_of_I_with_mu2_equal_mus(tmp_path):
    """Coulomb: mu(I) = mus everywhere, the closures of MuI with
    mu2 = mus bit for bit; mu2 and I0 of the file are not used (logged)."""
    _, coulomb, out = table(make_case(tmp_path, "coulomb",
                                      friction="Coulomb"))
    header, mui, _ = table(make_case(tmp_path, "muI",
                                     extra="mus 0.38; mu2 0.38; I0 0.004;"))
    assert coulomb == mui
    names = header.split()[2:]
    muI = np.array([r.split()[1:] for r in coulomb],
                   dtype=float)[:, names.index("muI")]
    assert np.all(muI == 0.38)
    assert "FrictionModel: Coulomb" in out
    assert "Coulomb: mu(I) of MuI with mu2 = mus = 0.38" in out
    ignored = re.search(r"Keywords of \S*granularRheologyProperties\"? not used "
                        r"with the models selected \(ignored\): \d+\((.*)\)",
                        out)
    assert ignored, out
    assert set(ignored.group(1).split()) == {"mu2", "I0"}


SEDFOAM_ONLY = [
    ("granularRheologyProperties", "FrictionModel MuI;",
     "FrictionModel MuIdimLess;", "FrictionModel MuIdimLess", "MuI"),
    ("granularRheologyProperties", "FluidViscosityModel BoyerEtAl;",
     "FluidViscosityModel KriegerDougherty;",
     "FluidViscosityModel KriegerDougherty", "BoyerEtAl"),
    ("interfacialProperties", "dragModela GidaspowSchillerNaumann;",
     "dragModela SchillerNaumann;", "dragModela SchillerNaumann",
     "GidaspowSchillerNaumann"),
    ("ppProperties", "ppModel JohnsonJackson;", "ppModel Hsu;",
     "ppModel Hsu", "JohnsonJackson"),
]


@pytest.mark.parametrize("fname,old,new,what,nearest", SEDFOAM_ONLY,
                         ids=[s[3].split()[1] for s in SEDFOAM_ONLY])
def test_sedfoam_model_not_here(tmp_path, fname, old, new, what, nearest):
    fatal = refused(make_case(tmp_path, "sedFoamOnly",
                              edits=[(fname, old, new)]))
    print(fatal)
    assert what + " in" in fatal and fname in fatal
    assert "is a sedFoam model that overSedDyMFoam does not have" in fatal
    assert re.search(r"nearest valid model: %s\n" % nearest, fatal), fatal
    assert "valid models:" in fatal


def test_unknown_model_is_not_called_sedfoam(tmp_path):
    """Control: a name that sedFoam does not have either keeps OpenFOAM's
    'Unknown ... type' message with the valid models."""
    fatal = refused(make_case(tmp_path, "unknown", edits=[
        ("granularRheologyProperties", "FrictionModel MuI;",
         "FrictionModel MuJ;")]))
    assert "Unknown FrictionModel type MuJ" in fatal
    assert "sedFoam model" not in fatal
    assert "Coulomb" in fatal


# The buoyancy-reduced mass of sedFoam's dynamicMeshDict ---------------------

RHO_F, RHO_S = 970.0, 1120.0        # silicone oil, nylon sphere (rhoObject)
DYNAMIC = "constant/dynamicMeshDict"
RHO_OBJECT = "rhoObject       1120;"


@pytest.fixture(scope="module")
def sphere(tmp_path_factory):
    """The falling sphere M0, 3 steps of 1e-4 s, 17 digits in the log."""
    case = build_sphere(tmp_path_factory.mktemp("massConvention"))
    set_controls(case, endTime="3e-4", deltaT="1e-4", adjustTimeStep="no",
                 writeControl="timeStep", writeInterval="1",
                 writePrecision="17")
    return case


def run_body(case):
    """Run the solver; the log and the body state of the last step."""
    out = run("overSedDyMFoam", case, log="log.overSedDyMFoam",
              timeout=120).stdout
    state = read_state(case)
    assert len(state["t"]) == 3
    return out, {key: value[-1] for key, value in state.items()}


@pytest.fixture(scope="module")
def reference(sphere, tmp_path_factory):
    """The sphere as rhoObject 1120: its log, the body that the solver took
    from the patches (volume, centre of mass, moments) and its last state."""
    case = copy(sphere, tmp_path_factory.mktemp("rhoObject") / "case")
    out, state = run_body(case)
    m = re.search(r"Body from the geometry of .*?volume (\S+), mass (\S+), "
                  r"centre of mass \(([^)]*)\), moment of inertia \(([^)]*)\)",
                  out)
    return {"V": float(m.group(1)), "mass": float(m.group(2)),
            "centre": m.group(3), "inertia": m.group(4), "state": state}


def with_mass(sphere, reference, path, entries):
    """The sphere with the body given by 'mass' (and the reference's centre
    of mass and moments) instead of rhoObject, plus the entries."""
    case = copy(sphere, path)
    edit(case / DYNAMIC, RHO_OBJECT,
         f"centreOfMass ({reference['centre']});\n"
         f"    momentOfInertia ({reference['inertia']});\n    {entries}")
    return case


def velocity_difference(state, reference):
    """Relative difference of the fall velocity w after 3 steps."""
    w_ref = reference["state"]["w"]
    assert w_ref < 0, "the reference sphere must fall"
    return abs(state["w"] - w_ref) / abs(w_ref)


def body_mass_line(out):
    lines = [l for l in out.splitlines() if l.startswith("Body mass:")]
    assert len(lines) == 1, lines
    return lines[0]


def test_sedfoam_reduced_mass_falls_as_rhoObject(sphere, reference,
                                                  tmp_path):
    """sedFoam's 'mass (rho_s - rho_f) V; rho rhoInf; rhoInf 970;': the real
    mass mass + rho_f V, the sphere falls as rhoObject 1120."""
    V = reference["V"]
    case = with_mass(sphere, reference, tmp_path / "case",
                     f"mass {(RHO_S - RHO_F) * V!r}; rho rhoInf; "
                     f"rhoInf {RHO_F:g};")
    out, state = run_body(case)
    line = body_mass_line(out)
    print(line)
    assert "massConvention buoyancyReduced (the default with sedFoam's " \
        "'rho rhoInf')" in line
    m = re.search(r"rho_f (\S+) and V (\S+) of the patches: real mass (\S+), "
                  r"body density (\S+)", line)
    assert float(m.group(1)) == RHO_F
    assert float(m.group(2)) == pytest.approx(V, rel=1e-14)
    assert float(m.group(3)) == pytest.approx(reference["mass"], rel=1e-13)
    assert float(m.group(4)) == pytest.approx(RHO_S, rel=1e-13)
    dw = velocity_difference(state, reference)
    print(f"w = {state['w']:.17g}, rhoObject: {reference['state']['w']:.17g}"
          f", relative difference {dw:.3g}")
    assert dw < 1e-6


def test_mass_without_rho_rhoInf_is_the_real_mass(sphere, reference,
                                                  tmp_path):
    """'mass' alone is the real mass: 1120 V falls as rhoObject 1120, and
    sedFoam's reduced mass without 'rho rhoInf' (a body of 150 kg/m3 then)
    rises, so that the convention decides the result."""
    V = reference["V"]
    real = with_mass(sphere, reference, tmp_path / "real",
                     f"mass {RHO_S * V!r};")
    out, state = run_body(real)
    assert "massConvention real (the default without sedFoam's " \
        "'rho rhoInf')" in body_mass_line(out)
    assert velocity_difference(state, reference) < 1e-6

    light = with_mass(sphere, reference, tmp_path / "light",
                      f"mass {(RHO_S - RHO_F) * V!r};")
    _, state = run_body(light)
    print(f"reduced mass read as the real mass: w = {state['w']:.3g}")
    assert state["w"] > 0


def test_massConvention_real_with_rho_rhoInf(sphere, reference, tmp_path):
    """massConvention real overrides the default of 'rho rhoInf'."""
    case = with_mass(sphere, reference, tmp_path / "case",
                     f"mass {RHO_S * reference['V']!r}; rho rhoInf; "
                     f"rhoInf {RHO_F:g}; massConvention real;")
    out, state = run_body(case)
    assert "massConvention real (given): 'mass' " in body_mass_line(out)
    assert velocity_difference(state, reference) < 1e-6


def split_patch(case, patch, lower):
    """Split a patch of constant/polyMesh/boundary into two of half its
    faces each (the second one named lower), with a pointDisplacement entry
    for the new one."""
    path = case / "constant" / "polyMesh" / "boundary"
    text = path.read_text()
    m = re.search(r"(\n\s*%s\s*\{[^}]*?nFaces\s+)(\d+);(\s*startFace\s+)(\d+);"
                  r"([^}]*\})" % re.escape(patch), text)
    n, start = int(m.group(2)), int(m.group(4))
    first = f"{m.group(1)}{n // 2};{m.group(3)}{start};{m.group(5)}"
    second = (f"\n    {lower}\n    {{\n        type            wall;\n"
              f"        nFaces          {n - n // 2};\n"
              f"        startFace       {start + n // 2};\n    }}")
    text = text[:m.start()] + first + second + text[m.end():]
    count = re.search(r"\n(\d+)\n\(", text)
    text = (text[:count.start(1)] + str(int(count.group(1)) + 1)
            + text[count.end(1):])
    path.write_text(text)
    edit(case / "0" / "pointDisplacement", "boundaryField\n{",
         "boundaryField\n{\n    %s { type fixedValue; value uniform (0 0 0); }"
         % lower)


def solver_refused(case):
    """overSedDyMFoam stops with one FatalIOError before the first step."""
    proc = run("overSedDyMFoam", case, log="log.overSedDyMFoam", check=False,
               timeout=60)
    out = proc.stdout
    assert proc.returncode != 0, "accepted"
    assert out.count("FOAM FATAL IO ERROR") == 1, out[-3000:]
    assert "printStack" not in out and "sigFpe" not in out, out[-3000:]
    assert time_dirs(case) == []
    return out[out.find("FOAM FATAL"):]


@pytest.mark.parametrize("mistake", ["bad value", "open body", "rhoObject"])
def test_massConvention_refused(sphere, reference, tmp_path, mistake):
    """A value that is not a convention; buoyancyReduced (the default of
    'rho rhoInf') on patches that do not enclose the body (half the sphere);
    massConvention with rhoObject."""
    reduced = (f"mass {(RHO_S - RHO_F) * reference['V']!r}; rho rhoInf; "
               f"rhoInf {RHO_F:g};")
    if mistake == "rhoObject":
        case = copy(sphere, tmp_path / "case")
        edit(case / DYNAMIC, RHO_OBJECT, RHO_OBJECT + " massConvention real;")
        expected = ["'massConvention'", "'rhoObject'",
                    "2(real buoyancyReduced)", "only with 'mass'"]
    else:
        case = with_mass(sphere, reference, tmp_path / "case", reduced + (
            " massConvention reduced;" if mistake == "bad value" else ""))
        expected = ["massConvention", "valid: ", "2(real buoyancyReduced)"]
    if mistake == "open body":
        split_patch(case, "sphere", "sphereLower")
        expected += ["massConvention buoyancyReduced", "'rho rhoInf'",
                     "do not enclose a body", "massConvention real"]
    if mistake == "bad value":
        expected += ["Invalid value 'reduced' for keyword 'massConvention'"]
    fatal = solver_refused(case)
    print(fatal)
    assert "dynamicMeshDict.sixDoFRigidBodyMotionCoeffs" in fatal
    missing = [s for s in expected if s not in fatal]
    assert not missing, f"{missing} not in:\n{fatal}"


# sedFoam's spellings of the falling sphere (tutorialsDyM/FallingSphereMorphing
# of SedFoam/sedfoam) in the solver's own dictionaries: the dimensioned numerical
# keys of transportProperties (at their defaults), reportToFile of the body,
# timeInterval of forcesSed and its library's name there, libforcesSedFoam.so
SEDFOAM_SPHERE_EDITS = [
    ("constant/transportProperties", "phaseb\n{",
     "nuMax nuMax [0 2 -1 0 0 0 0] 1000;\n"
     "alphaSmall alphaSmall [0 0 0 0 0 0 0] 1e-06;\n"
     "alphaDiffusion alphaDiffusion [0 2 -1 0 0 0 0] 0;\nphaseb\n{"),
    (DYNAMIC, "report          on;", "report          on;\n    reportToFile    on;"),
    ("system/controlDict", "writeInterval   1;\n        log",
     "writeInterval   1;\n        timeInterval    1;\n        log"),
    ("system/controlDict", '("libforcesSed.so")', '("libforcesSedFoam.so")'),
]


def test_sedfoam_sphere_spellings(sphere, reference, tmp_path):
    """The spellings run unchanged, bit for bit; reportToFile and
    timeInterval are listed as ignored; nuMax is read with its dimensions
    (a wrong set is refused naming it)."""
    case = copy(sphere, tmp_path / "case")
    for fname, old, new in SEDFOAM_SPHERE_EDITS:
        edit(case / fname, old, new)
    out, state = run_body(case)
    assert state["w"] == reference["state"]["w"]
    assert "Could not load" not in out
    assert re.search(r"dynamicMeshDict.sixDoFRigidBodyMotionCoeffs\" not used "
                     r"with the models selected \(ignored\): 1\(reportToFile\)",
                     out), out[:4000]
    assert re.search(r"functions.forces\" not used with the models selected "
                     r"\(ignored\): \d+\([^)]*timeInterval", out), out[:6000]

    wrong = copy(sphere, tmp_path / "wrong")
    edit(wrong / "constant/transportProperties", "phaseb\n{",
         "nuMax nuMax [0 0 0 0 0 0 0] 1000;\nphaseb\n{")
    fatal = solver_refused(wrong)
    print(fatal)
    assert "Wrong dimensions for keyword 'nuMax'" in fatal
    assert re.search(r"expected: +\[0 2 -1 0 0 0 0\]", fatal), fatal


def test_body_patches_not_in_the_mesh(sphere, tmp_path):
    """A dynamicMeshDict whose body is not in the mesh at all (sedFoam's
    Case1D precursors carry the 2-D case's body and run with a static-mesh
    solver) stops with the one-line fix; a misspelt patch beside a valid
    one gets the valid patches only."""
    absent = copy(sphere, tmp_path / "absent")
    edit(absent / DYNAMIC, "patches         (sphere);",
         "patches         (cylinder);")
    fatal = solver_refused(absent)
    print(fatal)
    assert "Patch 'cylinder' in 'patches'" in fatal
    assert "'dynamicFvMesh staticFvMesh;'" in fatal

    misspelt = copy(sphere, tmp_path / "misspelt")
    edit(misspelt / DYNAMIC, "patches         (sphere);",
         "patches         (sphere sphre);")
    fatal = solver_refused(misspelt)
    assert "Patch 'sphre' in 'patches'" in fatal
    assert "staticFvMesh" not in fatal


def test_centre_of_mass_away_from_the_body(sphere, reference, tmp_path):
    """A centreOfMass 1 m from the body along its fall line (sedFoam's
    cylinder gives one 1 m away): a warning with the centre of the patches,
    the same fall (to round-off of positions 1 m from the origin: 1e-8),
    and the domain check follows the body, not the given point."""
    away = dict(reference, centre="0 0 1")
    case = with_mass(sphere, away, tmp_path / "case",
                     f"mass {RHO_S * reference['V']!r};")
    out, state = run_body(case)
    m = re.search(r"centreOfMass \(0 0 1\) of \S+ lies outside the mesh "
                  r"\(.*?\) \(.*?\); the centre of the body's patches is "
                  r"\(([^)]*)\)", out)
    assert m, out[:5000]
    centre = [float(x) for x in m.group(1).split()]
    assert np.allclose(centre, 0, atol=1e-12), centre
    assert state["w"] == pytest.approx(reference["state"]["w"], rel=1e-8)


CYLINDER_DYNAMIC = """FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (sixDoFRigidBodyMotionSedFoam);
motionSolver        sixDoFRigidBodyMotion;
sixDoFRigidBodyMotionCoeffs
{
    patches         (cylinder);
    innerDistance   0.001;
    outerDistance   0.024;
    // sedFoam's convention: (rho_s - rho_f) pi R^2 span, R = 3.3 d/2
    mass            0.000471483;
    rho             rhoInf;
    rhoInf          2500;
    centreOfMass    (0.06375 0.02979 0.005);
    momentOfInertia (1e-9 1e-9 1e-9);
    solver          { type Newmark; }
}
"""


def test_sedfoam_cylinder_mass_on_a_10mm_deep_mesh(tmp_path):
    """sedFoam's cylinder: mass (2500 - 50) pi R^2 0.01 m with rhoInf 2500
    and phaseb rho 50 is a body of 2500 kg/m3 (rho_f is phaseb/rho, not
    rhoInf) on the M0 cylinder mesh made 0.01 m deep; the volume is that of
    the slab (the inscribed polygon of the mesh, slightly below pi R^2)."""
    case = tmp_path / "cylinder"
    case.mkdir()
    for sub in ("system", "constant", "0.orig"):
        shutil.copytree(CYLINDER_TUTORIAL / sub, case / sub)
    shutil.copytree(case / "0.orig", case / "0")
    (case / DYNAMIC).write_text(CYLINDER_DYNAMIC)
    # the walls of the moving cylinder move with it
    run(f"'{CYLINDER_TUTORIAL}/bin/setCylinderBC' . NoSlip free", case)
    run(f"./setMesh -case '{case}' M0", CYLINDER_TUTORIAL)
    run("blockMesh", case, log="log.blockMesh")
    run("transformPoints -scale '(1 1 6.666666666666667)'", case,
        log="log.transformPoints")
    set_controls(case, endTime="0", startFrom="startTime")
    out = run("overSedDyMFoam", case, log="log.overSedDyMFoam",
              timeout=120).stdout
    line = body_mass_line(out)
    print(line)
    m = re.search(r"'mass' (\S+) read as .* rho_f (\S+) and V (\S+) of the "
                  r"patches: real mass (\S+), body density (\S+)", line)
    mass, rho_f, V, real, rho = (float(g) for g in m.groups())
    R, span = 3.3 * 1.5e-3 / 2, 0.01
    assert mass == pytest.approx((2500 - 50) * np.pi * R**2 * span, rel=1e-6)
    assert rho_f == 50
    assert V == pytest.approx(np.pi * R**2 * span, rel=5e-3)
    assert V < np.pi * R**2 * span
    assert real == pytest.approx(mass + rho_f * V, rel=1e-12)
    assert rho == pytest.approx(2500, rel=5e-3)


# fvSchemes with 'default none' ---------------------------------------------

SECTIONS = ("ddtSchemes", "gradSchemes", "divSchemes", "laplacianSchemes",
            "interpolationSchemes", "snGradSchemes")

# Gradients that only some schemes need (the limiters of limitedLinear01 and
# limitedLinearV, the non-orthogonal correction): listed whatever the
# case's scheme, so a run with upwind does not look them all up
SCHEME_GRADIENTS = {"grad(alpha.a)", "grad(alpha.b)", "grad(U.a)", "grad(pa)",
                    "grad(pS)", "grad(pcorr)"}


@pytest.fixture(scope="module")
def scheme_templates(tmp_path_factory):
    """The templates of test_badInput.py: the settling column (sediment,
    contact pressure), the same with the mu(I) rheology, the falling sphere
    (fluid only, moving mesh, correctPhi)."""
    root = tmp_path_factory.mktemp("schemeTemplates")
    templates = build_templates(root)
    templates.update(turbulent_templates(root))
    return templates


def turbulent_templates(root):
    """The clear-water open channel with twophasekEpsilon and the dilute
    suspension in it (validation/turbulence), meshed, three writes."""
    studies = PROJECT / "validation/turbulence"
    found = {}
    for name, layers, end, interval in (
            ("openChannel", ["openChannel/case"], 0.3, 0.1),
            ("openChannelKOmega", ["openChannel/case"], 0.3, 0.1),
            ("rouse", ["openChannel/case", "rouse/case"], 0.06, 0.02)):
        case = root / name
        for layer in layers:
            shutil.copytree(studies / layer, case, dirs_exist_ok=True)
        (case / "system/meshResolution").write_text("NY 10;\n")
        shutil.copytree(case / "0.orig", case / "0")
        if name.endswith("KOmega"):
            run("foamDictionary -entry RAS/RASModel -set twophasekOmega "
                "constant/turbulenceProperties.b", case)
        run(f"foamDictionary -entry endTime -set {end} system/controlDict && "
            f"foamDictionary -entry writeInterval -set {interval} "
            "system/controlDict && blockMesh", case, log="log.blockMesh")
        found[name] = case
    return found


def test_default_none_reports_every_missing_term(scheme_templates, tmp_path):
    """The column's divSchemes (default none) without two of its terms, and
    with sedFoam's name of one of them: both are reported in one message,
    with the line to add, and sedFoam's name as an entry not used."""
    case = copy(scheme_templates["column"], tmp_path / "case")
    schemes = case / "system" / "fvSchemes"
    edit(schemes, "    div(phir,alpha) Gauss upwind;\n", "")
    edit(schemes, "    div(phi.a,U.a) Gauss upwind;\n",
         "    div(phia,Ua) Gauss upwind;\n")
    fatal = solver_refused(case)
    print(fatal)
    assert re.search(r"2 terms of overSedDyMFoam missing from \S*"
                     r"/system/fvSchemes\"", fatal)
    assert "divSchemes (no default scheme): 2 of 5 terms missing, add" in fatal
    assert re.search(r"\n {8}div\(phir,alpha\) Gauss upwind;", fatal)
    assert re.search(r"\n {8}div\(phi\.a,U\.a\) Gauss upwind;", fatal)
    unused = re.search(r"divSchemes entries not used with the options of "
                       r"this case \(e\.g\. sedFoam's names\): \d+\((.*)\)\n",
                       fatal)
    assert "div(phia,Ua)" in unused.group(1).split()
    assert "div(phi.b,U.b)" not in unused.group(1).split()
    assert "file: " in fatal and "system/fvSchemes" in fatal
    # the other sections have a default: nothing reported for them
    assert fatal.count("(no default scheme)") == 1


def listed_terms(fatal):
    """{section: [(term, scheme)]} of the message."""
    terms, section = {}, None
    for line in fatal.splitlines():
        m = re.match(r" {4}(\w+) \(no default scheme\)", line)
        if m:
            section = m.group(1)
            terms[section] = []
            continue
        m = re.match(r" {8}(\S+) (.*?);    // ", line)
        if m and section:
            terms[section].append((m.group(1), m.group(2)))
    return terms


def schemes_text(other, terms):
    return other + "\n" + "\n".join(
        f"{s}\n{{\n    default none;\n"
        + "".join(f"    {n} {scheme};\n" for n, scheme in terms.get(s, []))
        + "}" for s in SECTIONS) + "\n"


def lookups(out):
    """(section, term) of every scheme that OpenFOAM looked up."""
    found = set()
    for line in out.splitlines():
        m = re.match(r"Lookup (\w+)Scheme for (\S+)$", line)
        if m and m.group(1) != "fluxRequired":
            found.add((m.group(1) + "Schemes", m.group(2)))
    return found


@pytest.mark.parametrize("template", ["column", "rheology", "sphere",
                                      "openChannel", "openChannelKOmega",
                                      "rouse"])
def test_listed_terms_are_those_the_solver_uses(scheme_templates, tmp_path,
                                                template):
    """All six sections 'default none' and empty: the message lists the
    solver's terms (with the fluid's turbulence model in the open channel
    and the suspension).  A case with exactly those terms (and the suggested
    schemes) runs, and OpenFOAM looks up no other term (fvSchemes debug
    switch, from a user controlDict); the listed terms it does not look up
    are gradients of some schemes only.  README.md has every term."""
    case = copy(scheme_templates[template], tmp_path / "case")
    schemes = case / "system" / "fvSchemes"
    other = schemes.read_text()
    for section in SECTIONS:
        other = re.sub(section + r"\s*\{[^{}]*\}", "", other)
    schemes.write_text(schemes_text(other, {}))
    terms = listed_terms(solver_refused(case))
    listed = {(s, n) for s in terms for n, _ in terms[s]}
    assert ("divSchemes", "div(phi.b,U.b)") in listed

    schemes.write_text(schemes_text(other, terms))
    home = tmp_path / "home"
    (home / ".OpenFOAM").mkdir(parents=True)
    (home / ".OpenFOAM" / "controlDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object controlDict; }\nDebugSwitches { fvSchemes 1; }\n")
    out = run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=120,
              env={"HOME": str(home)}).stdout
    assert len(time_dirs(case)) == 3
    used = lookups(out)
    assert used, "no 'Lookup ...Scheme' lines: debug switch not applied"
    assert used <= listed, f"looked up, not listed: {sorted(used - listed)}"
    unused = {n for _, n in listed - used}
    print(template, len(listed), "listed, not looked up:", sorted(unused))
    assert unused <= SCHEME_GRADIENTS, unused

    readme = (PROJECT / "README.md").read_text()
    section = readme[readme.index("### fvSchemes without a default scheme"):]
    section = section[:section.index("\n### ", 1)]
    undocumented = [n for _, n in listed if f"`{n}`" not in section]
    assert not undocumented, undocumented


# OpenFOAM's own 6-DoF solver next to this one ------------------------------

def test_stock_sixDoF_stays_selectable(sphere, reference, tmp_path):
    """Loading sixDoFRigidBodyMotionSedFoam takes over the name
    'sixDoFRigidBodyMotion', and keeps OpenFOAM's solver selectable as
    'stockSixDoFRigidBodyMotion'.  With the same body and 'test yes' (the
    weight m g only, no surface forces) both move it alike: the stock one
    (no 'Motion solver sixDoFRigidBodyMotionSed' in its log) ends the three
    steps at the same velocity, to round-off, as this library's."""
    body = (f"mass {reference['mass']!r}; test yes;")
    ours = with_mass(sphere, reference, tmp_path / "ours", body)
    stock = with_mass(sphere, reference, tmp_path / "stock", body)
    edit(stock / DYNAMIC, "motionSolver        sixDoFRigidBodyMotion;",
         "motionSolver        stockSixDoFRigidBodyMotion;")
    velocities = {}
    for name, case in (("ours", ours), ("stock", stock)):
        out = run("overSedDyMFoam", case, log="log.overSedDyMFoam",
                  timeout=120).stdout
        assert ("Motion solver sixDoFRigidBodyMotionSed" in out) == (name == "ours")
        lines = re.findall(r"Linear velocity: \(([^)]*)\)", out)
        assert len(lines) >= 3, out[-3000:]
        velocities[name] = np.array(lines[-1].split(), dtype=float)
    print(velocities)
    assert velocities["ours"][2] < 0
    assert np.allclose(velocities["stock"], velocities["ours"], rtol=1e-12, atol=0)
