#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Script
#     summarise.py RUN...
#
# Description
#     The answer of the snow stage (Allrun.snow), from the sensor series
#     snow-<run>/postProcessing/snowSensors/0/<sensor>.dat (standard
#     library only):
#     - every sensor's deposit after the exposure with its 95 % interval
#       (from the parcel statistics, docs/physics.md), the stuck parcels and
#       the relative half-width; a sensor no parcel stuck to gets the 95 %
#       upper bound instead of a bare 0;
#     - the deposit-physics on/off differences of each scenario and the
#       multi-shot half-shot check, each with its 95 % interval (normal, the
#       two runs independent) and whether it is significant; where both
#       runs have replicas (snow-<run>/replicas, bin/snowReplicas), the
#       difference of the replica means with Welch's interval instead;
#     - per scenario the near-wall dispersion (snowCRW) against the stock
#       one (the -stock run): body, stilts, base and sensor deposits, the
#       impacts and the mean impact speeds (snowImpactStats), each with its
#       95 % interval, the difference new - stock with its interval and z,
#       and whether it is significant;
#     - results/sensorMass.png: deposit vs driving time with the 95 % band,
#       per run, for the sensors that collect snow (gnuplot).
#     Printed to standard output (Allrun.snow writes results/summary.txt).
#------------------------------------------------------------------------------
import math
import os
import subprocess
import sys

Z95 = 1.959963984540054


def series(run, sensor):
    path = os.path.join('snow-' + run, 'postProcessing', 'snowSensors', '0',
                        sensor + '.dat')
    names, rows = None, []
    for line in open(path):
        if line.startswith('# Time'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            rows.append(dict(zip(names, [float(x) for x in line.split()])))
    return rows


def sensors(run):
    d = os.path.join('snow-' + run, 'postProcessing', 'snowSensors', '0')
    return sorted(f[:-4] for f in os.listdir(d) if f.endswith('.dat'))


def fmt(x):
    return '%.3g' % x


# The replica statistics (bin/snowReplicaStats.py of snowFoam: from the
# environment, or this tutorial's place in the source tree)
sys.path.insert(0, os.path.join(
    os.environ.get('SNOWFOAM_PROJECT') or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'bin'))
import snowReplicaStats as rs                   # noqa: E402


def replicas(run):
    """The replica set of a run (bin/snowReplicas in snow-<run>/replicas):
    (use line, {(kind, name): row}), or None"""
    path = os.path.join('snow-' + run, 'replicas', 'replicas.dat')
    if not os.path.isfile(path):
        return None
    use, rows, names = '', {}, None
    for line in open(path):
        if line.startswith('# use:'):
            use = line[6:].strip()
        elif line.startswith('# kind'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            r = dict(zip(names, line.split()))
            rows[(r['kind'], r['name'])] = r
    return use, rows


runs = sys.argv[1:]
last = {r: {s: series(r, s)[-1] for s in sensors(r)} for r in runs}

print('Snow on the sensors of the Ahmed body at 90 km/h, 261 K')
for r in runs:
    drive = next(iter(last[r].values()))['drivingTime_s']
    print('\n== %s: %s s (%.1f min) of driving' % (r, fmt(drive), drive/60))
    print('  %-12s %-11s %-25s %-8s %-9s %s' % (
        'sensor', 'mass [kg]', '95 % interval [kg]', 'stuck', '+-rel',
        'mass/area [kg/m2]'))
    for s, v in last[r].items():
        if v['stuck'] > 0:
            iv = '[%s, %s]' % (fmt(v['low95_kg']), fmt(v['high95_kg']))
            rel = '%.0f %%' % (50*(v['high95_kg'] - v['low95_kg'])
                               / v['mass_kg'])
        else:
            iv = '< %s (none stuck)' % fmt(v['high95_kg'])
            rel = '-'
        print('  %-12s %-11s %-25s %-8d %-9s %s' % (
            s, fmt(v['mass_kg']), iv, v['stuck'], rel,
            fmt(v['massPerArea_kgm2'])))
    rep = replicas(r)
    if rep is not None:
        print('  replicas (snow-%s/replicas, use: %s):' % (
            r, rep[0].split(' ')[0]))
        for (kind, n), v in sorted(rep[1].items()):
            if kind == 'sensor' and v['emptyReplicas'] == v['R']:
                print('  %-12s mean of %s: < %s kg (95 %% upper bound: no'
                      ' parcel stuck in any replica)' % (
                          n, v['R'], fmt(float(v['emptyBound_kg']))))
            elif kind == 'sensor':
                print('  %-12s mean of %s: %s kg, 95 %% [%s, %s] kg (t); parcel'
                      ' statistics [%s, %s] kg%s' % (
                          n, v['R'], fmt(float(v['mean_kg'])),
                          fmt(float(v['replicaLow_kg'])),
                          fmt(float(v['replicaHigh_kg'])),
                          fmt(float(v['parcelLow_kg'])),
                          fmt(float(v['parcelHigh_kg'])),
                          ' (tail: one unseen parcel of w_M = %s kg would'
                          ' move the mean by more than its interval; the'
                          ' upper ends include it)' % fmt(float(
                              v['largestContribution_kg']))
                          if v.get('tailDominated') == '1' else ''))


def patches(run):
    """The last row of the per-patch totals (snowInteraction.dat)"""
    path = os.path.join('snow-' + run, 'postProcessing', 'lagrangian',
                        'kinematicCloud', 'patchInteractionModel', '0',
                        'snowInteraction.dat')
    names, row = None, None
    for line in open(path):
        if line.startswith('# Time'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            row = line
    return dict(zip(names, [float(x) for x in row.split()]))


def replicaValues(run):
    """Every replica's own deposit (snow-<run>/replicas/values.dat):
    {(kind, name): {replica: (seed, mass_kg)}}, or {}"""
    path = os.path.join('snow-' + run, 'replicas', 'values.dat')
    values = {}
    if os.path.isfile(path):
        for line in open(path):
            w = line.split()
            if len(w) >= 5 and not line.startswith('#'):
                values.setdefault((w[0], w[1]), {})[int(w[2])] = (
                    int(w[3]), float(w[4]))
    return values


def pairedValues(va, vb):
    """The two runs' replica deposits in replica order when replica k of
    both ran with the same seed (common random numbers), else None"""
    if not va or sorted(va) != sorted(vb):
        return None
    if any(va[k][0] != vb[k][0] for k in va):
        return None
    return ([va[k][1] for k in sorted(va)], [vb[k][1] for k in sorted(vb)])


def normalDifference(d, se, shiftLow, shiftHigh):
    """A difference d of two single runs with the normal interval
    d -+ z SE, widened by one unseen parcel of w_M of either run
    (rs.withTail): shiftLow the w_M of the run d subtracts, shiftHigh of
    the one it adds"""
    return rs.withTail(dict(diff=d, stdErr=se, t=Z95), shiftLow, shiftHigh)


def tailShift(row):
    """w_M/R of a replicas.dat row: what one unseen parcel of the largest
    possible contribution moves the mean by (0 for files without it)"""
    w = float(row.get('largestContribution_kg', 'nan'))
    return w/float(row['R']) if math.isfinite(w) else 0.0


def compareReplicas(a, b, what):
    """The difference of the replica means of runs a and b with Welch's
    interval (docs/physics.md, "Which interval to use"); False if either
    run has no replicas"""
    ra, rb = replicas(a), replicas(b)
    if ra is None or rb is None:
        return False
    print('\n== %s: %s minus %s (replica means; paired 95 %% intervals'
          ' where both ran the same seeds, else Welch)' % (what, b, a))
    print('  interval to use: %s: %s; %s: %s' % (a, ra[0].split(' ')[0],
                                                  b, rb[0].split(' ')[0]))
    valuesA, valuesB = replicaValues(a), replicaValues(b)
    for key in sorted(set(ra[1]) & set(rb[1])):
        va, vb = ra[1][key], rb[1][key]
        label = key[1] + (' (patch)' if key[0] == 'patch' else '')
        ma, mb = float(va['mean_kg']), float(vb['mean_kg'])
        if ma == 0 and mb == 0:
            print('  %-18s no parcel stuck in any replica of either run'
                  % label)
            continue
        # One unseen parcel of w_M in either run moves the difference by
        # w_M/R: both ends include it (rs.withTail)
        sa, sb = tailShift(va), tailShift(vb)
        w = rs.withTail(
            rs.welch((ma, float(va['replicaStdErr_kg']), int(va['dof'])),
                     (mb, float(vb['replicaStdErr_kg']), int(vb['dof']))),
            sa, sb)
        pv = pairedValues(valuesA.get(key), valuesB.get(key))
        if pv is not None:
            # The same seeds in both runs: the paired difference (common
            # random numbers) is the one to use; Welch's beside it
            pr = rs.withTail(rs.paired(pv[0], pv[1]), sa, sb)
            print('  %-18s %s kg (%s -> %s kg, R = %s, paired seeds), 95 %%'
                  ' [%s, %s] kg (t, nu %d, p %.2g): %s; independent-runs'
                  ' (Welch) [%s, %s] kg; variance gain of the pairing %s'
                  % (label, fmt(pr['diff']), fmt(ma), fmt(mb), va['R'],
                     fmt(pr['low']), fmt(pr['high']), pr['dof'], pr['p'],
                     'significant' if pr['significant']
                     else 'not significant',
                     fmt(w['low']), fmt(w['high']),
                     '%.3g' % pr['gain'] if math.isfinite(pr['gain'])
                     else 'inf (identical differences)'))
            continue
        print('  %-18s %s kg (%s -> %s kg, R = %s, %s), 95 %% [%s, %s] kg'
              ' (nu %.1f, p %.2g): %s' % (
                  label, fmt(w['diff']), fmt(ma), fmt(mb), va['R'], vb['R'],
                  fmt(w['low']), fmt(w['high']), w['dof'], w['p'],
                  'significant' if w['significant'] else 'not significant'))
    return True


def compare(a, b, what):
    if a not in last or b not in last:
        return
    if compareReplicas(a, b, what):
        return
    print('\n== %s: %s minus %s' % (what, b, a))
    pa, pb = patches(a), patches(b)
    for p in ('body', 'stilts'):
        ma, mb = pa[p + '_massDeposited'], pb[p + '_massDeposited']
        if ma == 0 and mb == 0:
            print('  %-12s no parcel stuck in either run' % (p + ' (patch)'))
            continue
        d = mb - ma
        se = math.hypot(pa[p + '_massDepositedStdErr'],
                        pb[p + '_massDepositedStdErr'])
        r = normalDifference(d, se, pa.get('largestContribution', 0.0),
                             pb.get('largestContribution', 0.0))
        print('  %-12s %s kg (%s -> %s kg), 95 %% [%s, %s] kg: %s' % (
            p + ' (patch)', fmt(d), fmt(ma), fmt(mb), fmt(r['low']),
            fmt(r['high']),
            'significant' if r['significant'] else 'not significant'))
    for s in last[a]:
        va, vb = last[a][s], last[b][s]
        if va['stuck'] == 0 and vb['stuck'] == 0:
            print('  %-12s no parcel stuck in either run' % s)
            continue
        d = vb['mass_kg'] - va['mass_kg']
        se = math.hypot(va['massStdErr_kg'], vb['massStdErr_kg'])
        r = normalDifference(d, se, va.get('largestContribution_kg', 0.0),
                             vb.get('largestContribution_kg', 0.0))
        print('  %-12s %s kg, 95 %% [%s, %s] kg: %s' % (
            s, fmt(d), fmt(r['low']), fmt(r['high']),
            'significant' if r['significant'] else 'not significant'))


for sc in ('self', 'thirdParty'):
    compare(sc, sc + '-depositPhysics', 'Deposit physics on vs off')
compare('thirdParty-depositPhysics', 'thirdParty-depositPhysics-halfShot',
        'Multi-shot convergence: half the shot length')
for sc in ('self', 'thirdParty'):
    compare(sc, sc + '-agglomerate',
            'Agglomerates (50 um grains, BAM1) vs single grains')


def impact_stats(run):
    """The last row of the impact-speed series (snowImpactStats), or None"""
    d = os.path.join('snow-' + run, 'postProcessing', 'lagrangian',
                     'kinematicCloud', 'impactStats', '0', 'impactStats.dat')
    if not os.path.exists(d):
        return None
    names, row = None, None
    for line in open(d):
        if line.startswith('# Time'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            row = line
    return dict(zip(names, [float(x) for x in row.split()])) if row else None


def est(m, lo, hi, stuck):
    """An estimate with its 95 % interval, or the upper bound if nothing
    stuck"""
    if stuck == 0:
        return '< %s (none stuck)' % fmt(hi)
    return '%s [%s, %s]' % (fmt(m), fmt(lo), fmt(hi))


def diff_line(label, a, sea, b, seb, unit, ta, tb, note='', wa=0.0, wb=0.0):
    """new (a, text ta) and stock (b, text tb), the difference new - stock
    with its 95 % interval (normal, the runs independent: different seeds)
    and z; wa, wb: the largest contribution w_M one parcel can make to a
    deposit of each run (one unseen parcel widens the end it would move;
    0 for counts and speeds)"""
    d = a - b
    se = math.hypot(sea, seb)
    z = d/se if se > 0 else float('nan')
    r = normalDifference(d, se, wb, wa)
    sig = se > 0 and r['significant']
    print('  %-16s new %s, stock %s %s; new - stock %s, 95 %% [%s, %s],'
          ' z = %s: %s%s' % (
              label, ta, tb, unit, fmt(d), fmt(r['low']), fmt(r['high']),
              '%.2f' % z if se > 0 else '-',
              'significant' if sig else 'not significant', note))


def dispersion(sc):
    """The near-wall CRW (run sc) against the stock model (sc-stock)"""
    new, stock = sc, sc + '-stock'
    if new not in last or stock not in last:
        return
    print('\n== Dispersion, %s: near-wall CRW (snowCRW, %s) vs stock'
          ' stochasticDispersionRAS (%s)' % (sc, new, stock))
    print('  (deposits [kg] with their 95 % intervals, or the 95 % upper'
          ' bound if none stuck; the difference new - stock with its 95 %'
          ' interval and z = d/SE from the standard errors)')
    pn, ps = patches(new), patches(stock)
    for p in ('body', 'stilts'):
        k = p + '_massDeposited'
        if pn[p + '_nStick'] == 0 and ps[p + '_nStick'] == 0:
            print('  %-16s no parcel stuck in either run (95 %% upper bounds'
                  ' %s and %s kg)' % (p + ' (patch)', fmt(pn[k + 'High95']),
                                      fmt(ps[k + 'High95'])))
            continue
        diff_line(p + ' (patch)', pn[k], pn[k + 'StdErr'], ps[k],
                  ps[k + 'StdErr'], 'kg',
                  est(pn[k], pn[k + 'Low95'], pn[k + 'High95'],
                      pn[p + '_nStick']),
                  est(ps[k], ps[k + 'Low95'], ps[k + 'High95'],
                      ps[p + '_nStick']),
                  '' if pn[p + '_nStick'] > 0 and ps[p + '_nStick'] > 0 else
                  ' (none stuck in one run: the normal interval of the'
                  ' difference understates; compare the upper bound)',
                  pn.get('largestContribution', 0.0),
                  ps.get('largestContribution', 0.0))
    for s in last[new]:
        vn, vs = last[new][s], last[stock][s]
        if vn['stuck'] == 0 and vs['stuck'] == 0:
            print('  %-16s no parcel stuck in either run (95 %% upper bounds'
                  ' %s and %s kg)' % (s, fmt(vn['high95_kg']),
                                      fmt(vs['high95_kg'])))
            continue
        diff_line(s, vn['mass_kg'], vn['massStdErr_kg'], vs['mass_kg'],
                  vs['massStdErr_kg'], 'kg',
                  est(vn['mass_kg'], vn['low95_kg'], vn['high95_kg'],
                      vn['stuck']),
                  est(vs['mass_kg'], vs['low95_kg'], vs['high95_kg'],
                      vs['stuck']),
                  '' if vn['stuck'] > 0 and vs['stuck'] > 0 else
                  ' (none stuck in one run: the normal interval of the'
                  ' difference understates; compare the upper bound)',
                  vn.get('largestContribution_kg', 0.0),
                  vs.get('largestContribution_kg', 0.0))
    # Impacts: counts, standard error sqrt(n) (Poisson; a parcel that
    # rebounds may hit again, so this is approximate)
    counts = [(p + ' impacts', pn[p + '_nImpact'], ps[p + '_nImpact'])
              for p in ('body', 'stilts')]
    counts += [(s + ' impacts', last[new][s]['impacts'],
                last[stock][s]['impacts']) for s in last[new]]
    for label, a, b in counts:
        if a == 0 and b == 0:
            print('  %-16s no impact in either run' % label)
            continue
        diff_line(label, a, math.sqrt(a), b, math.sqrt(b), '',
                  '%d [%s, %s]' % (a, fmt(a - Z95*math.sqrt(a)),
                                   fmt(a + Z95*math.sqrt(a))),
                  '%d [%s, %s]' % (b, fmt(b - Z95*math.sqrt(b)),
                                   fmt(b + Z95*math.sqrt(b))),
                  ' (Poisson SE)')
    # The impact speeds the wall model decides on (snowImpactStats,
    # mass-weighted means with their standard errors)
    sn, ss = impact_stats(new), impact_stats(stock)
    if sn and ss:
        for p in ('body', 'stilts'):
            for c, what in (('Vn', 'normal'), ('Vt', 'tangential')):
                if sn[p + '_W'] > 0 and ss[p + '_W'] > 0:
                    a, b = sn[p + '_mean' + c], ss[p + '_mean' + c]
                    sea = sn[p + '_mean' + c + 'SE']
                    seb = ss[p + '_mean' + c + 'SE']
                    diff_line('%s mean V_%s' % (p, c[1]), a, sea, b, seb,
                              'm/s',
                              '%s [%s, %s]' % (fmt(a), fmt(a - Z95*sea),
                                               fmt(a + Z95*sea)),
                              '%s [%s, %s]' % (fmt(b), fmt(b - Z95*seb),
                                               fmt(b + Z95*seb)),
                              ' (%s impact speed, mass-weighted; rms new %s,'
                              ' stock %s)' % (what, fmt(sn[p + '_rms' + c]),
                                              fmt(ss[p + '_rms' + c])))


for sc in ('self', 'thirdParty'):
    dispersion(sc)


def heated(a, b, sensor):
    """The heated sensor of run b against the unheated one of run a"""
    if a not in last or b not in last or sensor not in last[b]:
        return
    va, vb = last[a][sensor], last[b][sensor]
    if 'heatPower_W' not in vb:
        print('\n== %s: no heated wall (no melt columns)' % b)
        return
    print('\n== Heated %s (%s) against the unheated cover (%s)' % (
        sensor, b, a))
    if va['stuck'] > 0:
        print('  unheated: snow %s kg, 95 %% [%s, %s] kg (%d parcels stuck)'
              % (fmt(va['mass_kg']), fmt(va['low95_kg']),
                 fmt(va['high95_kg']), va['stuck']))
    else:
        print('  unheated: snow < %s kg (none stuck)' % fmt(va['high95_kg']))
    if vb['stuck'] > 0:
        print('  heated:   snow %s kg, 95 %% [%s, %s] kg (%d parcels stuck)'
              % (fmt(vb['mass_kg']), fmt(vb['low95_kg']),
                 fmt(vb['high95_kg']), vb['stuck']))
    else:
        print('  heated:   snow < %s kg (none stuck: the cover stays clear)'
              % fmt(vb['high95_kg']))
    if vb['melted_kg'] > 0:
        print('  melt water %s kg, 95 %% [%s, %s] kg' % (
            fmt(vb['melted_kg']), fmt(vb['meltedLow95_kg']),
            fmt(vb['meltedHigh95_kg'])))
        print('  heater power to melt the snow that arrives: %s W, 95 %% '
              '[%s, %s] W (%s W/m2 over the cover), mean over %s s of '
              'driving' % (fmt(vb['heatPower_W']), fmt(vb['heatPowerLow95_W']),
                           fmt(vb['heatPowerHigh95_W']),
                           fmt(vb['heatFlux_Wm2']), fmt(vb['drivingTime_s'])))
    else:
        print('  no grain melted: heater power < %s W (95 %% upper bound)'
              % fmt(vb['heatPowerHigh95_W']))
    # The melt water is the snow the unheated cover would have collected
    # plus the grains that would have bounced off it: at least as large
    d = vb['melted_kg'] - va['mass_kg']
    se = math.hypot(vb['meltedStdErr_kg'], va['massStdErr_kg'])
    r = normalDifference(d, se, va.get('largestContribution_kg', 0.0),
                         vb.get('largestContribution_kg', 0.0))
    print('  melt water minus the unheated deposit: %s kg, 95 %% [%s, %s] kg'
          ' (%s; the heated cover melts the grains that would bounce too)'
          % (fmt(d), fmt(r['low']), fmt(r['high']),
             'significant' if r['significant'] else 'not significant'))


heated('thirdParty', 'thirdParty-heatedRadar', 'frontRadar')
print('\nIntervals: 95 % from the parcel contributions (docs/physics.md,'
      ' "Statistical uncertainty of deposits"); differences assume'
      ' independent runs (different seeds; runs sharing the cloud\'s random'
      ' stream make this conservative).  Where the runs have replicas'
      ' (snow-<run>/replicas/replicas.txt: R runs with other seeds), the'
      ' differences are those of the replica means with Welch\'s interval:'
      ' under snow on snow and removal the parcel intervals are too narrow'
      ' (docs/physics.md, "Which interval to use").')

# The plot: deposit vs driving time, 95 % band, sensors with snow
plots = []
colour = 1
for r in runs:
    for s, v in last[r].items():
        if v['stuck'] == 0:
            continue
        f = os.path.join('snow-' + r, 'postProcessing', 'snowSensors', '0',
                         s + '.dat')
        plots.append("'%s' u 11:9:10 w filledcurves fs transparent solid 0.2"
                     " lc %d notitle" % (f, colour))
        plots.append("'%s' u 11:2 w l lw 2 lc %d t '%s (%s)'"
                     % (f, colour, s, r))
        colour += 1
if plots:
    try:
        subprocess.run(['gnuplot', '-e',
                        "set terminal pngcairo size 1100,700;"
                        " set output 'results/sensorMass.png'; set grid;"
                        " set key top left; set xlabel 'driving time [s]';"
                        " set ylabel 'deposited mass [kg]'; set yrange [0:*];"
                        " set title 'Snow on the sensors (bands: 95 %"
                        " intervals)'; plot " + ', '.join(plots)],
                       check=True, stderr=subprocess.DEVNULL)
    except (OSError, subprocess.CalledProcessError) as err:
        print('summarise.py: no plot (%s)' % err, file=sys.stderr)
