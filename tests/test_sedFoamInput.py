"""sedFoam's case conventions read by the closures (utility sedClosureTable,
the same library as overSedDyMFoam):

- dimensioned entries 'key [dims] value;' and 'key name [dims] value;' give
  the same closures, bit for bit, as plain numbers; a wrong dimension set is
  a FatalIOError naming the file, the keyword, the given and the expected
  dimensions;
- FrictionModel Coulomb is mu(I) with mu2 = mus (a log line says so);
- a sedFoam model that this solver does not have is reported as such, with
  the nearest valid model.
"""

import re

import numpy as np
import pytest

from conftest import copy_case, run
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
    assert "not used: 2(mu2 I0)" in out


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
