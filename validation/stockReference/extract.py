#!/usr/bin/python3
"""Falling-sphere trajectory against ten Cate et al. (2002), case E1.

Usage:
    extract.py CASE [CASE ...] [-label TEXT] [-plot FILE.png] [-table FILE.md]

For each CASE (an OpenFOAM case directory) the sphere trajectory is read from
    postProcessing/*/<time>/sixDoFRigidBodyState.dat   (function object
                                                         sixDoFRigidBodyState)
or, if there is none (e.g. overset cases, see README.md), from the solver log
(log.pimpleFoam, log.overPimpleDyMFoam, ...; 6-DoF 'report on' lines), and
written as
    CASE/trajectory.csv   columns t, z_centre, w   (SI units)
    CASE/errors.txt       RMSE and Eq. 36 errors, cells, CPU time
    CASE/trajectory.png   displacement and velocity against the experiment

Errors (paper Appendix B):
    RMSE_w   root-mean-square of w_sim - w_exp at the experimental times of
             the velocity series within 0 <= t <= 0.7 s (simulation linearly
             interpolated there),
    RMSE_dz  the same for the displacement z(t) - z(0) against the position
             series (experimental centre starts at 0.1275 m),
    Eq. 36   |w_exp - w_sim|/|w_exp|*100 at t = 0.125, 0.27, 0.54 s with the
             experimental velocity linearly interpolated at those times.
With several cases a comparison table is printed (markdown) and, with -plot,
a comparison figure is written.
"""

import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from oversed.logs import execution_time  # noqa: E402

DATA_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "tenCate2002")
Z0_EXP = 0.1275             # initial centre height in the experiment [m]
T_MAX = 0.7                 # comparison window [s]
T_EQ36 = (0.125, 0.27, 0.54)


def read_csv(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def experiment():
    vel = read_csv(os.path.join(DATA_DIR, "tenCate2002_E1_Re1.5_velocity.csv"))
    pos = read_csv(os.path.join(DATA_DIR, "tenCate2002_E1_Re1.5_position.csv"))
    return (vel["t_s"], vel["w_m_per_s"],
            pos["t_s"], pos["zc_m"] - Z0_EXP)


_num = r"[-+0-9.eE]+"
_vec = re.compile(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)" % (_num, _num, _num))


def read_state_files(case):
    """sixDoFRigidBodyState.dat: time, CofR, CofM, rotation, velocity, omega."""
    files = glob.glob(os.path.join(case, "postProcessing", "*", "*",
                                   "sixDoFRigidBodyState.dat"))
    if not files:
        return None
    files.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    rows = []
    for path in files:
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                t = float(line.split()[0])
                vecs = [tuple(map(float, m)) for m in _vec.findall(line)]
                if len(vecs) < 4:
                    continue
                rows.append((t, vecs[1][2], vecs[3][2]))
    return rows, "sixDoFRigidBodyState (%s)" % os.path.relpath(files[0], case)


def solver_logs(case):
    logs = [p for p in glob.glob(os.path.join(case, "log.*Foam*"))]
    return sorted(logs, key=os.path.getmtime)


def read_log(case):
    """6-DoF report lines of the solver log (last report of each time step)."""
    logs = solver_logs(case)
    if not logs:
        return None
    by_time = {}
    t = None
    com = None
    with open(logs[-1]) as f:
        for line in f:
            s = line.strip()
            if s.startswith("Time = "):
                t = float(s.split()[2])
            elif s.startswith("Centre of mass:"):
                com = tuple(map(float, _vec.search(s).groups()))
            elif s.startswith("Linear velocity:") and t is not None:
                v = tuple(map(float, _vec.search(s).groups()))
                by_time[t] = (t, com[2], v[2])
    rows = [by_time[k] for k in sorted(by_time)]
    return rows, "log (%s)" % os.path.basename(logs[-1])


def case_info(case):
    info = {}
    logs = solver_logs(case)
    if logs:
        exec_time, clock_time = execution_time(logs[-1])
        with open(logs[-1]) as f:
            dts = [float(line.split()[2]) for line in f
                   if line.startswith("deltaT = ")]
        info["log"] = os.path.basename(logs[-1])
        info["ExecutionTime_s"] = exec_time if exec_time == exec_time else None
        info["ClockTime_s"] = clock_time if clock_time == clock_time else None
        info["nSteps"] = len(dts)
        if dts:
            info["deltaT_min"] = min(dts)
            info["deltaT_max"] = max(dts)
    cm = os.path.join(case, "log.checkMesh")
    if os.path.isfile(cm):
        with open(cm) as f:
            for line in f:
                m = re.match(r"\s+cells:\s+(\d+)", line)
                if m:
                    info["cells"] = int(m.group(1))
                    break
    cd = os.path.join(case, "system", "controlDict")
    if os.path.isfile(cd):
        with open(cd) as f:
            m = re.search(r"^\s*maxCo\s+(%s)\s*;" % _num, f.read(), re.M)
            if m:
                info["maxCo"] = float(m.group(1))
    return info


def analyse(case, label=None):
    res = read_state_files(case) or read_log(case)
    if res is None or not res[0]:
        raise SystemExit("%s: no trajectory found" % case)
    rows, source = res
    t, z, w = (np.array(c) for c in zip(*rows))
    # start point (rest, t = 0) if the series does not contain it
    if t[0] > 0:
        z0 = z[0] - w[0]*t[0]/2     # first step from rest
        t, z, w = np.r_[0.0, t], np.r_[z0, z], np.r_[0.0, w]
    dz = z - z[0]

    tw, ww, tp, dzp = experiment()

    sel = tw <= T_MAX + 1e-12
    sel &= tw <= t[-1]
    rmse_w = float(np.sqrt(np.mean((np.interp(tw[sel], t, w) - ww[sel])**2)))
    selp = (tp <= T_MAX + 1e-12) & (tp <= t[-1])
    rmse_dz = float(np.sqrt(np.mean((np.interp(tp[selp], t, dz)
                                     - dzp[selp])**2)))
    eq36 = {}
    for tt in T_EQ36:
        if tt <= t[-1]:
            we = np.interp(tt, tw, ww)
            ws = np.interp(tt, t, w)
            eq36["%g" % tt] = float(abs(we - ws)/abs(we)*100)

    info = case_info(case)
    info.update({
        "case": os.path.abspath(case),
        "label": label or os.path.basename(os.path.abspath(case)),
        "source": source,
        "tEnd": float(t[-1]),
        "nExpPointsW": int(sel.sum()),
        "RMSE_w": rmse_w,
        "RMSE_dz": rmse_dz,
        "Eq36_percent": eq36,
        "w_at_0.7": float(np.interp(min(0.7, t[-1]), t, w)),
        "dz_at_0.7": float(np.interp(min(0.7, t[-1]), t, dz)),
        "w_min": float(w.min()),
    })

    np.savetxt(os.path.join(case, "trajectory.csv"),
               np.c_[t, z, w], delimiter=",", header="t,z_centre,w",
               comments="", fmt="%.8g")
    with open(os.path.join(case, "errors.txt"), "w") as f:
        for k, v in info.items():
            f.write("%s: %s\n" % (k, json.dumps(v)))
    plot([(info, t, dz, w)], os.path.join(case, "trajectory.png"))
    return info, t, dz, w


def plot(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tw, ww, tp, dzp = experiment()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for info, t, dz, w in runs:
        ax[0].plot(t, dz/0.015, label=info["label"])
        ax[1].plot(t, w, label=info["label"])
    ax[0].plot(tp, dzp/0.015, "ko", mfc="none", label="ten Cate et al. 2002")
    ax[1].plot(tw, ww, "ko", mfc="none", label="ten Cate et al. 2002")
    for a in ax:
        a.set_xlim(0, 1.0)
        a.axvline(T_MAX, color="0.7", lw=0.8)
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
    ax[0].set_ylim(-2.0, 0.2)
    ax[1].set_ylim(-0.045, 0.002)
    ax[0].set_ylabel("(z - z0)/D")
    ax[1].set_ylabel("w [m/s]")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def table(infos):
    lines = ["| run | cells | maxCo | steps | CPU [s] | RMSE_w [m/s] | "
             "RMSE_dz [m] | Eq36 A 0.125 s [%] | B 0.27 s [%] | "
             "C 0.54 s [%] | w(0.7) [m/s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for i in infos:
        e = i["Eq36_percent"]
        lines.append("| %s | %s | %s | %s | %s | %.5f | %.5f | %s | %s | %s | "
                     "%.5f |" % (
                         i["label"], i.get("cells", "?"), i.get("maxCo", "?"),
                         i.get("nSteps", "?"),
                         "%.0f" % i["ExecutionTime_s"]
                         if i.get("ExecutionTime_s") else "?",
                         i["RMSE_w"], i["RMSE_dz"],
                         *["%.2f" % e[k] if k in e else "-"
                           for k in ("0.125", "0.27", "0.54")],
                         i["w_at_0.7"]))
    return "\n".join(lines)


def main(argv):
    cases, label, plot_file, table_file = [], None, None, None
    it = iter(argv)
    for a in it:
        if a == "-label":
            label = next(it)
        elif a == "-plot":
            plot_file = next(it)
        elif a == "-table":
            table_file = next(it)
        elif a in ("-h", "-help", "--help"):
            print(__doc__)
            return
        else:
            cases.append(a)
    if not cases:
        print(__doc__)
        raise SystemExit(1)
    runs = [analyse(c, label if len(cases) == 1 else None) for c in cases]
    infos = [r[0] for r in runs]
    txt = table(infos)
    print(txt)
    if table_file:
        with open(table_file, "w") as f:
            f.write(txt + "\n")
    if plot_file:
        plot(runs, plot_file)


if __name__ == "__main__":
    main(sys.argv[1:])
