#!/usr/bin/env python3
# -----------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#     This file is part of snowFoam, an add-on to OpenFOAM.
#
# Script
#     bench/snowStageReport.py BENCH WORK PART...
#
# Description
#     The report of bench/snowStage (which calls it): for each PART (fom,
#     speed, scaling, profile) the section <!-- snowStage-PART begin/end -->
#     of bench/RESULTS.md from the runs in WORK/<part>.  Plain python3 (no
#     scipy: the t, chi-square and F quantiles are computed here).
# -----------------------------------------------------------------------------
import glob
import math
import os
import re
import subprocess
import sys

bench, work = sys.argv[1:3]
parts = sys.argv[3:]


def read(p):
    with open(p, errors='replace') as f:
        return f.read()


def loadSettings(path):
    # The options of the bench/snowStage run that made a part (each part
    # keeps a copy: parts can come from different runs)
    global settings, NOWAIT, QUICK, GATE, OTHERS, HZ, NCPU
    settings = dict(line.split(None, 1) for line in read(path).splitlines())
    settings = {k: v.strip() for k, v in settings.items()}
    NOWAIT = settings['nowait'] == 'true'
    QUICK = settings['quick'] == 'true'
    GATE = float(settings['loadGate'])
    OTHERS = float(settings['othersMax'])
    HZ = float(settings['hz'])
    NCPU = int(settings['ncpu'])


loadSettings(os.path.join(work, 'settings'))


# ----------------------------------------------------------------- statistics
def lgamma(x):
    return math.lgamma(x)


def betacf(a, b, x):
    # Continued fraction of the incomplete beta function (Numerical Recipes)
    qab, qap, qam = a + b, a + 1, a - 1
    c, d = 1.0, 1 - qab*x/qap
    d = 1/d if abs(d) > 1e-300 else 1e300
    h = d
    for m in range(1, 300):
        m2 = 2*m
        aa = m*(b - m)*x/((qam + m2)*(a + m2))
        d = 1 + aa*d
        d = 1/d if abs(d) > 1e-300 else 1e300
        c = 1 + aa/c if abs(c) > 1e-300 else 1e300
        h *= d*c
        aa = -(a + m)*(qab + m)*x/((a + m2)*(qap + m2))
        d = 1 + aa*d
        d = 1/d if abs(d) > 1e-300 else 1e300
        c = 1 + aa/c if abs(c) > 1e-300 else 1e300
        de = d*c
        h *= de
        if abs(de - 1) < 1e-14:
            break
    return h


def betai(a, b, x):
    # Regularised incomplete beta function I_x(a, b)
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    bt = math.exp(lgamma(a + b) - lgamma(a) - lgamma(b)
                  + a*math.log(x) + b*math.log(1 - x))
    if x < (a + 1)/(a + b + 2):
        return bt*betacf(a, b, x)/a
    return 1 - bt*betacf(b, a, 1 - x)/b


def gammainc(a, x):
    # Regularised lower incomplete gamma function P(a, x)
    if x <= 0:
        return 0.0
    if x < a + 1:
        s, t, n = 1/a, 1/a, a
        for _ in range(500):
            n += 1
            t *= x/n
            s += t
            if abs(t) < abs(s)*1e-15:
                break
        return s*math.exp(-x + a*math.log(x) - lgamma(a))
    b, c, d = x + 1 - a, 1e300, 1/(x + 1 - a)
    h = d
    for i in range(1, 500):
        an = -i*(i - a)
        b += 2
        d = an*d + b
        d = 1/d if abs(d) > 1e-300 else 1e300
        c = b + an/c if abs(c) > 1e-300 else 1e300
        de = d*c
        h *= de
        if abs(de - 1) < 1e-15:
            break
    return 1 - math.exp(-x + a*math.log(x) - lgamma(a))*h


def invert(cdf, p, lo, hi):
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if cdf(mid) < p:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def tq(p, nu):
    # Quantile of Student's t with nu degrees of freedom (p > 0.5)
    cdf = lambda t: 1 - 0.5*betai(nu/2, 0.5, nu/(nu + t*t))
    return invert(cdf, p, 0, 1e3)


def logMeanInterval(ratios):
    """Geometric mean of ratios with its 95 % interval (t on the logs, at
    least 2 ratios) and the sd of the logs: (mean, lower, upper, sd)."""
    n = len(ratios)
    lr = [math.log(x) for x in ratios]
    m = sum(lr)/n
    sd = math.sqrt(sum((x - m)**2 for x in lr)/(n - 1))
    h = tq(0.975, n - 1)*sd/math.sqrt(n)
    return math.exp(m), math.exp(m - h), math.exp(m + h), sd


def chi2q(p, nu):
    return invert(lambda x: gammainc(nu/2, x/2), p, 0, 1e4)


def fq(p, d1, d2):
    return invert(lambda x: betai(d1/2, d2/2, d1*x/(d1*x + d2)), p, 0, 1e6)


# ---------------------------------------------------------------- run records
def times(d, name):
    t = read(os.path.join(d, 'time.' + name))
    m = re.search(r'Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)', t)
    h, mi, s = m.groups()
    wall = (int(h) if h else 0)*3600 + int(mi)*60 + float(s)
    user = float(re.search(r'User time \(seconds\): ([\d.]+)', t).group(1))
    sys_ = float(re.search(r'System time \(seconds\): ([\d.]+)', t).group(1))
    rss = float(re.search(r'Maximum resident set size \(kbytes\): (\d+)',
                          t).group(1))*1024
    st = read(os.path.join(d, 'stat.' + name)).split()
    l0, b0, t0, l1, b1, t1 = (float(x) for x in st)
    # CPU of the other processes [cores, mean over the run]
    others = max(0.0, ((b1 - b0)/HZ - (user + sys_))/max(wall, 1e-9))
    return dict(wall=wall, cpu=user + sys_, rss=rss, load0=l0, load1=l1,
                others=others)


def validity(r, gated=True):
    # A timing is valid when the machine was quiet before (the gate) and
    # the other processes stayed below OTHERS cores during the run
    why = []
    if NOWAIT:
        why.append('-nowait')
    if gated and r['load0'] >= GATE:
        why.append('load %.2f at the start >= %.2f' % (r['load0'], GATE))
    if r['others'] > OTHERS:
        why.append('others used %.2f cores > %.2f' % (r['others'], OTHERS))
    return (not why), '; '.join(why)


def logInfo(d, name):
    """Per-step parcels in flight, steps, parcel work, transfers, loop CPU."""
    path = os.path.join(d, 'log.' + name)
    nSteps, inFlight, execT = 0, [], []
    work = transfers = imbalance = stepImbalance = None
    cells = None
    for line in open(path, errors='replace'):
        if line.startswith('Time = '):
            nSteps += 1
        elif 'Current number of parcels' in line:
            inFlight.append(float(line.split('=')[1]))
        elif line.startswith('ExecutionTime = '):
            execT.append(float(line.split()[2]))
        elif line.startswith('Parcel work of cloud'):
            work = float(re.search(r'\): ([\d.e+]+) parcel steps', line)
                         .group(1))
        elif 'imbalance max/mean' in line:
            imbalance = float(line.split()[-1])
        elif line.strip().startswith('processor transfers:'):
            transfers = float(line.split()[2])
        elif line.strip().startswith('step-wise balance:'):
            stepImbalance = float(line.split()[-1])
        elif line.strip().startswith('nCells:') and cells is None:
            cells = int(line.split()[1])
    loop = execT[-1] - execT[0] if len(execT) > 1 else float('nan')
    return dict(nSteps=nSteps, inFlight=inFlight, atEnd=inFlight[-1]
                if inFlight else 0, sumInFlight=sum(inFlight), work=work,
                transfers=transfers, imbalance=imbalance,
                stepImbalance=stepImbalance, loop=loop,
                first=execT[0] if execT else float('nan'),
                total=execT[-1] if execT else float('nan'))


def sensor(d, name):
    p = os.path.join(d, 'postProcessing', 'snowSensors', '0', name + '.dat')
    names, last = None, None
    for line in open(p):
        if line.startswith('# Time'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            last = dict(zip(names, [float(x) for x in line.split()]))
    return last


def loads(r):
    return '%.2f, %.2f' % (r['load0'], r['load1'])


def gateText(path):
    w, l = read(path).split()
    return 'waited %s min for a load below %s, load %s' % (w, GATE, l)


def now():
    return subprocess.run(['date', '-u', '+%Y-%m-%d %H:%M UTC'],
                          capture_output=True, text=True).stdout.strip()


def header(title):
    out = ['## %s' % title, '']
    out.append('Written by `bench/snowStage` on %s%s%s; machine: %s, %d '
               'cores (timings of different machines do not compare).' % (
        now(), ' (**-quick**: short runs, a check of the script, not a '
        'measurement)' if QUICK else '',
        ' (**-nowait**: no wait for a quiet machine, every timing INVALID)'
        if NOWAIT else '', settings.get('cpu', 'not recorded'), NCPU))
    return out


# ------------------------------------------------------------------------ fom
def partSources():
    """Where the front radar's snow comes from (plain sources restricted to
    a size class and a part of the plane), and the variance per parcel that
    plain sampling, the tutorial's importance sampling and the optimum
    q ~ pi sqrt(P) give, predicted from the measured P (docs/physics.md,
    "Choosing the importance")."""
    d0 = os.path.join(work, 'sources')
    design = {}
    for line in open(os.path.join(d0, 'design')):
        k, _, v = line.partition(' ')
        design[k] = v.split()
    N = float(settings['pps'])*float(settings['fomTime'])
    dMin, dMax, dBar, nRR = [float(x) for x in design['rosinRammler']]
    K = 1 - math.exp(-((dMax - dMin)/dBar)**nRR)

    def F(d):       # v1912's Rosin-Rammler (snowPhysics/snowSampling.hpp)
        return (1 - math.exp(-((d - dMin)/dBar)**nRR))/K

    def Finv(v):
        return dMin + dBar*(-math.log(1 - v*K))**(1/nRR)
    aPlane = float(design['planeArea'][0])
    cells = []
    for name in sorted(os.listdir(d0)):
        src = os.path.join(d0, name, 'source')
        if not os.path.exists(src):
            continue
        part, lo, hi, area = open(src).read().split()
        lo, hi = float(lo), float(hi)
        v = sensor(os.path.join(d0, name), 'frontRadar')
        share = F(hi) - F(lo)
        cells.append(dict(part=part, lo=lo, hi=hi, share=share,
                          pi=float(area)/aPlane*share, stuck=int(v['stuck']),
                          mass=v['mass_kg'], impacts=int(v['impacts']),
                          P=int(v['stuck'])/N))
    order = {'focus': 0, 'below': 1, 'above': 2, 'beside': 3}
    cells.sort(key=lambda c: (order.get(c['part'], 9), c['lo']))
    total = sum(c['pi']*c['P'] for c in cells)

    def wilson(k, n, z=1.96):
        ph = k/n
        c = (ph + z*z/(2*n))/(1 + z*z/n)
        h = z*math.sqrt(ph*(1 - ph)/n + z*z/(4*n*n))/(1 + z*z/n)
        return max(0.0, c - h), c + h
    out = header("Front radar: where its snow comes from (issue 21, item 5)")
    out.append(
        'Plain third-party sources, each restricted to one size class and '
        "one part of the source plane (the radar's footprint, i.e. the focus "
        'of the position importance; the bands below and above it; the strip '
        'beside it), serial, %s s of tracking, %d parcels per run, seed 201. '
        'pi: the share of the mass flux (area x size class, v1912\'s '
        'Rosin-Rammler). P = stuck/parcels: the probability that a parcel '
        'of that class and part sticks on the radar (95 %% Wilson interval). '
        'Written by `bench/snowStage -only sources`.' % (
            settings['fomTime'], N))
    out.append('')
    out.append('| part | d [um] | pi | impacts | stuck | P [95 %] | share of '
               'the radar deposit (pi P) |')
    out.append('|---|---|---:|---:|---:|---|---:|')
    for c in cells:
        lo, hi = wilson(c['stuck'], N)
        out.append('| %s | %.0f-%.0f | %.4f | %d | %d | %.3g [%.2g, %.2g] | '
                   '%.4f |' % (c['part'], c['lo']*1e6, c['hi']*1e6, c['pi'],
                               c['impacts'], c['stuck'], c['P'], lo, hi,
                               c['pi']*c['P']/total if total > 0 else 0))
    out.append('')
    # A stuck parcel adds its weight W (in nominal parcel masses).  Plain:
    # E[X^2] = mu; with q: E[X^2] = sum pi^2 P/q; Var = E[X^2] - mu^2
    mu = sum(c['pi']*c['P'] for c in cells)
    f = float(design['fraction'][0])
    eps = float(design['defensive'][0])
    aF = float(design['focusArea'][0])/aPlane
    tab = [float(x) for x in design.get('table', [])]
    pts = list(zip(tab[0::2], tab[1::2]))

    def g(d):
        if design['sizeType'][0] == 'powerLaw' or not pts:
            return 1.0
        if d <= pts[0][0]:
            return pts[0][1]
        for (d1, w1), (d2, w2) in zip(pts, pts[1:]):
            if d <= d2:
                return w1 + (w2 - w1)*(d - d1)/(d2 - d1)
        return pts[-1][1]
    nb = 1000   # the sampler's bins (equal in v = F(d); pi_k at the centre)
    ws = [g(Finv((k + 0.5)/nb)) for k in range(nb)]
    W = sum(ws)

    def qSize(lo, hi):
        inside = sum(w for k, w in enumerate(ws)
                     if lo <= Finv((k + 0.5)/nb) < hi)
        return eps*(F(hi) - F(lo)) + (1 - eps)*inside/W

    def qPos(c):
        a = c['pi']/c['share']
        return f + (1 - f)*a if c['part'] == 'focus' else (1 - f)*a
    e2 = sum(c['pi']**2*c['P']/(qPos(c)*qSize(c['lo'], c['hi']))
             for c in cells if c['P'] > 0)
    e2opt = sum(c['pi']*math.sqrt(c['P']) for c in cells)**2
    vPlain = mu - mu*mu
    out.append('Predicted variance per parcel (in nominal parcel masses '
               'squared; a stuck parcel adds its weight): plain %.3g; the '
               "tutorial's importance sampling (focus fraction %g, size "
               'table, defensive fraction %g) %.3g, **a gain of %.1f**; the '
               'optimum q ~ pi sqrt(P) %.3g, a gain of %.1f (docs/physics.md, '
               '"Choosing the importance"). Cells with no stuck parcel add '
               'nothing to the prediction; a rare heavy parcel there would '
               '(the fom part measures the gain from the seeds\' scatter).' % (
                   vPlain, f, eps, e2 - mu*mu, vPlain/(e2 - mu*mu),
                   e2opt - mu*mu, vPlain/(e2opt - mu*mu)))
    return out


def partFom():
    d0 = os.path.join(work, 'fom')
    nSeeds = int(settings['nSeeds'])
    nPlain = int(settings.get('plainSeeds', nSeeds))
    kinds = [('plain', 'frontRadar', 'third party, plain source'),
             ('importance', 'frontRadar',
              'third party, position and size importance (the tutorial)'),
             ('sizeOnly', 'frontRadar', 'third party, size importance only'),
             ('self', 'rearCamera', 'self-contamination (wheel spray)')]
    out = header('Snow stage: figures of merit from the scatter between '
                 'seeds (issue 21, item 5)')
    out.append('%d seeds per source (the plain source: %d), serial, %s s '
               'of tracking, no '
               'multi-shot; third-party source at %s parcels/s, wheel spray '
               '%s parcels/s per wheel. %s.' % (
                   nSeeds, nPlain, settings['fomTime'], settings['pps'], settings['pSelf'],
                   gateText(os.path.join(d0, 'gate'))))
    out.append('')
    out.append('FOM = 1/(CV^2 t): CV = s/m, m the mean of the sensor\'s mass '
               'over the seeds, s their standard deviation (the scatter, not '
               'the per-run standard error), t the mean CPU time (user + '
               'sys) of a run. 95 % interval of the FOM from the chi-square '
               'distribution of s^2 with n - 1 degrees of freedom (t and m '
               'taken as exact); of a ratio of two FOMs from the F '
               'distribution. CPU time is less sensitive to the load than '
               'wall time, but not immune: the table gives the load and the '
               'CPU the other processes used during each run.')
    out.append('')
    res = {}
    rows = []
    for kind, sens, label in kinds:
        n = nPlain if kind == 'plain' else nSeeds
        ms, ts, bad = [], [], []
        for seed in range(1, n + 1):
            d = os.path.join(d0, '%s-%d' % (kind, seed))
            r = times(d, 'serial')
            v = sensor(d, sens)
            ok, why = validity(r, gated=False)
            ms.append(v['mass_kg'])
            ts.append(r['cpu'])
            if not ok:
                bad.append('%d (%s)' % (seed, why))
            rows.append((label, seed, sens, v['mass_kg'], v['massStdErr_kg'],
                         int(v['stuck']), r, ok))
        m = sum(ms)/n
        s2 = sum((x - m)**2 for x in ms)/(n - 1)
        t = sum(ts)/n
        res[kind] = dict(m=m, s2=s2, t=t, n=n, bad=bad, sens=sens,
                         label=label)
    out.append('| source | sensor | mean mass [kg] | scatter s [kg] | CV | '
               'mean CPU [s] | FOM [1/s] | 95 % interval | runs invalid |')
    out.append('|---|---|---:|---:|---:|---:|---:|---|---|')
    for kind, sens, label in kinds:
        r = res[kind]
        n = r['n']
        lo_f = chi2q(0.025, n - 1)/(n - 1)
        hi_f = chi2q(0.975, n - 1)/(n - 1)
        if r['m'] <= 0 or r['s2'] <= 0:
            out.append('| %s | %s | %.4g | %.3g | - | %.1f | not defined '
                       '(no mass or no scatter) | - | %s |' % (
                           label, sens, r['m'], math.sqrt(r['s2']), r['t'],
                           ', '.join(r['bad']) or 'none'))
            continue
        cv2 = r['s2']/r['m']**2
        fom = 1/(cv2*r['t'])
        r['fom'] = fom
        out.append('| %s | %s | %.4g | %.3g | %.3g | %.2f | **%.4g** | '
                   '[%.3g, %.3g] | %s |' % (
                       label, sens, r['m'], math.sqrt(r['s2']),
                       math.sqrt(cv2), r['t'], fom, fom*lo_f, fom*hi_f,
                       ', '.join(r['bad']) or 'none'))
    out.append('')
    for kind in ('importance', 'sizeOnly'):
        a, b = res[kind], res['plain']
        if 'fom' not in a or 'fom' not in b:
            continue
        g = a['fom']/b['fom']
        # FOM_a/FOM_b = (s_b^2/m_b^2 t_b)/(s_a^2/m_a^2 t_a): the observed
        # over the true gain is (s_b^2/sigma_b^2)/(s_a^2/sigma_a^2), which
        # is F(n_b - 1, n_a - 1) distributed
        nb, na = b['n'], a['n']
        lo = g/fq(0.975, nb - 1, na - 1)
        hi = g/fq(0.025, nb - 1, na - 1)
        out.append('- **Gain in FOM, %s / plain: %.3g, 95 %% interval [%.3g, '
                   '%.3g]** (F distribution with (%d, %d) degrees of freedom). '
                   '%s' % (a['label'].split(', ', 1)[1], g, lo, hi, nb - 1,
                           na - 1, 'The aim of 10x is met.' if lo >= 10 else
                           ('The aim of 10x is met by the estimate but not by '
                            'the lower end of its interval.' if g >= 10 else
                            'The aim of 10x is not met.')))
    # Unbiasedness: mean of the seeds with the scatter's standard error
    out.append('')
    out.append('Unbiasedness (front radar, mean over the seeds, standard '
               'error from their scatter; Welch\'s t interval of the '
               'difference):')
    out.append('')
    b = res['plain']
    for kind in ('importance', 'sizeOnly'):
        a = res[kind]
        va, vb = a['s2']/a['n'], b['s2']/b['n']
        dm = a['m'] - b['m']
        se = math.sqrt(va + vb)
        if se <= 0:
            continue
        nu = (va + vb)**2/(va*va/(a['n'] - 1) + vb*vb/(b['n'] - 1))
        t = tq(0.975, nu)
        out.append('- %s minus plain: %.3g kg, 95 %% [%.3g, %.3g] kg: %s' % (
            a['label'].split(', ', 1)[1], dm, dm - t*se, dm + t*se,
            'significant (a bias)' if abs(dm) > t*se else 'not significant'))
    out.append('')
    out.append('<details><summary>Runs</summary>')
    out.append('')
    out.append('| source | seed | sensor | mass [kg] | per-run std. error [kg] '
               '| stuck | wall [s] | CPU [s] | load (start, end) | others '
               '[cores] |')
    out.append('|---|---:|---|---:|---:|---:|---:|---:|---|---:|')
    for label, seed, sens, m, s, k, r, ok in rows:
        out.append('| %s | %d | %s | %.4g | %.3g | %d | %.1f | %.1f | %s | '
                   '%.2f%s |' % (label, seed, sens, m, s, k, r['wall'],
                                 r['cpu'], loads(r), r['others'],
                                 '' if ok else ' (invalid)'))
    out.append('')
    out.append('</details>')
    return out


# ---------------------------------------------------------------------- speed
def slabsText():
    n = settings.get('slabs', '1')
    if n == '1':
        return 'hierarchical (1 2 1) at the weighted median of `cellWeight`'
    if n == 'auto':
        return ('cyclic slabs of equal measured work, alternating between '
                'the ranks (snowParcelWork\'s decomposition entry, '
                'decomposePar\'s manual method), the direction and the number '
                'of slabs per rank (1-8) chosen by the work run (`slabs auto; '
                'direction auto;`): the best rating W/(2 (C + 20 T)), C the '
                'sum over its 8 time windows of the busier rank\'s work, T the '
                'processor transfers the candidate would make (the work '
                'run\'s face crossings); 1 slab is the single weighted split. '
                'The choice is in each work run\'s log')
    return ('cyclic slabs along y, %s per rank, of equal measured work, '
            'alternating between the ranks (snowParcelWork\'s decomposition '
            'entry, decomposePar\'s manual method)' % n)


def partSpeed():
    d0 = os.path.join(work, 'speed')
    out = header('Snow stage: speed-up on 2 ranks (issue 22)')
    out.append('%s s of tracking per run, no multi-shot, the tutorial\'s '
               'test-mesh flow. The 2-rank case is decomposed as the tutorial '
               'does, by the measured work, %s per cell '
               '(`snowParcelWork`) of a serial work run with %s of the '
               'parcels (another seed): %s. Before each run the script waits for '
               'a 1-min load below %s; during it, it measures the CPU the '
               'other processes used (/proc/stat busy jiffies minus the '
               'run\'s own user + sys): above %s cores on average, or a load '
               'at the start at or above the gate, the run is INVALID and no '
               'speed-up is given. Open MPI ranks yield when idle '
               '(etc/bashrc).' % (settings['speedTime'],
                                  'the measured time of the parcel steps '
                                  '(`measure time`)'
                                  if settings.get('measure') == 'time' else
                                  'the parcel steps',
                                  settings['workFraction'], slabsText(),
                                  GATE, OTHERS))
    out.append('')
    nRep = int(settings.get('nRepeats', 1))
    out.append('%d pairs of runs per scenario (serial, then 2 ranks; '
               'repeated because a single pair scatters by 15-20 %% on this '
               'machine): the speed-up is the geometric mean of the valid '
               'pairs\' ratios of the wall times, with its 95 %% interval '
               '(t on the log ratios).' % nRep)
    out.append('')
    out.append('| scenario | pair | serial wall [s] | -np 2 wall [s] | '
               'speed-up | serial CPU [s] | -np 2 CPU [s] | load serial '
               '(start, end) | load -np 2 (start, end) | others [cores] '
               'serial, -np 2 | parcel-step imbalance max/mean | step-wise '
               'imbalance | processor '
               'transfers per step | transfers per parcel in flight per '
               'step |')
    out.append('|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---:|'
               '---:|')
    notes, summary, bounds = [], [], []
    for label, sc in (('third party (importance-sampled)', 'thirdParty'),
                      ('self-contamination', 'self')):
        d1 = os.path.join(d0, sc)
        d2 = os.path.join(d0, sc + '-np2')
        ratios, stepIm = [], []
        for i in range(1, nRep + 1):
            sfx = '' if i == 1 else '.%d' % i
            r1, r2 = times(d1, 'serial' + sfx), times(d2, 'np2' + sfx)
            i2 = logInfo(d2, 'np2' + sfx)
            ok1, w1 = validity(r1)
            ok2, w2 = validity(r2)
            if ok1 and ok2:
                ratios.append(r1['wall']/r2['wall'])
                sp = '%.2f' % ratios[-1]
            else:
                sp = 'INVALID'
                notes.append('%s, pair %d: %s' % (label, i, '; '.join(
                    x for x in ('serial: ' + w1 if w1 else '',
                                '-np 2: ' + w2 if w2 else '') if x)))
            tps = (i2['transfers']/i2['nSteps'] if i2['transfers'] is not None
                   and i2['nSteps'] else float('nan'))
            mean = i2['sumInFlight']/max(len(i2['inFlight']), 1)
            if i2['stepImbalance']:
                stepIm.append(i2['stepImbalance'])
            out.append('| %s | %d | %.1f | %.1f | %s | %.1f | %.1f | %s | %s '
                       '| %.2f, %.2f | %s | %s | %.1f | %.2g |' % (
                           label, i, r1['wall'], r2['wall'], sp, r1['cpu'],
                           r2['cpu'], loads(r1), loads(r2), r1['others'],
                           r2['others'], '%.3f' % i2['imbalance']
                           if i2['imbalance'] else '-',
                           '%.3f' % i2['stepImbalance']
                           if i2['stepImbalance'] else '-', tps,
                           tps/mean if mean > 0 else float('nan')))
        summary.append((label, ratios))
        if stepIm:
            bounds.append('- %s: step-wise imbalance %.3f (the busiest rank '
                          'of each time step: the ranks meet at least once a '
                          'step), which alone bounds the speed-up at %.2f; '
                          'the rest of the gap to it is communication, '
                          'transfers and the work outside the parcel steps.'
                          % (label, max(stepIm), 2/max(stepIm)))
    out.append('')
    for label, ratios in summary:
        n = len(ratios)
        if n == 0:
            out.append('- %s: **INVALID**: no valid pair, no speed-up.' % label)
            continue
        if n > 1:
            g, lo, hi, sd = logMeanInterval(ratios)
            verdict = ('>= 1.8 (the whole interval)' if lo >= 1.8
                       else 'below 1.8 (the whole interval)' if hi < 1.8
                       else 'not distinguishable from 1.8')
            out.append('- %s: **speed-up %.2f, 95 %% interval [%.2f, %.2f]** '
                       '(%d valid pairs; sd of the pairs %.0f %%): %s.' % (
                           label, g, lo, hi, n, 100*sd, verdict))
        else:
            out.append('- %s: speed-up %.2f from 1 valid pair (no interval).'
                       % (label, ratios[0]))
    out.extend(bounds)
    for n_ in notes:
        out.append('- INVALID: %s.' % n_)
    out.append('')
    out.append('Target: >= 1.8 on 2 ranks for both scenarios (issue 22).')
    return out


# -------------------------------------------------------------------- scaling
def linfit(x, y):
    n = len(x)
    mx, my = sum(x)/n, sum(y)/n
    sxx = sum((a - mx)**2 for a in x)
    b = sum((a - mx)*(c - my) for a, c in zip(x, y))/sxx
    a = my - b*mx
    return a, b, sxx


def partScaling():
    d0 = os.path.join(work, 'scaling')
    out = header('Snow stage: cost against the work, and a projection to a '
                 'car on a cluster (issue 22)')
    F = [int(x) for x in settings.get('scaleFactors', '1 2 4').split()]
    out.append('Serial third-party runs (importance-sampled), %s s of '
               'tracking, no multi-shot, at %s the parcel rate '
               '(%s parcels/s), on the tutorial\'s test mesh and on a coarser '
               'mesh (Allrun.flow -test with one refinement level less). '
               'Time: CPU of the time loop (ExecutionTime of the last step '
               'minus that of the first; start-up apart). %s.' % (
                   settings['scaleTime'],
                   ', '.join('%dx' % f for f in F), settings['pps'],
                   gateText(os.path.join(d0, 'gate'))))
    out.append('')
    out.append('| mesh | cells | rate | parcels in flight at the end | '
               'parcel steps | time steps | loop CPU [s] | start-up CPU [s] | '
               'ns per parcel step | peak RSS [MB] | load (start, end) | '
               'others [cores] |')
    out.append('|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|')
    data = {}
    for mesh in ('test', 'coarse'):
        for f in F:
            d = os.path.join(d0, '%s-%d' % (mesh, f))
            r = times(d, 'serial')
            i = logInfo(d, 'serial')
            cells = int(re.search(r'nCells: *(\d+)', read(os.path.join(
                d, 'constant', 'polyMesh', 'owner'))).group(1))
            ok, why = validity(r, gated=False)
            data[(mesh, f)] = (r, i, cells, ok)
            out.append('| %s | %d | %dx | %d | %.4g | %d | %.2f | %.2f | '
                       '%.0f | %.1f | %s | %.2f%s |' % (
                           mesh, cells, f, i['atEnd'], i['work'], i['nSteps'],
                           i['loop'], i['first'], 1e9*i['loop']/i['work'],
                           r['rss']/2**20, loads(r), r['others'],
                           '' if ok else ' (invalid: %s)' % why))
    out.append('')
    # Exponent: log(loop CPU) = a_mesh + p log(parcel steps), both meshes
    xs, ys, g = [], [], []
    for (mesh, f), (r, i, c, ok) in data.items():
        xs.append(math.log(i['work']))
        ys.append(math.log(i['loop']))
        g.append(mesh)
    # Remove each mesh's mean (the intercepts), then one slope
    xc, yc = [], []
    for mesh in ('test', 'coarse'):
        xm = [x for x, gg in zip(xs, g) if gg == mesh]
        ym = [y for y, gg in zip(ys, g) if gg == mesh]
        mx, my = sum(xm)/len(xm), sum(ym)/len(ym)
        xc += [x - mx for x in xm]
        yc += [y - my for y in ym]
    sxx = sum(x*x for x in xc)
    p = sum(x*y for x, y in zip(xc, yc))/sxx
    res = [y - p*x for x, y in zip(xc, yc)]
    dof = len(xc) - 3
    s2 = sum(e*e for e in res)/dof
    se = math.sqrt(s2/sxx)
    t = tq(0.975, dof)
    out.append('- **Exponent of the loop CPU time vs the parcel steps: %.3f, '
               '95 %% interval [%.3f, %.3f]** (least squares in log-log with '
               'one intercept per mesh, %d points, t with %d degrees of '
               'freedom); aim 0.9 - 1.1: %s.' % (
                   p, p - t*se, p + t*se, len(xc), dof,
                   'met' if 0.9 <= p - t*se and p + t*se <= 1.1 else
                   ('met by the estimate, not by its interval'
                    if 0.9 <= p <= 1.1 else 'not met')))
    # Exponent against the parcel rate (parcels injected)
    xr = []
    for mesh in ('test', 'coarse'):
        xr += [math.log(f) - sum(math.log(k) for k in F)/len(F)
               for f in F]
    pr = sum(x*y for x, y in zip(xr, yc))/sum(x*x for x in xr)
    out.append('- Exponent of the loop CPU vs the parcel rate: %.3f.' % pr)
    # Memory per parcel: RSS vs parcels in flight at the end, per mesh
    mems = []
    for mesh in ('test', 'coarse'):
        x = [data[(mesh, f)][1]['atEnd'] for f in F]
        y = [data[(mesh, f)][0]['rss'] for f in F]
        a, b, _ = linfit(x, y)
        mems.append((mesh, b, a))
        out.append('- Memory per parcel in flight (%s mesh; slope of the peak '
                   'RSS vs the parcels at the end): **%.0f bytes**; RSS with '
                   'no parcel (intercept) %.1f MB, %.0f bytes per cell.' % (
                       mesh, b, a/2**20, a/data[(mesh, 1)][2]))
    nsTest = [1e9*data[('test', f)][1]['loop']/data[('test', f)][1]['work']
              for f in F]
    out.append('- Cost per parcel step (test mesh): **%s ns** at %s '
               '(CPU of the time loop / parcel steps; all of a step: '
               'tracking, forces, dispersion, wall model, injection, '
               'function objects, output at the end).' % (', '.join(
                   '%.0f' % v for v in nsTest),
                   ', '.join('%dx' % f for f in F)))
    out.append('')
    out += projection(data, mems, [nsTest[F.index(4)]])   # the 4x run
    return out


def projection(data, mems, nsTest):
    out = ['### Paper projection: a 20-million-cell car, 4 million parcels in '
           'flight, 64 and 256 ranks', '']
    r4, i4, cells4, _ = data[('test', 4)]
    # Parcel steps per parcel in flight per time step (the tracking loop
    # passes per parcel: face crossings + 1)
    k = i4['work']/max(i4['sumInFlight'], 1)
    c = nsTest[-1]*1e-9                  # [s] per parcel step
    startCell = i4['first']/cells4       # [s] start-up CPU per cell
    memParcel = mems[0][1]
    memCell = mems[0][2]/cells4
    # Processor transfers measured on 2 ranks (speed part), if present
    f2 = None
    try:
        i2 = logInfo(os.path.join(work, 'speed', 'thirdParty-np2'), 'np2')
        mean = i2['sumInFlight']/max(len(i2['inFlight']), 1)
        if i2['transfers'] is not None and mean > 0:
            f2 = i2['transfers']/i2['nSteps']/mean
    except (OSError, IndexError, ValueError):
        pass
    # MPI calls per time step measured on 2 ranks (profile part), if present
    calls = None
    try:
        calls = float(read(os.path.join(work, 'profile',
                                        'collectivesPerStep')).split()[0])
    except (OSError, IndexError, ValueError):
        pass
    N = 4e6
    cellsCar = 20e6
    # The tutorial's full multi-shot settings (Allrun.snow): spin-up 0.06 s,
    # 40 shots of 0.025 s of tracking standing for 15 s of driving each
    tracked = 0.06 + 40*0.025
    dt = 5e-4
    steps = tracked/dt
    U, dtU = 25.0, 25.0*5e-4       # [m/s], [m] per step
    Vp = 6.0*2.5*2.0               # [m3] where the parcels fly (near the car)
    alpha = 2e-6                   # [s] MPI latency (InfiniBand class)
    beta = 10e9                    # [B/s] per rank link bandwidth
    bytesParcel = 250.0            # [B] a parcel on the wire
    nColl = calls if calls else 60.0
    if not data[('test', 4)][3]:
        out.append('**The cost per parcel step below comes from a run marked '
                   'invalid above (a shared machine): the projection '
                   'inherits that; rerun on a quiet machine.**')
        out.append('')
    out.append('Measured here (test mesh, 4x rate, serial): %.3g parcel steps '
               'per parcel in flight per time step; %.0f ns per parcel step; '
               'start-up %.2g us CPU per cell (mesh, fields, cloud and its '
               'search trees); %.0f bytes per parcel, %.0f bytes per cell.'
               % (k, c*1e9, startCell*1e6, memParcel, memCell))
    if f2 is not None:
        out.append('Processor transfers on 2 ranks (split plane along the '
                   'flow, speed part): %.2g per parcel in flight per step.'
                   % f2)
    else:
        out.append('Processor transfers on 2 ranks: not measured in this '
                   'run (run the speed part).')
    out.append('Latency-bound MPI operations per time step (2 ranks: MPI '
               'collectives plus OpenFOAM\'s reductions, callgrind call '
               'counts of the profile part): %s.' % (
                   '%.0f' % calls if calls else 'not measured in this run '
                   '(run -profile); 60 assumed'))
    out.append('')
    out.append('Assumptions: the tutorial\'s full multi-shot exposure '
               '(spin-up 0.06 s + 40 shots x 0.025 s = %.2f s of tracking '
               'for 10 min of driving), deltaT %g s (%d steps); the cost '
               'per parcel step and the steps per parcel as measured here '
               '(a finer car mesh has smaller cells: more face crossings per '
               'step, k scales with the inverse cell size; the table keeps '
               'k); the parcels fly in a region of %.0f m3 around the car, '
               'split by the measured work into cubes of side L = (V/P)^(1/3); '
               'a parcel crosses a subdomain face per step with probability '
               '1.5 U dt / L (U = %g m/s, isotropic crossing of a cube); '
               '%g bytes per parcel sent, latency %g us, bandwidth %g GB/s; '
               'each collective costs 2 log2(P) latencies; imbalance of the '
               'parcel work 1.2 (the work-weighted split, with the parcels '
               'that move between re-decompositions); the flow is frozen '
               '(no cost per step); start-up and the mesh reading scale with '
               'the cells per rank.' % (
                   tracked, dt, steps, Vp, U, bytesParcel, alpha*1e6,
                   beta/1e9))
    out.append('')
    out.append('| ranks | parcels per rank | parcel work per step [ms] | '
               'transfers per rank per step | transfer time per step [ms] | '
               'collectives per step [ms] | wall per step [ms] | tracking '
               'wall for 10 min of driving [s] | start-up [s] | memory per '
               'rank [GB] | limited by |')
    out.append('|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|')
    for P in (64, 256):
        Np = N/P
        work_ = 1.2*Np*k*c
        L = (Vp/P)**(1/3)
        f = 1.5*dtU/L
        tr = f*Np
        tt = tr*bytesParcel/beta + 2*26*alpha  # up to 26 neighbours, 2 rounds
        tc = nColl*2*math.log2(P)*alpha
        per = work_ + tt + tc
        wall = steps*per
        start = startCell*cellsCar/P
        mem = (memParcel*Np + memCell*cellsCar/P)/1e9
        parts_ = {'parcel work': work_, 'transfers': tt, 'collectives': tc}
        lim = max(parts_, key=parts_.get)
        out.append('| %d | %.0f | %.1f | %.0f | %.2f | %.2f | %.1f | **%.0f** '
                   '| %.0f | %.2f | %s (%.0f %% of a step) |' % (
                       P, Np, 1e3*work_, tr, 1e3*tt, 1e3*tc, 1e3*per, wall,
                       start, mem, lim, 100*parts_[lim]/per))
    out.append('')
    out.append('What limits it: at these sizes the parcel work per rank '
               '(tracking, forces, dispersion: see the profile) dominates a '
               'step; the transfers and the latency-bound operations (the '
               'cloud\'s info, the mass balance, the sensors: reductions '
               'every step) grow with log2(P) and with the subdomain '
               'surface and take the larger share as P grows; the balance '
               'of the parcel work between ranks (the parcels concentrate '
               'near the car; the split by the measured work) sets how '
               'close a run stays to 1/P, and is assumed, not measured, '
               'here. Outside the tracking wall time: the start-up per rank '
               '(the table; it scales with the cells per rank) and the '
               'serial steps before it, decomposePar of 20 M cells and the '
               'serial work run for the weights, which do not divide and '
               'bound the turnaround (use a parallel decomposition, or '
               'weights from a coarser run mapped to the mesh). A paper '
               'estimate from measured costs, not a run on a cluster.')
    return out


# -------------------------------------------------------------------- profile
# Categories: (label, [regex of function names]); a category's inclusive
# cost is the sum over its patterns of the largest inclusive cost of a
# function matching that pattern (patterns chosen not to nest)
CATEGORIES = [
    ('time loop (cloud evolve)', [r'Foam::KinematicCloud<.*>::evolve\(\)']),
    ('parcel tracking loop (Cloud::move, all per-parcel work and the '
     'transfers)', [r'^void Foam::Cloud<.*>::move<']),
    ('- geometric tracking (trackToFace)', [r'Foam::particle::trackToFace']),
    ('- interpolation of the carrier (setCellValues)',
     [r'Foam::KinematicParcel<.*>::setCellValues']),
    ('- dispersion (snowCRW: its first kick in update, its Langevin step '
     'and interception in the SnowCRWTracking cloud function)',
     [r'Foam::StochasticDispersionRAS<.*>::update',
      r'Foam::SnowDispersionCRW<.*>::update',
      r'Foam::SnowCRWTracking<.*>::postMove']),
    ('- forces (drag, gravity; calcCoupled + calcNonCoupled)',
     [r'Foam::ParticleForceList<.*>::calcCoupled',
      r'Foam::ParticleForceList<.*>::calcNonCoupled']),
    ('- wall model (SnowInteraction::correct)',
     [r'Foam::SnowInteraction<.*>::correct']),
    ('- cloud functions per parcel (postMove, postPatch, postFace)',
     [r'Foam::CloudFunctionObjectList<.*>::postMove',
      r'Foam::CloudFunctionObjectList<.*>::postPatch',
      r'Foam::CloudFunctionObjectList<.*>::postFace',
      r'Foam::SnowParcelWork<.*>::postMove',
      r'Foam::SnowParcelWork<.*>::postPatch',
      r'Foam::SnowImpactStats<.*>::postPatch',
      r'Foam::SnowDispersionStats<.*>::postMove']),
    ('injection (InjectionModel::inject)',
     [r'Foam::InjectionModel<.*>::inject<']),
    ('- of it: the mesh\'s cell search tree, built at the first point '
     'search (polyMesh::cellTree; once per run)',
     [r'Foam::polyMesh::cellTree\(\)']),
    ('cloud functions per step (pre/postEvolve: mass balance, multi-shot, '
     'parcel work)', [r'Foam::CloudFunctionObjectList<.*>::preEvolve',
                      r'Foam::CloudFunctionObjectList<.*>::postEvolve']),
    ('cloud info and statistics (KinematicCloud::info: counters, deposit '
     'estimates)', [r'Foam::KinematicCloud<.*>::info\(\)']),
    ('sensors (snowSensors::update)', [r'Foam::snowSensors::update\(\)']),
    ('MPI: all calls (transfers, reductions, waits)',
     [r'^P?MPI_(?!Init|Finalize)[A-Z][a-z_]+$']),
    ('output (Time::writeObject)', [r'Foam::Time::writeObject']),
]


def parseCallgrind(path):
    """Self and inclusive cost per function, and calls to each function."""
    names = {}          # id -> name (function name compression)
    selfc, incl, calls = {}, {}, {}
    fn = None
    cfn = None
    pendingCalls = None
    total = 0
    events = None

    def name(tok):
        m = re.match(r'\((\d+)\)(?: (.*))?$', tok)
        if m:
            if m.group(2) is not None:
                names[m.group(1)] = m.group(2)
            return names.get(m.group(1), tok)
        return tok
    with open(path, errors='replace') as f:
        for line in f:
            if not line or line[0] == '#':
                continue
            c0 = line[0]
            if line.startswith('fn='):
                fn = name(line[3:].strip())
                cfn = None
            elif line.startswith('cfn='):
                cfn = name(line[4:].strip())
            elif line.startswith('calls='):
                pendingCalls = int(line[6:].split()[0])
            elif c0.isdigit() or c0 in '+-*':
                if fn is None:
                    continue
                tok = line.split()
                cost = int(tok[1]) if len(tok) > 1 else 0
                if pendingCalls is not None:
                    calls[cfn] = calls.get(cfn, 0) + pendingCalls
                    # the caller's inclusive cost includes its calls
                    incl[fn] = incl.get(fn, 0) + cost
                    pendingCalls = None
                else:
                    selfc[fn] = selfc.get(fn, 0) + cost
                    incl[fn] = incl.get(fn, 0) + cost
                    total += cost
            elif line.startswith('events:'):
                events = line.split()[1:]
            elif line.startswith('totals:') or line.startswith('summary:'):
                total = max(total, int(line.split()[1]))
    # The program's total: the sum of the self costs (PROGRAM TOTALS)
    return selfc, incl, calls, sum(selfc.values())


def categoryCosts(incl, total):
    out = []
    for label, pats in CATEGORIES:
        v = 0
        for pat in pats:
            rx = re.compile(pat)
            best = max((c for f, c in incl.items() if rx.search(f)),
                       default=0)
            if pat.startswith('^P?MPI_('):
                # the MPI API entry points do not call each other: sum
                best = sum(c for f, c in incl.items() if rx.search(f))
            v += best
        out.append((label, v))
    c = dict(out)
    loop = c['time loop (cloud evolve)']
    tree = [v for k, v in out if 'cell search tree' in k][0]
    inj = [v for k, v in out if k.startswith('injection')][0]
    # The tree is in the time loop when the injection builds it (the
    # third-party source's first point search); the cone injections
    # locate their cells at construction (start-up)
    tree = tree if tree <= inj else 0
    out.append(('start-up and the rest outside the time loop (mesh, flow '
                'fields, turbulence model, cloud, interpolation weights; '
                'output apart)', total - loop
                - c['output (Time::writeObject)']))
    out.append(('per-step work: the time loop without the one-time cell '
                'tree', loop - tree))
    return out


COLLECTIVES = re.compile(r'^P?MPI_(Allreduce|Reduce|Bcast|Gather|Gatherv|'
                         r'Scatter|Scatterv|Alltoall|Alltoallv|Allgather|'
                         r'Allgatherv|Barrier)$')
# OpenFOAM v1912 does its reductions (returnReduce, listCombineGather/
# Scatter) as blocking sends and receives along the communication tree:
# one send per stage of a reduction; the parcel transfers are non-blocking
P2P = re.compile(r'^P?MPI_(Send|Bsend|Ssend)$')
NB = re.compile(r'^P?MPI_(Isend|Irecv)$')
WAITS = re.compile(r'^P?MPI_(Wait|Waitall|Waitany|Test|Testall|Probe|'
                   r'Iprobe)$')


def partProfile():
    d0 = os.path.join(work, 'profile')
    out = header('Snow stage: where the time goes (callgrind; issue 22)')
    out.append('valgrind --tool=callgrind of snowParcelFoam, %s s of tracking '
               '(%d time steps), no multi-shot, the tutorial\'s test-mesh '
               'flow; serial and on 2 ranks (mpirun -np 2 valgrind ..., '
               'decomposed by the measured work, one profile per rank). '
               'Instruction counts (Ir): independent of the load; they do '
               'not see cache misses or waiting at the OS (a rank that waits '
               'in MPI counts the instructions of its polling, which depend '
               'on how long it waits). Shares are inclusive (a function and '
               'everything it calls), in %% of the run\'s instructions; '
               'the indented rows are parts of the tracking loop; rows can '
               'overlap (e.g. MPI inside the tracking loop, output inside '
               'the cloud functions).' % (
                   settings['profTime'],
                   round(float(settings['profTime'])/5e-4)))
    out.append('')
    cols, colData = [], []
    collectives = {}
    for sc, label in (('thirdParty', 'third party'), ('self', 'self')):
        runs = [('serial', os.path.join(d0, sc, 'callgrind.serial'),
                 os.path.join(d0, sc), 'serial')]
        for rank in (0, 1):
            runs.append(('rank %d' % rank,
                         os.path.join(d0, sc + '-np2', 'callgrind.np2.%d'
                                      % rank), os.path.join(d0, sc + '-np2'),
                         'np2'))
        for tag, path, d, logName in runs:
            selfc, incl, calls, total = parseCallgrind(path)
            cats = categoryCosts(incl, total)
            nSteps = logInfo(d, logName)['nSteps']
            cols.append('%s, %s' % (label, tag))
            colData.append((total, cats))
            if tag != 'serial':
                cnt = lambda rx: sum(n for f, n in calls.items()
                                     if rx.search(f))/nSteps
                collectives[(sc, tag)] = (cnt(COLLECTIVES), cnt(P2P),
                                          cnt(NB), cnt(WAITS))
    out.append('| part | ' + ' | '.join(cols) + ' |')
    out.append('|---|' + '---:|'*len(cols))
    out.append('| instructions [1e9] | ' + ' | '.join(
        '%.2f' % (t/1e9) for t, _ in colData) + ' |')
    for j, (label, _) in enumerate(colData[0][1]):
        out.append('| %s | ' % label + ' | '.join(
            '%.1f %%' % (100*c[j][1]/t if t else 0) for t, c in colData)
            + ' |')
    out.append('')
    out.append('The same in % of the per-step work (the time loop without the '
               'one-time cell tree: what a long run is made of):')
    out.append('')
    out.append('| part | ' + ' | '.join(cols) + ' |')
    out.append('|---|' + '---:|'*len(cols))
    for j, (label, _) in enumerate(colData[0][1]):
        if label.startswith('time loop') or 'cell search tree' in label \
                or label.startswith('start-up') \
                or label.startswith('per-step work'):
            continue
        def perStep(c):
            v = c[j][1]
            if label.startswith('injection'):
                # without the one-time tree (when it is built in the loop)
                loop = [x for k, x in c if k.startswith('time loop')][0]
                v -= loop - c[-1][1]
            return 100*v/c[-1][1] if c[-1][1] else 0
        out.append('| %s | ' % (label + (' without the cell tree'
                                         if label.startswith('injection')
                                         else '')) + ' | '.join(
            '%.1f %%' % perStep(c) for t, c in colData) + ' |')
    out.append('')
    # Load-independent bound of the 2-rank speed-up: the serial run's
    # instructions over the larger rank's instructions outside MPI (the
    # work of the rank that works longest; waiting costs no work)
    iMpi = [j for j, (label, _) in enumerate(CATEGORIES)
            if label.startswith('MPI')][0]
    for k in range(0, len(colData), 3):
        ser = colData[k][0]
        ranks = [t - c[iMpi][1] for t, c in colData[k + 1:k + 3]]
        out.append('- %s: instructions outside MPI per rank %s (serial %.3g): '
                   'balance max/mean %.3f; **speed-up bound from the '
                   'instructions %.2f** (serial / the larger rank; what the '
                   'split allows on 2 free cores, if an instruction costs '
                   'the same everywhere).' % (
                       cols[k].split(',')[0], ', '.join('%.3g' % r
                                                        for r in ranks),
                       ser, max(ranks)/(sum(ranks)/2), ser/max(ranks)))
    out.append('')
    out.append('MPI calls per time step on 2 ranks (callgrind call counts of '
               'the MPI entry points, whole run / time steps):')
    out.append('')
    out.append('| scenario, rank | MPI collectives (all-to-all of the '
               'transfer sizes, allreduce, broadcast, barrier) | blocking '
               'sends (OpenFOAM\'s reductions: one per reduction stage) | '
               'non-blocking sends and receives (parcel transfers) | waits '
               'and probes |')
    out.append('|---|---:|---:|---:|---:|')
    for (sc, tag), (c, p, nb, w) in collectives.items():
        out.append('| %s, %s | %.1f | %.1f | %.1f | %.1f |' % (
            sc, tag, c, p, nb, w))
    if collectives:
        # Latency-bound operations per step (for the projection): the
        # collectives and the reductions
        v = max(c + p for c, p, _, _ in collectives.values())
        with open(os.path.join(d0, 'collectivesPerStep'), 'w') as f:
            f.write('%g\n' % v)
    out.append('')
    out.append('The serial and per-rank totals: %s.' % ', '.join(
        '%s %.3g' % (c, t) for c, (t, _) in zip(cols, colData)))
    return out


# ---------------------------------------------------------------- dispersion
def partDispersion():
    d0 = os.path.join(work, 'dispersion')
    n = int(settings['nRepeats'])
    out = header('Snow stage: cost of the near-wall dispersion against the '
                 'stock model (issue 20, item 6)')
    out.append('Serial runs of both scenarios on the tutorial\'s test-mesh '
               'flow, %s s of tracking, no multi-shot: `snowCRW` (the '
               'tutorial\'s dispersion) and OpenFOAM\'s '
               '`stochasticDispersionRAS` (`snowCRW` `stock true`), %d runs '
               'of each, alternating, each after a wait for a 1-min load '
               'below %s. Cost: CPU of the time loop (start-up apart) per '
               'parcel step (a parcel in flight during one time step: the '
               'sum over the steps of the parcels in flight) and per '
               'tracking sub-step (snowParcelWork\'s count, one per face '
               'crossing). Ratio: snowCRW / stock, the mean of the %d '
               'paired log ratios with its 95 %% interval (t, %d degrees of '
               'freedom).' % (settings['dispTime'], n, GATE, n, n - 1))
    out.append('')
    out.append('| scenario | model | run | loop CPU [s] | parcel steps | '
               'sub-steps | ns per parcel step | ns per sub-step | load '
               '(start, end) | others [cores] |')
    out.append('|---|---|---:|---:|---:|---:|---:|---:|---|---:|')
    summary = []
    for sc in ('thirdParty', 'self'):
        cost = {}
        allOk = True
        for model in ('crw', 'stock'):
            d = os.path.join(d0, '%s-%s' % (sc, model))
            cost[model] = []
            for i in range(1, n + 1):
                name = 'run%d' % i
                r = times(d, name)
                info = logInfo(d, name)
                ok, why = validity(r)
                allOk = allOk and ok
                nsStep = 1e9*info['loop']/info['sumInFlight']
                nsSub = 1e9*info['loop']/info['work']
                cost[model].append((nsStep, nsSub))
                out.append('| %s | %s | %d | %.2f | %.4g | %.4g | %.0f | %.0f '
                           '| %s | %.2f%s |' % (
                               sc, 'snowCRW' if model == 'crw' else 'stock',
                               i, info['loop'], info['sumInFlight'],
                               info['work'], nsStep, nsSub, loads(r),
                               r['others'],
                               '' if ok else ' (invalid: %s)' % why))
        ratios = [logMeanInterval([a[k]/b[k] for a, b in
                                   zip(cost['crw'], cost['stock'])])[:3]
                  for k in (0, 1)]
        summary.append((sc, ratios, allOk))
    out.append('')
    for sc, ratios, ok in summary:
        if not ok:
            out.append('- %s: **INVALID** (a run was not on a free machine): '
                       'no ratio.' % sc)
            continue
        (r, lo, hi), (rs, los, his) = ratios
        verdict = ('within 1.3x (the whole interval)' if hi <= 1.3 else
                   'above 1.3x (the whole interval)' if lo > 1.3 else
                   'not distinguishable from 1.3x')
        out.append('- %s: **snowCRW / stock per parcel step %.2f, 95 %% '
                   'interval [%.2f, %.2f]**: %s; per sub-step %.2f [%.2f, '
                   '%.2f].' % (sc, r, lo, hi, verdict, rs, los, his))
    out.append('')
    out.append('Target (issue 20): within 1.3x of the stock model\'s time per '
               'parcel step.')
    return out


# --------------------------------------------------------------------- write
funcs = {'sources': partSources, 'fom': partFom, 'speed': partSpeed,
         'scaling': partScaling, 'dispersion': partDispersion,
         'profile': partProfile}
path = os.path.join(bench, 'RESULTS.md')
old = read(path) if os.path.exists(path) else ''
# The section of the former single-part script (figures of merit and
# speed-up) is replaced when the figures of merit are written anew
ob, oe = '<!-- snowStage begin -->', '<!-- snowStage end -->'
if ob in old and oe in old and 'fom' in parts:
    old = old[:old.index(ob)] + old[old.index(oe) + len(oe) + 1:]
order = ['profile', 'speed', 'scaling', 'dispersion', 'sources', 'fom']
for part in sorted(parts, key=order.index):
    own = os.path.join(work, part, 'settings')
    loadSettings(own if os.path.exists(own) else
                 os.path.join(work, 'settings'))
    text = '\n'.join(funcs[part]()) + '\n'
    b = '<!-- snowStage-%s begin -->' % part
    e = '<!-- snowStage-%s end -->' % part
    block = b + '\n' + text + e + '\n'
    if b in old and e in old:
        old = old[:old.index(b)] + block + old[old.index(e) + len(e) + 1:]
    else:
        old = old + ('\n' if old and not old.endswith('\n\n') else '') + block
    print(text)
open(path, 'w').write(old)
