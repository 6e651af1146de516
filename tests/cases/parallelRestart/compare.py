#!/usr/bin/env python3
# snowFoam test parallelRestart | GPL-3.0-or-later (see LICENSE)
# Usage:
#   compare.py predict CASE TIME     final totals of CASE and the wall sums
#                                    of snowMassSqr and maxima of snowMassMax
#                                    = expected.txt (setupInjections.py,
#                                    physics core)
#   compare.py same CASEA CASEB TIME final totals and the deposit fields at
#                                    TIME of CASEA and CASEB agree
#   compare.py decomposition CASE TIME  processor0 has the left wall,
#                                    processor1 the right one, both with
#                                    stuck parcels
#   compare.py balance CASE...       massBalanceError <= 1e-10 in every row
#                                    of every time series of each CASE
# The time series of a case: postProcessing/lagrangian/kinematicCloud/
# patchInteractionModel/<startTime>/snowInteraction.dat, one per (re)start;
# its totals are since the start of the first run.
import glob
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'lib'))
import snowResults as sr

cloud = 'kinematicCloud'
snowPatches = ('left', 'right')
patches = ('left', 'right', 'top', 'sides')
counts = ('nImpact', 'nStick', 'nRebound', 'nEscape')
masses = ('massImpact', 'massStick', 'massRebound', 'massEscape')
fields = ('snowMass', 'snowMassSqr', 'snowMassMax', 'snowStuck',
          'snowImpacts', 'snowMeanImpactSpeed', 'snowMassPerArea')
failures = []


def series(case):
    """(start time, columns) of every time series of case, by start time."""
    files = glob.glob(os.path.join(case, 'postProcessing', 'lagrangian', cloud,
                                   'patchInteractionModel', '*',
                                   'snowInteraction.dat'))
    starts = [os.path.basename(os.path.dirname(f)) for f in files]
    out = [(float(t0), sr.interaction_series(case, t0, cloud))
           for t0 in starts]
    return sorted(out, key=lambda x: x[0])


def final(case, time):
    """Last row of the last time series; it must be at time."""
    s = series(case)
    if not s:
        raise SystemExit('FAILED no time series in ' + case)
    ts = s[-1][1]
    sr.check(abs(ts['Time'][-1] - float(time)) < 1e-9,
             '%s: time series ends at %g (expected %s)'
             % (case, ts['Time'][-1], time), failures)
    return {k: v[-1] for k, v in ts.items()}


NFACES = 4*2     # faces of each wall (system/blockMeshDict: 20 x 4 x 2 cells)


def wall_values(case, time, name, patch):
    """Face values of a deposit field on a wall; a uniform value (written
    when all faces agree) stands for all NFACES faces."""
    v = sr.patch_values(case, time, cloud + ':' + name, patch)
    return v*NFACES if len(v) == 1 else v


def close(a, b, rel):
    return abs(a - b) <= rel*max(abs(a), abs(b)) + 1e-300


mode = sys.argv[1]
if mode == 'predict':
    case, time = sys.argv[2:4]
    row = final(case, time)
    exp = dict((l.split()[0], float(l.split()[1]))
               for l in open(os.path.join(case, 'expected.txt')))
    for p in patches:
        for c in counts:
            k = p + '_' + c
            sr.check(row[k] == exp[k], '%s: %s = %d (predicted %d)'
                     % (case, k, row[k], exp[k]), failures)
        for c in masses:
            k = p + '_' + c
            sr.check(close(row[k], exp[k], 1e-9), '%s: %s = %.12e kg'
                     ' (predicted %.12e)' % (case, k, row[k], exp[k]),
                     failures)
    for p in snowPatches:
        sr.check(exp[p + '_nStick'] > 0 and exp[p + '_nRebound'] > 0,
                 '%s: parcels stick and rebound (both sides of V_s)' % p,
                 failures)
    # The deposit fields' variance estimate and largest parcel against the
    # prediction: over a wall's faces the squares sum to the sum of the
    # squared stuck parcel masses, and the largest face value is the
    # largest stuck parcel
    for p in snowPatches:
        sqr = wall_values(case, time, 'snowMassSqr', p)
        mx = wall_values(case, time, 'snowMassMax', p)
        k = p + '_massStickSqr'
        sr.check(len(sqr) == NFACES and close(sum(sqr), exp[k], 1e-9),
                 '%s: %s:snowMassSqr on %s sums to %.12e kg2 (predicted %.12e)'
                 % (case, cloud, p, sum(sqr), exp[k]), failures)
        k = p + '_massStickMax'
        sr.check(len(mx) == NFACES and close(max(mx), exp[k], 1e-9)
                 and min(mx) >= 0,
                 '%s: %s:snowMassMax on %s: largest %.12e kg (predicted %.12e)'
                 % (case, cloud, p, max(mx), exp[k]), failures)
    dep = sum(exp[p + '_massStick'] for p in patches)
    sr.check(close(row['massDeposited'], dep, 1e-9),
             '%s: massDeposited = %.12e kg (predicted %.12e)'
             % (case, row['massDeposited'], dep), failures)
elif mode == 'same':
    a, b, time = sys.argv[2:5]
    ra, rb = final(a, time), final(b, time)
    for p in patches:
        for c in counts:
            k = p + '_' + c
            sr.check(ra[k] == rb[k], '%s %s: %d = %d' % (time, k, ra[k], rb[k]),
                     failures)
        for c in masses:
            k = p + '_' + c
            sr.check(close(ra[k], rb[k], 1e-12), '%s %s: %.15e = %.15e kg'
                     % (time, k, ra[k], rb[k]), failures)
    for k in ('massInjected', 'massAirborne', 'massDeposited', 'massEscaped'):
        sr.check(close(ra[k], rb[k], 1e-12), '%s %s: %.15e = %.15e kg'
                 % (time, k, ra[k], rb[k]), failures)
    for f in fields:
        for p in snowPatches:
            fa = wall_values(a, time, f, p)
            fb = wall_values(b, time, f, p)
            bad = [i for i, (x, y) in enumerate(zip(fa, fb))
                   if not abs(x - y) <= 1e-12*max(abs(x), abs(y)) + 1e-30]
            sr.check(len(fa) == len(fb) == NFACES and not bad
                     and sum(fa) > 0,
                     '%s %s:%s on %s: %d of %d faces agree (sums %.12e,'
                     ' %.12e)' % (time, cloud, f, p, len(fa) - len(bad),
                                  len(fa), sum(fa), sum(fb)), failures)
elif mode == 'decomposition':
    case, time = sys.argv[2:4]
    for proc, mine, theirs in ((0, 'left', 'right'), (1, 'right', 'left')):
        d = os.path.join(case, 'processor%d' % proc)
        f = cloud + ':snowStuck'
        own = sr.patch_values(d, time, f, mine)
        other = sr.patch_values(d, time, f, theirs)
        sr.check(len(own) == 8 and sum(own) > 0 and len(other) == 0,
                 'processor%d: %d stuck on its %d %s faces, %d %s faces'
                 % (proc, sum(own), len(own), mine, len(other), theirs),
                 failures)
elif mode == 'balance':
    for case in sys.argv[2:]:
        s = series(case)
        n = sum(len(ts['Time']) for t0, ts in s)
        err = max(max(ts['massBalanceError']) for t0, ts in s) if s else 1
        sr.check(s and err <= 1e-10,
                 '%s: mass balance closes in all %d rows of %d time series'
                 ' (max error %.2e)' % (case, n, len(s), err), failures)
else:
    raise SystemExit('compare.py: unknown mode ' + mode)

if failures:
    print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
