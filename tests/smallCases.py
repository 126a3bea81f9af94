"""Small cases shared by test_badInput.py, test_faults.py, test_signals.py
and test_sedFoamInput.py: the 1-D settling column (100 cells) and the M0
falling sphere (768 cells, moving body), the templates of test_badInput.py
built from them, with helpers to edit the controls and to list the time
directories."""

import pathlib
import re
import shutil

from conftest import PROJECT, copy_case, run
from oversed.foam import time_directories

SPHERE_TUTORIAL = PROJECT / "tutorialsDyM" / "FallingSphereMorphing"
OVERSET_TUTORIAL = PROJECT / "tutorialsDyM" / "FallingSphereOverset"
CYLINDER_TUTORIAL = PROJECT / "tutorialsDyM" / "2DCylinderUniformGranularFlow"

# The mu(I) rheology on the column: friction, shear-induced pressure and
# effective fluid viscosity all active
RHEOLOGY_ON = """FoamFile { version 2.0; format ascii; class dictionary; object granularRheologyProperties; }
granularRheology    on;
FrictionModel       MuI;
PPressureModel      MuIPPressure;
FluidViscosityModel Einstein;
mus                 0.4;
mu2                 0.7;
I0                  0.3;
Dsmall              1e-6;
alphaMaxG           0.625;
Bphi                0.31;
"""


def set_controls(case, **entries):
    """Replace (or add) top-level entries of system/controlDict."""
    path = pathlib.Path(case) / "system" / "controlDict"
    text = path.read_text()
    for key, value in entries.items():
        line = f"{key} {value};"
        text, n = re.subn(rf"(?m)^{key}\s+[^;]*;", line, text)
        if n == 0:
            text += "\n" + line + "\n"
    path.write_text(text)


def add_to_control(case, text):
    """Add entries (e.g. a solutionChecks dictionary) to system/controlDict
    before its functions."""
    path = pathlib.Path(case) / "system" / "controlDict"
    old = path.read_text()
    if "\nfunctions" in old:
        path.write_text(old.replace("\nfunctions", "\n" + text + "\nfunctions", 1))
    else:
        path.write_text(old + "\n" + text + "\n")


def edit(path, old, new):
    """Replace the first occurrence of old in a file, which must have it."""
    path = pathlib.Path(path)
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, 1))


def time_dirs(case):
    """Numeric time directories of a case other than 0/, sorted by time."""
    return [p.name for p in time_directories(case) if float(p.name) != 0]


def build_column(root):
    """The settling column of tests/cases with its mesh."""
    column = copy_case("settlingColumn", root)
    run("blockMesh", column, log="log.blockMesh")
    return column


def build_sphere(root):
    """The FallingSphereMorphing tutorial on its M0 mesh, 0/ from 0.orig."""
    sphere = pathlib.Path(root) / "sphere"
    sphere.mkdir()
    for sub in ("system", "constant", "0.orig"):
        shutil.copytree(SPHERE_TUTORIAL / sub, sphere / sub)
    shutil.rmtree(sphere / "constant" / "polyMesh", ignore_errors=True)
    run(f"./Allrun.pre -case '{sphere}' M0", SPHERE_TUTORIAL)
    shutil.copytree(sphere / "0.orig", sphere / "0")
    set_controls(sphere, startFrom="startTime")
    return sphere


def copy(template, dest):
    """Copy a built template to dest and return it."""
    shutil.copytree(template, dest)
    return pathlib.Path(dest)


def build_templates(root):
    """The templates of test_badInput.py, each a few steps written every
    step: the settling column ("column", 3 steps of 1e-3 s), the same with
    the mu(I) rheology of RHEOLOGY_ON ("rheology") and the falling sphere
    ("sphere", 3 steps of 1e-4 s)."""
    root = pathlib.Path(root)
    column = build_column(root)
    set_controls(column, endTime="0.003", deltaT="1e-3", adjustTimeStep="no",
                 writeControl="timeStep", writeInterval="1")

    rheology = copy(column, root / "rheology")
    (rheology / "constant" / "granularRheologyProperties").write_text(
        RHEOLOGY_ON)
    edit(rheology / "system" / "fvSchemes", "default none;", "default none;\n"
         "    div((((alpha.a*nu)+nuFra)*dev2(T(grad(U.a))))) Gauss linear;")

    sphere = build_sphere(root)
    set_controls(sphere, endTime="3e-4", deltaT="1e-4", adjustTimeStep="no",
                 writeControl="timeStep", writeInterval="1")
    return {"column": column, "rheology": rheology, "sphere": sphere}


def write_turbulence_field(case, name, dims, value, patch_type):
    """Write 0/<name>, a uniform volScalarField of a turbulence model with
    the condition patch_type on every patch (the empty ones take it as
    empty)."""
    (pathlib.Path(case) / "0" / name).write_text(
        f"""FoamFile {{ version 2.0; format ascii;
           class volScalarField; object {name}; }}
dimensions {dims};
internalField uniform {value};
boundaryField {{ ".*" {{ type {patch_type}; value uniform {value}; }} }}
""")
