"""Force on the cylinder of the tutorial per unit length, from the forcesSed
output (postProcessing/forcesCylinder/<start time>/force.dat of every run
and restart, the later run kept where two overlap).

forces(case) gives {"t": times, "<part>_x": ..., "<part>_y": ...} in N/m for
the parts of Eqs. 17-22 (NAMES): the force.dat values divided by the one
cell of the mesh in z (DEPTH).
"""

from oversed.foam import merged_rows

DEPTH = 1.5e-3                      # the one cell of the mesh in z
NAMES = ("total", "fluidPressure", "particlePressure", "viscous",
         "frictional", "buoyancy", "gravity")


def forces(case):
    rows = merged_rows(case / "postProcessing" / "forcesCylinder", "force.dat")
    out = {"t": rows[:, 0]}
    for i, n in enumerate(NAMES):
        if 1 + 3 * i + 1 < rows.shape[1]:
            out[n + "_x"] = rows[:, 1 + 3 * i] / DEPTH
            out[n + "_y"] = rows[:, 2 + 3 * i] / DEPTH
    return out
