#!/usr/bin/env python3
# snowFoam test hopper | GPL-3.0-or-later (see LICENSE)
# Checks stage 2 (hopperEmptying, mapped parcels, no injector) of ESI's
# hopper tutorial with snowInteraction (run directory: the Alltest's run/).
# HOPPER_CHECK_FACTOR (default 1) scales the face-field sum the estimate is
# compared with: 0.5 shows check (a) failing.
import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

failures = []
stage1, stage2 = 'hopperInitialState', 'hopperEmptying'
factor = float(os.environ.get('HOPPER_CHECK_FACTOR', '1'))


def times(case):
    return sorted((d for d in os.listdir(case)
                   if re.match(r'^[0-9.eE+-]+$', d) and float(d) > 0),
                  key=float)


# The tutorial's grains (hopperInitialState/constant/kinematicCloudProperties:
# rho0 964 kg/m3, fixedValue diameter 0.006 m, nParticle 1): every parcel
# has the mass of a 6 mm sphere, m_p = rho0 pi d^3/6
mParcel = 964*math.pi*0.006**3/6

# Mapped parcels: stage 2's 0/lagrangian fields (written by mapFields), the
# parcels of stage 1's last time
d0 = sr.lagrangian(stage2, 0, field='d')
n0 = sr.lagrangian(stage2, 0, field='nParticle')
rho0 = sr.lagrangian(stage2, 0, field='rho')
d1 = sr.lagrangian(stage1, times(stage1)[-1], field='d')
mMapped = sum(n*r*math.pi*d**3/6 for d, n, r in zip(d0, n0, rho0))
sr.check(len(d0) == len(d1) == 3300 and len(n0) == len(rho0) == len(d0),
         'mapFields mapped all %d parcels of stage 1 (%d; the tutorial has'
         ' 3300)' % (len(d1), len(d0)), failures)

ts = sr.interaction_series(stage2)
nSteps = len(ts['Time'])

# (c) the mass balance of stage 2 closes at every step, with the mapped
# parcels as its initial mass
sr.check(all(m == 0 for m in ts['massInjected']),
         'stage 2 injects nothing', failures)
sr.check(all(abs(m - mMapped) <= 1e-9*mMapped for m in ts['massInitial'])
         and abs(mMapped - 3300*mParcel) <= 1e-9*mMapped,
         'initial mass %.6e kg = the mapped parcels %.6e kg = 3300 m_p'
         ' (%.6e kg)' % (ts['massInitial'][-1], mMapped, 3300*mParcel),
         failures)
err = max(abs(e) for e in ts['massBalanceError'])
sr.check(err <= 1e-10 and nSteps >= 1000,
         'mass balance closes at every one of %d steps (max relative error'
         ' %.1e)' % (nSteps, err), failures)

# (a) the per-patch deposit estimate at the last time equals the face field
# kinematicCloud:snowMass summed over walls (another code path: the field
# the deposit writes), which is nStick parcels of m_p each
last = times(stage2)[-1]
field = factor*sum(sr.patch_values(stage2, last, 'kinematicCloud:snowMass',
                                   'walls'))
est = ts['walls_massDeposited'][-1]
nStick = int(ts['walls_nStick'][-1])
lo = ts['walls_massDepositedLow95'][-1]
hi = ts['walls_massDepositedHigh95'][-1]
sr.check(abs(ts['Time'][-1] - float(last)) <= 1e-9,
         'the series ends at the last write time %s' % last, failures)
sr.check(field > 0 and abs(est - field) <= 1e-9*field,
         'walls: estimate %.6e kg = face-field sum %.6e kg (> 0)'
         % (est, field), failures)
sr.check(nStick > 0 and abs(field - nStick*mParcel) <= 1e-9*field
         and abs(ts['massDeposited'][-1] - field) <= 1e-9*field,
         'face-field sum = %d stuck x m_p = %.6e kg = the balance\'s'
         ' deposited term %.6e kg' % (nStick, nStick*mParcel,
                                      ts['massDeposited'][-1]), failures)
sr.check(0 < lo < est < hi,
         'walls: 95 %% interval [%.6e, %.6e] kg is two-sided and contains'
         ' it' % (lo, hi), failures)
# Equal parcel masses: S^2 = n m_p^2, n_eff = n, x_max = w_M = m_p; at
# n_eff >= 1000 (nEffNormal) the normal interval of docs/physics.md
# ("Statistical uncertainty of deposits"): lower = M - z sqrt(S^2), upper
# with one more parcel of w = m_p added, M + w + z sqrt(S^2 + w^2), where
# z = Phi^-1(0.975) = 1.959964 (A&S 26.2)
z = 1.959964
loExpected = field - z*mParcel*math.sqrt(nStick)
hiExpected = field + mParcel + z*mParcel*math.sqrt(nStick + 1)
sr.check(nStick >= 1000 and abs(lo - loExpected) <= 1e-6*field
         and abs(hi - hiExpected) <= 1e-6*field,
         'walls: interval = [M - z m_p sqrt(n), M + m_p + z m_p sqrt(n + 1)]'
         ' = [%.6e, %.6e] kg (n = %d >= 1000, normal)'
         % (loExpected, hiExpected, nStick), failures)

# w_M, the largest contribution one parcel can make (the upper end's extra
# parcel), comes from the parcels present: the mapped 6 mm grains, m_p, at
# every step (no injector says anything here)
wM = ts.get('largestContribution', [])
sr.check(len(wM) == nSteps and all(abs(w - mParcel) <= 1e-9*mParcel
                                   for w in wM),
         'largest contribution w_M = m_p = %.6e kg at every step (%s)'
         % (mParcel, ('%.6e .. %.6e kg' % (min(wM), max(wM))) if wM
            else 'no column'), failures)

# Before the first parcel sticks the deposit is empty: its upper end is the
# one-sided bound -ln(1 - c) w_M = -ln(0.05) m_p (docs/physics.md, "No
# stuck parcel"), also at the first step, whose parcels are all mapped
empty = [k for k in range(nSteps) if ts['walls_nStick'][k] == 0]
bound = -math.log(0.05)*mParcel
sr.check(empty and empty[0] == 0 and all(
    abs(ts['walls_massDepositedHigh95'][k] - bound) <= 1e-9*bound
    for k in empty),
    'walls: empty deposit at %d steps from the first, 95 %% upper bound'
    ' -ln(0.05) m_p = %.6e kg at each (first step: %.6e kg)'
    % (len(empty), bound, ts['walls_massDepositedHigh95'][0]), failures)

# (b) the log's last 'deposit walls:' line prints that mass and interval
log = open(os.path.join(stage2, 'log.icoUncoupledKinematicParcelFoam')).read()
lines = log.splitlines()
deposit = [l.strip() for l in lines if 'deposit walls:' in l]
m = re.match(r'deposit walls:\s+([0-9.eE+-]+) kg', deposit[-1]) \
    if deposit else None
printed = float(m.group(1)) if m else 0.0
sr.check(m is not None and abs(printed - field) <= 1e-5*field
         and '< ' not in deposit[-1] and ' 0 kg' not in deposit[-1],
         'the log prints the walls deposit %.6e kg with its interval: %r'
         % (field, deposit[-1] if deposit else None), failures)
# ... and never says that nothing can deposit: 3300 parcels are present
nothing = [l for l in deposit if 'nothing can deposit' in l]
sr.check(len(deposit) == nSteps and not nothing,
         'no "deposit walls:" line of the %d says that nothing can deposit'
         ' (%d do, first: %r)' % (len(deposit), len(nothing),
                                  nothing[0] if nothing else None), failures)

# (d) the total counter line has plain numbers, the sums of the patch lines
totals = [i for i, l in enumerate(lines) if 'Snow interaction (impacts' in l]
ok = False
text = None
if totals:
    i = totals[-1]
    text = lines[i].split(':', 1)[1].strip()
    try:
        number, mass = [[float(x) for x in part.split(',')]
                        for part in text.split('/')]
        patchRows = []
        for l in lines[i + 1:]:
            mp = re.match(r'\s+- (\w+): (.*)$', l)
            if not mp:
                break
            patchRows.append([[float(x) for x in part.split(',')]
                              for part in mp.group(2).split('/')])
        ok = (len(patchRows) == 4 and all(
            abs(number[k] - sum(r[0][k] for r in patchRows)) < 0.5
            and abs(mass[k] - sum(r[1][k] for r in patchRows))
            <= 1e-5*max(mass[k], 1e-30) for k in range(len(number))))
    except ValueError:
        ok = False
sr.check(ok and not any(c in text for c in '{}()'),
         'the total counter line has plain numbers, the sums of the 4 patch'
         ' lines: %r' % text, failures)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
