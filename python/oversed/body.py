"""The rigid-body state written by sixDoFRigidBodyMotionSedFoam:
postProcessing/sixDoFRigidBodyMotion/<startTime>/state.dat, one row per time
step (restarts add a folder; the rows of all folders are merged in time)."""

import pathlib

import numpy as np

from oversed.foam import read_columns

COLUMNS = ("t",
           "x", "y", "z",                   # centre of mass [m]
           "u", "v", "w",                   # velocity [m/s]
           "omega_x", "omega_y", "omega_z",  # angular velocity [1/s]
           "Fx", "Fy", "Fz",                # force applied [N]
           "Mx", "My", "Mz")                # moment applied [N m]


def read_state(case):
    """The body state as a dict of numpy arrays (keys: COLUMNS)."""
    folders = sorted(pathlib.Path(case, "postProcessing",
                                  "sixDoFRigidBodyMotion").glob("*"),
                     key=lambda p: float(p.name))
    if not folders:
        raise FileNotFoundError(
            f"{case}: no postProcessing/sixDoFRigidBodyMotion/*/state.dat")
    rows = np.vstack([read_columns(f / "state.dat") for f in folders])
    # A restart repeats no row, but keep the latest value of any time
    _, last = np.unique(rows[::-1, 0], return_index=True)
    rows = rows[::-1][last]
    return {name: rows[:, i] for i, name in enumerate(COLUMNS)}
