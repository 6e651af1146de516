#!/usr/bin/env python3
# snowFoam test twoStage | GPL-3.0-or-later (see LICENSE)
# Checks the mass balance of stage 2 (run directory stage2).
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

failures = []
# The two parcels of badInput/constant/injections: one 50 um ice grain each
mParcel = 917*math.pi*(50e-6)**3/6
ts = sr.interaction_series('stage2')

sr.check(all(m == 0 for m in ts['massInjected']),
         'stage 2 injects nothing', failures)
sr.check(all(abs(m - 2*mParcel) <= 1e-9*mParcel for m in ts['massInitial']),
         'initial mass %.6e kg = the 2 mapped parcels (%.6e kg)'
         % (ts['massInitial'][-1], 2*mParcel), failures)
err = max(ts['massBalanceError'])
sr.check(err <= 1e-10 and len(ts['Time']) >= 10,
         'mass balance closes at every one of %d steps (max %.1e)'
         % (len(ts['Time']), err), failures)
sr.check(ts['wall_nStick'][-1] == 1 and
         abs(ts['massDeposited'][-1] - mParcel) <= 1e-9*mParcel,
         'the slow mapped parcel sticks (%d stuck, %.6e kg deposited)'
         % (ts['wall_nStick'][-1], ts['massDeposited'][-1]), failures)

# The deposit estimate of the mapped stage comes from the parcels' own
# masses (no injector ran, so no injected mean exists): the per-patch
# estimate equals the face field summed over the patch (a different code
# path: the registered field snowMass, written by the deposit) and its 95 %
# interval is two-sided and contains it.  One stuck parcel: the gamma
# (Garwood) interval of one count, lower = m G^-1(0.025; 1)
# = m (-ln 0.975) = 0.0253 m.
last = os.path.join('stage2', sorted(
    (d for d in os.listdir('stage2') if d.replace('.', '').isdigit()
     and float(d) > 0), key=float)[-1])
field = sum(sr.patch_values('stage2', os.path.basename(last),
                            'kinematicCloud:snowMass', 'wall'))
est = ts['wall_massDeposited'][-1]
lo, hi = ts['wall_massDepositedLow95'][-1], ts['wall_massDepositedHigh95'][-1]
sr.check(abs(est - field) <= 1e-9*max(field, 1e-30) and field > 0,
         'patch estimate %.6e kg = face-field sum %.6e kg' % (est, field),
         failures)
sr.check(abs(lo - (-math.log(0.975))*mParcel) <= 1e-6*mParcel
         and lo < est < hi,
         'two-sided 95 %% interval [%.4e, %.4e] kg contains it (lower ='
         ' -ln(0.975) m = %.4e kg)' % (lo, hi, -math.log(0.975)*mParcel),
         failures)
log = open(os.path.join('stage2', 'log.icoUncoupledKinematicParcelFoam')).read()
deposit = [l for l in log.splitlines() if 'deposit wall:' in l]
sr.check(deposit and ' 0 kg' not in deposit[-1] and '1 parcels' in deposit[-1],
         'the log reports the deposit with its interval: %r'
         % (deposit[-1].strip() if deposit else None), failures)
totals = [l for l in log.splitlines() if 'Snow interaction (impacts' in l]
sr.check(totals and not any(c in totals[-1].split(':', 1)[1] for c in '{}()'),
         'the total counter line has plain numbers: %r'
         % (totals[-1].split(':', 1)[1].strip() if totals else None),
         failures)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
