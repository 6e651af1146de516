#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#     This file is part of snowFoam, an add-on to OpenFOAM.
#
# Script
#     compareTransient.py
#
# Description
#     Frozen vs transient flow for the transient stage (Allrun.transient):
#     - the transient flow record (transient-flow/postProcessing): Cd of
#       the body and the near-wake probes over the stored window: mean,
#       standard deviation, the drift between the halves of the record and
#       the jump at the seam of the cycle (is the record stationary and
#       periodic?), the dominant period from the mean crossings of the
#       probe signals (at least 2 cycles) and the Strouhal number
#       St = f sqrt(A)/U;
#     - the sensors (postProcessing/snowSensors/0/*.dat, final row), the
#       rear ones (rearCamera, rearWindow) first: the deposited mass after
#       the exposure with its standard error and 95 % interval (columns
#       massStdErr_kg, low95_kg, high95_kg: parcel statistics from the
#       solver), impacts and stuck parcels; the difference transient -
#       frozen with its standard error SE = sqrt(SE_f^2 + SE_t^2), its
#       95 % interval d +- 1.96 SE and z = d/SE (the runs independent;
#       significant at 5 % if |z| > 1.96).  A sensor without stuck parcels
#       in one run has only the 95 % upper bound high95_kg there: the
#       difference is significant only if the other run's low95_kg exceeds
#       that bound (the intervals do not overlap);
#     - the body and stilts patches (snowInteraction.dat, final row): the
#       deposited mass with its standard error and 95 % interval (columns
#       <patch>_massDeposited{,StdErr,Low95,High95}) and the difference,
#       as for the sensors;
#     - the mass balance of each run (snowMassBalance.dat): injected +
#       initial + extrapolated = airborne + deposited + escaped + melted
#       at the end, and the largest relative error of any step;
#     - the body's impact map by region (VTK/snowDeposit_<t>.vtk at the
#       ends of the windows of one flow period): impacts and stuck parcels
#       per window after the first (the snow's spin-up); the totals with
#       batch-means standard errors (the windows are independent to the
#       extent that a parcel's stay is shorter than a window) and the
#       difference with its 95 % interval d +- t SE and its t statistic
#       (Welch degrees of freedom); significant at 5 % if |t| exceeds the
#       two-sided quantile.
#     Standard library only.
#
# Usage
#     python3 compareTransient.py -period P -windows K [-mode M]
#         [-flow transient-flow] FROZEN REPLAY
#------------------------------------------------------------------------------
import math
import os
import re
import sys

U_INF = 25.0                 # [m/s]
SQRT_A = math.sqrt(0.389*0.288)   # sqrt of the full body's frontal area [m]
H = 0.288                    # body height [m]

# Two-sided 95 % quantiles of Student's t (Abramowitz & Stegun table 26.10)
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447,
        7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228, 12: 2.179, 14: 2.145,
        15: 2.131, 16: 2.120, 20: 2.086, 25: 2.060, 30: 2.042}


def t975(dof):
    if dof <= 0:
        return float('inf')
    keys = sorted(T975)
    for k in keys:
        if dof <= k:
            return T975[k]
    return 1.96


# --- readers ----------------------------------------------------------------

def read_vtk(path):
    """Face centres and cell data of a legacy ASCII POLYDATA file."""
    tok = open(path).read().split()
    i = tok.index('POINTS')
    n = int(tok[i + 1])
    vals = list(map(float, tok[i + 3:i + 3 + 3*n]))
    pts = [vals[3*k:3*k + 3] for k in range(n)]
    i = tok.index('POLYGONS')
    nPoly = int(tok[i + 1])
    j = i + 3
    centres = []
    for _ in range(nPoly):
        k = int(tok[j])
        ids = [int(x) for x in tok[j + 1:j + 1 + k]]
        centres.append(tuple(sum(pts[p][c] for p in ids)/k for c in range(3)))
        j += 1 + k
    data = {}
    i = tok.index('CELL_DATA', j)
    nCell = int(tok[i + 1])
    j = i + 2
    while j < len(tok):
        if tok[j] == 'SCALARS':
            name = tok[j + 1]
            j += 4
            if tok[j] == 'LOOKUP_TABLE':
                j += 2
            data[name] = list(map(float, tok[j:j + nCell]))
            j += nCell
        else:
            j += 1
    return centres, data


def vtk_times(case):
    out = []
    d = os.path.join(case, 'VTK')
    for f in os.listdir(d):
        m = re.match(r'snowDeposit_(.*)\.vtk$', f)
        if m:
            out.append((float(m.group(1)), os.path.join(d, f)))
    return sorted(out)


def sensor_rows(case):
    d = os.path.join(case, 'postProcessing', 'snowSensors', '0')
    out = {}
    for f in sorted(os.listdir(d)):
        if not f.endswith('.dat'):
            continue
        names, rows = None, []
        for line in open(os.path.join(d, f)):
            if line.startswith('# Time'):
                names = line[2:].split()
            elif line.strip() and not line.startswith('#'):
                rows.append([float(x) for x in line.split()])
        out[f[:-4]] = [dict(zip(names, r)) for r in rows]
    return out


def series(path, column):
    """(time, value) of a whitespace table with a '# Time ...' header."""
    names, out = None, []
    for line in open(path):
        if line.startswith('#'):
            w = line[1:].split()
            if w and w[0] == 'Time':
                names = w
            continue
        v = line.replace('(', ' ').replace(')', ' ').split()
        if v:
            out.append([float(x) for x in v])
    return names, out


Z975 = 1.959963984540054     # two-sided 95 % quantile of the normal


def last_row(path):
    """The header names and the final row of a '# Time ...' table."""
    names, row = None, None
    for line in open(path):
        if line.startswith('#'):
            w = line[1:].split()
            if w and w[0] == 'Time':
                names = w
            continue
        if line.strip():
            row = [float(x) for x in line.split()]
    if names is None or row is None:
        sys.exit('compareTransient.py: no table in %s' % path)
    return dict(zip(names, row)), names


def table(path):
    """All rows of a '# Time ...' table as dicts."""
    names, rows = None, []
    for line in open(path):
        if line.startswith('#'):
            w = line[1:].split()
            if w and w[0] == 'Time':
                names = w
            continue
        if line.strip():
            rows.append(dict(zip(names, [float(x) for x in line.split()])))
    return rows


def pp_file(case, what, name):
    path = os.path.join(case, 'postProcessing', 'lagrangian',
                        'kinematicCloud', what, '0', name)
    if not os.path.isfile(path):
        sys.exit('compareTransient.py: missing %s' % path)
    return path


def mass_difference(name, a, b, key=('mass_kg', 'massStdErr_kg', 'low95_kg',
                                     'high95_kg', 'stuck')):
    """Verdict on b - a of two (mass, SE, low95, high95, stuck) records."""
    m, se, lo, hi, n = key
    d = b[m] - a[m]
    s = math.hypot(a[se], b[se])
    if a[n] == 0 and b[n] == 0:
        return ('%s: no snow in either run (95 %% upper bounds %.3g and '
                '%.3g kg): no difference can be shown; significant no'
                % (name, a[hi], b[hi]))
    if a[n] == 0 or b[n] == 0:
        zero, other = (a, b) if a[n] == 0 else (b, a)
        sig = other[lo] > zero[hi]
        return ('%s: difference %.3g kg; snow in one run only (its 95 %% '
                'interval [%.3g, %.3g] kg, the other run\'s upper bound %.3g'
                ' kg): significant %s' % (name, d, other[lo], other[hi],
                                          zero[hi], 'yes' if sig else 'no'))
    z = d/s if s > 0 else float('inf')
    return ('%s: difference %.4g +- %.3g kg (SE), 95 %% interval [%.4g, '
            '%.4g] kg, z = %.2f: significant %s'
            % (name, d, s, d - Z975*s, d + Z975*s, z,
               'yes' if abs(z) > Z975 else 'no'))


# --- regions of the body ----------------------------------------------------

def region(c):
    """Region of a deposit face from its centre (x from the nose, z up,
    half model y >= 0; body 0.05 <= z <= 0.338, half width 0.1945, base at
    x = 1.044, slant from x = 0.8428)."""
    x, y, z = c
    if z < 0.0495:
        return 'stilts'
    if x > 1.035:
        return 'base'
    if z < 0.06:
        return 'underbody front' if x < 0.522 else 'underbody rear'
    if y > 0.185:
        return 'side'
    if x > 0.84 and z > 0.235:
        return 'slant'
    if z > 0.33:
        return 'roof'
    if x < 0.12:
        return 'front'
    return 'other'


REGIONS = ['front', 'roof', 'side', 'underbody front', 'underbody rear',
           'slant', 'base', 'stilts', 'other']


def window_counts(case, period, nWindows, field):
    """Per region, the increments of field over the windows 2..K+1."""
    times = vtk_times(case)
    ends = [k*period for k in range(1, nWindows + 2)]
    snaps = []
    for te in ends:
        best = min(times, key=lambda tp: abs(tp[0] - te))
        if abs(best[0] - te) > 1e-6:
            sys.exit('compareTransient.py: no VTK map at t = %g in %s'
                     % (te, case))
        snaps.append(best[1])
    totals = []
    for path in snaps:
        centres, data = read_vtk(path)
        tot = {r: 0.0 for r in REGIONS}
        for c, v in zip(centres, data[field]):
            tot[region(c)] += v
        totals.append(tot)
    return {r: [totals[k + 1][r] - totals[k][r] for k in range(nWindows)]
            for r in REGIONS}


def mean_se(x):
    n = len(x)
    m = sum(x)/n
    s2 = sum((v - m)**2 for v in x)/(n - 1) if n > 1 else 0.0
    return m, math.sqrt(s2/n), n


def welch(a, b):
    """Total over the windows (sum) of each, the difference b - a, its SE,
    t and the Welch degrees of freedom."""
    ma, sa, na = mean_se(a)
    mb, sb, nb = mean_se(b)
    Ta, Tb = ma*na, mb*nb
    SEa, SEb = sa*na, sb*nb
    se = math.sqrt(SEa**2 + SEb**2)
    d = Tb - Ta
    if se == 0:
        return Ta, SEa, Tb, SEb, d, 0.0, (float('inf') if d else 0.0), 0
    num = se**4
    den = (SEa**4/(na - 1) if SEa else 0) + (SEb**4/(nb - 1) if SEb else 0)
    dof = int(num/den) if den > 0 else na + nb - 2
    return Ta, SEa, Tb, SEb, d, se, d/se, dof


# --- the flow record --------------------------------------------------------

def flow_record(flow, t0):
    lines = []
    fc = None
    for root, _, files in os.walk(os.path.join(flow, 'postProcessing',
                                               'forceCoeffs')):
        for f in files:
            if f.startswith('coefficient') or f.startswith('forceCoeffs'):
                fc = os.path.join(root, f)
    if fc:
        names, rows = series(fc, 'Cd')
        iCd = names.index('Cd') if names and 'Cd' in names else 2
        cd = [r[iCd] for r in rows if r[0] >= t0 - 1e-12]
        if cd:
            m = sum(cd)/len(cd)
            sd = math.sqrt(sum((v - m)**2 for v in cd)/max(len(cd) - 1, 1))
            lines.append('Cd of the body over the record (t >= %g s, %d '
                         'steps): mean %.4f, sd %.4f, min %.4f, max %.4f'
                         % (t0, len(cd), m, sd, min(cd), max(cd)))
    pr = None
    for root, _, files in os.walk(os.path.join(flow, 'postProcessing',
                                               'probes')):
        for f in files:
            if f == 'U':
                pr = os.path.join(root, f)
    if pr:
        _, rows = series(pr, None)
        rows = [r for r in rows if r[0] >= t0 - 1e-12]
        t = [r[0] for r in rows]
        nProbe = (len(rows[0]) - 1)//3
        lines.append('Near-wake probes (U, %d steps from %g s): mean, rms of'
                     ' the fluctuation, drift (mean of the second half -'
                     ' mean of the first half), seam (last - first value:'
                     ' the jump where the cycled record restarts), period'
                     ' from the mean up-crossings (at least 2 cycles)'
                     % (len(t), t0))
        for p in range(nProbe):
            ux = [r[1 + 3*p] for r in rows]
            uz = [r[3 + 3*p] for r in rows]
            for name, s in (('Ux', ux), ('Uz', uz)):
                m = sum(s)/len(s)
                rms = math.sqrt(sum((v - m)**2 for v in s)/len(s))
                h = len(s)//2
                drift = sum(s[h:])/(len(s) - h) - sum(s[:h])/h
                seam = s[-1] - s[0]
                ups = [t[i] for i in range(1, len(s))
                       if s[i - 1] < m <= s[i]]
                if len(ups) >= 3:
                    T = (ups[-1] - ups[0])/(len(ups) - 1)
                    per = ('period %.4f s (%d cycles), St_sqrtA %.3f, '
                           'St_H %.3f' % (T, len(ups) - 1,
                                          SQRT_A/(T*U_INF), H/(T*U_INF)))
                else:
                    per = 'no period resolved (%d up-crossings)' % len(ups)
                lines.append('    probe %d %s: mean %7.3f m/s, rms %6.3f m/s,'
                             ' drift %7.3f m/s, seam %7.3f m/s, %s'
                             % (p, name, m, rms, drift, seam, per))
    return lines


# --- main -------------------------------------------------------------------

def main(argv):
    period, nWindows, mode, flow = None, None, '?', 'transient-flow'
    args = []
    i = 0
    while i < len(argv):
        if argv[i] == '-period':
            period = float(argv[i + 1]); i += 2
        elif argv[i] == '-windows':
            nWindows = int(argv[i + 1]); i += 2
        elif argv[i] == '-mode':
            mode = argv[i + 1]; i += 2
        elif argv[i] == '-flow':
            flow = argv[i + 1]; i += 2
        else:
            args.append(argv[i]); i += 1
    if period is None or nWindows is None or len(args) != 2:
        sys.exit('usage: compareTransient.py -period P -windows K '
                 '[-mode M] [-flow DIR] FROZEN REPLAY')
    frozen, replay = args

    out = []
    out.append('# Transient stage (%s mode): self-contamination, frozen '
               'steady flow (%s) vs the replayed transient flow (%s)'
               % (mode, frozen, replay))
    out.append('# %d windows of one flow period (%g s) after a first window '
               'of spin-up; exposure %g s' % (nWindows, period,
                                             (nWindows + 1)*period))
    if os.path.isdir(flow):
        out.append('')
        out.append('## The transient flow record (%s)' % flow)
        recStart = float(re.search(r'timeRange\s*\(\s*(\S+)',
                                   open(os.path.join(replay, 'constant',
                                                     'flowSnapshots'))
                                   .read()).group(1))
        out.extend(flow_record(flow, recStart))

    # Sensors
    out.append('')
    out.append('## Sensors at the end (deposited mass after the exposure with'
               ' its standard error and 95 % interval from the parcel '
               'statistics; difference transient - frozen)')
    out.append('%-11s %-8s %12s %11s %25s %8s %6s %9s' % (
        'sensor', 'run', 'mass [kg]', 'SE [kg]', '95 % interval [kg]',
        'impacts', 'stuck', 'drive [s]'))
    sf, sr = sensor_rows(frozen), sensor_rows(replay)
    rear = [n for n in ('rearCamera', 'rearWindow') if n in sf]
    verdicts = []
    for name in rear + sorted(n for n in sf if n not in rear):
        rows = []
        for run, s in (('frozen', sf), ('replay', sr)):
            r = s[name][-1]
            rows.append(r)
            out.append('%-11s %-8s %12.4g %11.4g [%11.4g, %11.4g] %8d %6d '
                       '%9.4g' % (name, run, r['mass_kg'], r['massStdErr_kg'],
                                  r['low95_kg'], r['high95_kg'], r['impacts'],
                                  r['stuck'], r['drivingTime_s']))
        verdicts.append(mass_difference(name, rows[0], rows[1]))
    out.extend(['    ' + v for v in verdicts])

    # Patches: deposited mass with the statistics columns
    out.append('')
    out.append('## Patches at the end (deposited mass with its standard '
               'error and 95 % interval; difference transient - frozen)')
    out.append('%-11s %-8s %12s %11s %25s %8s %6s' % (
        'patch', 'run', 'mass [kg]', 'SE [kg]', '95 % interval [kg]',
        'impacts', 'stuck'))
    last = {}
    for run, case in (('frozen', frozen), ('replay', replay)):
        last[run], _ = last_row(pp_file(case, 'patchInteractionModel',
                                        'snowInteraction.dat'))
    verdicts = []
    for patch in ('body', 'stilts'):
        recs = []
        for run in ('frozen', 'replay'):
            r = last[run]
            rec = {'mass_kg': r[patch + '_massDeposited'],
                   'massStdErr_kg': r[patch + '_massDepositedStdErr'],
                   'low95_kg': r[patch + '_massDepositedLow95'],
                   'high95_kg': r[patch + '_massDepositedHigh95'],
                   'impacts': r.get(patch + '_nImpact', float('nan')),
                   'stuck': r.get(patch + '_nStick', float('nan'))}
            recs.append(rec)
            out.append('%-11s %-8s %12.4g %11.4g [%11.4g, %11.4g] %8d %6d'
                       % (patch, run, rec['mass_kg'], rec['massStdErr_kg'],
                          rec['low95_kg'], rec['high95_kg'], rec['impacts'],
                          rec['stuck']))
        verdicts.append(mass_difference(patch, recs[0], recs[1]))
    out.extend(['    ' + v for v in verdicts])

    # Mass balance
    out.append('')
    out.append('## Mass balance (injected + initial + extrapolated = airborne'
               ' + deposited + escaped + melted) [kg]')
    for run, case in (('frozen', frozen), ('replay', replay)):
        rows = table(pp_file(case, 'snowMassBalance', 'snowMassBalance.dat'))
        r = rows[-1]
        lhs = r['massInjected'] + r['massInitial'] + r['massExtrapolated']
        rhs = (r['massAirborne'] + r['massDeposited'] + r['massEscaped']
               + r['massMelted'])
        out.append('%-8s in %.6g = out %.6g (airborne %.4g, deposited %.4g,'
                   ' escaped %.4g, melted %.4g); largest relative error of '
                   'a step %.3g' % (run, lhs, rhs, r['massAirborne'],
                                    r['massDeposited'], r['massEscaped'],
                                    r['massMelted'],
                                    max(abs(x['massBalanceError'])
                                        for x in rows)))

    # Impact map by region
    for field, what in (('snowImpacts', 'impacts'),
                        ('snowStuck', 'stuck parcels')):
        out.append('')
        out.append('## Body and stilts, %s by region over the %d windows '
                   '(total +- batch-means SE; difference transient - frozen,'
                   ' Welch t)' % (what, nWindows))
        out.append('%-16s %18s %18s %18s %21s %7s %s' % (
            'region', 'frozen', 'transient', 'difference',
            '95 % interval', 't', 'significant (5 %)'))
        a = window_counts(frozen, period, nWindows, field)
        b = window_counts(replay, period, nWindows, field)
        for r in REGIONS:
            Ta, SEa, Tb, SEb, d, se, t, dof = welch(a[r], b[r])
            if Ta == 0 and Tb == 0:
                continue
            sig = abs(t) > t975(dof) if se > 0 else d != 0
            q = t975(dof) if se > 0 else 0.0
            out.append('%-16s %9.0f +- %5.0f %9.0f +- %5.0f %9.0f +- %5.0f '
                       '[%8.0f, %8.0f] %7.2f %s'
                       % (r, Ta, SEa, Tb, SEb, d, se, d - q*se, d + q*se, t,
                          ('yes' if sig else 'no')
                          + ' (|t| > %.2f, %d dof)' % (q, dof)))
    print('\n'.join(out))


if __name__ == '__main__':
    main(sys.argv[1:])
