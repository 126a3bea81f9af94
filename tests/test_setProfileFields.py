"""setProfileFields, the replacement of sedFoam's funkySetFields lines:
fields of the start time set from 1-D profiles along a direction.

- from a 1-D case (the settling column of tests/cases, 100 cells over
  0.05 m, with alpha.a = 0.6 z/H written into it): the same mesh gets the
  source values (to its writePrecision), a column of 40 cells gets alpha = 0.6 z/H at
  its centres (the linear profile is reproduced by the linear
  interpolation, to round-off), and the cells below the first source
  centre take its value;
- inline points (s value) for a vector field, with an origin;
- the boundary conditions are kept;
- bad input (points not increasing in s, a field missing, a zero
  direction, a misspelt keyword) is a FatalIOError naming the file and
  the keyword.
"""

import os
import re

import numpy as np
import pytest

from conftest import run
from oversed.foam import read_internal
from smallCases import build_column, copy, edit

H, N = 0.05, 100


def write_linear_alpha(case):
    """alpha.a = 0.6 z/H at the cell centres of the column."""
    z = (np.arange(N) + 0.5) * H / N
    path = case / "0" / "alpha.a"
    text = path.read_text()
    values = "\n".join(f"{0.6 * zi / H:.17g}" for zi in z)
    text = re.sub(r"internalField\s+uniform\s+\S+;",
                  f"internalField nonuniform List<scalar>\n{N}\n(\n{values}\n);",
                  text, count=1)
    path.write_text(text)


def write_dict(case, profiles, direction="(0 0 1)", extra=""):
    (case / "system" / "setProfileFieldsDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object setProfileFieldsDict; }\n"
        f"direction {direction};\n{extra}\nprofiles\n{{\n{profiles}\n}}\n")


@pytest.fixture(scope="module")
def source(tmp_path_factory):
    root = tmp_path_factory.mktemp("profileSource")
    case = build_column(root)
    write_linear_alpha(case)
    return case


def set_profiles(case, profiles, **kw):
    write_dict(case, profiles, **kw)
    return run("setProfileFields", case, log="log.setProfileFields").stdout


def digits_of(case):
    return int(re.search(r"writePrecision\s+(\d+)",
                         (case / "system" / "controlDict").read_text()).group(1))


def clear_alpha(case):
    path = case / "0" / "alpha.a"
    path.write_text(re.sub(r"internalField\s+nonuniform.*?\);",
                           "internalField uniform 0;", path.read_text(),
                           count=1, flags=re.S))


def test_same_mesh_gets_the_source_values(source, tmp_path):
    target = copy(source, tmp_path / "same")
    clear_alpha(target)
    out = set_profiles(target, f'alpha.a {{ case "{source}"; time latestTime; }}')
    assert "100 cell values of" in out
    # the source's values, written with the case's writePrecision
    digits = digits_of(target)
    assert np.allclose(read_internal(target / "0" / "alpha.a", N),
                       read_internal(source / "0" / "alpha.a", N),
                       rtol=10.0**(1 - digits), atol=0)


def test_coarser_mesh_gets_the_linear_profile(source, tmp_path):
    """40 cells from the 100 of the source, the source given relative to
    the target case."""
    target = copy(source, tmp_path / "coarse")
    edit(target / "system" / "blockMeshDict", "(1 1 100)", "(1 1 40)")
    run("blockMesh", target, log="log.blockMesh.coarse")
    clear_alpha(target)
    relative = os.path.relpath(source, target)
    assert relative.startswith("..")
    set_profiles(target, f'alpha.a {{ case "{relative}"; }}')
    alpha = read_internal(target / "0" / "alpha.a", 40)
    z = (np.arange(40) + 0.5) * H / 40
    expected = np.clip(0.6 * z / H, 0.6 * 0.5 / N, 0.6 * (N - 0.5) / N)
    assert np.max(np.abs(alpha - expected)) < 10.0**(1 - digits_of(target))
    # the boundary conditions are those of the target
    assert "bottom" in (target / "0" / "alpha.a").read_text()


def test_inline_vector_profile_with_origin(source, tmp_path):
    target = copy(source, tmp_path / "inline")
    out = set_profiles(target, "U.a { values ((0 (0 0 0)) (0.02 (0.01 0 0))); }",
                       extra="origin (0 0 0.01);")
    assert "U.a: 100 cells set from 2 profile points" in out
    ua = read_internal(target / "0" / "U.a", N)
    z = (np.arange(N) + 0.5) * H / N
    expected = np.clip((z - 0.01) / 0.02, 0, 1) * 0.01
    assert np.max(np.abs(ua[:, 0] - expected)) < 1e-2 * 10.0**(1 - digits_of(target))
    assert np.all(ua[:, 1:] == 0)
    assert "type" in (target / "0" / "U.a").read_text()


@pytest.mark.parametrize("profiles,direction,expected", [
    ("alpha.a { values ((0 0.6) (0 0.5)); }", "(0 0 1)",
     ["not strictly increasing in s", "setProfileFieldsDict.profiles.alpha.a"]),
    ("alpha.x { values ((0 0.6) (1 0.5)); }", "(0 0 1)",
     ["No scalar or vector field alpha.x", "setProfileFieldsDict.profiles"]),
    ("alpha.a { values ((0 0.6) (1 0.5)); }", "(0 0 0)",
     ["'direction'", "a non-zero vector"]),
    ("alpha.a { valuse ((0 0.6) (1 0.5)); }", "(0 0 1)",
     ["Unknown keyword 'valuse'", "did you mean 'values'?"]),
    ("alpha.a { values ((0 0.6)); case \"../x\"; }", "(0 0 1)",
     ["exactly one of 'values', 'file' and 'case'"]),
], ids=["decreasing", "missing field", "zero direction", "misspelt", "two sources"])
def test_bad_profiles(source, tmp_path, profiles, direction, expected):
    target = copy(source, tmp_path / "bad")
    write_dict(target, profiles, direction=direction)
    proc = run("setProfileFields", target, check=False)
    out = proc.stdout
    fatal = out[out.find("FOAM FATAL"):]
    print(fatal)
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in out
    assert "printStack" not in out
    for s in expected:
        assert s in fatal, (s, fatal)
