#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Script
#     tests/cases/weightedStatistics/power.py
#
# Description
#     A measurement, not a test: how often check.py's decision rejects the
#     real outputs with the standard errors as reported and scaled by 1.3
#     and 1/1.3, from a pool of more runs than the test makes.  Random
#     subsets of R runs per family (without replacement within a subset;
#     subsets overlap, so the fractions are estimates with correlated
#     draws) and, separately, the disjoint subsets:
#         WEIGHTED_STATISTICS_RUNS=40 ./Alltest    # a pool of 40 + 40 runs
#         power.py run [R [DRAWS]]                 # default R 6, DRAWS 2000
#     Also the pooled Q/nu over the whole pool, with each run's own SE and
#     with the face's mean SE (the decision's).
#------------------------------------------------------------------------------
import math
import random
import sys

import check as c

SCALES = (1.0, 1.3, 1/1.3)


def main():
    rundir = sys.argv[1]
    R = int(sys.argv[2]) if len(sys.argv) > 2 else 6
    draws = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
    rng = random.Random(12345)
    pool = {}
    for fam in c.FAMILIES:
        cases = c.runs(rundir, fam)
        E = c.expected_deposits(cases[0])[0]
        pool[fam] = (E, [c.read_run(x) for x in cases])
        data = pool[fam][1]
        for own in (False, True):
            z = c.z_values(data, E, 1.0, own=own)
            print('%s: pool of %d runs, Q/nu = %.4f (nu = %d; %s SE), mean z'
                  ' %+.4f (sd %.4f)'
                  % (fam, len(data), sum(x*x for x in z)/len(z), len(z),
                     "each run's own" if own else "the face's mean",
                     sum(z)/len(z), 1/math.sqrt(len(z))))
            print('    fraction of the face deposits with |z| <= 1.96 (the'
                  ' normal 95 %% interval M +- 1.96 SE contains E_f): %.4f'
                  % (sum(1 for x in z if abs(x) <= 1.96)/len(z)))

    # Information: coverage of the documented 95 % interval
    # (docs/physics.md, "Confidence interval for the expected deposit":
    # n_eff < 1000, so the gamma interval, the upper end with one more
    # parcel of max(x_max, m0)) for every face deposit of the pool
    def gamma_ppf(p, a):
        lo, hi = 0.0, a + 12*math.sqrt(a) + 12
        for _ in range(60):
            mid = 0.5*(lo + hi)
            if c.gamma_p(a, mid) < p:
                lo = mid
            else:
                hi = mid
        return 0.5*(lo + hi)

    for fam in c.FAMILIES:
        E, data = pool[fam]
        m0 = c.expected_deposits(c.runs(rundir, fam)[0])[3]
        inside = below = above = n = 0
        for r in data:
            for f, Ef in enumerate(E):
                M, S2, x = r['M'][f], r['S2'][f], r['xmax'][f]
                lo = S2/M*gamma_ppf(0.025, M*M/S2)
                w = max(x, m0)
                M1, S21 = M + w, S2 + w*w
                hi = S21/M1*gamma_ppf(0.975, M1*M1/S21)
                n += 1
                if Ef < lo:
                    below += 1
                elif Ef > hi:
                    above += 1
                else:
                    inside += 1
        print('%s: the documented 95 %% (gamma) interval of a face deposit'
              ' contains E_f for %.4f of %d (E_f below it %.4f, above'
              ' %.4f)' % (fam, inside/n, n, below/n, above/n))

    def rejections(subsets):
        rej = {(fam, k): 0 for fam in c.FAMILIES + ('either',)
               for k in SCALES}
        for sub in subsets:
            for k in SCALES:
                failed = False
                for fam in c.FAMILIES:
                    E, data = pool[fam]
                    ok = c.decide(c.z_values([data[i] for i in sub[fam]],
                                             E, k))['passed']
                    if not ok:
                        rej[(fam, k)] += 1
                        failed = True
                if failed:
                    rej[('either', k)] += 1
        return rej

    n = min(len(pool[f][1]) for f in c.FAMILIES)
    random_subsets = [{f: rng.sample(range(len(pool[f][1])), R)
                       for f in c.FAMILIES} for _ in range(draws)]
    disjoint = [{f: list(range(i*R, (i + 1)*R)) for f in c.FAMILIES}
                for i in range(n//R)]
    for name, subs in (('random subsets', random_subsets),
                       ('disjoint subsets', disjoint)):
        rej = rejections(subs)
        print('%s of %d runs per family (%d): fraction rejected' %
              (name, R, len(subs)))
        for fam in c.FAMILIES + ('either',):
            print('    %-9s SE x1: %.4f   x1.3: %.4f   x1/1.3: %.4f'
                  % (fam, *(rej[(fam, k)]/len(subs) for k in SCALES)))


if __name__ == '__main__':
    main()
