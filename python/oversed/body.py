"""The rigid-body state written by sixDoFRigidBodyMotionSedFoam:
postProcessing/sixDoFRigidBodyMotion/<startTime>/state.dat, one row per time
step (restarts add a folder; the rows of all folders are merged in time)."""

import pathlib

import numpy as np

from oversed.foam import merged_rows

COLUMNS = ("t",
           "x", "y", "z",                   # centre of mass [m]
           "u", "v", "w",                   # velocity [m/s]
           "omega_x", "omega_y", "omega_z",  # angular velocity [1/s]
           "Fx", "Fy", "Fz",                # force applied [N]
           "Mx", "My", "Mz")                # moment applied [N m]


def read_state(case):
    """The body state as a dict of numpy arrays (keys: COLUMNS)."""
    rows = merged_rows(pathlib.Path(case, "postProcessing",
                                    "sixDoFRigidBodyMotion"), "state.dat")
    return {name: rows[:, i] for i, name in enumerate(COLUMNS)}


def acceleration_sign_changes(t, w, after=0.02, significant=0.02):
    """Sign changes of the body's acceleration dw/dt after the time `after`,
    counting only accelerations above `significant` times the largest one
    (not the round-off of a body at its terminal velocity): an added-mass
    oscillation shows as many; a body settling or rising at Re = O(1)
    approaches its terminal velocity with at most a couple."""
    accel = np.diff(w) / np.diff(t)
    accel = accel[t[1:] > after]
    if not accel.size:
        return 0
    accel = accel[np.abs(accel) > significant * np.max(np.abs(accel))]
    return int(np.count_nonzero(np.diff(np.sign(accel))))
