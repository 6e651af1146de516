#!/usr/bin/env python3
# snowFoam test replicas | GPL-3.0-or-later (see LICENSE)
# Usage: check.py FEEDBACK CONTROL [CONE] (the -dir of bin/snowReplicas
# runs: snow on snow on, off, and a coneInjection case with -reseedCloud).
# The design and the bands: Alltest's header.
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'lib'))
from snowResults import check, patch_values, sensor_rows, time_series  # noqa

fbDir, ctlDir = sys.argv[1], sys.argv[2]
failures = []

# Student's t_{nu, 0.975}: A&S table 26.10 (not the tool's own function)
T975 = {1: 12.7062, 2: 4.30265, 3: 3.18245, 4: 2.77645, 5: 2.57058,
        6: 2.44691, 7: 2.36462, 8: 2.30600, 9: 2.26216, 10: 2.22814,
        11: 2.20099, 15: 2.13145}
Z975 = 1.959963984540054
# The band of the mean per-face variance ratio without feedback, and the
# least ratio that counts as "the replica interval is wider" (Alltest)
BAND = (0.75, 1.33)


def close(a, b, rel=1e-9, absTol=0.0):
    return abs(a - b) <= rel*max(abs(a), abs(b)) + absTol


def replicaDirs(d):
    ds = [x for x in os.listdir(d) if re.match(r'^replica\d+$', x)]
    return [os.path.join(d, x) for x in
            sorted(ds, key=lambda x: int(x[len('replica'):]))]


def latestTime(case):
    ts = []
    for x in os.listdir(case):
        try:
            if float(x) > 0:
                ts.append(x)
        except ValueError:
            pass
    return max(ts, key=float)


def readDat(d):
    use, rows = None, {}
    for line in open(os.path.join(d, 'replicas.dat')):
        if line.startswith('# use:'):
            use = line[len('# use:'):].strip()
        elif line.startswith('# kind'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            v = line.split()
            r = dict(zip(names, v))
            rows[(r['kind'], r['name'])] = {
                k: (float(x) if k not in ('kind', 'name') else x)
                for k, x in r.items()}
    return use, rows


def checkSet(d, label):
    """The combined numbers against the replicas' own outputs; returns the
    per-face variance ratios and the 'use' line"""
    dirs = replicaDirs(d)
    R = len(dirs)
    use, rows = readDat(d)
    print('\n%s: %d replicas in %s; use: %s' % (label, R, d, use))
    t = T975.get(R - 1)
    check(t is not None, '%s: R - 1 = %d in the t table' % (label, R - 1),
          failures)
    # Seeds: every replica its own (values.dat against the injector)
    seeds = []
    for r in dirs:
        text = open(os.path.join(r, 'constant',
                                 'kinematicCloudProperties')).read()
        seeds.append(int(re.search(r'\bseed\s+(\d+);', text).group(1)))
    check(len(set(seeds)) == R, '%s: %d distinct seeds %s' % (label, R,
                                                             seeds), failures)
    # Sensors and the plate patch, from each replica's own files
    # (masses, standard errors, w_M: the largest contribution one parcel
    # can make, each replica's own)
    own = {}
    for s in ('plateAll', 'plateCorner'):
        last = [sensor_rows(r, s)[-1] for r in dirs]
        own[('sensor', s)] = ([x['mass_kg'] for x in last],
                              [x['massStdErr_kg'] for x in last],
                              [x['largestContribution_kg'] for x in last])
    for p in ('plate',):
        ser = [time_series(os.path.join(
            r, 'postProcessing', 'lagrangian', 'kinematicCloud',
            'patchInteractionModel', '0', 'snowInteraction.dat'))
            for r in dirs]
        own[('patch', p)] = ([x[p + '_massDeposited'][-1] for x in ser],
                             [x[p + '_massDepositedStdErr'][-1] for x in ser],
                             [x['largestContribution'][-1] for x in ser])
    for key, (M, SE, WM) in own.items():
        check(key in rows, '%s: %s %s in replicas.dat' % ((label,) + key),
              failures)
        if key not in rows:
            continue
        row = rows[key]
        m = sum(M)/R
        s2 = sum((x - m)**2 for x in M)/(R - 1)
        seR = math.sqrt(s2/R)
        seP = math.sqrt(sum(x*x for x in SE))/R
        ratio = s2/(sum(x*x for x in SE)/R)
        # The upper ends: one unseen parcel of w_M moves the mean by
        # a = w_M/R (snowStatistics.hpp's normal branch, for the mean)
        a = max(WM)/R
        hiR = m + a + (t or 0)*math.sqrt(seR*seR + a*a)
        hiP = m + a + Z975*math.sqrt(seP*seP + a*a)
        ok = (len(set(M)) == R and close(row['mean_kg'], m)
              and close(row['replicaStdErr_kg'], seR)
              and close(row['parcelStdErr_kg'], seP)
              and close(row['varianceRatio'], ratio, 1e-5)
              and t is not None
              and close(row['replicaLow_kg'], m - t*seR, 0, 1e-5*seR)
              and close(row['replicaHigh_kg'], hiR, 0, 1e-5*seR)
              and close(row['parcelLow_kg'], m - Z975*seP, 0, 1e-9*seP)
              and close(row['parcelHigh_kg'], hiP, 0, 1e-9*seP)
              and close(row['largestContribution_kg'], max(WM), 1e-5)
              and row['tailDominated'] == int(a > t*seR or a > Z975*seP)
              and a > 0
              and row['dof'] == R - 1)
        check(ok, '%s: %s %s: mean %.5g kg, replica SE %.4g kg, t_%d'
              ' interval [%.5g, %.5g] kg, parcel SE %.4g kg, upper end %.5g'
              ' kg with w_M/R = %.4g kg, s2/SE2 %.3f: as recomputed from the'
              ' %d replicas\' own outputs' % (
                  label, key[0], key[1], m, seR, R - 1, m - (t or 0)*seR,
                  hiR, seP, hiP, a, ratio, R), failures)
    # Per face: the combined fields against the replicas' snowMass and
    # snowMassSqr fields
    time = latestTime(dirs[0])
    mass = [patch_values(r, latestTime(r), 'kinematicCloud:snowMass',
                         'plate') for r in dirs]
    sqr = [patch_values(r, latestTime(r), 'kinematicCloud:snowMassSqr',
                        'plate') for r in dirs]
    fdir = os.path.join(d, 'faces')
    cm = patch_values(fdir, time, 'kinematicCloud:snowMassReplicaMean',
                      'plate')
    cr = patch_values(fdir, time, 'kinematicCloud:snowMassReplicaStdErr',
                      'plate')
    cp = patch_values(fdir, time, 'kinematicCloud:snowMassParcelStdErr',
                      'plate')
    nf = len(mass[0])
    bad, ratios = 0, []
    for f in range(nf):
        M = [x[f] for x in mass]
        m = sum(M)/R
        seR = math.sqrt(sum((x - m)**2 for x in M)/(R - 1)/R)
        seP = math.sqrt(sum(x[f] for x in sqr))/R
        if not (close(cm[f], m, 1e-9, 1e-30) and close(cr[f], seR, 1e-9,
                                                       1e-30)
                and close(cp[f], seP, 1e-9, 1e-30)):
            bad += 1
        if seP > 0:
            ratios.append(seR**2/seP**2)
    check(nf == 64 and len(cm) == nf and bad == 0,
          '%s: per face (%d plate faces): mean, replica SE and parcel SE'
          ' fields as recomputed from the replicas\' snowMass and'
          ' snowMassSqr (%d differ)' % (label, nf, bad), failures)
    rbar = sum(ratios)/len(ratios) if ratios else float('nan')
    print('%s: per-face variance ratio s2/SE2: mean %.3f over %d faces'
          ' (min %.2f, max %.2f); replica/parcel half-width, mean over the'
          ' faces %.3f' % (label, rbar, len(ratios), min(ratios),
                           max(ratios), sum(math.sqrt(x)*(t or 0)/Z975
                                             for x in ratios)/len(ratios)))
    return use, rbar, R


useF, rF, RF = checkSet(fbDir, 'feedback')
useC, rC, RC = checkSet(ctlDir, 'control')
print()
check(useF is not None and useF.startswith('replica') and 'snowOnSnow' in useF,
      'feedback: the tool says use the replica interval, naming snowOnSnow'
      ' (%s)' % useF, failures)
check(useC is not None and useC.startswith('parcel'),
      'control (snow on snow off): the tool says the parcel statistics hold'
      ' (%s)' % useC, failures)
check(BAND[0] <= rC <= BAND[1],
      'control: the mean per-face variance ratio %.3f is in [%.2f, %.2f]'
      ' (independent parcels: the replica scatter matches the parcel'
      ' statistics)' % (rC, BAND[0], BAND[1]), failures)
check(rF > BAND[1],
      'feedback: the mean per-face variance ratio %.3f > %.2f (snow on snow:'
      ' the replica interval is wider than the parcel one, by %.2fx in'
      ' standard error)' % (rF, BAND[1], math.sqrt(rF)), failures)

# The coneInjection case with -reseedCloud: independent replicas, and
# the idle reseeding injector injects nothing
if len(sys.argv) > 3:
    coneDirs = replicaDirs(sys.argv[3])
    impacts = [sensor_rows(r, 'plateAll')[-1]['impacts'] for r in coneDirs]
    injected = [time_series(os.path.join(
        r, 'postProcessing', 'lagrangian', 'kinematicCloud',
        'snowMassBalance', '0', 'snowMassBalance.dat'))['massInjected'][-1]
        for r in coneDirs]
    check(len(coneDirs) == 3 and len(set(impacts)) == 3,
          'coneInjection with -reseedCloud: %d replicas, plate impacts %s'
          ' (all different: the cloud generator is reseeded)'
          % (len(coneDirs), [int(x) for x in impacts]), failures)
    check(all(close(m, 1e-4, 1e-6) for m in injected),
          'coneInjection with -reseedCloud: injected %s kg = the cone\'s'
          ' massTotal 1e-4 kg (the idle injector adds nothing)'
          % ['%.6g' % m for m in injected], failures)

if failures:
    print('\n%d check(s) FAILED' % len(failures))
    sys.exit(1)
print('\nAll checks passed')
