#!/usr/bin/env python3
# snowFoam test rankAgreement | GPL-3.0-or-later (see LICENSE)
# Usage: check.py   (in the run directory: off-np1 .. on-np4)
# Deposits of 1, 2 and 4 ranks: equal to round-off without dispersion,
# equal within the 95 % interval of their difference with dispersion.
import math
import os
import re
import sys
from statistics import NormalDist
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

T = '0.15'                  # endTime (system/controlDict)
NCELLS = 20*8*8             # system/blockMeshDict
NPLATE = 64                 # plate faces (8 x 8)
RANKS = (1, 2, 4)
SENSORS = ('plateAll', 'plateCorner')
REL = 1e-10                 # round-off: relative difference
WORKTOL = 1e-2              # parcel steps: relative (see below)
failures = []


def check(ok, message):
    sr.check(ok, message, failures)


def rel(a, b):
    return abs(a - b)/max(abs(a), abs(b), 1e-300)


def internal_field(case, field):
    """Cell values of a volScalarField written in ASCII."""
    text = open(os.path.join(case, T, field)).read()
    m = re.search(r'internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*'
                  r'\((.*?)\)\s*;', text, flags=re.S)
    if m:
        vals = [float(x) for x in m.group(2).split()]
        if len(vals) != int(m.group(1)):
            raise ValueError('%s/%s: bad list' % (case, field))
        return vals
    m = re.search(r'internalField\s+uniform\s+([^;]+);', text)
    return [float(m.group(1))]*NCELLS


def work_log(case, np):
    """The last 'Parcel work' report of the run's log: total, cells, and
    per processor min, max, imbalance."""
    log = 'log.snowParcelFoam' if np == 1 else 'log.snowParcelFoam.parallel%d' % np
    text = open(os.path.join(case, log)).read()
    rows = re.findall(
        r'Parcel work of cloud \S+ \(\S+\): (\S+) parcel steps in (\d+) cells'
        r'.*?\n\s+per processor: min (\S+), max (\S+), imbalance max/mean'
        r' (\S+)', text)
    if not rows:
        raise ValueError('%s: no parcel work report' % log)
    return [float(x) for x in rows[-1]]


def step_wise(case, np):
    """The step-wise imbalance of the run's last 'Parcel work' report
    (parallel runs): the busiest rank's work summed over the steps over the
    mean's."""
    log = 'log.snowParcelFoam.parallel%d' % np
    rows = re.findall(r'step-wise balance: .* over (\d+) time steps / the'
                      r' mean\'s (\S+)', open(os.path.join(case, log)).read())
    if not rows:
        raise ValueError('%s/%s: no step-wise balance' % (case, log))
    return int(rows[-1][0]), float(rows[-1][1])


def last(series):
    return {k: v[-1] for k, v in series.items()}


def same_run(case, ts1, sen1):
    """Patch counts equal and masses to REL of the serial run's, sensors
    too."""
    a, b = last(ts1), last(sr.interaction_series(case))
    for col, v in a.items():
        if col in ('Time', 'massBalanceError'):
            continue
        if col.split('_')[-1].startswith('n'):
            if b[col] != v:
                return False
        elif rel(b[col], v) > REL:
            return False
    for s in SENSORS:
        r = sr.sensor_rows(case, s)[-1]
        if r['stuck'] != sen1[s]['stuck'] or \
                rel(r['mass_kg'], sen1[s]['mass_kg']) > REL:
            return False
    return True


# --- every run: mass balance and something deposited ------------------------
runs = {}
for disp in ('off', 'on'):
    for np in RANKS:
        case = '%s-np%d' % (disp, np)
        ts = sr.interaction_series(case)
        sensors = {s: sr.sensor_rows(case, s)[-1] for s in SENSORS}
        runs[disp, np] = (case, ts, sensors)
        check(max(ts['massBalanceError']) <= 1e-10,
              '%s: mass balance closes every step (max %.1e)'
              % (case, max(ts['massBalanceError'])))
        check(ts['plate_nStick'][-1] >= 50 and sensors['plateCorner']['stuck'] >= 10,
              '%s: %d parcels stuck on the plate, %d in plateCorner'
              % (case, ts['plate_nStick'][-1], sensors['plateCorner']['stuck']))

# --- dispersion off: round-off agreement -------------------------------------
case1, ts1, sen1 = runs['off', 1]
end1 = last(ts1)
steps1 = internal_field(case1, 'parcelSteps')
work1 = work_log(case1, 1)
check(len(steps1) == NCELLS and sum(steps1) > 0 and
      abs(sum(steps1) - work1[0]) <= 0.5,
      '%s: parcelSteps field sums to the reported %d parcel steps'
      % (case1, work1[0]))
for np in RANKS[1:]:
    case, ts, sen = runs['off', np]
    end = last(ts)
    # every per-patch count and mass of the last step, the airborne mass
    worst, worstCol = 0.0, ''
    countsEqual = True
    for col, v1 in end1.items():
        if col in ('Time', 'massBalanceError'):
            continue
        if col.split('_')[-1].startswith('n'):
            countsEqual = countsEqual and end[col] == v1
        else:
            r = rel(end[col], v1)
            if r > worst:
                worst, worstCol = r, col
    check(countsEqual, '%s: every patch count (impacts, sticks, rebounds,'
          ' escapes) equals serial' % case)
    check(worst <= REL, '%s: every patch mass and the airborne mass equal'
          ' serial, largest relative difference %.1e (%s) <= %.0e'
          % (case, worst, worstCol or '-', REL))
    for s in SENSORS:
        a, b = sen1[s], sen[s]
        r = max(rel(a['mass_kg'], b['mass_kg']),
                rel(a['massStdErr_kg'], b['massStdErr_kg']))
        check(a['stuck'] == b['stuck'] and r <= REL,
              '%s: sensor %s %.10e kg (%d stuck) = serial %.10e kg, relative'
              ' difference %.1e' % (case, s, b['mass_kg'], b['stuck'],
                                    a['mass_kg'], r))
    f1 = sr.patch_values(case1, T, 'kinematicCloud:snowMass', 'plate')
    f = sr.patch_values(case, T, 'kinematicCloud:snowMass', 'plate')
    r = max((rel(x, y) for x, y in zip(f1, f) if max(x, y) > 0), default=1.0)
    check(len(f1) == NPLATE and len(f) == NPLATE and r <= REL,
          '%s: reconstructed deposit snowMass equals serial face by face'
          ' (largest relative difference %.1e)' % (case, r))
    # The measured work: the same steps in the same cells, to the tracking's
    # round-off: a parcel's position after a processor transfer equals the
    # serial one to round-off, which moves a few sub-step boundaries (the
    # cells downstream of the processor boundary differ by a few steps; the
    # deposits, whole parcels, do not).  A decomposition weight needs far
    # less than WORKTOL.
    steps = internal_field(case, 'parcelSteps')
    work = work_log(case, np)
    l1 = sum(abs(x - y) for x, y in zip(steps1, steps))/sum(steps1)
    check(len(steps) == NCELLS and l1 <= WORKTOL,
          '%s: parcel steps per cell (reconstructed) equal serial: sum of'
          ' |differences| %.1e of the total <= %.0e' % (case, l1, WORKTOL))
    check(abs(sum(steps) - work[0]) <= 0.5 and
          rel(work[0], work1[0]) <= WORKTOL and work[2] > 0,
          '%s: %d parcel steps (serial %d, relative %.1e), = the field; per'
          ' rank min %d, max %d, imbalance max/mean %.3f'
          % (case, work[0], work1[0], rel(work[0], work1[0]), work[2],
             work[3], work[4]))
    # The step-wise imbalance: sum_t max_p W_pt >= max_p sum_t W_pt (the
    # busiest rank of the run is at most the busiest of each step) and
    # <= sum_t sum_p W_pt (= np times the mean): between the totals'
    # imbalance and np; over the run's time steps
    nStepsSw, sw = step_wise(case, np)
    nSteps = len(ts['Time'])
    check(work[4]*(1 - 1e-12) <= sw <= np*(1 + 1e-12) and nStepsSw == nSteps,
          '%s: step-wise imbalance %.4f over %d steps (the run has %d),'
          ' between the totals\' %.4f and %d ranks'
          % (case, sw, nStepsSw, nSteps, work[4], np))

# --- decomposed by the measured work ------------------------------------------
# hierarchical sorts the cells along x and splits where the cumulative
# weight reaches half the total W: each rank's weight is within one cell's
# weight w_max of W/2.  The run's own steps differ from the weights by the
# tracking round-off, at most the sum of |differences| D per cell.  So
# max/mean <= 1 + 2 (w_max + D)/W.
case = 'off-np2-work'
steps = internal_field(case, 'parcelSteps')
work = work_log(case, 2)
W = sum(steps1)
D = sum(abs(x - y) for x, y in zip(steps1, steps))
bound = 1 + 2*(max(steps1) + D)/W
uniform = work_log('off-np2', 2)[4]
check(work[4] <= bound and work[4] < uniform,
      '%s: decomposed by the serial parcel steps, imbalance max/mean %.4f'
      ' <= %.4f (one-cell bound; by cells alone %.3f)'
      % (case, work[4], bound, uniform))
check(same_run(case, ts1, sen1),
      '%s: deposits equal serial to round-off' % case)

# --- dispersion on: agreement within the intervals ---------------------------
# Each run's sensor reports its standard error; the runs of two
# decompositions are independent in the dispersion (the injected parcels are
# the same, which only lowers the variance of the difference).  z = (M_a -
# M_b)/sqrt(SE_a^2 + SE_b^2); family-wise 95 % over the m comparisons
# (Sidak: each at 1 - 0.95^(1/m)).
pairs = [(1, 2), (1, 4), (2, 4)]
m = len(pairs)*len(SENSORS)
alpha = 1 - 0.95**(1/m)
zCrit = NormalDist().inv_cdf(1 - alpha/2)
print('dispersion on: %d comparisons, each at |z| <= %.2f (family-wise 95 %%)'
      % (m, zCrit))
for a, b in pairs:
    for s in SENSORS:
        ra, rb = runs['on', a][2][s], runs['on', b][2][s]
        se = math.hypot(ra['massStdErr_kg'], rb['massStdErr_kg'])
        z = (ra['mass_kg'] - rb['mass_kg'])/se
        check(abs(z) <= zCrit,
              'dispersion on, %s: %d ranks %.4e +- %.1e kg vs %d ranks %.4e'
              ' +- %.1e kg: difference %.2f combined SE (relative %.1e)'
              % (s, a, ra['mass_kg'], ra['massStdErr_kg'], b, rb['mass_kg'],
                 rb['massStdErr_kg'], z, rel(ra['mass_kg'], rb['mass_kg'])))
# The dispersion acts: the decompositions differ, and differ from no
# dispersion (else the check above cannot fail)
for np in RANKS[1:]:
    d = max(rel(runs['on', 1][2][s]['mass_kg'], runs['on', np][2][s]['mass_kg'])
            for s in SENSORS)
    check(d > 1e-6, 'dispersion on: %d ranks differ from serial (largest'
          ' relative difference %.1e): the generator is per processor' % (np, d))
d = max(rel(runs['on', 1][2][s]['mass_kg'], runs['off', 1][2][s]['mass_kg'])
        for s in SENSORS)
check(d > 1e-6, 'dispersion on differs from off (relative %.1e)' % d)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
