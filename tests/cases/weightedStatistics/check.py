#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Script
#     tests/cases/weightedStatistics/check.py
#
# Description
#     The decision of the weightedStatistics test (the derivation of the
#     thresholds is in ./Alltest's header):
#         check.py [--se-scale K] RUNDIR
#     RUNDIR holds the finished runs weighted-<seed> and plain-<seed>.
#     For every plate face f of every run r, with M_rf (snowMass) and
#     S^2_rf (snowMassSqr) as the run reports them, the face's mean
#     reported variance SE_f^2 = mean_r S^2_rf and the exact expected
#     deposit E_f (no forces: each parcel hits the plate where it was
#     injected, at U0, and sticks by the physics core's regime map):
#         z_rf = (M_rf - E_f)/(K SE_f),   Q = sum z_rf^2  ~  chi2(nu),
#     nu = faces x runs.  A family passes if chi2_0.0015(nu) <= Q <=
#     chi2_0.9985(nu) and |sum z|/sqrt(nu) <= z_0.999 = 3.09 (no bias).  --se-scale K (default 1, or the environment
#     variable SNOW_SE_SCALE) multiplies every reported standard error: with
#     K = 1.3 or 1/1.3 the check must fail (the test seen failing).
#     The functions are also used by power.py (rejection rates on subsets).
#------------------------------------------------------------------------------
import glob
import math
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'lib'))
import snowResults as sr                                        # noqa: E402

CLOUD = 'kinematicCloud'
ALPHA = 0.003           # chi2 rule, per family (weighted, plain), two-sided
ALPHA_MEAN = 0.002      # mean-z rule, per family, two-sided
FAMILIES = ('weighted', 'plain')


# ------------------------------------------------------------ chi-square ---

def gamma_p(a, x):
    """Regularised lower incomplete gamma P(a, x): the series A&S 6.5.29
    for x < a + 1, else Legendre's continued fraction A&S 6.5.31 (modified
    Lentz), as snowPhysics/snowStatistics.cpp."""
    if x <= 0:
        return 0.0
    lead = math.exp(-x + a*math.log(x) - math.lgamma(a))
    if x < a + 1:
        term = total = 1.0/a
        ap = a
        while abs(term) > 1e-17*abs(total):
            ap += 1
            term *= x/ap
            total += term
        return total*lead
    tiny = 1e-300
    b = x + 1 - a
    c, d = 1/tiny, 1/b
    h = d
    i = 0
    while True:
        i += 1
        an = -i*(i - a)
        b += 2
        d = an*d + b
        d = tiny if abs(d) < tiny else d
        c = b + an/c
        c = tiny if abs(c) < tiny else c
        d = 1/d
        h *= d*c
        if abs(d*c - 1) < 1e-16 or i > 100000:
            break
    return 1 - lead*h


def chi2_cdf(x, nu):
    return gamma_p(nu/2.0, x/2.0)


def chi2_ppf(p, nu):
    """Quantile of chi2(nu) by bisection (A&S table 26.8: chi2_0.975(2) =
    7.37776, chi2_0.95(100) = 124.342; checked in main())."""
    lo, hi = 0.0, nu + 60*math.sqrt(2.0*nu) + 100
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if chi2_cdf(mid, nu) < p:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def thresholds(nu, alpha=ALPHA):
    return chi2_ppf(alpha/2, nu), chi2_ppf(1 - alpha/2, nu)


def power(nu, k, alpha=ALPHA):
    """Probability that the chi2 decision rejects standard errors reported
    k times too large (k > 1: Q = chi2/k^2) or 1/k too small (Q = k^2
    chi2), the z-values being otherwise exact standard normals."""
    lo, hi = thresholds(nu, alpha)
    return chi2_cdf(k*k*lo, nu) + 1 - chi2_cdf(k*k*hi, nu)


# ----------------------------------------------------------------- input ---

def entry(text, key):
    m = re.search(r'\b%s\s+([^;]+);' % re.escape(key), text)
    if not m:
        raise KeyError(key)
    return m.group(1).strip()


def vector(s):
    return tuple(float(x) for x in s.strip('() ').split())


def case_parameters(case):
    """The injector's entries (constant/injection) and the wall model's."""
    inj = open(os.path.join(case, 'constant', 'injection')).read()
    cloud = open(os.path.join(case, 'constant',
                              'kinematicCloudProperties')).read()
    rect = inj[inj.index('rectangle'):]
    rect = rect[rect.index('{'):rect.index('}')]
    rr = inj[inj.index('RosinRammlerDistribution'):]
    rr = rr[rr.index('{'):rr.index('}')]
    plate = re.search(r'plate\s*\{([^}]*)\}', cloud).group(1)
    return {
        'massFlux': float(entry(inj, 'massFlux')),
        'duration': float(entry(inj, 'duration')),
        'parcelsPerSecond': float(entry(inj, 'parcelsPerSecond')),
        'U0': vector(entry(inj, 'U0')),
        'origin': vector(entry(rect, 'origin')),
        'edge1': vector(entry(rect, 'edge1')),
        'edge2': vector(entry(rect, 'edge2')),
        'RR': {k: float(entry(rr, k)) for k in ('minValue', 'maxValue',
                                                 'd', 'n')},
        'T': float(entry(cloud, 'T')),
        'material': entry(plate, 'material'),
        'rho': float(entry(cloud, 'rho0')),
    }


def sticks(R, par, speed):
    """The physics core's decision (snowRegimeMap, the code the wall model
    uses) for a grain of radius R [m] hitting the plate normally."""
    rows = sr.regime_map(['-R', '%.17g' % R, '-T', '%.17g' % par['T'],
                          '-rho', '%.17g' % par['rho'],
                          '-material', par['material'],
                          '-speeds', '(%.17g)' % speed])
    return rows[0]['regime'] == 'stick'


def stick_intervals(par, speed, nScan=60):
    """The diameters [m] of the size range that stick at this speed, as a
    list of intervals: a scan at nScan log-spaced diameters, each change of
    the decision refined by bisection to 1e-10 relative."""
    lo, hi = par['RR']['minValue'], par['RR']['maxValue']
    ds = [lo*(hi/lo)**(i/(nScan - 1.0)) for i in range(nScan)]
    st = [sticks(d/2, par, speed) for d in ds]
    edges = []
    for i in range(nScan - 1):
        if st[i] != st[i + 1]:
            a, b = ds[i], ds[i + 1]
            while b - a > 1e-10*b:
                m = 0.5*(a + b)
                if sticks(m/2, par, speed) == st[i]:
                    a = m
                else:
                    b = m
            edges.append(0.5*(a + b))
    bounds = [lo] + edges + [hi]
    return [(bounds[i], bounds[i + 1]) for i in range(len(bounds) - 1)
            if st[0] == (i % 2 == 0)]


def rr_cdf(d, rr):
    """Mass cdf of OpenFOAM v1912's Rosin-Rammler (a Weibull shifted to
    minValue, truncated at maxValue; snowPhysics/snowSampling.hpp)."""
    K = 1 - math.exp(-((rr['maxValue'] - rr['minValue'])/rr['d'])**rr['n'])
    x = min(max(d, rr['minValue']), rr['maxValue']) - rr['minValue']
    return (1 - math.exp(-(x/rr['d'])**rr['n']))/K


def plate_faces(case):
    """[(ymin, ymax, zmin, zmax)] of the plate's faces, in patch order."""
    mesh = os.path.join(case, 'constant', 'polyMesh')
    points = sr.read_list(os.path.join(mesh, 'points'))
    faces = sr.read_list(os.path.join(mesh, 'faces'))
    bnd = open(os.path.join(mesh, 'boundary')).read()
    blk = re.search(r'\bplate\s*\{([^}]*)\}', bnd).group(1)
    n, start = int(entry(blk, 'nFaces')), int(entry(blk, 'startFace'))
    out = []
    for f in faces[start:start + n]:
        ys = [points[int(i)][1] for i in f]
        zs = [points[int(i)][2] for i in f]
        xs = [points[int(i)][0] for i in f]
        if max(xs) - min(xs) > 1e-9:
            raise ValueError('plate face not in a plane x = const')
        out.append((min(ys), max(ys), min(zs), max(zs)))
    return out


def expected_deposits(case, cache={}):
    """Exact expected deposit [kg] of each plate face: massFlux x duration
    x (area of the face inside the injection rectangle) x (mass fraction
    of the sizes that stick).  No forces act, so a parcel injected at
    (y, z) hits the plate at (y, z) at exactly U0; the importance weights
    are exact (docs/physics.md), so the weighted runs have the same
    expectation."""
    par = case_parameters(case)
    o, e1, e2 = par['origin'], par['edge1'], par['edge2']
    if abs(e1[0]) + abs(e1[2]) + abs(e2[0]) + abs(e2[1]) > 0 or \
            abs(par['U0'][1]) + abs(par['U0'][2]) > 0:
        raise ValueError('check.py needs an injection rectangle at x = const'
                         ' with edges along y and z, and U0 along x')
    key = (par['T'], par['rho'], par['material'], par['U0'][0],
           tuple(sorted(par['RR'].items())))
    # The intervals take some hundred snowRegimeMap runs: kept beside the
    # runs (RUNDIR/stickIntervals) for the next check of the same runs
    store = os.path.join(os.path.dirname(os.path.abspath(case)),
                         'stickIntervals')
    if repr(key) not in cache and os.path.exists(store):
        for line in open(store):
            k, v = line.split('|')
            cache[k] = [tuple(float(x) for x in ab.split()) for ab in
                        v.strip().split(',') if ab]
    if repr(key) not in cache:
        cache[repr(key)] = stick_intervals(par, par['U0'][0])
        with open(store, 'a') as f:
            f.write('%s|%s\n' % (repr(key), ','.join(
                '%.17g %.17g' % ab for ab in cache[repr(key)])))
    iv = cache[repr(key)]
    pStick = sum(rr_cdf(b, par['RR']) - rr_cdf(a, par['RR']) for a, b in iv)
    y0, y1 = o[1], o[1] + e1[1]
    z0, z1 = o[2], o[2] + e2[2]
    E = []
    for ya, yb, za, zb in plate_faces(case):
        overlap = max(0.0, min(yb, y1) - max(ya, y0)) * \
            max(0.0, min(zb, z1) - max(za, z0))
        E.append(par['massFlux']*par['duration']*overlap*pStick)
    m0 = par['massFlux']*e1[1]*e2[2]/par['parcelsPerSecond']
    return E, iv, pStick, m0


def latest_time(case):
    times = [d for d in os.listdir(case)
             if re.match(r'^[0-9.eE+-]+$', d) and float(d) > 0]
    return max(times, key=float)


def read_run(case):
    """Per plate face: mass, sum of squares, largest parcel, stuck count."""
    t = latest_time(case)
    get = lambda q: sr.patch_values(case, t, CLOUD + ':' + q, 'plate')
    M, S2, xmax, n = (get('snowMass'), get('snowMassSqr'),
                      get('snowMassMax'), get('snowStuck'))
    nf = len(plate_faces(case))
    M, S2, xmax, n = [v*nf if len(v) == 1 else v for v in (M, S2, xmax, n)]
    return {'M': M, 'S2': S2, 'xmax': xmax, 'n': n}


def runs(rundir, family):
    dirs = glob.glob(os.path.join(rundir, family + '-*'))
    return sorted(dirs, key=lambda d: int(d.rsplit('-', 1)[1]))


# ------------------------------------------------------------- statistic ---

def z_values(data, E, k=1.0, own=False):
    """z of every face of every run (data: list of read_run results), with
    the face's mean reported variance over the runs, k^2 mean_r S^2_rf
    (own: with the run's own k^2 S^2_rf instead); None where the variance
    is 0."""
    R = len(data)
    z = []
    for f, Ef in enumerate(E):
        var = k*k*sum(r['S2'][f] for r in data)/R
        for r in data:
            v = k*k*r['S2'][f] if own else var
            z.append((r['M'][f] - Ef)/math.sqrt(v) if v > 0 else None)
    return z


def decide(z):
    """The rule on the z-values: a dict with Q = sum z^2, nu, the chi2
    band [lo, hi], S = sum z/sqrt(nu) and its bound zc, chi2Ok, meanOk
    and passed (both)."""
    nu = len(z)
    zc = statistics.NormalDist().inv_cdf(1 - ALPHA_MEAN/2)
    if nu == 0 or any(x is None for x in z):
        nan = float('nan')
        return {'Q': nan, 'nu': nu, 'lo': nan, 'hi': nan, 'S': nan,
                'zc': zc, 'chi2Ok': False, 'meanOk': False, 'passed': False}
    Q = sum(x*x for x in z)
    S = sum(z)/math.sqrt(nu)
    lo, hi = thresholds(nu)
    d = {'Q': Q, 'nu': nu, 'lo': lo, 'hi': hi, 'S': S, 'zc': zc,
         'chi2Ok': lo <= Q <= hi, 'meanOk': abs(S) <= zc}
    d['passed'] = d['chi2Ok'] and d['meanOk']
    return d


# ------------------------------------------------------------------ main ---

def main():
    args = sys.argv[1:]
    k = float(os.environ.get('SNOW_SE_SCALE', '1'))
    if args[:1] == ['--se-scale']:
        k = float(args[1])
        args = args[2:]
    if len(args) != 1:
        sys.exit('Usage: check.py [--se-scale K] RUNDIR')
    rundir = args[0]
    failures = []

    def check(ok, message):
        sr.check(ok, message, failures)

    # The chi-square quantiles against A&S table 26.8
    check(abs(chi2_ppf(0.975, 2) - 7.37776) < 1e-4 and
          abs(chi2_ppf(0.95, 100) - 124.342) < 1e-3,
          'chi2 quantiles: chi2_0.975(2) = %.5f (7.37776), chi2_0.95(100) ='
          ' %.3f (124.342, A&S 26.8)' % (chi2_ppf(0.975, 2),
                                          chi2_ppf(0.95, 100)))
    if k != 1:
        print('NOTE   every reported standard error scaled by %.4g'
              ' (--se-scale / SNOW_SE_SCALE): the check must fail' % k)

    for family in FAMILIES:
        cases = runs(rundir, family)
        E, iv, pStick, m0 = expected_deposits(cases[0])
        data = [read_run(c) for c in cases]
        nf = len(E)
        print('== %s: %d runs x %d plate faces; sticking diameters %s um,'
              ' stuck mass fraction %.4f; expected deposit per face %.3e to'
              ' %.3e kg' % (family, len(cases), nf,
                            ', '.join('%.2f-%.2f' % (a*1e6, b*1e6)
                                      for a, b in iv),
                            pStick, min(E), max(E)))
        mbe = max(max(abs(x) for x in sr.interaction_series(c)
                          ['massBalanceError']) for c in cases)
        check(mbe <= 1e-10, '%s: mass balance closes at every step of every'
              ' run (largest relative error %.1e <= 1e-10)' % (family, mbe))
        nStuck = [min(r['n']) for r in data]
        check(min(nStuck) > 0,
              '%s: every face of every run has stuck parcels (fewest %d)'
              % (family, min(nStuck)))
        # What the family is: unequal parcel masses with a heavy tail
        # (weighted) or equal ones (plain), from the runs' own sums
        M = sum(sum(r['M']) for r in data)
        S2 = sum(sum(r['S2']) for r in data)
        n = sum(sum(r['n']) for r in data)
        nEffRatio = M*M/S2/n    # a run's n_eff/n on the plate
        xmax = max(max(r['xmax']) for r in data)
        meanx = M/n
        print('%s: %d stuck parcels a run, n_eff/n = %.3f, mean stuck parcel'
              ' %.3e kg, largest %.3e kg = %.1f mean = %.1f m0 (m0 = %.3e kg)'
              % (family, n/len(data), nEffRatio, meanx, xmax, xmax/meanx,
                 xmax/m0, m0))
        if family == 'weighted':
            check(nEffRatio < 0.5 and xmax > 10*meanx,
                  'weighted: unequal parcel masses (n_eff/n %.3f < 0.5) with'
                  ' a heavy tail (largest parcel %.1f > 10 x the mean)'
                  % (nEffRatio, xmax/meanx))
        else:
            check(nEffRatio > 0.95,
                  'plain: nearly equal parcel masses (n_eff/n %.3f > 0.95)'
                  % nEffRatio)

        z = z_values(data, E, k)
        d = decide(z)
        nu = d['nu']
        print('%s: power of the rule at this nu against SE x1.3: %.4f,'
              ' x1/1.3: %.4f' % (family, power(nu, 1.3), power(nu, 1/1.3)))
        # Information: each run's own SE instead of the face's mean one
        # (the intervals a user sees); and the mean of the other runs as
        # the reference instead of E_f: (M_r - mean of the others)^2
        # (R-1)/R has the expectation SE^2 (summed over the R runs of a
        # face, R/(R-1) chi2(R-1)), so Q/(faces x runs) should be about 1
        zo = z_values(data, E, k, own=True)
        if all(x is not None for x in zo):
            print('%s: with each run\'s own SE instead: Q/nu = %.3f'
                  % (family, sum(x*x for x in zo)/len(zo)))
        R = len(data)
        if R > 2:
            q2 = 0.0
            for f in range(nf):
                tot = sum(r['M'][f] for r in data)
                var = k*k*sum(r['S2'][f] for r in data)/R
                for r in data:
                    others = (tot - r['M'][f])/(R - 1)
                    q2 += (r['M'][f] - others)**2/var*(R - 1)/R
            print('%s: against the mean of the other runs instead of E_f:'
                  ' Q/(faces x runs) = %.3f (%d independent z-values)'
                  % (family, q2/(nf*R), nf*(R - 1)))
        # Unbiased weights: S = sum z/sqrt(nu) ~ N(0, 1)
        check(d['meanOk'], '%s: no bias: mean z %+.4f, |S| = |sum z|/sqrt(nu)'
              ' = %.2f <= z_%.4g = %.3f'
              % (family, d['S']/math.sqrt(max(nu, 1)), abs(d['S']),
                 1 - ALPHA_MEAN/2, d['zc']))
        check(d['chi2Ok'], '%s: Q = sum z^2 = %.1f (Q/nu = %.3f) over nu = %d'
              ' z-values in [chi2_%.4g, chi2_%.4g] = [%.1f, %.1f]'
              % (family, d['Q'], d['Q']/max(nu, 1), nu, ALPHA/2,
                 1 - ALPHA/2, d['lo'], d['hi']))

    print('%d checks failed' % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == '__main__':
    main()
