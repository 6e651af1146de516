#!/usr/bin/env python3
# snowFoam test impactStatistics | GPL-3.0-or-later (see LICENSE)
#
# check.py expected RUN      the snowImpactStats output of RUN against the
#                            impacts it was set up with (impacts.json of
#                            setupInjections.py): every parcel hits the
#                            stick wall once at its injected velocity, so
#                            per class the impacts, the summed weight
#                            (nParticle x rho pi d^3/6, or nParticle, or 1),
#                            the weighted mean and rms of V_n and V_t, the
#                            standard errors and the histograms follow from
#                            the list alone (to 1e-9); the time series has
#                            none before the first hits at 0.2 s, the first
#                            group until 0.5 s, all after
# check.py same REF RUN      RUN (a restart, a parallel run) ends with the
#                            same sums and histograms as REF (to 1e-12)
import json
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

PP = 'postProcessing/lagrangian/kinematicCloud/impactStats'
COLS = ('n', 'W', 'meanVn', 'rmsVn', 'meanVnSE', 'meanVt', 'rmsVt',
        'meanVtSE')


def series(run):
    """The time series, the runs of a restarted case joined in time"""
    d = os.path.join(run, PP)
    out = {}
    for start in sorted((t for t in os.listdir(d)
                         if os.path.exists(os.path.join(d, t,
                                                        'impactStats.dat'))),
                        key=float):
        ts = sr.time_series(os.path.join(d, start, 'impactStats.dat'))
        for k, v in ts.items():
            out.setdefault(k, []).extend(v)
    return out


def histograms(run, time):
    rows = {}
    for line in open(os.path.join(run, PP, time, 'histograms.dat')):
        if line.startswith('#') or not line.strip():
            continue
        slot, comp, lo, hi, n, w, f = line.split()
        rows[(slot, comp, float(lo), float(hi))] = (float(n), float(w),
                                                    float(f))
    return rows


def expected(setup):
    D, rho = setup['D'], setup['rho']
    out = {}
    for c in range(len(D)):
        imp = [i for i in setup['impacts'] if i[2] == c]

        def w(i):
            m = i[3]*rho*math.pi*D[c]**3/6
            return {'mass': m, 'particles': i[3], 'parcels': 1.0}[
                setup['weight']]

        W = sum(w(i) for i in imp)
        res = {'n': len(imp), 'W': W}
        for name, k in (('Vn', 0), ('Vt', 1)):
            v = [(abs(i[k]), w(i)) for i in imp]
            mean = sum(x*wi for x, wi in v)/W
            res['mean' + name] = mean
            res['rms' + name] = math.sqrt(sum(x*x*wi for x, wi in v)/W)
            res['mean' + name + 'SE'] = math.sqrt(
                sum(wi*wi*(x - mean)**2 for x, wi in v))/W
        hist = {}
        for comp, edges, k in (('normal', setup['normal'], 0),
                               ('tangential', setup['tangential'], 1)):
            bins = [(-math.inf, edges[0])] + list(zip(edges[:-1], edges[1:])) \
                + [(edges[-1], math.inf)]
            for lo, hi in bins:
                sel = [w(i) for i in imp if lo <= abs(i[k]) < hi]
                hist[(comp, lo, hi)] = (len(sel), sum(sel), sum(sel)/W)
        res['hist'] = hist
        out['wall_d%d' % c] = res
    return out


def close(a, b, tol):
    return abs(a - b) <= tol*max(abs(a), abs(b), 1e-300)


failures = []
mode = sys.argv[1]
if mode == 'expected':
    run = sys.argv[2]
    setup = json.load(open(os.path.join(run, 'impacts.json')))
    exp = expected(setup)
    ts = series(run)
    for slot, e in exp.items():
        for c in COLS:
            got = ts[slot + '_' + c][-1]
            sr.check(close(got, e[c], 1e-9),
                     '%s %s = %.10g, expected %.10g (from the injected'
                     ' velocities, weight %s)' % (slot, c, got, e[c],
                                                  setup['weight']), failures)
        h = histograms(run, '0.55')
        for (comp, lo, hi), (n, w, f) in sorted(e['hist'].items()):
            got = h.get((slot, comp, lo, hi))
            sr.check(got is not None and got[0] == n and close(got[1], w, 1e-9)
                     and close(got[2], f, 1e-9),
                     '%s %s bin [%g, %g): n %s weight %s, expected %d %.6g'
                     % (slot, comp, lo, hi, got and got[0], got and got[1],
                        n, w), failures)
        sr.check(sum(1 for k in h if k[0] == slot) == len(e['hist']),
                 '%s: %d histogram rows' % (slot, len(e['hist'])), failures)
        # In time: none before the hits at 0.2 s, the first group after
        # them, everything after 0.5 s (a hit is booked in the step that
        # ends at its time or, injected in that step, the one before)
        first = sum(1 for i in setup['impacts']
                    if 'wall_d%d' % i[2] == slot and i[4] < 0.3)
        bad = [t for t, n in zip(ts['Time'], ts[slot + '_n'])
               if not ((t < 0.185 and n == 0)
                       or (0.185 <= t <= 0.205 and 0 <= n <= first)
                       or (0.205 < t < 0.485 and n == first)
                       or (0.485 <= t <= 0.505 and first <= n <= e['n'])
                       or (t > 0.505 and n == e['n']))]
        sr.check(not bad and len(ts['Time']) >= 50,
                 '%s: impacts in time 0 / %d / %d around 0.2 and 0.5 s'
                 ' (%d of %d steps differ)'
                 % (slot, first, e['n'], len(bad), len(ts['Time'])), failures)
elif mode == 'same':
    ref, run = sys.argv[2], sys.argv[3]
    a, b = series(ref), series(run)
    for k in a:
        if k == 'Time':
            continue
        sr.check(close(a[k][-1], b[k][-1], 1e-12),
                 '%s: %s %.12g = %.12g' % (run, k, b[k][-1], a[k][-1]),
                 failures)
    sr.check(abs(a['Time'][-1] - b['Time'][-1]) < 1e-9 and
             len(a['Time']) == len(b['Time']),
             '%s: the series ends at %g with %d steps (reference %d)'
             % (run, b['Time'][-1], len(b['Time']), len(a['Time'])), failures)
    ha, hb = histograms(ref, '0.55'), histograms(run, '0.55')
    sr.check(ha.keys() == hb.keys() and all(
        ha[k][0] == hb[k][0] and close(ha[k][1], hb[k][1], 1e-12)
        for k in ha), '%s: the %d histogram rows equal the reference'
        % (run, len(ha)), failures)
else:
    sys.exit('check.py: mode expected or same, not ' + mode)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
