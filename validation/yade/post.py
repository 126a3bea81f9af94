#!/usr/bin/python3
"""Post-processing of the YADE cylinder runs (validation/yade/results/<case>/).

    /usr/bin/python3 validation/yade/post.py [resultsDir] [--bins N] [--freed VARIANT] [--partial]

--freed selects the freed-phase variant <release>_rho<rhoCyl> of cylflow.py (default start_rho2500,
the paper's case; the earlier runs are fixedEnd_rhobulk); --partial lets freed phases that have
not finished (a partial cyl_height_<variant>.csv, written at every checkpoint) into the height
statistics, over the time that all of them cover.

Groups the cases by everything but the seed (e.g. L20_W7, L40_W7) and writes, in
<resultsDir>/summary/:
  stress_theta_<group>.csv   mean and RMS spread over seeds of sigma_N/(rho g d) and sigma_T, per seed columns
  height_<group>_<variant>.csv  cylinder height vs time in d and in D: mean, RMS spread, per seed
  summary.csv / summary.md   per case and per group (n packings with a finished fixed phase, n_freed of them
                             with a finished freed phase, which alone enter the height statistics):
                             peak sigma_N and its angle, mean forces, final height,
                             cost (wall/cpu s per simulated s), and of the freed cylinder after the release
                             transient (t >= FREED_SETTLE_S) its mean rise velocity and drag
  friction_<group>.csv       effective friction mu = tau/p of the dense (phi > 0.5) cells of the fixed-cylinder
                             fields in bins of the inertial number I (all seeds pooled: median, quartiles), with
                             the continuum's mu(I) of Table 3 (mu_s 0.4, mu_2 0.7, I_0 0.3) at the median I
  fig_stress_theta.png, fig_height.png, fig_force_fixed.png, fig_profile.png, fig_fields_<group>.png,
  fig_friction.png
"""
import os, sys, re, json, glob
import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
from oversed.friction import effective_friction, friction_by_inertial_number, mu_of_I  # noqa: E402

import argparse  # noqa: E402
parser = argparse.ArgumentParser(description='Post-processing of the YADE cylinder runs')
parser.add_argument('results', nargs='?', default=os.path.join(HERE, 'results'))
parser.add_argument('--bins', type=int, default=None, help='re-bin sigma_N(theta) to N bins')
parser.add_argument('--freed', default='start_rho2500', help='freed-phase variant <release>_rho<rhoCyl>')
parser.add_argument('--partial', action='store_true', help='also unfinished freed phases')
opts = parser.parse_args()
RES = os.path.abspath(opts.results)
REBIN, FREED, PARTIAL = opts.bins, opts.freed, opts.partial
OUT = os.path.join(RES, 'summary')
os.makedirs(OUT, exist_ok=True)

PAPER_DEM_PEAK = 66.0     # paper Sec. 4.4: YADE sigma_N peak / (rho g d), peak "between 20 and 30 deg"
PAPER_DEM_PEAK_THETA = 30.0
DENSE_PHI = 0.5           # cells of the packing, not of the gap under the lid or the cylinder's surroundings
SHEARED_I = 1e-3          # I above which a cell flows (below: the plug, tau/p under the yield value)
I_EDGES = [0, 1e-3, 3e-3, 1e-2, 3e-2, 1]
FREED_SETTLE_S = 0.5      # release transient of the freed cylinder, left out of its steady rise and drag


def read_csv(path):
    if not os.path.exists(path):
        return None
    a = np.genfromtxt(path, delimiter=',', names=True)
    return a if a.size > 1 else None


def rms_spread(a, axis=0):
    """RMS deviation from the mean over seeds (population std); 0 for a single seed."""
    return np.sqrt(np.mean((a - a.mean(axis=axis, keepdims=True)) ** 2, axis=axis))


cases = {}
for dd in sorted(glob.glob(os.path.join(RES, '*', ''))):
    name = os.path.basename(os.path.dirname(dd))
    m = re.match(r'L([\d.]+)_W([\d.]+)_s(\d+)(_.*)?$', name)
    if not m:
        continue
    fixedDone = os.path.exists(os.path.join(dd, 'phase_fixed_done.json'))
    freedDone = os.path.exists(os.path.join(dd, 'phase_freed_%s_done.json' % FREED))
    heightFile = os.path.join(dd, 'cyl_height_%s.csv' % FREED)
    if not fixedDone and not (freedDone or (PARTIAL and os.path.exists(heightFile))):
        print('skipped %s: neither its fixed phase nor its freed phase %s has finished' % (name, FREED))
        continue
    group = 'L%s_W%s%s' % (m.group(1), m.group(2), m.group(4) or '')
    c = dict(name=name, group=group, L=float(m.group(1)), W=float(m.group(2)), seed=int(m.group(3)), dir=dd)
    fixedFile = lambda f: os.path.join(dd, f) if fixedDone else ''
    c['stress'] = read_csv(fixedFile('stress_theta.csv'))
    # a running freed phase has a partial cyl_height_<variant>.csv
    c['height'] = read_csv(heightFile) if freedDone or PARTIAL else None
    c['heightPartial'] = not freedDone
    c['force'] = read_csv(fixedFile('force_fixed.csv'))
    c['profile'] = read_csv(fixedFile('profile_fixed.csv'))
    c['fields'] = read_csv(fixedFile('fields_fixed.csv'))
    for k, f in (('sumfix', 'summary_fixed.json'), ('pfix', 'params_fixed.json'),
                 ('pfree', 'params_freed_%s.json' % FREED)):
        p = os.path.join(dd, f)
        c[k] = json.load(open(p)) if os.path.exists(p) else None
    tp = os.path.join(dd, 'timing.csv')
    c['timing'] = {}
    if os.path.exists(tp):
        import csv
        for rr in csv.DictReader(open(tp)):
            # a phase resumed from a checkpoint appears several times: sum the pieces
            t = c['timing'].setdefault(rr['phase'], dict(wall=0.0, cpu=0.0, sim=0.0))
            t['wall'] += float(rr['wall_s'])
            t['cpu'] += float(rr.get('cpu_s', rr['wall_s']))
            t['sim'] += float(rr['sim_s'])
            t['bodies'] = int(rr['bodies'])
    cases[name] = c

if not cases:
    raise SystemExit('no case found in %s' % RES)
groups = sorted(set(c['group'] for c in cases.values()), key=lambda g: (float(g.split('_')[0][1:]), g))
print('cases:', ', '.join(sorted(cases)))


colors = plt.rcParams['axes.prop_cycle'].by_key()['color']


def colors_of(i):
    return colors[i % len(colors)]


def rebin(th, s, n):
    if n is None or n >= len(th):
        return th, s
    f = len(th) // n
    return th[:n * f].reshape(n, f).mean(1), s[:n * f].reshape(n, f).mean(1)


# ------------------------------------------------------------------------ effective friction of the flow
# mu = tau/p against I in the dense cells of the fixed-cylinder fields, all seeds of a group pooled: the
# friction the grains develop, to set against the continuum's mu(I).
sheared_mu = {}
figM, axM = plt.subplots(figsize=(6.5, 4.5))
for gi, g in enumerate(groups):
    fl = [c for c in cases.values() if c['group'] == g and c['fields'] is not None and c['pfix']]
    if not fl:
        continue
    MU, II = [], []
    for c in fl:
        prm = c['pfix']['params']
        mu, I, phi = effective_friction(c['fields'], prm['d'], prm['u0'], prm['g'])
        dense = phi > DENSE_PHI
        MU.append(mu[dense])
        II.append(I[dense])
    MU, II = np.concatenate(MU), np.concatenate(II)
    sheared_mu[g] = float(np.median(MU[II >= SHEARED_I]))
    fr = np.array(friction_by_inertial_number(MU, II, I_EDGES))
    np.savetxt(os.path.join(OUT, 'friction_%s.csv' % g),
               np.c_[fr, mu_of_I(fr[:, 3])], delimiter=',', comments='', fmt='%.5g',
               header='I_low,I_high,cells,I_median,mu_median,mu_q25,mu_q75,mu_of_I_continuum')
    axM.errorbar(fr[:, 3], fr[:, 4], yerr=[fr[:, 4] - fr[:, 5], fr[:, 6] - fr[:, 4]], marker='o', capsize=3,
                 color=colors_of(gi), label='%s, %d seeds (median over I > %g: %.3f)'
                 % (g, len(fl), SHEARED_I, sheared_mu[g]))
Iline = np.logspace(-4.5, -1, 100)
axM.plot(Iline, mu_of_I(Iline), 'k--', label=r'continuum $\mu(I)$: $\mu_s$ 0.4, $\mu_2$ 0.7, $I_0$ 0.3')
axM.set_xscale('log')
axM.set_xlabel(r'$I = \dot\gamma d/\sqrt{p/\rho_s}$')
axM.set_ylabel(r'$\tau/p$ (median, quartiles)')
axM.grid(alpha=0.3)
axM.legend(fontsize=7)
figM.tight_layout()
figM.savefig(os.path.join(OUT, 'fig_friction.png'), dpi=130)


rows, grows = [], []
figS, axS = plt.subplots(figsize=(7.5, 4.8))
figH, axH = plt.subplots(figsize=(7.5, 4.8))
for gi, g in enumerate(groups):
    col = colors_of(gi)
    cs = sorted([c for c in cases.values() if c['group'] == g], key=lambda c: c['seed'])
    # ---------------------------------------------------------------- stress
    st = [c for c in cs if c['stress'] is not None]
    peakm = thm = float('nan')
    if st:
        th = st[0]['stress']['theta_deg']
        SN = np.array([rebin(th, c['stress']['sigmaN_over_rhogd'], REBIN)[1] for c in st])
        ST = np.array([rebin(th, c['stress']['sigmaT_over_rhogd'], REBIN)[1] for c in st])
        thb = rebin(th, th, REBIN)[0]
        mN, sN, mT, sT = SN.mean(0), rms_spread(SN), ST.mean(0), rms_spread(ST)
        k = int(np.argmax(mN))
        peakm, thm = mN[k], thb[k]
        hdr = ['theta_deg', 'sigmaN_mean', 'sigmaN_rms_spread', 'sigmaT_mean', 'sigmaT_rms_spread'] + \
              ['sigmaN_s%d' % c['seed'] for c in st]
        np.savetxt(os.path.join(OUT, 'stress_theta_%s.csv' % g), np.c_[thb, mN, sN, mT, sT, SN.T],
                   delimiter=',', header=','.join(hdr), comments='', fmt='%.5g')
        for c, s in zip(st, SN):
            axS.plot(thb, s, color=col, lw=0.6, alpha=0.5)
        axS.plot(thb, mN, color=col, lw=2, label='%s mean of %d (peak %.1f at %+.0f deg)' % (g, len(st), peakm, thm))
        axS.fill_between(thb, mN - sN, mN + sN, color=col, alpha=0.15)
        for c, s in zip(st, SN):
            kk = int(np.argmax(s))
            c['peak'], c['peakTheta'] = s[kk], thb[kk]
    # ---------------------------------------------------------------- height
    hs = [c for c in cs if c['height'] is not None]
    hm_end = hs_end = float('nan')
    if hs:
        tmax = min(c['height']['t_s'][-1] for c in hs)
        tg = np.linspace(0, tmax, 301)
        Z = np.array([np.interp(tg, np.r_[0, c['height']['t_s']], np.r_[0, c['height']['dz_cyl_d']]) for c in hs])
        zm, zs = Z.mean(0), rms_spread(Z)
        hm_end, hs_end = zm[-1], zs[-1]
        DOverd = hs[0]['pfree']['params']['DOverd'] if hs[0]['pfree'] else 3.3
        hdr = ['t_s', 'dz_mean_d', 'dz_rms_spread_d', 'dz_mean_D', 'dz_rms_spread_D'] + \
              ['dz_s%d_d' % c['seed'] for c in hs]
        np.savetxt(os.path.join(OUT, 'height_%s_%s.csv' % (g, FREED)),
                   np.c_[tg, zm, zs, zm / DOverd, zs / DOverd, Z.T], delimiter=',',
                   header=','.join(hdr), comments='', fmt='%.5g')
        for c, z in zip(hs, Z):
            axH.plot(tg, z, color=col, lw=0.6, alpha=0.6)
            c['dzEnd'] = z[-1]
        nPart = sum(c['heightPartial'] for c in hs)
        axH.plot(tg, zm, color=col, lw=2, label='%s mean of %d%s' % (g, len(hs), ' (%d unfinished)' % nPart if nPart else ''))
        axH.fill_between(tg, zm - zs, zm + zs, color=col, alpha=0.15)
    # ---------------------------------------------------------------- per case rows
    for c in cs:
        h = c['height']
        steady = h['t_s'] >= FREED_SETTLE_S if h is not None else np.zeros(0, bool)
        vz_steady, fx_steady = ([float(np.mean(h[k][steady])) for k in ('vz_cyl_mps', 'Fx_per_span_Npm')]
                                if steady.any() else [float('nan')] * 2)
        sf = c['sumfix'] or {}
        tm = c['timing']
        simall = sum(v['sim'] for v in tm.values())
        wall = sum(v['wall'] for v in tm.values())
        cpu = sum(v['cpu'] for v in tm.values())
        flow = [v for k, v in tm.items() if k == 'fixed' or k.startswith('freed')]
        fsim = sum(v['sim'] for v in flow)
        rows.append([c['name'], g, c['seed'], c.get('peak', float('nan')), c.get('peakTheta', float('nan')),
                     sf.get('Fx_per_span', float('nan')), sf.get('Fz_per_span', float('nan')),
                     sf.get('t_avg_s', float('nan')), sf.get('phiBulk', float('nan')),
                     (c['pfree'] or {}).get('meta', {}).get('rhoCyl', float('nan')),
                     c.get('dzEnd', float('nan')),
                     c['height']['t_s'][-1] if c['height'] is not None else float('nan'),
                     wall, cpu, simall,
                     sum(v['wall'] for v in flow) / fsim if fsim else float('nan'),
                     sum(v['cpu'] for v in flow) / fsim if fsim else float('nan'),
                     vz_steady, fx_steady])
    sel = [r for r in rows if r[1] == g]
    arr = lambda j: np.array([r[j] for r in sel], dtype=float)
    grows.append([g, len(sel), len(hs), peakm, thm, np.nanmean(arr(3)), rms_spread(arr(3)[~np.isnan(arr(3))]) if np.any(~np.isnan(arr(3))) else float('nan'),
                  np.nanmean(arr(4)), np.nanmean(arr(5)), np.nanmean(arr(6)), sheared_mu.get(g, float('nan')),
                  hm_end, hs_end, np.nanmean(arr(15)), np.nanmean(arr(16)), np.nanmean(arr(17)), np.nanmean(arr(18))])

axS.axhline(PAPER_DEM_PEAK, color='k', ls=':', lw=1)
axS.plot([PAPER_DEM_PEAK_THETA], [PAPER_DEM_PEAK], 'k*', ms=10, label='paper YADE peak (66 at ~30 deg)')
axS.set_xlabel(r'$\theta$ [deg]  (0 = upstream stagnation point, >0 towards the bottom)')
axS.set_ylabel(r'$\sigma_N/(\rho_s g d)$')
axS.set_xlim(-180, 180)
axS.set_xticks(range(-180, 181, 45))
axS.grid(alpha=0.3)
axS.legend(fontsize=7)
figS.tight_layout()
figS.savefig(os.path.join(OUT, 'fig_stress_theta.png'), dpi=130)
axH.set_title('freed phase %s' % FREED, fontsize=9)
axH.set_xlabel('t after release [s]')
axH.set_ylabel(r'$(z_c - z_{c,0})/d$')
axH.grid(alpha=0.3)
axH.legend(fontsize=7)
figH.tight_layout()
figH.savefig(os.path.join(OUT, 'fig_height_%s.png' % FREED), dpi=130)

# ------------------------------------------------------------------------ force time series, profiles
fig, ax = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True)
for gi, g in enumerate(groups):
    for c in [c for c in cases.values() if c['group'] == g and c['force'] is not None]:
        f = c['force']
        ax[0].plot(f['t_s'], f['Fx_per_span_Npm'], color=colors_of(gi), lw=0.6)
        ax[1].plot(f['t_s'], f['Fz_per_span_Npm'], color=colors_of(gi), lw=0.6,
                   label='%s' % c['name'])
ax[0].set_ylabel('drag Fx / W [N/m]')
ax[1].set_ylabel('lift Fz / W [N/m]')
ax[1].set_xlabel('t since start of driving (fixed cylinder) [s]')
for a in ax:
    a.grid(alpha=0.3)
ax[1].legend(fontsize=6, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(OUT, 'fig_force_fixed.png'), dpi=130)

fig, ax = plt.subplots(1, 3, figsize=(10, 4.5), sharey=True)
for gi, g in enumerate(groups):
    for c in [c for c in cases.values() if c['group'] == g and c['profile'] is not None]:
        p = c['profile']
        if not np.any(p['phi'] > 0):      # domain too short for the |x - x_c| > 2D window
            continue
        col = colors_of(gi)
        ax[0].plot(p['ux_over_u0'], p['z_d'], color=col, lw=0.8)
        ax[1].plot(p['phi'], p['z_d'], color=col, lw=0.8)
        ax[2].plot(p['szz_over_rhogd'], p['z_d'], color=col, lw=0.8, label=c['name'])
ax[0].set_xlabel(r'$u_x/u_0$ (|x-x_c| > 2D)')
ax[1].set_xlabel(r'$\phi$')
ax[2].set_xlabel(r'$\sigma_{zz}/(\rho_s g d)$')
ax[0].set_ylabel('z/d')
for a in ax:
    a.grid(alpha=0.3)
ax[2].legend(fontsize=6)
fig.tight_layout()
fig.savefig(os.path.join(OUT, 'fig_profile.png'), dpi=130)

# ------------------------------------------------------------------------ fields (seed average)
for g in groups:
    A = [c['fields'] for c in cases.values() if c['group'] == g and c['fields'] is not None]
    if not A:
        continue
    x, z = A[0]['x_rel_d'], A[0]['z_d']
    xs, zs = np.unique(x), np.unique(z)
    sh = (len(xs), len(zs))
    meanf = lambda k: np.mean([a[k] for a in A], axis=0).reshape(sh)
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    cyl = [c for c in cases.values() if c['group'] == g and c['pfix']][0]['pfix']['params']
    zc = cyl['H'] - cyl['hOverD'] * cyl['DOverd']
    for a, (k, lab, cm) in zip(ax, [('p_over_rhogd', r'$p/(\rho_s g d)$', 'viridis'),
                                    ('ux_over_u0', r'$u_x/u_0$', 'RdBu_r'),
                                    ('uz_over_u0', r'$u_z/u_0$', 'RdBu_r')]):
        v = meanf(k)
        if cm == 'RdBu_r':
            vmax = np.nanpercentile(np.abs(v - (1 if k == 'ux_over_u0' else 0)), 99)
            kw = dict(vmin=(1 if k == 'ux_over_u0' else 0) - vmax, vmax=(1 if k == 'ux_over_u0' else 0) + vmax)
        else:
            kw = {}
        im = a.pcolormesh(xs, zs, v.T, cmap=cm, shading='auto', **kw)
        a.add_patch(plt.Circle((0, zc), cyl['DOverd'] / 2, color='w', ec='k'))
        a.set_aspect('equal')
        a.set_xlabel('(x - x_c)/d')
        a.set_title('%s  %s (%d seeds)' % (g, lab, len(A)), fontsize=9)
        plt.colorbar(im, ax=a, shrink=0.8)
    ax[0].set_ylabel('z/d')
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'fig_fields_%s.png' % g), dpi=130)
    plt.close(fig)

# ------------------------------------------------------------------------ tables
hdr = ['case', 'group', 'seed', 'peak_sigmaN', 'peak_theta_deg', 'Fx_per_span_Npm', 'Fz_per_span_Npm', 't_avg_s',
       'phi_bulk', 'rho_cyl', 'dz_end_d', 't_freed_s', 'wall_s_total', 'cpu_s_total', 'sim_s_total',
       'wall_per_sim_s_flow', 'cpu_per_sim_s_flow', 'vz_freed_steady_mps', 'Fx_freed_steady_per_span_Npm']
with open(os.path.join(OUT, 'summary.csv'), 'w') as f:
    f.write(','.join(hdr) + '\n')
    for r in rows:
        f.write(','.join(str(v) if isinstance(v, str) else '%.5g' % v for v in r) + '\n')
ghdr = ['group', 'n', 'n_freed', 'peak_of_mean', 'theta_of_peak_of_mean', 'mean_of_peaks', 'rms_of_peaks', 'mean_peak_theta',
        'Fx_per_span', 'Fz_per_span', 'mu_sheared', 'dz_end_mean_d', 'dz_end_rms_d', 'wall_per_sim_s', 'cpu_per_sim_s',
        'vz_freed_steady', 'Fx_freed_steady']
with open(os.path.join(OUT, 'summary.md'), 'w') as f:
    f.write('| ' + ' | '.join(ghdr) + ' |\n|' + '---|' * len(ghdr) + '\n')
    for r in grows:
        f.write('| ' + ' | '.join(str(v) if isinstance(v, (str, int)) else '%.3g' % v for v in r) + ' |\n')
    f.write('\n| ' + ' | '.join(hdr) + ' |\n|' + '---|' * len(hdr) + '\n')
    for r in rows:
        f.write('| ' + ' | '.join(str(v) if isinstance(v, (str, int)) else '%.3g' % v for v in r) + ' |\n')
print(open(os.path.join(OUT, 'summary.md')).read())
print('written to', OUT)
