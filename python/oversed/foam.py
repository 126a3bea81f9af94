"""Minimal reading and writing of OpenFOAM ASCII files for the tests."""

import pathlib
import re

import numpy as np

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""


def _internal_field_text(text):
    match = re.search(r"internalField\s+", text)
    if not match:
        raise ValueError("no internalField")
    return text[match.end():]


def _parse_value(text):
    """The value that starts text ('uniform X;' or 'nonuniform List<T> N
    (...)'): (True, the single value as a 1-D array) or (False, the list)."""
    if text.startswith("uniform"):
        value = text[len("uniform"):].split(";")[0].strip()
        return True, np.array(value.strip("()").split(), dtype=float)
    match = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    kind, n = match.group(1), int(match.group(2))
    body = text[match.end():]
    if kind == "scalar":
        # OpenFOAM writes lists of up to 10 values on one line, "10(a b ...)"
        return False, np.array(body.split(")")[0].split()[:n], dtype=float)
    vectors = re.findall(r"\(([^()]*)\)", body)[:n]
    return False, np.array([[float(x) for x in v.split()] for v in vectors])


def read_internal(path, ncells=None):
    """internalField of a volScalarField/volVectorField as a numpy array
    (uniform values are expanded when ncells is given)."""
    uniform, value = _parse_value(
        _internal_field_text(pathlib.Path(path).read_text()))
    if not uniform:
        return value
    if value.size > 1:
        return np.tile(value, (ncells or 1, 1))
    return np.full(ncells or 1, value[0])


def read_patch_value(path, patch):
    """The 'value' entry of one patch of a volField file as a numpy array
    (one row per face; a uniform value gives a single row)."""
    text = pathlib.Path(path).read_text()
    boundary = text[text.index("boundaryField"):]
    start = re.search(r"\n\s*%s\s*\n\s*\{" % re.escape(patch), boundary)
    if not start:
        raise ValueError(f"no patch {patch} in {path}")
    entry = boundary[start.end():]
    uniform, value = _parse_value(entry[re.search(r"\bvalue\s+", entry).end():])
    return np.atleast_2d(value) if uniform else value


def read_columns(path):
    """Whitespace columns of an OpenFOAM postProcessing .dat file (comment
    lines start with '#'; brackets are ignored)."""
    rows = []
    for line in pathlib.Path(path).read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        rows.append([float(v) for v in line.replace("(", " ")
                     .replace(")", " ").split()])
    return np.array(rows)


def read_labelled_columns(path):
    """A postProcessing .dat file with a '# Time ...' header line (forces,
    forcesSed) as {column name: series}."""
    header = next(line for line in pathlib.Path(path).read_text().splitlines()
                  if line.startswith("# Time")).split()[1:]
    rows = read_columns(path)
    return {name: rows[:, i] for i, name in enumerate(header)}


def run_products(directory, names):
    """shutil.copytree ignore function for a tutorial: the time directories
    and the other products of an earlier run in place (logs, processor*,
    postProcessing, runs/, the written meshResolution, the tutorials' CSV,
    PNG and checks files)."""
    return [n for n in names
            if re.fullmatch(r"[0-9.eE+-]+", n)
            or n in ("postProcessing", "runs", "meshResolution")
            or n.startswith(("log.", "processor", "fallingSphere.",
                             "restingSphere.", "cylinderHeight."))]


def write_dict(path, obj, body, cls="dictionary"):
    """Write an OpenFOAM dictionary file with a standard header."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, obj=obj) + body + "\n")


def time_directories(case):
    """The numeric time directories of a case (0 included), sorted by time."""
    return sorted((p for p in pathlib.Path(case).iterdir()
                   if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)),
                  key=lambda p: float(p.name))


def latest_time(case):
    """Name of the latest numeric time directory of a case."""
    return time_directories(case)[-1].name


def merged_rows(directory, filename):
    """The rows of directory/<start time>/filename of a run and of each of
    its restarts (a function object starts a folder per start time), merged
    in time; where two pieces overlap the later one is kept."""
    folders = sorted((p for p in pathlib.Path(directory).glob("*")
                      if (p / filename).is_file()),
                     key=lambda p: float(p.name))
    if not folders:
        raise FileNotFoundError(f"no {directory}/*/{filename}")
    rows = np.vstack([read_columns(f / filename) for f in folders])
    _, last = np.unique(rows[::-1, 0], return_index=True)
    return rows[::-1][last]


def dictionary_value(path, entry):
    """The value of a dictionary entry (dotted path, e.g.
    sixDoFRigidBodyMotionCoeffs.rhoObject) as OpenFOAM reads it, through
    foamDictionary (includes and macros expanded); None when absent."""
    import subprocess
    try:
        out = subprocess.run(["foamDictionary", "-entry", entry, "-value",
                              str(path)], capture_output=True, text=True)
    except FileNotFoundError:
        raise RuntimeError("foamDictionary not found: source etc/bashrc "
                           "(the OpenFOAM environment) first") from None
    return out.stdout.strip() if out.returncode == 0 else None
