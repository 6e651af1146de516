#!/usr/bin/env python3
# snowFoam tutorial test ahmedBodyTransient | GPL-3.0-or-later (see LICENSE)
# Checks the outputs of 'Allrun -transient -test' of
# tutorials/snowParcelFoam/ahmedBody (run directory: argv[1]): every number
# of results/transient.txt is finite and equals what the solver wrote
# (sensor series, snowInteraction.dat, snowMassBalance.dat, VTK maps); the
# intervals are present and contain the estimates; the differences, their
# 95 % intervals and the significance verdicts follow from the two runs;
# the mass balance closes; the injected mass and the driving time are
# those set by the inputs; the replay read the transient record.
import math
import os
import re
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '../../lib'))
import snowResults as sr

case = sys.argv[1]
failures = []
Z = 1.959963984540054
NUM = r'([-+0-9.eEinfa]+)'

# Settings of Allrun.transient -test (its header): 8 windows of one flow
# period 0.0625 s after one of spin-up; 2 wheels x 5 g/s of snow
# (snow/constant/injection.self); 12 s of driving (Allrun.snow -test:
# 2 shots of 6 s)
PERIOD, NWIN = 0.0625, 8
END = (NWIN + 1)*PERIOD
INJECTED = 2*5e-3*END
DRIVE = 12.0
SENSORS = ('rearCamera', 'rearWindow', 'frontRadar', 'sideLidar')
runs = {'frozen': os.path.join(case, 'transient-snow-frozen'),
        'replay': os.path.join(case, 'transient-snow-replay')}


def close(a, b, rel=2e-3, absTol=1e-14):
    return abs(a - b) <= max(rel*max(abs(a), abs(b)), absTol)


def finite(*xs):
    return all(math.isfinite(x) for x in xs)


text = open(os.path.join(case, 'results', 'transient.txt')).read()
lines = text.splitlines()


def section(title):
    out, inside = [], False
    for line in lines:
        if line.startswith('## '):
            inside = line.startswith('## ' + title)
            continue
        if inside and line.strip():
            out.append(line)
    sr.check(len(out) > 0, 'transient.txt has the section "%s"' % title,
             failures)
    return out


def record_lines(sec, names):
    """name -> run -> (mass, se, low, high, impacts, stuck)"""
    pat = re.compile(r'^(\w+)\s+(frozen|replay)\s+' + r'\s+'.join([NUM]*2)
                     + r'\s+\[\s*' + NUM + r',\s*' + NUM + r'\]\s+'
                     + r'\s+'.join([NUM]*2))
    out = {}
    for line in sec:
        m = pat.match(line)
        if m and m.group(1) in names:
            out.setdefault(m.group(1), {})[m.group(2)] = \
                [float(m.group(k)) for k in range(3, 9)]
    return out


def check_verdict(sec, name, a, b):
    """a, b: (mass, se, low, high, stuck) of frozen and replay from the
    solver's files; the verdict line of name in sec must follow."""
    v = [l for l in sec if l.strip().startswith(name + ':')]
    if len(v) != 1:
        sr.check(False, '%s: one verdict line (found %d)' % (name, len(v)),
                 failures)
        return
    v = v[0]
    if a[4] == 0 and b[4] == 0:
        sr.check('no snow in either run' in v and v.endswith('significant no'),
                 '%s: no stuck parcel in either run, reported as such with '
                 'no significance' % name, failures)
        return
    if a[4] == 0 or b[4] == 0:
        zero, other = (a, b) if a[4] == 0 else (b, a)
        sig = other[2] > zero[3]
        sr.check('one run only' in v
                 and v.endswith('significant ' + ('yes' if sig else 'no')),
                 '%s: snow in one run only, significant %s (low95 %.3g vs '
                 'upper bound %.3g)' % (name, sig, other[2], zero[3]),
                 failures)
        return
    m = re.search(r'difference ' + NUM + r' \+- ' + NUM + r' kg \(SE\), 95 % '
                  r'interval \[' + NUM + r', ' + NUM + r'\] kg, z = ' + NUM
                  + r': significant (yes|no)', v)
    if not m:
        sr.check(False, '%s: verdict line parses: %s' % (name, v), failures)
        return
    d, s, lo, hi, z = (float(m.group(k)) for k in range(1, 6))
    dd, ss = b[0] - a[0], math.hypot(a[1], b[1])
    sr.check(finite(d, s, lo, hi, z) and close(d, dd) and close(s, ss)
             and close(lo, dd - Z*ss) and close(hi, dd + Z*ss)
             and abs(z - dd/ss) <= 0.01
             and m.group(6) == ('yes' if abs(dd/ss) > Z else 'no'),
             '%s: difference %.4g +- %.3g kg, 95 %% interval [%.4g, %.4g], '
             'z = %.2f, significant %s (recomputed: %.4g +- %.3g)'
             % (name, d, s, lo, hi, z, m.group(6), dd, ss), failures)


# --- sensors -----------------------------------------------------------------
sec = section('Sensors at the end')
rec = record_lines(sec, SENSORS)
for name in SENSORS:
    solver = {}
    for run, d in runs.items():
        rows = sr.time_series(os.path.join(d, 'postProcessing', 'snowSensors',
                                           '0', name + '.dat'))
        last = {k: v[-1] for k, v in rows.items()}
        solver[run] = (last['mass_kg'], last['massStdErr_kg'],
                       last['low95_kg'], last['high95_kg'], last['stuck'])
        got = rec.get(name, {}).get(run)
        if got is None:
            sr.check(False, '%s %s: line in transient.txt' % (name, run),
                     failures)
            continue
        mass, se, lo, hi, imp, stuck = got
        sr.check(finite(*got) and close(mass, last['mass_kg'])
                 and close(se, last['massStdErr_kg'])
                 and close(lo, last['low95_kg'])
                 and close(hi, last['high95_kg'])
                 and imp == last['impacts'] and stuck == last['stuck'],
                 '%s %s: mass %.4g kg, SE %.3g, 95 %% [%.4g, %.4g], %d '
                 'impacts, %d stuck as in the sensor file'
                 % (name, run, mass, se, lo, hi, imp, stuck), failures)
        sr.check(hi > 0 and lo <= mass <= hi,
                 '%s %s: 95 %% interval present (upper %.3g > 0) and holds '
                 'the mass' % (name, run, hi), failures)
        sr.check(close(last['drivingTime_s'], DRIVE),
                 '%s %s: %.4g s of driving (expected %g s)'
                 % (name, run, last['drivingTime_s'], DRIVE), failures)
    check_verdict(sec, name, solver['frozen'], solver['replay'])

# --- patches -----------------------------------------------------------------
sec = section('Patches at the end')
rec = record_lines(sec, ('body', 'stilts'))
series = {run: sr.interaction_series(d) for run, d in runs.items()}
for patch in ('body', 'stilts'):
    solver = {}
    for run in runs:
        ts = series[run]
        last = {k: v[-1] for k, v in ts.items()}
        p = patch + '_massDeposited'
        solver[run] = (last[p], last[p + 'StdErr'], last[p + 'Low95'],
                       last[p + 'High95'], last[patch + '_nStick'])
        got = rec.get(patch, {}).get(run)
        if got is None:
            sr.check(False, '%s %s: line in transient.txt' % (patch, run),
                     failures)
            continue
        mass, se, lo, hi, imp, stuck = got
        sr.check(finite(*got) and close(mass, solver[run][0])
                 and close(se, solver[run][1]) and close(lo, solver[run][2])
                 and close(hi, solver[run][3]) and hi > 0
                 and lo <= mass <= hi
                 and imp == last[patch + '_nImpact']
                 and stuck == last[patch + '_nStick'],
                 '%s %s: deposit %.4g kg, 95 %% [%.4g, %.4g], %d impacts as '
                 'in snowInteraction.dat' % (patch, run, mass, lo, hi, imp),
                 failures)
    check_verdict(sec, patch, solver['frozen'], solver['replay'])

# --- mass balance ------------------------------------------------------------
sec = section('Mass balance')
for run in runs:
    ts = series[run]
    inj = ts['massInjected'][-1]
    lhs = inj + ts['massInitial'][-1] + ts['massExtrapolated'][-1]
    rhs = (ts['massAirborne'][-1] + ts['massDeposited'][-1]
           + ts['massEscaped'][-1] + ts['massMelted'][-1])
    err = max(abs(x) for x in ts['massBalanceError'])
    # massBalanceTolerance of SnowMassBalance (default 1e-8, relative)
    sr.check(abs(lhs - rhs) <= 1e-8*lhs and err <= 1e-8,
             '%s: mass balance closes (in %.6g = out %.6g kg, largest step '
             'error %.1e)' % (run, lhs, rhs, err), failures)
    m = [re.match(r'^%s\s+in %s = out %s .*error of a step %s$'
                  % (run, NUM, NUM, NUM), l) for l in sec]
    m = [x for x in m if x]
    sr.check(len(m) == 1 and close(float(m[0].group(1)), lhs)
             and close(float(m[0].group(2)), rhs)
             and float(m[0].group(3)) <= 1e-8,
             '%s: transient.txt reports the balance the solver wrote' % run,
             failures)
    # Injection: 5 g/s per wheel, 2 wheels, over the run (injection.self)
    sr.check(close(inj, INJECTED, rel=2/1125.0),
             '%s: injected %.6g kg (2 x 5 g/s x %g s = %.6g kg)'
             % (run, inj, END, INJECTED), failures)

# --- impacts by region -------------------------------------------------------
row = re.compile(r'^(\w+(?: \w+)?)\s+' + r'\s+'.join([NUM + r' \+-\s+' + NUM]*3)
                 + r'\s+\[\s*' + NUM + r',\s*' + NUM + r'\]\s+' + NUM
                 + r' (yes|no) \(\|t\| > ' + NUM + r', (\d+) dof\)$')
for title, col in (('Body and stilts, impacts', '_nImpact'),
                   ('Body and stilts, stuck parcels', '_nStick')):
    sec = section(title)
    rows = [row.match(l) for l in sec[1:]]
    sr.check(len(rows) > 0 and all(rows),
             '%s: every region row parses' % title, failures)
    rows = [r for r in rows if r]
    tot = {'frozen': 0.0, 'replay': 0.0}
    ok = True
    for r in rows:
        Ta, SEa, Tb, SEb, d, se, lo, hi, t = (float(r.group(k))
                                             for k in range(2, 11))
        q = float(r.group(12))
        tot['frozen'] += Ta
        tot['replay'] += Tb
        ok = ok and finite(Ta, SEa, Tb, SEb, d, se, lo, hi, t, q)
        # Printed to the unit (%.0f, rounding error <= 0.5 each) and t to
        # 0.01: the tolerances are the propagated rounding errors
        ok = ok and abs(d - (Tb - Ta)) <= 1.5 \
            and abs(se - math.hypot(SEa, SEb)) <= 1.25
        ok = ok and abs(lo - (d - q*se)) <= 1.0 + 0.5*q \
            and abs(hi - (d + q*se)) <= 1.0 + 0.5*q
        if se >= 1:
            ok = ok and abs(t - d/se) <= 0.005 + (0.5 + 0.5*abs(t))/se
        if se > 0:
            ok = ok and (r.group(11) == 'yes') == (abs(t) > q)
    sr.check(ok, '%s: totals, batch-means SE, 95 %% intervals, t and '
             'significance consistent in %d regions' % (title, len(rows)),
             failures)
    # The regions cover the body and stilts: their totals over windows
    # 2..9 are the counters' increments from t = 0.0625 to 0.5625 s
    for run in runs:
        ts = series[run]
        i0 = min(range(len(ts['Time'])),
                 key=lambda i: abs(ts['Time'][i] - PERIOD))
        inc = sum(ts[p + col][-1] - ts[p + col][i0] for p in ('body', 'stilts'))
        sr.check(abs(tot[run] - inc) <= 0.5*len(rows) + 0.5,
                 '%s %s: regions sum to %.0f, counters grew by %.0f over the '
                 'windows' % (title, run, tot[run], inc), failures)

# --- the flow record and the replay -----------------------------------------
m = re.search(r'Cd of the body over the record .*: mean ' + NUM + ', sd '
              + NUM, text)
sr.check(m is not None and finite(float(m.group(1)), float(m.group(2)))
         and float(m.group(2)) > 0,
         'transient flow: Cd varies over the record (sd %s)'
         % (m.group(2) if m else '?'), failures)
logs = {run: open(os.path.join(d, 'log.snowParcelFoam')).read()
        for run, d in runs.items()}
nRead = len(re.findall(r'Flow snapshots: reading processor0/', logs['replay']))
# 25 snapshots, cycled 9 times: every one read once per cycle (two held)
sr.check(nRead >= 25*(NWIN + 1) - 1
         and 'multi-shot window is 1 flow period' in logs['replay'],
         'replay: %d snapshot reads on processor0 (>= %d), window = 1 period'
         % (nRead, 25*(NWIN + 1) - 1), failures)
sr.check('Flow snapshots' not in logs['frozen'],
         'frozen: no flow snapshots read', failures)
# snowCRW computes its carrier fields (k, epsilon, nu, grad sqrt(2k/3), the
# friction velocity) again only when U, k or nu changed: once for the
# frozen flow, every step for the replayed one (its fields change in place
# every step)
for run, expect in (('frozen', lambda n: 1), ('replay', lambda n: n)):
    up = re.findall(r'snowCRW: intercepted parcels \d+, mass \S+ kg; carrier'
                    r' fields computed (\d+) times', logs[run])
    nSteps = len(re.findall(r'^Time = ', logs[run], re.M))
    sr.check(bool(up) and nSteps > 0 and int(up[-1]) == expect(nSteps),
             '%s: snowCRW carrier fields computed %s times in %d steps'
             ' (expected %d)' % (run, up[-1] if up else '?', nSteps,
                                 expect(nSteps)), failures)

if failures:
    print('%d check(s) FAILED' % len(failures))
    sys.exit(1)
print('all checks passed')
