# -*- coding: utf-8 -*-
"""
DEM reference (YADE) for the paper's Section 4.4: uniform granular flow around a cylinder.

Run (headless, one thread, repeatable):
    nice -n 19 yade -j1 -n -x cylflow.py phase=all seed=1 L=40 W=7 [key=value ...]

Phases (each resumes from its own checkpoint if one exists, and is skipped when done):
    prepare : random cloud -> settle under gravity (cylinder already in place, fixed) ->
              cut the bed at H -> glue the top grains into a rigid lid -> freeze the first grain
              layer on the base lattice (driven base) -> short re-settle -> states/<case>/prepared.yade.gz
    fixed   : base (and every grain, as initial condition) set to u0 in x, cylinder fixed; start-up
              of tStartup s, then time averaging over tFixed s: sigma_N(theta), force, fields, profile
    freed   : cylinder free in z only (x, y and rotations blocked), density rhoCyl, tFreed s:
              centre height vs time.  release=start (default, the paper's case): released at the
              start of the driving, from the prepared packing with the same initial conditions as
              the fixed phase; release=fixedEnd: released from the end of the fixed phase.
              Outputs and states are named after the variant freed_<release>_rho<rhoCyl>
    all     : prepare, fixed, freed in sequence (prepare, freed, fixed with release=start)

Coordinates: x = flow direction (periodic, length L), y = span (periodic, width W),
z = vertical (gravity -z). z = 0 is the top of the base lattice; the bed (lid included) fills
0 < z < H. All lengths given on the command line are in grain diameters d.
Angle theta on the cylinder: theta = 0 at the upstream stagnation point (x < x_c side, facing the
incoming flow), theta > 0 towards the bottom, theta = +-180 at the downstream point,
theta = -90 on top (paper Fig. 9 convention: the "upper back" part is -180 < theta < -90).
"""
import sys, os, math, time, json, shutil
import numpy as np
from yade import pack, utils

# ----------------------------------------------------------------------------------- parameters
DEFAULTS = dict(
    phase='all',          # prepare | fixed | freed | all
    seed=1,               # random packing (makeCloud seed)
    L=100.0,              # domain length (flow direction, periodic) [d]; paper (Table 3): 100
    W=7.0,                # spanwise period [d] (>= 7: the 3.3 d sphere-chain must be < W/2)
    H=39.0,               # bed depth incl. lid [d]
    d=1.5e-3,             # grain diameter [m]
    rho=2500.0,           # grain density [kg/m3]
    E=5e4,                # YADE 'young': kn = E * r (r = grain radius) [Pa]
    ksKn=0.4,             # YADE 'poisson' = ks/kn (NOT Poisson's ratio), see README
    mu=0.4,               # Coulomb friction coefficient (friction angle atan(mu))
    betan=0.2,            # normal viscous damping, fraction of critical (0 = pure Cundall-Strack)
    g=9.81,               # gravity [m/s2]
    u0=0.01,              # base velocity in x [m/s]
    DOverd=3.3,           # cylinder diameter [d]
    hOverD=5.8,           # depth of cylinder centre below top surface [D]
    chainSpacing=0.5,     # spacing of the sphere chain that makes the cylinder [d]
    lidThick=2.0,         # thickness of the glued top layer (grain centres) [d]
    lid='free',           # free: lid free in x,z | drive: lid x-velocity = u0, free in z | fixed: x-velocity 0, free in z
    initVel=1,            # 1: all grains start at u0 (as the sedFoam initial condition), 0: start at rest
    dampSettle=0.4,       # Newton (Cundall local) damping while settling
    dampFlow=0.0,         # Newton damping during the flow phases (non-zero damping brakes the mean flow)
    dtFactor=0.5,         # dt = dtFactor * PWaveTimeStep
    phiGuess=0.60,        # solid fraction assumed to size the cloud
    extra=2.5,            # overfill of the cloud [d] (cut off after settling)
    tSettleMin=0.25, tSettleMax=1.5,   # settling window [s]
    tResettle=0.1,        # re-settling after cut/lid [s]
    unbSettle=0.02,       # unbalanced-force criterion for settling
    tStartup=1.0,         # fixed phase: start-up before averaging [s]
    tFixed=2.0,           # fixed phase: averaging window [s]
    tFreed=8.0,           # freed phase duration [s] (paper Fig. 10: 0-8 s)
    rhoCyl=2500.0,        # cylinder density: number [kg/m3] or 'bulk' (= phi_bulk*rho, neutrally buoyant);
                          # 2500: the paper's case file (mass (2500 - 50) pi R^2 0.01 m, see README)
    release='start',      # start: freed at the start of the driving (paper's case) | fixedEnd: after the fixed phase
    nBins=36,             # angular bins on the cylinder
    statEvery=10,         # steps between samples of cylinder contacts
    outEvery=0.01,        # time-series output interval [s]
    fieldEvery=0.05,      # coarse-grained fields sampling interval [s]
    fieldDx=0.5,          # field grid spacing [d]
    fieldHalfWidth=15.0,  # field grid covers |x - x_c| <= min(L/2, fieldHalfWidth) [d], full depth
    ckptEvery=0.25,       # checkpoint interval [s of simulated time]
    tag='',               # appended to case name
    outDir='',            # default: directory of this script
)


def parse_args(argv):
    P = dict(DEFAULTS)
    for a in argv:
        if '=' not in a:
            continue
        k, v = a.split('=', 1)
        if k not in P:
            raise SystemExit('cylflow.py: unknown parameter %s on the command line (known: %s)'
                             % (k, ', '.join(sorted(P))))
        dv = P[k]
        if k == 'rhoCyl':
            P[k] = v if v == 'bulk' else float(v)
            if v != 'bulk' and not P[k] > 0:
                raise SystemExit('cylflow.py: rhoCyl=%s on the command line: valid values are a density > 0 '
                                 '[kg/m3] or bulk' % v)
        elif isinstance(dv, bool):
            P[k] = v.lower() in ('1', 'true', 'yes')
        elif isinstance(dv, int):
            P[k] = int(v)
        elif isinstance(dv, float):
            P[k] = float(v)
        else:
            P[k] = v
    if P['release'] not in ('start', 'fixedEnd'):
        raise SystemExit('cylflow.py: release=%s on the command line: valid values are start, fixedEnd'
                         % P['release'])
    return P


class NS(dict):
    __getattr__ = dict.__getitem__


P = NS(parse_args(sys.argv[1:]))
HERE = P.outDir or os.path.dirname(os.path.abspath(sys.argv[0]))
CASE = 'L%g_W%g_s%d%s' % (P.L, P.W, P.seed, ('_' + P.tag) if P.tag else '')
RES = os.path.join(HERE, 'results', CASE)
ST = os.path.join(HERE, 'states', CASE)
FREED = 'freed_%s_rho%s' % (P.release, P.rhoCyl if P.rhoCyl == 'bulk' else '%g' % P.rhoCyl)
os.makedirs(RES, exist_ok=True)
os.makedirs(ST, exist_ok=True)

d = P.d
r = d / 2
Lx, Ly, Hm = P.L * d, P.W * d, P.H * d
D = P.DOverd * d
R = D / 2
hDepth = P.hOverD * D
zc0 = Hm - hDepth           # cylinder centre height above the base
xc0 = Lx / 2
Vg = math.pi / 6 * d ** 3
SIG0 = P.rho * P.g * d      # stress unit rho_s g d


def log(msg):
    line = '[%s] %s' % (time.strftime('%Y-%m-%d %H:%M:%S'), msg)
    print(line)
    sys.stdout.flush()
    with open(os.path.join(RES, 'log.txt'), 'a') as f:
        f.write(line + '\n')


def newton():
    return [e for e in O.engines if isinstance(e, NewtonIntegrator)][0]


def collider():
    return [e for e in O.engines if isinstance(e, InsertionSortCollider)][0]


def meta():
    return json.loads(O.tags['cylmeta'])


def set_meta(m):
    O.tags['cylmeta'] = json.dumps(m)


def save_state(path):
    tmp = path + '.tmp.yade.gz'
    O.save(tmp)
    os.replace(tmp, path)


def phase_timing(name, wall, cpu, tsim, steps):
    """Append to timing.csv. cpu = CPU time of this process (all threads): on a loaded machine
    with nice 19 the wall time can be several times the CPU time."""
    nb = len([b for b in O.bodies if not b.isClump])
    f = os.path.join(RES, 'timing.csv')
    new = not os.path.exists(f)
    per = lambda x: x / tsim if tsim > 0 else float('nan')
    with open(f, 'a') as fh:
        if new:
            fh.write('phase,wall_s,cpu_s,sim_s,steps,bodies,wall_per_sim_s,cpu_per_sim_s,cpu_us_per_body_step,date\n')
        fh.write('%s,%.1f,%.1f,%.4f,%d,%d,%.1f,%.1f,%.3f,%s\n' % (name, wall, cpu, tsim, steps, nb, per(wall), per(cpu),
                 1e6 * cpu / max(steps, 1) / max(nb, 1), time.strftime('%Y-%m-%dT%H:%M:%S')))
    log('%s: wall %.1f s, cpu %.1f s for %.3f s simulated (%d steps, %d bodies): %.1f wall s (%.1f cpu s) per simulated s'
        % (name, wall, cpu, tsim, steps, nb, per(wall), per(cpu)))


# ----------------------------------------------------------------------------------- prepare
def unbalanced():
    try:
        return utils.unbalancedForce()
    except Exception:
        return float('nan')


def settle(tmin, tmax, label):
    chunk = max(1, int(0.02 / O.dt))
    t0 = O.time
    while True:
        O.run(chunk, True)
        ub = unbalanced()
        vmax = max([b.state.vel.norm() for b in O.bodies if b.dynamic and not b.isClump] or [0])
        if (O.time - t0) >= tmin and ub < P.unbSettle and vmax < 0.05 * math.sqrt(P.g * d):
            log('%s converged at t=%.3f s (unbalanced %.4f, vmax %.2e m/s)' % (label, O.time - t0, ub, vmax))
            break
        if (O.time - t0) >= tmax:
            log('%s stopped at tmax=%.3f s (unbalanced %.4f, vmax %.2e m/s)' % (label, O.time - t0, ub, vmax))
            break


def make_collider():
    # the cylinder members (3.3 d) plus Verlet margins exceed W/2 for W = 7 d: allow it
    # (a grain still touches a single image of a member since 2R < W/2)
    return InsertionSortCollider([Bo1_Sphere_Aabb()], allowBiggerThanPeriod=True)


def fresh_collider():
    """After erasing bodies, a periodic collider with allowBiggerThanPeriod hangs in
    insertionSortPeri (doSort=True does not help then): replace it by a new instance."""
    O.engines = [make_collider() if isinstance(e, InsertionSortCollider) else e for e in O.engines]


def build_engines():
    O.engines = [
        ForceResetter(),
        make_collider(),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()],
                        [Ip2_FrictViscoMat_FrictViscoMat_FrictViscoPhys()],
                        [Law2_ScGeom_FrictViscoPhys_CundallStrackVisco()]),
        NewtonIntegrator(damping=P.dampSettle, gravity=(0, 0, -P.g)),
    ]


def prepare():
    out = os.path.join(ST, 'prepared.yade.gz')
    # a prepared packing committed for a later session (resume/<case>/, see README)
    committed = os.path.join(HERE, 'resume', CASE, 'prepared.yade.gz')
    if not os.path.exists(out) and os.path.exists(committed):
        shutil.copy(committed, out)
        log('prepare: %s taken from %s' % (os.path.basename(out), committed))
    if os.path.exists(out):
        log('prepare: %s exists, skipped' % out)
        return
    w0, c0 = time.time(), time.process_time()
    O.reset()
    O.periodic = True
    nGrain = int(P.phiGuess * (Lx * Ly * (Hm + P.extra * d) - math.pi * R ** 2 * Ly) / Vg)
    zlo = 0.02 * d + r
    phiCloud = 0.22           # makeCloud gives up (fewer spheres than asked) near 0.3
    hCloud = (nGrain * Vg / phiCloud + math.pi * (R + d) ** 2 * Ly) / (Lx * Ly)
    zhi = zlo + hCloud
    Lz = zhi + 20 * d
    O.cell.setBox(Lx, Ly, Lz)
    mat = O.materials.append(FrictViscoMat(young=P.E, poisson=P.ksKn, density=P.rho,
                                           frictionAngle=math.atan(P.mu), betan=P.betan, label='grain'))
    # base lattice (square, spacing ~d, centres at z=-r so that its top is z=0)
    nxl, nyl = max(1, int(round(P.L))), max(1, int(round(P.W)))
    lat = []
    for i in range(nxl):
        for j in range(nyl):
            lat.append(O.bodies.append(utils.sphere(((i + 0.5) * Lx / nxl, (j + 0.5) * Ly / nyl, -r), r,
                                                    material=mat, fixed=True, color=(0.3, 0.3, 0.3))))
    # cylinder = chain of spheres (radius R) along y, clumped
    nCh = max(2, int(round(P.W / P.chainSpacing)))
    mem = [utils.sphere((xc0, (k + 0.5) * Ly / nCh, zc0), R, material=mat, color=(1, 0, 0)) for k in range(nCh)]
    cid, mids = O.bodies.appendClumped(mem)
    O.bodies[cid].state.blockedDOFs = 'xyzXYZ'
    O.bodies[cid].state.vel = Vector3(0, 0, 0)
    # random cloud, periodic in x and y
    sp = pack.SpherePack()
    n = sp.makeCloud((0, 0, zlo), (Lx, Ly, zhi), rMean=r, rRelFuzz=0, num=nGrain + int(1.2 * math.pi * (R + r) ** 2 * Ly / Vg * phiCloud),
                     periodic=True, seed=P.seed)
    if n < nGrain:
        log('WARNING: makeCloud placed only %d of %d spheres' % (n, nGrain))
    grains = []
    for c, rr in sp:
        if (c[0] - xc0) ** 2 + (c[2] - zc0) ** 2 < (R + r + 0.05 * d) ** 2:
            continue
        grains.append(O.bodies.append(utils.sphere(c, r, material=mat)))
    log('prepare: case %s, %d grains in cloud (asked %d), z in [%.4f, %.4f] m, cell %s' %
        (CASE, len(grains), nGrain, zlo, zhi, O.cell.size))
    build_engines()
    O.dt = P.dtFactor * utils.PWaveTimeStep()
    log('dt = %.3e s (PWave %.3e), kn = %.2f N/m, ks/kn = %g' % (O.dt, utils.PWaveTimeStep(), P.E * r, P.ksKn))
    set_meta(dict(params=P, lattice=lat, cylClump=cid, cylMembers=list(mids), R=R, xc=xc0, zc=zc0))
    it0 = O.iter
    settle(P.tSettleMin, P.tSettleMax, 'settling')
    # bed height before cut
    zs = np.array([O.bodies[i].state.pos[2] for i in grains])
    top = np.sort(zs)[-int(Lx * Ly / d ** 2):].mean() + r  # mean top of the highest ~monolayer
    log('settled bed: mean top of upper layer %.2f d (target H = %g d)' % (top / d, P.H))
    if top < Hm:
        log('WARNING: bed lower than H (%.2f d < %g d): increase extra/phiGuess' % (top / d, P.H))
    # cut at H
    cut = [i for i in grains if O.bodies[i].state.pos[2] > Hm - r]
    for i in cut:
        O.bodies.erase(i)
    cutset = set(cut)
    grains = [i for i in grains if i not in cutset]
    # lid: grains in the top layer of thickness lidThick, glued into one rigid clump
    lidIds = [i for i in grains if O.bodies[i].state.pos[2] > Hm - r - P.lidThick * d]
    for i in lidIds:
        O.bodies[i].shape.color = (0, 0, 1)
    lid = O.bodies.clump(lidIds)
    O.bodies[lid].state.blockedDOFs = 'yXYZ'
    # driven base layer: first grain layer resting on the lattice
    base = [i for i in grains if O.bodies[i].state.pos[2] < 0.7 * d]
    for i in base:
        b = O.bodies[i]
        b.state.vel = Vector3(0, 0, 0)
        b.state.angVel = Vector3(0, 0, 0)
        b.dynamic = False
        b.shape.color = (0.5, 0.5, 0.5)
    fresh_collider()
    log('cut %d grains above H; lid = %d grains (clump %d); driven base = %d lattice + %d grains'
        % (len(cut), len(lidIds), lid, len(lat), len(base)))
    m = meta()
    m.update(lid=lid, lidMembers=lidIds, base=lat + base, nGrains=len(grains))
    set_meta(m)
    settle(P.tResettle, 3 * P.tResettle + 0.2, 're-settling')
    # bulk solid fraction (centre counting) in a slab between base and lid, outside a disk of
    # radius R + d around the cylinder axis
    pos = np.array([[O.bodies[i].state.pos[0], O.bodies[i].state.pos[2]] for i in grains])
    xr = (pos[:, 0] - xc0 + Lx / 2) % Lx - Lx / 2
    z1, z2 = 3 * d, Hm - P.lidThick * d - 2 * d
    rex = R + d
    sel = (pos[:, 1] > z1) & (pos[:, 1] < z2) & (xr ** 2 + (pos[:, 1] - zc0) ** 2 > rex ** 2)
    zz = np.linspace(zc0 - rex, zc0 + rex, 2001)
    chord = 2 * np.sqrt(np.maximum(rex ** 2 - (zz - zc0) ** 2, 0))
    inside = (zz > z1) & (zz < z2)
    adisk = np.trapz(chord * inside, zz)
    phi = sel.sum() * Vg / (((z2 - z1) * Lx - adisk) * Ly)
    lidz = O.bodies[lid].state.pos[2]
    m = meta()
    m.update(phiBulk=phi, lidZ0=lidz, tPrepared=O.time, nBodies=len(O.bodies))
    set_meta(m)
    log('prepared: phi_bulk = %.4f, lid centre z = %.2f d, bodies %d' % (phi, lidz / d, len(O.bodies)))
    save_state(out)
    phase_timing('prepare', time.time() - w0, time.process_time() - c0, O.time, O.iter - it0)


# ----------------------------------------------------------------------------------- sampling
class Acc:
    """Accumulators of the time averages (Eq. 33) and the time series; saved with checkpoints."""

    def __init__(self, nb, nx, nz, nzp):
        self.nS = 0                       # number of contact samples
        self.sN = np.zeros(nb)            # sum of normal force [N] per angular bin
        self.sT = np.zeros(nb)            # sum of tangential (d/dtheta) force
        self.cnt = np.zeros(nb)           # contact count
        self.F = np.zeros(3)              # sum of force samples in averaging window
        self.nF = 0                       # number of field samples
        self.fld = np.zeros((9, nx, nz))  # phi, ux, uz, sxx, szz, sxz, syy, w (normaliser), ux2
        self.prof = np.zeros((5, nzp))    # count, sum ux, sum ux^2, sum szz*V, sum p*V
        self.rows = []                    # time series rows
        self.win = np.zeros(4)            # running sums over output interval: Fx, Fy, Fz, n

    def save(self, path):
        np.savez(path, nS=self.nS, sN=self.sN, sT=self.sT, cnt=self.cnt, F=self.F, nF=self.nF,
                 fld=self.fld, prof=self.prof, rows=np.array(self.rows, dtype=float), win=self.win,
                 iter=O.iter)

    def load(self, path):
        z = np.load(path)
        if int(z['iter']) != O.iter:
            raise RuntimeError('accumulator file %s does not match checkpoint (iter %d vs %d)'
                               % (path, int(z['iter']), O.iter))
        self.nS = int(z['nS']); self.sN = z['sN']; self.sT = z['sT']; self.cnt = z['cnt']
        self.F = z['F']; self.nF = int(z['nF']); self.fld = z['fld']; self.prof = z['prof']
        self.rows = [list(x) for x in z['rows']]; self.win = z['win']


def theta_of(ex, ez):
    """theta [rad]: 0 upstream (-x), +90 deg at the bottom (-z), -90 deg on top."""
    return math.atan2(-ez, -ex)


def cyl_sample(m, acc, accumulate):
    """Contact forces on the cylinder members: binned normal/tangential traction, total force."""
    Ft = Vector3(0, 0, 0)
    nb = P.nBins
    for mid in m['cylMembers']:
        Ft += O.forces.f(mid)
        if not accumulate:
            continue
        for i in O.interactions.withBody(mid):
            if not i.isReal:
                continue
            F = i.phys.normalForce + i.phys.shearForce        # force applied on id2
            n = i.geom.normal                                 # from id1 to id2
            if i.id1 == mid:
                Fc, e = -F, n
            else:
                Fc, e = F, -n
            ex, ez = e[0], e[2]
            ne = math.hypot(ex, ez)
            if ne < 1e-9:
                continue
            ex, ez = ex / ne, ez / ne
            th = theta_of(ex, ez)
            fN = -(Fc[0] * ex + Fc[2] * ez)                   # compressive normal traction > 0
            fT = Fc[0] * math.sin(th) - Fc[2] * math.cos(th)  # along e_theta = (sin th, -cos th)
            k = int((th + math.pi) / (2 * math.pi) * nb) % nb
            acc.sN[k] += fN
            acc.sT[k] += fT
            acc.cnt[k] += 1
    if accumulate:
        acc.nS += 1
        acc.F += np.array([Ft[0], Ft[1], Ft[2]])
    acc.win += np.array([Ft[0], Ft[1], Ft[2], 1.0])
    return Ft


def grain_arrays(m, xcyl):
    """Positions (x relative to cylinder, wrapped), velocities and per-grain stress*volume."""
    skip = set(m['cylMembers']) | set(m['lattice'])
    st = utils.bodyStressTensors()
    X, U, S = [], [], []
    for b in O.bodies:
        if b.isClump or b.id in skip:
            continue
        p, v, s = b.state.pos, b.state.vel, st[b.id]
        X.append((p[0], p[2]))
        U.append((v[0], v[2]))
        S.append((s[0, 0], s[2, 2], s[0, 2], s[1, 1]))
    X = np.array(X); U = np.array(U); S = np.array(S) * Vg   # sigma_j V_j, compression negative
    X[:, 0] = (X[:, 0] - xcyl + Lx / 2) % Lx - Lx / 2
    return X, U, S


def field_grids():
    hw = min(P.L / 2, P.fieldHalfWidth)
    nx = int(round(2 * hw / P.fieldDx))
    xg = ((np.arange(nx) + 0.5) * 2 * hw / nx - hw) * d
    nz = int(round(P.H / P.fieldDx))
    zg = (np.arange(nz) + 0.5) * Hm / nz
    zp = (np.arange(int(round(2 * P.H))) + 0.5) * d / 2
    return xg, zg, zp


def field_sample(m, acc, xcyl):
    """Eq. (32) Gaussian coarse-graining, w = exp(-|r/d|^2) in the x-z plane (separable)."""
    X, U, S = grain_arrays(m, xcyl)
    xg, zg, zp = field_grids()
    dx = xg[:, None] - X[None, :, 0]
    dx = (dx + Lx / 2) % Lx - Lx / 2
    Gx = np.exp(-(dx / d) ** 2)                       # nx x N
    Gz = np.exp(-((zg[:, None] - X[None, :, 1]) / d) ** 2)   # nz x N
    norm = 1.0 / (math.pi * d ** 2 * Ly)              # 2D Gaussian integral, spread over the span
    vals = [np.full(len(X), Vg * norm), U[:, 0], U[:, 1],
            S[:, 0] * norm, S[:, 1] * norm, S[:, 2] * norm, S[:, 3] * norm, np.ones(len(X)), U[:, 0] ** 2]
    for k, v in enumerate(vals):
        acc.fld[k] += Gx @ (v[:, None] * Gz.T)
    # horizontal-average profile away from the cylinder (|x_rel| > 2 D)
    far = np.abs(X[:, 0]) > 2 * D
    k = np.clip((X[far, 1] / (d / 2)).astype(int), 0, len(zp) - 1)
    acc.prof[0] += np.bincount(k, minlength=len(zp))
    acc.prof[1] += np.bincount(k, U[far, 0], minlength=len(zp))
    acc.prof[2] += np.bincount(k, U[far, 0] ** 2, minlength=len(zp))
    acc.prof[3] += np.bincount(k, S[far, 1], minlength=len(zp))
    acc.prof[4] += np.bincount(k, -(S[far, 0] + S[far, 1] + S[far, 3]) / 3, minlength=len(zp))
    acc.nF += 1


def mean_grain_ux(m):
    skip = set(m['cylMembers']) | set(m['base'])
    s, n = 0.0, 0
    for b in O.bodies:
        if b.isClump or b.id in skip or b.isClumpMember:
            continue
        s += b.state.vel[0]
        n += 1
    return s / max(n, 1)


def write_csv(path, header, rows, fmt='%.6g'):
    with open(path + '.tmp', 'w') as f:
        f.write(','.join(header) + '\n')
        for row in rows:
            f.write(','.join(fmt % v for v in row) + '\n')
    os.replace(path + '.tmp', path)


# ----------------------------------------------------------------------------------- flow phases
def start_driving(m):
    """Initial conditions of the flow (paper Sec. 4.4: the bottom plate at u0 and the initial
    velocity u0): base at u0, lid by its mode, every free grain at u0 when initVel."""
    u = Vector3(P.u0, 0, 0)
    for i in m['base']:
        O.bodies[i].state.vel = u
    lidb = O.bodies[m['lid']]
    if P.lid == 'free':
        lidb.state.blockedDOFs = 'yXYZ'
        lidb.state.vel = u if P.initVel else Vector3(0, 0, 0)
    elif P.lid == 'drive':
        lidb.state.blockedDOFs = 'xyXYZ'
        lidb.state.vel = u
    elif P.lid == 'fixed':
        lidb.state.blockedDOFs = 'xyXYZ'
        lidb.state.vel = Vector3(0, 0, 0)
    else:
        raise SystemExit('lid must be free, drive or fixed')
    if P.initVel:
        skip = set(m['cylMembers']) | set(m['base'])
        for b in O.bodies:
            if b.dynamic and not b.isClump and not b.isClumpMember and b.id not in skip:
                b.state.vel = u


def free_cylinder(m):
    """Release the cylinder: vertical translation only (the paper's case constrains it to a
    vertical line; its rotation is held by a moment of inertia 1e12 times the real one), mass
    rho_c pi R^2 W (the clump builder's sum over overlapping members is wrong)."""
    cb = O.bodies[m['cylClump']]
    rc = m['phiBulk'] * P.rho if P.rhoCyl == 'bulk' else float(P.rhoCyl)
    rhoBulk = m['phiBulk'] * P.rho
    if rc < 0.01 * rhoBulk:
        # its contacts would need a time step sqrt(rc/rho) times the grains' (explicit DEM)
        raise SystemExit('cylflow.py: rhoCyl=%g is %.3g %% of the bulk density %.1f kg/m3 of the packing; '
                         'valid: at least 1 %% (e.g. 1.12 typed for 1120?)' % (rc, 100 * rc / rhoBulk, rhoBulk))
    mass = rc * math.pi * R ** 2 * Ly
    cb.state.mass = mass
    cb.state.inertia = Vector3(mass * (3 * R ** 2 + Ly ** 2) / 12, mass * R ** 2 / 2, mass * (3 * R ** 2 + Ly ** 2) / 12)
    cb.state.vel = Vector3(0, 0, 0)
    cb.state.angVel = Vector3(0, 0, 0)
    cb.state.blockedDOFs = 'xyXYZ'
    m['rhoCyl'] = rc
    m['cylMass'] = mass
    m['cylZ0'] = cb.state.pos[2]
    log('freed: cylinder density %.1f kg/m3 (%s), mass %.4e kg, weight per length %.4f N/m, release %s'
        % (rc, P.rhoCyl, mass, mass * P.g / Ly, P.release))


def needs_start_state(name, T):
    """Whether phase `name` of duration T starts from the prepared (or fixed-end) state: not when
    it is finished to T, or resumes from a local or committed checkpoint."""
    donef = os.path.join(RES, 'phase_%s_done.json' % name)
    if os.path.exists(donef) and T <= float(json.load(open(donef))['T']) + 1e-9:
        return False
    for where in (ST, os.path.join(HERE, 'resume', CASE)):
        if all(os.path.exists(os.path.join(where, name + ext)) for ext in ('_ckpt.yade.gz', '_ckpt.npz')):
            return False
    return True


def run_flow(name, T, accumulate_from, freed):
    """Generic loop for the fixed and freed phases, with checkpoint/resume. A phase is done when
    results/<case>/phase_<name>_done.json says so (its end state may have been deleted)."""
    fromPrepared = (not freed) or P.release == 'start'
    src = os.path.join(ST, 'prepared.yade.gz' if fromPrepared else 'fixed_end.yade.gz')
    end = os.path.join(ST, name + '_end.yade.gz')
    endacc = os.path.join(ST, name + '_end.npz')
    ck, ckacc = os.path.join(ST, name + '_ckpt.yade.gz'), os.path.join(ST, name + '_ckpt.npz')
    donef = os.path.join(RES, 'phase_%s_done.json' % name)
    # a checkpoint committed to resume a phase in a later session (resume/<case>/, see README)
    for f in (ck, ckacc):
        committed = os.path.join(HERE, 'resume', CASE, os.path.basename(f))
        if not os.path.exists(donef) and not os.path.exists(f) and os.path.exists(committed):
            shutil.copy(committed, f)
            log('%s: checkpoint %s taken from %s' % (name, os.path.basename(f), committed))
    xg, zg, zp = field_grids()
    acc = Acc(P.nBins, len(xg), len(zg), len(zp))
    w0, c0 = time.time(), time.process_time()
    resume = None
    if os.path.exists(ck) and os.path.exists(ckacc):
        resume = (ck, ckacc, 'checkpoint')
    elif os.path.exists(donef):
        # finished phase: skipped, unless a longer duration is asked (then it is continued)
        done = float(json.load(open(donef))['T'])
        if T <= done + 1e-9:
            log('%s: finished (%.3f s), skipped' % (name, done))
            return
        if not (os.path.exists(end) and os.path.exists(endacc)):
            raise SystemExit('%s: cannot continue from %.3f s to %.3f s: its end state %s is missing'
                             % (name, done, T, end))
        resume = (end, endacc, 'end state (continued from %.3f s to %.3f s)' % (done, T))
        if name == 'fixed' and P.release == 'fixedEnd' and os.path.exists(os.path.join(ST, FREED + '_end.yade.gz')):
            log('WARNING: fixed phase extended although the freed phase already ran from the old fixed_end')
    if resume:
        O.load(resume[0])
        acc.load(resume[1])
        m = meta()
        t0 = m[name + 'T0']
        it0 = O.iter
        log('%s: resumed from %s at phase time %.3f s (iter %d)' % (name, resume[2], O.time - t0, O.iter))
    else:
        if not os.path.exists(src):
            raise SystemExit('%s: missing %s (run the previous phase first)' % (name, src))
        O.load(src)
        m = meta()
        t0 = O.time
        it0 = O.iter
        m[name + 'T0'] = t0
        nw = newton()
        nw.damping = P.dampFlow
        if fromPrepared:
            start_driving(m)
        if freed:
            free_cylinder(m)
        set_meta(m)
        log('%s: start from %s at t=%.3f s, lid mode %s, damping %g' % (name, os.path.basename(src), t0, P.lid, P.dampFlow))
        with open(os.path.join(RES, 'params_%s.json' % name), 'w') as f:
            json.dump(dict(params=P, meta={k: v for k, v in m.items() if not isinstance(v, list)},
                           dt=O.dt, case=CASE), f, indent=1)
    collider().doSort = True
    cyl = O.bodies[m['cylClump']]
    lidb = O.bodies[m['lid']]
    nOut = max(1, int(round(P.outEvery / O.dt / P.statEvery))) * P.statEvery
    nFld = max(1, int(round(P.fieldEvery / O.dt / nOut))) * nOut
    nCk = max(1, int(round(P.ckptEvery / O.dt / nOut))) * nOut
    nTot = int(round(T / O.dt))
    iStart = int(round(m.get(name + 'I0', -1)))
    if iStart < 0:
        iStart = O.iter
        m[name + 'I0'] = iStart
        set_meta(m)
    iEnd = iStart + nTot
    iAcc = iStart + int(round(accumulate_from / O.dt))
    zcyl0 = m.get('cylZ0', cyl.state.pos[2])
    lastLog = time.time()
    while O.iter < iEnd:
        O.run(P.statEvery, True)
        k = O.iter - iStart
        accu = (O.iter > iAcc) and not freed
        cyl_sample(m, acc, accu)
        if k % nOut == 0:
            w = acc.win
            Fm = w[:3] / max(w[3], 1)
            acc.win = np.zeros(4)
            t = O.time - t0
            row = [t, Fm[0], Fm[1], Fm[2], Fm[0] / Ly, Fm[2] / Ly,
                   (cyl.state.pos[2] - zcyl0) / d, cyl.state.vel[2],
                   lidb.state.vel[0], (lidb.state.pos[2] - m['lidZ0']) / d, mean_grain_ux(m) / P.u0]
            acc.rows.append(row)
            if (not freed) and O.iter > iAcc and k % nFld == 0:
                field_sample(m, acc, cyl.state.pos[0])
            if time.time() - lastLog > 300:
                lastLog = time.time()
                log('%s: t=%.3f/%.3f s, Fx=%.3e Fz=%.3e N, dz=%.3f d, lid vx/u0=%.3f, <ux>/u0=%.3f, wall %.0f s'
                    % (name, t, T, Fm[0], Fm[2], row[6], row[8] / P.u0, row[10], time.time() - w0))
        if k % nCk == 0 and O.iter < iEnd:
            save_state(ck)
            acc.save(ckacc)
            flush_outputs(name, acc, m, partial=True)
    if acc.win[3] > 0:          # last, incomplete output interval
        w = acc.win
        Fm = w[:3] / w[3]
        acc.rows.append([O.time - t0, Fm[0], Fm[1], Fm[2], Fm[0] / Ly, Fm[2] / Ly,
                         (cyl.state.pos[2] - zcyl0) / d, cyl.state.vel[2],
                         lidb.state.vel[0], (lidb.state.pos[2] - m['lidZ0']) / d, mean_grain_ux(m) / P.u0])
        acc.win = np.zeros(4)
    flush_outputs(name, acc, m, partial=False)
    save_state(end)
    acc.save(endacc)
    with open(os.path.join(RES, 'phase_%s_done.json' % name), 'w') as f:
        json.dump(dict(T=T, iter=O.iter, time=O.time), f)
    for f in (ck, ckacc):
        if os.path.exists(f):
            os.remove(f)
    phase_timing(name, time.time() - w0, time.process_time() - c0, (O.iter - it0) * O.dt, O.iter - it0)


def flush_outputs(name, acc, m, partial):
    hdr = ['t_s', 'Fx_N', 'Fy_N', 'Fz_N', 'Fx_per_span_Npm', 'Fz_per_span_Npm',
           'dz_cyl_d', 'vz_cyl_mps', 'vx_lid_mps', 'dz_lid_d', 'mean_ux_grains_over_u0']
    if name.startswith('freed'):
        write_csv(os.path.join(RES, 'cyl_height_%s.csv' % name[len('freed_'):]), hdr, acc.rows)
        return
    write_csv(os.path.join(RES, 'force_fixed.csv'), hdr, acc.rows)
    if acc.nS == 0:
        return
    nb = P.nBins
    th = (-180 + (np.arange(nb) + 0.5) * 360.0 / nb)
    area = R * (2 * math.pi / nb) * Ly
    sN = acc.sN / acc.nS / area / SIG0
    sT = acc.sT / acc.nS / area / SIG0
    write_csv(os.path.join(RES, 'stress_theta.csv'),
              ['theta_deg', 'sigmaN_over_rhogd', 'sigmaT_over_rhogd', 'contacts_per_sample'],
              np.c_[th, sN, sT, acc.cnt / acc.nS])
    Fm = acc.F / acc.nS
    with open(os.path.join(RES, 'summary_fixed.json'), 'w') as f:
        k = int(np.argmax(sN))
        json.dump(dict(case=CASE, partial=partial, samples=acc.nS, field_samples=acc.nF,
                       t_avg_s=acc.nS * P.statEvery * O.dt,
                       Fx_mean_N=Fm[0], Fz_mean_N=Fm[2], Fx_per_span=Fm[0] / Ly, Fz_per_span=Fm[2] / Ly,
                       drag_over_rhogDhW=Fm[0] / (P.rho * P.g * D * hDepth * Ly),
                       peak_sigmaN_over_rhogd=float(sN[k]), peak_theta_deg=float(th[k]),
                       phiBulk=m['phiBulk']), f, indent=1)
    if acc.nF == 0:
        return
    xg, zg, zp = field_grids()
    F = acc.fld / acc.nF
    wsum = np.maximum(F[7], 1e-12)
    ux = F[1] / wsum; uz = F[2] / wsum
    p = -(F[3] + F[4] + F[6]) / 3
    X, Z = np.meshgrid(xg, zg, indexing='ij')
    write_csv(os.path.join(RES, 'fields_fixed.csv'),
              ['x_rel_d', 'z_d', 'phi', 'ux_over_u0', 'uz_over_u0', 'p_over_rhogd',
               'sxx_over_rhogd', 'szz_over_rhogd', 'sxz_over_rhogd'],
              np.c_[X.ravel() / d, Z.ravel() / d, F[0].ravel(), ux.ravel() / P.u0, uz.ravel() / P.u0,
                    p.ravel() / SIG0, -F[3].ravel() / SIG0, -F[4].ravel() / SIG0, -F[5].ravel() / SIG0])
    c = np.maximum(acc.prof[0], 1)
    frac = (Lx - 4 * D) / Lx
    vol = (d / 2) * Lx * frac * Ly
    write_csv(os.path.join(RES, 'profile_fixed.csv'),
              ['z_d', 'phi', 'ux_over_u0', 'ux_rms_over_u0', 'szz_over_rhogd', 'p_over_rhogd'],
              np.c_[zp / d, acc.prof[0] / acc.nF * Vg / vol, acc.prof[1] / c / P.u0,
                    np.sqrt(np.maximum(acc.prof[2] / c - (acc.prof[1] / c) ** 2, 0)) / P.u0,
                    -acc.prof[3] / acc.nF / vol / SIG0, acc.prof[4] / acc.nF / vol / SIG0])


# ----------------------------------------------------------------------------------- main
log('cylflow.py %s: %s' % (CASE, ' '.join(sys.argv[1:])))
# released at the start of the driving, the freed phase does not need the fixed one: it runs first
allPhases = ['prepare', 'freed', 'fixed'] if P.release == 'start' else ['prepare', 'fixed', 'freed']
phases = allPhases if P.phase == 'all' else [P.phase]
# (name, duration) of the flow phases
flowPhases = {'fixed': ('fixed', P.tStartup + P.tFixed), 'freed': (FREED, P.tFreed)}
later = [flowPhases[ph] for ph in phases if ph in flowPhases]
for ph in phases:
    if ph == 'prepare':
        if later and not any(needs_start_state(name, T) for name, T in later):
            log('prepare: not needed (the later phases are finished or resume from a checkpoint)')
        else:
            prepare()
    elif ph == 'fixed':
        run_flow(*flowPhases['fixed'], P.tStartup, freed=False)
    elif ph == 'freed':
        run_flow(*flowPhases['freed'], 0.0, freed=True)
    else:
        raise SystemExit('unknown phase ' + ph)
log('done: %s' % ', '.join(phases))
