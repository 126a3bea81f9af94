"""Function object forcesSed (src/forcesSed) against closed forms of the
paper's Eqs. 17-22.

Meshes (blockMesh, rigidly rotated and shifted, so the body is neither
axis-aligned nor centred; tensor-product cells so Gauss linear is exact for
linear fields):
- 3-D: a box domain with an off-centre L-shaped hole of three blocks (its
  volume centroid differs from the centre of its surface), whose faces are
  the patches 'body' and 'bodyTop' (the faces with the body's local +y
  normal);
- 2-D: one cell deep (z0 != 0), with an L-shaped cylinder 'cylinder'.

Prescribed fields (written from the cell/face centres of writeCellCentres):
p_rbgh = P0 + G.x, pS = Q0 + H.x, a uniform pUniform, U.b = shear
gamma (e2.x) e1 + rigid rotation + isotropic expansion + translation (only
the shear may produce a deviatoric stress), U.a likewise with beta (e2.x) e3
(2-D: beta (e1.x) e2),
uniform muEff, muFra.  Closed forms (Sf points into the body):
- uniform p: force and moment 0 on the closed surface;
- linear p: f = -G V, M = -V (x_c - CofR) ^ G (same for pS with H);
- viscous/frictional: 0 force and moment on the closed surface; on the open
  patch bodyTop (area A, centre C_t): mu gamma A e1, (C_t - CofR) ^ f;
- pressure on bodyTop: -(P0 + G.C_t) A e2;
- buoyancy -rho_f g V, gravity rhoObject V g or mass g, moments
  (x_c - CofR) ^ f, with V, x_c of the L-shaped body (2-D: the slab of
  depth h, x_c at mid-depth).
Each value must match within 1e-10 relative (zero results: 1e-10 of the
natural scale).  Both the function-object path (postProcess, files
force.dat/moment.dat) and the programmatic path (a small runner calling
forcesSed(name, mesh, dict, false) and calcForcesMoment) are checked, as
are a decomposed run on two processors and the error messages for a
misspelt patch, a missing field and mass + rhoObject.
"""

import math
import pathlib
import re
import shutil

import numpy as np
import pytest

from conftest import CASES, run
from oversed.foam import read_columns, read_internal, write_dict

TOL = 1e-10
CONTRIBUTIONS = ("fluidPressure", "particlePressure", "viscous",
                 "frictional", "buoyancy", "gravity")
TEMPLATE = CASES / "forcesSed"

# Physical data (rho_f default: phaseb/rho of the template, 970)
RHO_F, RHO_F_OVERRIDE, RHO_OBJ, MASS = 970.0, 1000.0, 1120.0, 3.3
GRAV = np.array([0.7, -9.81, 1.3])                  # template constant/g
P0, Q0, PU = 1.0e3, 250.0, 2.5e4
MU_EFF, MU_FRA = 0.013, 0.47
GAMMA, BETA = 3.0, -1.7
C1, C2 = 0.8, -0.35                                  # isotropic expansion
U0 = np.array([0.1, 0.2, -0.3])

# 3-D geometry (body-local coordinates): an L-shaped body of three blocks,
# so that its volume centroid differs from the centre of its surface
XS, YS, ZS = (0.0, 0.35, 0.60, 0.75, 1.1), (0.0, 0.30, 0.50, 0.62, 0.9), \
    (0.0, 0.40, 0.55, 1.1)
NS = ((3, 3, 2, 3), (3, 3, 2, 3), (3, 2, 4))
HOLES3 = ((1, 1, 1), (2, 1, 1), (1, 2, 1))
G3 = np.array([120.0, -340.0, 75.0])
H3 = np.array([-50.0, 20.0, 400.0])
OMEGA_B3, OMEGA_A3 = np.array([0.4, -1.1, 0.7]), np.array([-0.3, 0.5, 0.9])
COFR3 = np.array([1.1, -0.2, 2.5])

# 2-D geometry (z0 = 0.3, depth 0.05)
XS2, YS2, ZS2 = (0.0, 0.4, 0.7, 0.82, 1.2), (0.0, 0.35, 0.55, 0.7, 1.0), \
    (0.3, 0.35)
NS2 = ((4, 3, 2, 4), (3, 2, 2, 3), (1,))
HOLES2 = ((1, 1, 0), (2, 1, 0), (1, 2, 0))
G2 = np.array([120.0, -340.0, 0.0])
H2 = np.array([-50.0, 20.0, 0.0])
OMEGA_B2, OMEGA_A2 = np.array([0, 0, 0.7]), np.array([0, 0, -0.4])
COFR2 = np.array([0.9, 0.1, 0.31])

FIELDS = "(p_rbgh pS pUniform U.a U.b muEff muFra)"


# --------------------------------------------------------------------------
# Geometry helpers

def rotation(yaw, pitch, roll):
    """Proper rotation matrix (degrees), columns = body axes e1, e2, e3."""
    cy, sy = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    cp, sp = math.cos(math.radians(pitch)), math.sin(math.radians(pitch))
    cr, sr = math.cos(math.radians(roll)), math.sin(math.radians(roll))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


class Geometry:
    """A tensor-product block mesh whose blocks 'holes' are left out (the
    body), mapped by x = R x_local + T."""

    def __init__(self, xs, ys, zs, ns, holes, rot, shift, two_d):
        self.xs, self.ys, self.zs, self.ns = xs, ys, zs, ns
        self.holes = set(holes)
        self.rot, self.shift, self.two_d = rot, np.array(shift), two_d

    def to_global(self, local):
        return self.rot @ np.asarray(local, dtype=float) + self.shift

    @property
    def axes(self):
        return self.rot[:, 0], self.rot[:, 1], self.rot[:, 2]

    def block_box(self, ijk):
        i, j, k = ijk
        return (np.array([self.xs[i], self.ys[j], self.zs[k]]),
                np.array([self.xs[i + 1], self.ys[j + 1], self.zs[k + 1]]))

    @property
    def volume(self):
        return float(sum(np.prod(hi - lo) for lo, hi in
                         map(self.block_box, self.holes)))

    @property
    def centroid(self):
        moment = sum(np.prod(hi - lo) * 0.5 * (lo + hi) for lo, hi in
                     map(self.block_box, self.holes))
        return self.to_global(moment / self.volume)

    @property
    def size(self):
        """Diameter of the body."""
        los, his = zip(*map(self.block_box, self.holes))
        return float(np.linalg.norm(np.max(his, 0) - np.min(los, 0)))

    def body_faces(self, axes=(0, 1, 2), sides=(0, 1)):
        """(area, local centre) of the body faces normal to the given axes
        (2-D: the empty direction is not part of the body)."""
        faces = []
        for ijk in self.holes:
            lo, hi = self.block_box(ijk)
            for axis in axes:
                if self.two_d and axis == 2:
                    continue
                for side in sides:
                    nb = list(ijk)
                    nb[axis] += 1 if side else -1
                    if tuple(nb) in self.holes:
                        continue
                    ext = hi - lo
                    centre = 0.5 * (lo + hi)
                    centre[axis] = hi[axis] if side else lo[axis]
                    faces.append((np.prod(np.delete(ext, axis)), centre))
        return faces

    @property
    def area(self):
        return float(sum(a for a, _ in self.body_faces()))

    @property
    def top_area(self):
        return float(sum(a for a, _ in self.body_faces((1,), (1,))))

    @property
    def top_centre(self):
        faces = self.body_faces((1,), (1,))
        return self.to_global(sum(a * c for a, c in faces) / self.top_area)

    def block_mesh_dict(self, hole_patches, outer_patches):
        """blockMeshDict text; hole_patches[(axis, side)] and
        outer_patches[(axis, side)] give (name, type); side 0 = min."""
        nx, ny, nz = len(self.xs), len(self.ys), len(self.zs)

        def vid(i, j, k):
            return i + nx * (j + ny * k)

        verts = []
        for k in range(nz):
            for j in range(ny):
                for i in range(nx):
                    x = self.to_global([self.xs[i], self.ys[j], self.zs[k]])
                    verts.append("    (%s)" % " ".join(repr(float(v))
                                                       for v in x))
        # Faces of the model hex (outward): (axis, side) -> local vertices
        hex_faces = {(0, 0): (0, 4, 7, 3), (0, 1): (1, 2, 6, 5),
                     (1, 0): (0, 1, 5, 4), (1, 1): (3, 7, 6, 2),
                     (2, 0): (0, 3, 2, 1), (2, 1): (4, 5, 6, 7)}
        blocks, patches = [], {}
        shape = (nx - 1, ny - 1, nz - 1)
        for k in range(nz - 1):
            for j in range(ny - 1):
                for i in range(nx - 1):
                    if (i, j, k) in self.holes:
                        continue
                    hv = [vid(i, j, k), vid(i + 1, j, k),
                          vid(i + 1, j + 1, k), vid(i, j + 1, k),
                          vid(i, j, k + 1), vid(i + 1, j, k + 1),
                          vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1)]
                    cells = (self.ns[0][i], self.ns[1][j], self.ns[2][k])
                    blocks.append("    hex (%s) (%d %d %d) simpleGrading "
                                  "(1 1 1)" % ((" ".join(map(str, hv)),)
                                               + cells))
                    for (axis, side), loc in hex_faces.items():
                        nb = [i, j, k]
                        nb[axis] += 1 if side else -1
                        if not 0 <= nb[axis] < shape[axis]:
                            key = outer_patches[(axis, side)]
                        elif tuple(nb) in self.holes:
                            key = hole_patches[(axis, 1 - side)]
                        else:
                            continue
                        face = "(%s)" % " ".join(str(hv[v]) for v in loc)
                        patches.setdefault(key, []).append(face)
        bnd = []
        for (name, ptype), faces in patches.items():
            bnd.append("    %s\n    {\n        type %s;\n        faces\n"
                       "        (\n            %s\n        );\n    }"
                       % (name, ptype, "\n            ".join(faces)))
        return ("convertToMeters 1;\n\nvertices\n(\n%s\n);\n\nblocks\n(\n%s"
                "\n);\n\nedges ();\n\nboundary\n(\n%s\n);\n"
                % ("\n".join(verts), "\n".join(blocks), "\n".join(bnd)))


GEOM3 = Geometry(XS, YS, ZS, NS, HOLES3, rotation(25, -40, 60),
                 (1.3, -0.7, 2.1), two_d=False)
GEOM2 = Geometry(XS2, YS2, ZS2, NS2, HOLES2, rotation(27, 0, 0),
                 (0.5, -0.2, 0.0), two_d=True)


# --------------------------------------------------------------------------
# Prescribed fields

def fields_of(geom, x):
    """All prescribed fields at the points x (n x 3)."""
    e1, e2, e3 = geom.axes
    if geom.two_d:
        grad_p, grad_ps, om_b, om_a = G2, H2, OMEGA_B2, OMEGA_A2
        plane = np.array([1.0, 1.0, 0.0])
    else:
        grad_p, grad_ps, om_b, om_a = G3, H3, OMEGA_B3, OMEGA_A3
        plane = np.ones(3)
    s = x @ e2
    return {
        "p_rbgh": P0 + x @ grad_p,
        "pS": Q0 + x @ grad_ps,
        "pUniform": np.full(len(x), PU),
        "U.b": (GAMMA * s[:, None] * e1 + np.cross(om_b, x)
                + C1 * x * plane + U0),
        # 2-D: in-plane shear (an out-of-plane one is balanced by the
        # traction on the front and back faces, which are not body patches)
        "U.a": (BETA * ((x @ e1)[:, None] * e2 if geom.two_d
                        else s[:, None] * e3)
                + np.cross(om_a, x) + C2 * x * plane),
        "muEff": np.full(len(x), MU_EFF),
        "muFra": np.full(len(x), MU_FRA),
    }


DIMS = {"p_rbgh": "[1 -1 -2 0 0 0 0]", "pS": "[1 -1 -2 0 0 0 0]",
        "pUniform": "[1 -1 -2 0 0 0 0]", "U.a": "[0 1 -1 0 0 0 0]",
        "U.b": "[0 1 -1 0 0 0 0]", "muEff": "[1 -1 -1 0 0 0 0]",
        "muFra": "[1 -1 -1 0 0 0 0]"}


def read_patch_values(path):
    """{patch: (n x 3) array or None} from the boundaryField of 0/C."""
    text = pathlib.Path(path).read_text()
    bf = text[text.index("boundaryField"):]
    out = {}
    for m in re.finditer(r"\n\s*([\w.]+)\s*\{(.*?)\n\s*\}", bf, re.S):
        name, body = m.group(1), m.group(2)
        if "value" not in body:
            out[name] = None
            continue
        rest = body[body.index("value") + len("value"):].strip()
        if rest.startswith("uniform"):
            vec = re.search(r"\(([^()]*)\)", rest).group(1)
            out[name] = np.array([[float(v) for v in vec.split()]])
            continue
        n = int(re.match(r"nonuniform\s+List<vector>\s*(\d+)", rest)
                .group(1))
        vecs = re.findall(r"\(([^()]*)\)", rest)[:n]
        out[name] = np.array([[float(v) for v in s.split()] for s in vecs])
    return out


def fmt(value):
    if np.ndim(value) == 0:
        return repr(float(value))
    return "(%s)" % " ".join(repr(float(v)) for v in value)


def write_field(case, name, internal, patches):
    """A vol field with fixedValue (exact values) on every non-empty
    patch; patches[name] = values or None (empty)."""
    vector = np.ndim(internal) == 2
    cls = "volVectorField" if vector else "volScalarField"
    kind = "vector" if vector else "scalar"

    def lst(values):
        return "nonuniform List<%s> %d\n(\n%s\n)\n" % (
            kind, len(values), "\n".join(fmt(v) for v in values))

    bnd = []
    for pname, values in patches.items():
        if values is None:
            bnd.append("    %s { type empty; }" % pname)
        else:
            bnd.append("    %s\n    {\n        type fixedValue;\n"
                       "        value %s;\n    }" % (pname, lst(values)))
    write_dict(pathlib.Path(case, "0", name), name,
               "dimensions %s;\n\ninternalField %s;\n\nboundaryField\n{\n%s"
               "\n}\n" % (DIMS[name], lst(internal), "\n".join(bnd)), cls)


CONTROL_DICT = """application     postProcess;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   6;

functions
{
%s
}
"""


def function_entry(name, cofr, **keys):
    body = "".join("        %-12s %s;\n" % (k, v) for k, v in keys.items())
    return ("    %s\n    {\n        type         forcesSed;\n"
            "        libs         (\"libforcesSed.so\");\n"
            "        CofR         %s;\n%s    }\n" % (name, fmt(cofr), body))


def write_control(case, functions=""):
    write_dict(pathlib.Path(case, "system", "controlDict"), "controlDict",
               CONTROL_DICT % functions)


def make_case(dest, geom, hole_patches, outer_patches):
    """Mesh + exact fields in dest (a copy of the template)."""
    shutil.copytree(TEMPLATE / "system", dest / "system")
    shutil.copytree(TEMPLATE / "constant", dest / "constant")
    (dest / "0").mkdir()
    write_control(dest)
    write_dict(dest / "system" / "blockMeshDict", "blockMeshDict",
               geom.block_mesh_dict(hole_patches, outer_patches))
    run("blockMesh", dest, log="log.blockMesh")
    run("checkMesh", dest, log="log.checkMesh")
    run("postProcess -time 0 -func writeCellCentres", dest,
        log="log.writeCellCentres")
    centres = read_internal(dest / "0" / "C")
    faces = read_patch_values(dest / "0" / "C")
    for tmp in ("C", "Cx", "Cy", "Cz", "V"):
        (dest / "0" / tmp).unlink(missing_ok=True)
    internal = fields_of(geom, centres)
    patch_fields = {p: (None if v is None else fields_of(geom, v))
                    for p, v in faces.items()}
    for name in internal:
        write_field(dest, name, internal[name],
                    {p: (None if f is None else f[name])
                     for p, f in patch_fields.items()})
    return dest


def read_results(case, name):
    """{'force'|'moment': {column: vector}} of the last row, plus the
    column header line."""
    out = {}
    for kind in ("force", "moment"):
        path = case / "postProcessing" / name / "0" / (kind + ".dat")
        header = [ln for ln in path.read_text().splitlines()
                  if ln.startswith("#")][-1].split()
        row = read_columns(path)[-1]
        cols = ("total",) + CONTRIBUTIONS
        out[kind] = {c: row[1 + 3 * i:4 + 3 * i] for i, c in enumerate(cols)}
        out[kind + "Header"] = header
    return out


def rel_error(value, expected, scale=None):
    """|value - expected| / |expected| (or / scale for zero results)."""
    value, expected = np.asarray(value), np.asarray(expected)
    ref = scale if scale is not None else np.linalg.norm(expected)
    assert ref > 0
    return float(np.linalg.norm(value - expected) / ref)


ERRORS = {}      # measured relative errors, printed at the end


def check(label, value, expected, scale=None):
    err = rel_error(value, expected, scale)
    ERRORS[label] = err
    assert err < TOL, (label, value, expected, err)


@pytest.fixture(scope="module", autouse=True)
def report_errors():
    yield
    if ERRORS:
        print("\nforcesSed relative errors:")
        for label, err in ERRORS.items():
            print("    %-45s %.2e" % (label, err))


# --------------------------------------------------------------------------
# Expected values

def closed_body(geom, cofr, grad_p, grad_ps, rho_f, mass, grav=GRAV):
    """Expected forces and moments on the closed surface."""
    vol, xc = geom.volume, geom.centroid
    arm = xc - cofr
    f = {"fluidPressure": -grad_p * vol,
         "particlePressure": -grad_ps * vol,
         "viscous": np.zeros(3), "frictional": np.zeros(3),
         "buoyancy": -rho_f * grav * vol, "gravity": mass * grav}
    m = {"fluidPressure": -vol * np.cross(arm, grad_p),
         "particlePressure": -vol * np.cross(arm, grad_ps),
         "viscous": np.zeros(3), "frictional": np.zeros(3),
         "buoyancy": np.cross(arm, f["buoyancy"]),
         "gravity": np.cross(arm, f["gravity"])}
    f["total"] = sum(f[c] for c in CONTRIBUTIONS)
    m["total"] = sum(m[c] for c in CONTRIBUTIONS)
    return f, m


def scales(geom, cofr, p_scale):
    """Natural scales of the zero results: force, moment per contribution."""
    lever = np.linalg.norm(geom.centroid - cofr) + geom.size
    fs = {"fluidPressure": p_scale * geom.area,
          "particlePressure": p_scale * geom.area,
          "viscous": MU_EFF * GAMMA * geom.area,
          "frictional": MU_FRA * abs(BETA) * geom.area}
    return fs, {c: v * lever for c, v in fs.items()}


def check_all(prefix, got_f, got_m, exp_f, exp_m, fscale, mscale, keys):
    for c in keys:
        zero = not np.any(exp_f[c])
        check(prefix + " force " + c, got_f[c], exp_f[c],
              fscale[c] if zero else None)
        zero = not np.any(exp_m[c])
        check(prefix + " moment " + c, got_m[c], exp_m[c],
              mscale[c] if zero else None)


# --------------------------------------------------------------------------
# Cases

HOLE3 = {(0, 0): ("body", "wall"), (0, 1): ("body", "wall"),
         (1, 0): ("body", "wall"), (1, 1): ("bodyTop", "wall"),
         (2, 0): ("body", "wall"), (2, 1): ("body", "wall")}
OUTER3 = {key: ("outer", "wall") for key in HOLE3}
HOLE2 = {key: ("cylinder", "wall") for key in HOLE3}
OUTER2 = {**{key: ("outer", "wall") for key in HOLE3},
          (2, 0): ("frontBack", "empty"), (2, 1): ("frontBack", "empty")}

FUNCTIONS3 = (
    function_entry("closed", COFR3, patches="(body bodyTop)",
                   rhoObject=RHO_OBJ, log="yes")
    + function_entry("uniform", COFR3, patches='("body.*")', p="pUniform",
                     pS="pUniform", mass=MASS, rhoFluid=RHO_F_OVERRIDE)
    + function_entry("top", COFR3, patches="(bodyTop)", log="no"))


@pytest.fixture(scope="module")
def mesh3(tmp_path_factory):
    return make_case(tmp_path_factory.mktemp("forcesSed") / "box3d",
                     GEOM3, HOLE3, OUTER3)


@pytest.fixture(scope="module")
def case3(mesh3):
    write_control(mesh3, FUNCTIONS3)
    proc = run('postProcess -time 0 -fields "%s"' % FIELDS, mesh3,
               log="log.postProcess")
    return mesh3, proc.stdout


@pytest.fixture(scope="module")
def case2(tmp_path_factory):
    case = make_case(tmp_path_factory.mktemp("forcesSed") / "slab2d",
                     GEOM2, HOLE2, OUTER2)
    write_control(case, function_entry("slab", COFR2, patches="(cylinder)",
                                       rhoObject=RHO_OBJ))
    # g registered by postProcess here (read by forcesSed itself in 3-D)
    run('postProcess -time 0 -fields "(p_rbgh pS U.a U.b muEff muFra g)"',
        case, log="log.postProcess")
    return case


@pytest.fixture(scope="module")
def runner(tmp_path_factory):
    """The test driver of the programmatic interface, built in tmp."""
    build = tmp_path_factory.mktemp("forcesSedRunner")
    shutil.copytree(TEMPLATE / "runner", build / "src")
    run("wmake", build / "src", log="log.wmake",
        env={"FORCESSED_RUNNER_DIR": str(build)})
    return build / "forcesSedRunner"


def run_runner(runner, case, entries, options=""):
    write_dict(case / "system" / "forcesSedRunnerDict",
               "forcesSedRunnerDict", entries.replace(
                   "type         forcesSed;", "").replace(
                   'libs         ("libforcesSed.so");', ""))
    proc = run("%s -case %s %s" % (runner, case, options), case,
               log="log.runner")
    res = {}
    for line in proc.stdout.splitlines():
        if line.startswith("RESULT "):
            parts = line.split()
            obj, kind = parts[1], parts[2]
            if kind == "volume":
                res.setdefault(obj, {})["volume"] = float(parts[3])
            else:
                res.setdefault(obj, {}).setdefault(kind, {})[parts[3]] = \
                    np.array([float(v) for v in parts[4:7]])
    return res, proc.stdout


# --------------------------------------------------------------------------
# Tests

def test_output_files_header_and_totals(case3):
    case, _ = case3
    expected = ["#", "Time", "total_x", "total_y", "total_z"] + [
        c + s for c in CONTRIBUTIONS for s in ("_x", "_y", "_z")]
    for name in ("closed", "uniform", "top"):
        res = read_results(case, name)
        for kind in ("force", "moment"):
            assert res[kind + "Header"] == expected
            total = sum(res[kind][c] for c in CONTRIBUTIONS)
            scale = max(np.linalg.norm(res[kind][c]) for c in CONTRIBUTIONS)
            assert np.linalg.norm(res[kind]["total"] - total) <= TOL * scale


def check_closed3(prefix, res):
    exp_f, exp_m = closed_body(GEOM3, COFR3, G3, H3, RHO_F,
                               RHO_OBJ * GEOM3.volume)
    fs, ms = scales(GEOM3, COFR3, P0 + np.linalg.norm(G3) * 3)
    fs["total"] = ms["total"] = None
    check_all(prefix, res["force"], res["moment"], exp_f, exp_m, fs, ms,
              CONTRIBUTIONS + ("total",))


def test_closed_box_3d(case3):
    """Linear p and pS, shear flows, buoyancy (rho_f from
    transportProperties), gravity from rhoObject: closed surface."""
    case, log = case3
    check_closed3("3D closed", read_results(case, "closed"))
    # log yes prints the contributions
    assert "forcesSed closed write:" in log
    assert "particlePressure" in log


def test_uniform_pressure_3d(case3):
    """Uniform p and pS give no force/moment; mass and rhoFluid keys; the
    regular expression selects both body patches."""
    case, _ = case3
    res = read_results(case, "uniform")
    exp_f, exp_m = closed_body(GEOM3, COFR3, np.zeros(3), np.zeros(3),
                               RHO_F_OVERRIDE, MASS)
    fs, ms = scales(GEOM3, COFR3, PU)
    check_all("3D uniform", res["force"], res["moment"], exp_f, exp_m, fs,
              ms, CONTRIBUTIONS)


def test_open_top_face_3d(case3):
    """Viscous and frictional traction and pressure on the open patch."""
    case, log = case3
    res = read_results(case, "top")
    e1, e2, e3 = GEOM3.axes
    area, ct = GEOM3.top_area, GEOM3.top_centre
    arm = ct - COFR3
    f_visc = MU_EFF * GAMMA * area * e1
    f_fric = MU_FRA * BETA * area * e3
    check("3D top force viscous", res["force"]["viscous"], f_visc)
    check("3D top moment viscous", res["moment"]["viscous"],
          np.cross(arm, f_visc))
    check("3D top force frictional", res["force"]["frictional"], f_fric)
    check("3D top moment frictional", res["moment"]["frictional"],
          np.cross(arm, f_fric))
    check("3D top force fluidPressure", res["force"]["fluidPressure"],
          -(P0 + G3 @ ct) * area * e2)
    check("3D top force particlePressure", res["force"]["particlePressure"],
          -(Q0 + H3 @ ct) * area * e2)
    # neither mass nor rhoObject: no weight at all
    assert not np.any(res["force"]["gravity"])
    assert not np.any(res["moment"]["gravity"])
    # an open surface is reported (once)
    assert log.count("do not enclose a body") == 1
    # log no: nothing printed for this object
    assert "forcesSed top write:" not in log


def test_slab_2d(case2):
    """One cell deep: slab volume a b h, centroid at mid-depth (the g and
    CofR z-components make the moments depend on it)."""
    res = read_results(case2, "slab")
    vol = GEOM2.volume
    section = (0.3 * 0.2 + 0.12 * 0.2 + 0.3 * 0.15)   # L of three rectangles
    assert vol == pytest.approx(section * 0.05, rel=1e-14)
    exp_f, exp_m = closed_body(GEOM2, COFR2, G2, H2, RHO_F,
                               RHO_OBJ * vol)
    fs, ms = scales(GEOM2, COFR2, P0 + np.linalg.norm(G2) * 2)
    fs["total"] = ms["total"] = None
    check_all("2D slab", res["force"], res["moment"], exp_f, exp_m, fs, ms,
              CONTRIBUTIONS + ("total",))


def test_programmatic_interface(runner, mesh3, case2):
    """forcesSed(name, mesh, dict, false) + calcForcesMoment(): accessors,
    body volume and centroid, and no output files or log.  In 2-D g is
    registered on Time (as the solver's meshObjects::gravity) with a value
    that differs from constant/g: the registered one must be used."""
    g_time = np.array([-0.4, -3.5, 0.25])
    for geom, case, entries, exp, options in (
            (GEOM3, mesh3,
             function_entry("closed", COFR3, patches="(body bodyTop)",
                            rhoObject=RHO_OBJ),
             closed_body(GEOM3, COFR3, G3, H3, RHO_F,
                         RHO_OBJ * GEOM3.volume), ""),
            (GEOM2, case2,
             function_entry("slab", COFR2, patches="(cylinder)",
                            mass=MASS),
             closed_body(GEOM2, COFR2, G2, H2, RHO_F, MASS, g_time),
             "-g '%s'" % fmt(g_time))):
        out_dir = case / "postProcessing"
        before = sorted(out_dir.rglob("*")) if out_dir.exists() else []
        res, log = run_runner(runner, case, entries, options)
        (name, got), = res.items()
        label = "%s runner " % ("2D" if geom.two_d else "3D")
        check(label + "volume", got["volume"], geom.volume)
        check(label + "centroid", got["centroid"]["body"], geom.centroid)
        exp_f, exp_m = exp
        for c in ("fluidPressure", "particlePressure", "buoyancy",
                  "gravity", "total"):
            check(label + "force " + c, got["force"][c], exp_f[c])
            check(label + "moment " + c, got["moment"][c], exp_m[c])
        fs, ms = scales(geom, COFR3 if not geom.two_d else COFR2, 1.0)
        for c in ("viscous", "frictional"):
            check(label + "force " + c, got["force"][c], exp_f[c], fs[c])
        after = sorted(out_dir.rglob("*")) if out_dir.exists() else []
        assert before == after, "programmatic use wrote files"
        assert "Sum of forces" not in log and "CofR      :" not in log


def test_parallel(mesh3, tmp_path):
    """Two processors, the body split between them: the reduced sums match
    the closed forms and only the master writes."""
    case = tmp_path / "parallel"
    shutil.copytree(mesh3, case, ignore=shutil.ignore_patterns(
        "postProcessing", "log.*"))
    write_control(case, function_entry(
        "closed", COFR3, patches="(body bodyTop)", rhoObject=RHO_OBJ))
    write_dict(case / "system" / "decomposeParDict", "decomposeParDict",
               "numberOfSubdomains 2;\nmethod simple;\n"
               "coeffs { n (2 1 1); }\n")
    run("decomposePar -time 0", case, log="log.decomposePar")
    for proc in ("processor0", "processor1"):
        bnd = (case / proc / "constant" / "polyMesh" / "boundary").read_text()
        nfaces = re.search(r"\n\s*body\s*\{[^}]*nFaces\s+(\d+)", bnd)
        assert int(nfaces.group(1)) > 0, proc
    run('mpirun -np 2 postProcess -parallel -time 0 -fields "%s"' % FIELDS,
        case, log="log.postProcess")
    out = case / "postProcessing" / "closed" / "0"
    assert sorted(p.name for p in out.iterdir()) == ["force.dat",
                                                     "moment.dat"]
    check_closed3("3D parallel", read_results(case, "closed"))


# --------------------------------------------------------------------------
# Errors

def error_case(mesh3, tmp_path, functions):
    case = tmp_path / "case"
    shutil.copytree(mesh3, case, ignore=shutil.ignore_patterns(
        "postProcessing", "log.*"))
    write_control(case, functions)
    return run('postProcess -time 0 -fields "%s"' % FIELDS, case,
               check=False)


def test_misspelt_patch(mesh3, tmp_path):
    proc = error_case(mesh3, tmp_path, function_entry(
        "badPatch", COFR3, patches="(body bodyTopp)", rhoObject=RHO_OBJ))
    assert proc.returncode != 0
    out = proc.stdout
    assert "bodyTopp" in out and "patches" in out
    assert "controlDict" in out                       # the dictionary
    valid = re.search(r"valid patch names: *(\d*)\s*\(([^)]*)\)", out)
    assert valid, out[-3000:]
    assert set(valid.group(2).split()) == {"outer", "body", "bodyTop"}


def test_missing_field(mesh3, tmp_path):
    proc = error_case(mesh3, tmp_path, function_entry(
        "missingField", COFR3, patches="(body bodyTop)",
        muFra="muFraMissing"))
    assert proc.returncode != 0
    assert "muFraMissing" in proc.stdout
    assert "missingField" in proc.stdout


def test_mass_and_rho_object(mesh3, tmp_path):
    proc = error_case(mesh3, tmp_path, function_entry(
        "both", COFR3, patches="(body bodyTop)", mass=MASS,
        rhoObject=RHO_OBJ))
    assert proc.returncode != 0
    assert "'mass'" in proc.stdout and "'rhoObject'" in proc.stdout


# --------------------------------------------------------------------------
# Centre of rotation and axes as OpenFOAM's forces reads them: CofR, sedFoam's
# origin + coordinateRotation, or a coordinateSystem dictionary

E1 = np.array([0.6, 0.8, 0.0])                       # local axes
E3 = np.array([0.0, 0.0, 1.0])
E2 = np.cross(E3, E1)


def axes_entry(name, position, patches="(body bodyTop)"):
    """A forcesSed entry with the position/axes text given verbatim."""
    return ("    %s\n    {\n        type         forcesSed;\n"
            "        libs         (\"libforcesSed.so\");\n"
            "        patches      %s;\n        rhoObject    %s;\n"
            "        %s\n    }\n" % (name, patches, fmt(RHO_OBJ), position))


def sedfoam_axes(e1, e3):
    return ("origin %s; coordinateRotation { type axesRotation; e1 %s; "
            "e3 %s; }" % (fmt(COFR3), fmt(e1), fmt(e3)))


@pytest.fixture(scope="module")
def axes_case(mesh3, tmp_path_factory):
    case = tmp_path_factory.mktemp("forcesSedAxes") / "case"
    shutil.copytree(mesh3, case, ignore=shutil.ignore_patterns(
        "postProcessing", "log.*"))
    write_control(case, "".join([
        axes_entry("cofr", "CofR %s;" % fmt(COFR3)),
        axes_entry("sedFoamIdentity", sedfoam_axes((1, 0, 0), (0, 0, 1))),
        axes_entry("sedFoamRotated", sedfoam_axes(E1, E3)),
        axes_entry("coordinateSystem",
                   "coordinateSystem { origin %s; rotation { type axes; "
                   "e1 %s; e3 %s; } }" % (fmt(COFR3), fmt(E1), fmt(E3))),
    ]))
    proc = run('postProcess -time 0 -fields "%s"' % FIELDS, case,
               log="log.postProcess")
    return case, proc.stdout


def data_rows(case, name, kind):
    path = case / "postProcessing" / name / "0" / (kind + ".dat")
    return [ln for ln in path.read_text().splitlines()
            if not ln.startswith("#")]


def test_origin_identity_rotation_equals_cofr(axes_case):
    """origin + an identity coordinateRotation: the files of CofR, bit for
    bit, and the closed forms."""
    case, _ = axes_case
    for kind in ("force", "moment"):
        assert data_rows(case, "sedFoamIdentity", kind) == \
            data_rows(case, "cofr", kind)
    check_closed3("3D origin+coordinateRotation identity",
                  read_results(case, "sedFoamIdentity"))


@pytest.mark.parametrize("name", ["sedFoamRotated", "coordinateSystem"])
def test_rotated_axes_give_local_components(axes_case, name):
    """Moments about origin, every column in the local axes (e1, e2, e3):
    the global result of CofR projected on them; header and log say so."""
    case, log = axes_case
    glob, local = read_results(case, "cofr"), read_results(case, name)
    for kind in ("force", "moment"):
        for col in ("total",) + CONTRIBUTIONS:
            g = glob[kind][col]
            expected = np.array([E1 @ g, E2 @ g, E3 @ g])
            scale = max(np.linalg.norm(glob[kind][c]) for c in CONTRIBUTIONS)
            check("%s %s %s" % (name, kind, col), local[kind][col], expected,
                  scale)
        text = (case / "postProcessing" / name / "0" /
                (kind + ".dat")).read_text()
        assert re.search(r"# axes\s+: local", text), text[:800]
    assert "files and log in these local axes" in log


def test_cofr_and_origin_together(mesh3, tmp_path):
    proc = error_case(mesh3, tmp_path, axes_entry(
        "ambiguous", "CofR %s; %s" % (fmt(COFR3), sedfoam_axes(E1, E3))))
    assert proc.returncode != 0
    out = proc.stdout
    assert "FOAM FATAL IO ERROR" in out, out[-2000:]
    for s in ("ambiguous", "'CofR'", "'origin'", "coordinateSystem",
              "found: 2(CofR origin)", "controlDict"):
        assert s in out, (s, out[-2000:])
