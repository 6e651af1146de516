#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Script
#     tests/cases/weightWindows/check.py
#
# Description
#     The decision of the weightWindows test (the case and the derivation
#     of the thresholds are in ./Alltest's header):
#         check.py RUNDIR
#     RUNDIR holds the finished runs plain-<seed> (no windows) and
#     windows-<seed> (the snowWeightWindows of constant/windows.orig).
#     The exact expected deposit E_f of each plate face and the reading of
#     the runs are those of tests/cases/weightedStatistics/check.py (the
#     same duct, injector and plate; no forces: each parcel hits the plate
#     where it was injected and sticks by the physics core's regime map).
#------------------------------------------------------------------------------
import importlib.util
import math
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', '..', 'lib'))
import snowResults as sr                                        # noqa: E402

_spec = importlib.util.spec_from_file_location(
    'weightedStatisticsCheck',
    os.path.join(here, '..', 'weightedStatistics', 'check.py'))
ws = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ws)

ALPHA_T = 0.001     # t test of each quadrant's mean, two-sided, per test
QUADRANTS = ('A', 'B', 'C', 'D')
# The mean number of parcels a parcel of the background becomes before it
# reaches the plate in each quadrant (constant/windows.orig): A split by
# 2.5, B kept with p = 0.4, C split by 2 and then by 5/2, D none
COUNT_FACTOR = {'A': 2.5, 'B': 0.4, 'C': 5.0, 'D': 1.0}
WEIGHT_FACTOR_BOUND = 1/0.4     # 1/min(I) of constant/windows.orig


# ------------------------------------------------------------ Student t ---

def t_cdf(t, nu, n=4000):
    """Student's t cdf (Simpson's rule on the density from 0 to |t|)."""
    c = math.exp(math.lgamma((nu + 1)/2.0) - math.lgamma(nu/2.0)) / \
        math.sqrt(nu*math.pi)
    f = lambda x: c*(1 + x*x/nu)**(-(nu + 1)/2.0)
    a = abs(t)
    h = a/n
    s = f(0) + f(a) + sum((4 if i % 2 else 2)*f(i*h) for i in range(1, n))
    half = s*h/3
    return 0.5 + half if t >= 0 else 0.5 - half


def t_ppf(p, nu):
    lo, hi = 0.0, 1000.0
    for _ in range(100):
        mid = 0.5*(lo + hi)
        if t_cdf(mid, nu) < p:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


# ----------------------------------------------------------------- input ---

def quadrant(face):
    ya, yb, za, zb = face
    yc, zc = 0.5*(ya + yb), 0.5*(za + zb)
    return {(True, True): 'A', (False, True): 'B', (True, False): 'C',
            (False, False): 'D'}[(yc < 0.2, zc < 0.2)]


def glob_one(case, pattern):
    import glob
    found = sorted(glob.glob(os.path.join(case, pattern)))
    if not found:
        raise FileNotFoundError(os.path.join(case, pattern))
    return found[0]


def window_totals(case):
    """copies, rouletted, removed, gained and removed mass of the windows
    (the summary line at the last write time), or None."""
    return window_totals_text(
        open(os.path.join(case, 'log.snowParcelFoam')).read())


def window_totals_text(log):
    m = re.findall(r'Weight windows of cloud \S+ \(\S+\): (\S+) copies made,'
                   r' (\S+) parcels rouletted, (\S+) removed; mass gained'
                   r' (\S+) kg, removed (\S+) kg', log)
    return [float(x) for x in m[-1]] if m else None


def mean_sd(x):
    m = sum(x)/len(x)
    return m, math.sqrt(sum((v - m)**2 for v in x)/(len(x) - 1))


# ------------------------------------------------------------------ main ---

def main():
    if len(sys.argv) != 2:
        sys.exit('Usage: check.py RUNDIR')
    rundir = sys.argv[1]
    failures = []

    def check(ok, message):
        sr.check(ok, message, failures)

    check(abs(t_ppf(0.975, 5) - 2.5706) < 2e-4 and
          abs(t_ppf(0.9995, 5) - 6.8688) < 2e-3,
          't quantiles: t_0.975(5) = %.4f (2.5706), t_0.9995(5) = %.4f'
          ' (6.8688)' % (t_ppf(0.975, 5), t_ppf(0.9995, 5)))

    fams = {}
    for family in ('plain', 'windows'):
        cases = ws.runs(rundir, family)
        check(len(cases) >= 3, '%s: %d runs (>= 3)' % (family, len(cases)))
        fams[family] = cases
    E, iv, pStick, m0 = ws.expected_deposits(fams['plain'][0])
    faces = ws.plate_faces(fams['plain'][0])
    quad = [quadrant(f) for f in faces]
    print('== %d plate faces; sticking diameters %s um, stuck mass fraction'
          ' %.4f; expected deposit per face %.4e kg; m0 = %.4e kg'
          % (len(E), ', '.join('%.2f-%.2f' % (a*1e6, b*1e6) for a, b in iv),
             pStick, max(E), m0))

    data = {}
    for family, cases in fams.items():
        data[family] = [ws.read_run(c) for c in cases]

        # The mass balance, every step of every run: the code's error and
        # the balance recomputed from the written terms
        worst = worstOwn = 0.0
        lastWindows = []
        for c in cases:
            ts = sr.interaction_series(c)
            worst = max(worst, max(abs(x) for x in ts['massBalanceError']))
            win = ts.get('massWindows', [0.0]*len(ts['Time']))
            for i in range(len(ts['Time'])):
                lhs = ts['massInjected'][i] + ts['massInitial'][i] + \
                    ts['massExtrapolated'][i] + win[i]
                rhs = ts['massAirborne'][i] + ts['massDeposited'][i] + \
                    ts['massEscaped'][i] + ts['massMelted'][i]
                worstOwn = max(worstOwn, abs(lhs - rhs)/max(lhs, 1e-300))
            lastWindows.append(win[-1])
        check(worst <= 1e-10 and worstOwn <= 1e-10,
              '%s: mass balance closes at every step of every run (largest'
              ' relative error %.1e as written, %.1e recomputed from the'
              ' terms, <= 1e-10)' % (family, worst, worstOwn))

        # w_M: the largest contribution covers a rouletted survivor, from
        # the first step on (before any survivor is seen)
        wM = [x for c in cases
              for x in sr.interaction_series(c)['largestContribution']]
        want = WEIGHT_FACTOR_BOUND if family == 'windows' else 1.0
        check(all(abs(w/(m0*want) - 1) < 1e-6 for w in wM),
              '%s: w_M = %.4g to %.4g m0 at every step of every run'
              ' (expected %.4g m0: the injector\'s largest parcel times the'
              ' largest weight factor of the windows, 1/min(I))'
              % (family, min(wM)/m0, max(wM)/m0, want))
        xmax = max(max(r['xmax']) for r in data[family])
        check(xmax <= max(wM)*(1 + 1e-9),
              '%s: the largest stuck parcel %.4g m0 <= w_M' % (family,
                                                               xmax/m0))

        if family == 'windows':
            tot = [window_totals(c) for c in cases]
            check(all(t is not None and t[0] > 0 and t[1] > 0 and t[2] > 0
                      for t in tot),
                  'windows: every run split and rouletted (copies %s,'
                  ' rouletted %s, removed %s)'
                  % tuple('/'.join('%d' % t[j] for t in tot) for j in
                          range(3)))
            net = [t[3] - t[4] for t in tot]
            check(all(abs(a - b) <= 1e-9*max(abs(b), 1e-300) + 1e-20
                      for a, b in zip(net, lastWindows)),
                  'windows: the balance\'s windows term is the windows\' own'
                  ' net (gained - removed), %s kg'
                  % ', '.join('%.3e' % x for x in net))

    # The mechanism: stuck parcels per quadrant against the plain runs
    for q in QUADRANTS:
        n = {fam: sum(sum(r['n'][f] for f in range(len(E)) if quad[f] == q)
                      for r in data[fam]) for fam in data}
        runsRatio = len(data['plain'])/len(data['windows'])
        ratio = n['windows']/n['plain']*runsRatio
        # counts: the plain one near Poisson; the windows one a sum of the
        # copies' counts (variance below the mean times the factor)
        sd = COUNT_FACTOR[q]*math.sqrt(1/n['plain'] + max(1, COUNT_FACTOR[q])
                                       / n['windows'])
        check(abs(ratio - COUNT_FACTOR[q]) <= 5*sd,
              'quadrant %s: %.3f x the stuck parcels of the plain runs'
              ' (expected %.2f +- 5 x %.3f)' % (q, ratio, COUNT_FACTOR[q], sd))

    # Unbiased, with and without windows: each quadrant's deposit against
    # its exact value, interval from the scatter of the runs (seeds)
    for family in ('plain', 'windows'):
        R = len(data[family])
        tc = t_ppf(1 - ALPHA_T/2, R - 1)
        for q in QUADRANTS:
            Eq = sum(E[f] for f in range(len(E)) if quad[f] == q)
            T = [sum(r['M'][f] for f in range(len(E)) if quad[f] == q)
                 for r in data[family]]
            m, s = mean_sd(T)
            t = (m - Eq)/(s/math.sqrt(R))
            h95 = t_ppf(0.975, R - 1)*s/math.sqrt(R)
            check(abs(t) <= tc,
                  '%s %s: deposit %.5e kg [%.5e, %.5e] (95 %%, %d seeds),'
                  ' exact %.5e kg; t = %+.2f, |t| <= t_%.4g(%d) = %.2f'
                  % (family, q, m, m - h95, m + h95, R, Eq, t,
                     1 - ALPHA_T/2, R - 1, tc))

    # The run on 2 ranks (A and C, the splits, on one; B, the roulette, on
    # the other): balance, the windows act, the plate's deposit
    par = os.path.join(rundir, 'windowsParallel-7')
    if os.path.isdir(par):
        ts = sr.interaction_series(par)
        worst = max(abs(x) for x in ts['massBalanceError'])
        check(worst <= 1e-10 and abs(ts['massWindows'][-1]) > 0,
              'windows on 2 ranks: mass balance closes at every step (largest'
              ' relative error %.1e <= 1e-10), windows term %.3e kg'
              % (worst, ts['massWindows'][-1]))
        log = open(glob_one(par, 'log.snowParcelFoam.parallel*')).read()
        tot = window_totals_text(log)
        check(tot is not None and tot[0] > 0 and tot[1] > 0,
              'windows on 2 ranks: copies %s (rank of A, C), rouletted %s'
              ' (both)'
              % ((tot[0], tot[1]) if tot else ('?', '?')))
        r = ws.read_run(par)
        Mp = sum(r['M'])
        Ts = [sum(x['M']) for x in data['windows']]
        m, s_ = mean_sd(Ts)
        check(abs(Mp - sum(E)) <= 4*s_,
              'windows on 2 ranks: plate deposit %.5e kg, exact %.5e kg'
              ' (|difference| %.2f sd of the serial windows runs <= 4)'
              % (Mp, sum(E), abs(Mp - sum(E))/s_))

    # The parcel-statistics intervals (S^2 of the deposit): right where no
    # copies are made (plain; windows B: roulette only, D: none); with
    # copies (A, C) S^2 counts the copies of one parcel as independent,
    # which on these straight tracks they are not: Q/nu printed only
    for family, qs, asserted in (('plain', 'ABCD', True),
                                 ('windows', 'BD', True),
                                 ('windows', 'AC', False)):
        idx = [f for f in range(len(E)) if quad[f] in qs]
        sub = [{k: [r[k][f] for f in idx] for k in ('M', 'S2')}
               for r in data[family]]
        z = ws.z_values(sub, [E[f] for f in idx])
        d = ws.decide(z)
        msg = ('%s %s: parcel-statistics z of %d faces x runs: Q/nu = %.3f,'
               ' band [%.3f, %.3f]; mean z %+.3f'
               % (family, '+'.join(qs), d['nu'], d['Q']/d['nu'],
                  d['lo']/d['nu'], d['hi']/d['nu'], d['S']/math.sqrt(d['nu'])))
        if asserted:
            check(d['passed'], msg)
        else:
            print('INFO   ' + msg + ' (split copies: S^2 too small, not'
                  ' checked)')

    print('%d checks failed' % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == '__main__':
    main()
