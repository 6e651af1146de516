#!/usr/bin/env python3
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# impactStats.py CASE [--out FILE]
#
# The impact speeds of a finished channel run (Allrun.impacts) per tau+
# class, from its snowImpactStats output (postProcessing/lagrangian/
# kinematicCloud/impactStats, weight parcels, both walls summed): impacts,
# the mean wall-normal speed V_n+ = V_n/u_tau and tangential speed
# V_t+ = V_t/u_tau with their standard errors (the impacts taken as
# independent), the rms, and the fraction of impacts with V_n < 0.01 m/s
# with its 95 % Wilson interval (the note of issue 20: 63 % on the
# resolved mesh with the stock model).  u_tau is the measured mean wall
# friction velocity (snowDispersionStats, yPlusBands.dat); tau+ =
# tau_p u_tau^2/nu with tau_p = rho_p d^2/(18 mu) (Stokes), nu 1.5e-5 m2/s,
# rho 1.2 kg/m3, rho_p 917 kg/m3 (tests/cases/channelDeposition).
import math
import os
import sys

case = sys.argv[1]
out = open(sys.argv[sys.argv.index('--out') + 1], 'a') \
    if '--out' in sys.argv else None
nu, rhoAir, rhoP = 1.5e-5, 1.2, 917.0
Z = 1.959963984540054


def say(s):
    print(s)
    if out:
        out.write(s + '\n')


pp = os.path.join(case, 'postProcessing', 'lagrangian', 'kinematicCloud')
d = os.path.join(pp, 'impactStats')
start = sorted(os.listdir(d), key=float)[0]
header, names, row = [], None, None
for line in open(os.path.join(d, start, 'impactStats.dat')):
    if line.startswith('# Time'):
        names = line[1:].split()
    elif line.startswith('#'):
        header.append(line)
    elif line.strip():
        row = [float(x) for x in line.split()]
last = dict(zip(names, row))
cls = next(h for h in header if 'd [m] = ' in h)
D = [float(x) for x in cls[cls.index('(') + 1:cls.index(')')].split()]

ds = os.path.join(pp, 'depositionStats')
ds = os.path.join(ds, sorted(os.listdir(ds), key=float)[0], 'yPlusBands.dat')
uTau = [float(l.split()[-1]) for l in open(ds)
        if l.strip() and not l.startswith('#')][-1]

times = [t for t in os.listdir(d)
         if os.path.exists(os.path.join(d, t, 'histograms.dat'))]
hist = {}
for line in open(os.path.join(d, max(times, key=float), 'histograms.dat')):
    if line.startswith('#') or not line.strip():
        continue
    slot, comp, lo, hi, n, w, f = line.split()
    hist[(slot, comp, float(lo), float(hi))] = float(n)

walls = sorted({k[:-2].rsplit('_d', 1)[0] for k in last
                if k.endswith('_n')})


def wilson(k, n):
    if n == 0:
        return 0.0, 1.0
    p = k/n
    c = (p + Z*Z/(2*n))/(1 + Z*Z/n)
    w = Z*math.sqrt(p*(1 - p)/n + Z*Z/(4*n*n))/(1 + Z*Z/n)
    return max(0.0, c - w), min(1.0, c + w)


say('Impact speeds per tau+ (%s; both walls %s; u_tau %.4f m/s measured;'
    ' parcels that touch the face: no interception)' % (case, walls, uTau))
say('')
say('| tau+ | d [um] | impacts | V_n+ mean +- SE | V_n+ rms | V_t+ mean +- SE'
    ' | V_t+ rms | V_n < 0.01 m/s: fraction, 95 % |')
say('|---|---|---|---|---|---|---|---|')
for c, dc in enumerate(D):
    tp = rhoP*dc*dc/(18*nu*rhoAir)*uTau**2/nu
    n = sum(last['%s_d%d_n' % (w, c)] for w in walls)
    cells = ['%.3g' % tp, '%.2f' % (1e6*dc), '%d' % n]
    if n == 0:
        say('| ' + ' | '.join(cells + ['-']*5) + ' |')
        continue
    for v in ('Vn', 'Vt'):
        m = sum(last['%s_d%d_n' % (w, c)]*last['%s_d%d_mean%s' % (w, c, v)]
                for w in walls)/n
        rms = math.sqrt(sum(last['%s_d%d_n' % (w, c)]
                            * last['%s_d%d_rms%s' % (w, c, v)]**2
                            for w in walls)/n)
        se = math.sqrt(sum((last['%s_d%d_n' % (w, c)]
                            * last['%s_d%d_mean%sSE' % (w, c, v)])**2
                           for w in walls))/n
        cells += ['%.3g +- %.2g' % (m/uTau, se/uTau), '%.3g' % (rms/uTau)]
    slow = sum(v for (s, comp, lo, hi), v in hist.items()
               if comp == 'normal' and hi <= 0.01 + 1e-15
               and s.rsplit('_d', 1)[1] == str(c))
    lo, hi = wilson(slow, n)
    cells.append('%.2f [%.2f, %.2f]' % (slow/n, lo, hi))
    say('| ' + ' | '.join(cells) + ' |')
say('')
