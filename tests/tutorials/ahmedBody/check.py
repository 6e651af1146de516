#!/usr/bin/env python3
# snowFoam tutorial test ahmedBody | GPL-3.0-or-later (see LICENSE)
# Checks the outputs of 'Allrun -test' of tutorials/snowParcelFoam/ahmedBody
# (run directory: argv[1]) and the serial re-run of the self-contamination
# snow case without dispersion against its parallel twin (argv[2], argv[3]).
import glob
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

case, serial, parallel = sys.argv[1:4]
failures = []

# Drag: Ahmed et al. (1984) Cd = 0.285 for the 25 deg body; the coarse test
# mesh (45k cells, no layers) measured 0.33 (tutorial README): accept
# 0.25-0.40 so that a broken flow (Cd of thousands early on, notes) fails
text = open(os.path.join(case, 'results/Cd.txt')).read()
m = re.search(r'body:\s+Cd mean = ([0-9.eE+-]+)', text)
cd = float(m.group(1)) if m else float('nan')
sr.check(0.25 <= cd <= 0.40, 'flow: Cd = %.3f (published 0.285)' % cd,
         failures)

runs = ('self', 'self-depositPhysics', 'thirdParty',
        'thirdParty-depositPhysics', 'thirdParty-depositPhysics-halfShot',
        'thirdParty-heatedRadar', 'self-agglomerate',
        'thirdParty-agglomerate', 'self-stock', 'thirdParty-stock')
SENSORS = ('frontRadar', 'rearCamera', 'sideLidar', 'rearWindow', 'base')
for scenario in runs:
    d = os.path.join(case, 'snow-' + scenario)
    ts = sr.interaction_series(os.path.join(d))
    err = max(ts['massBalanceError'])
    sr.check(err <= 1e-10 and len(ts['Time']) > 10,
             '%s: mass balance closes in all %d steps (max %.1e)'
             % (scenario, len(ts['Time']), err), failures)
    sr.check(ts['massInjected'][-1] > 0, '%s: snow injected' % scenario,
             failures)
    sr.check(ts['body_nImpact'][-1] > 0,
             '%s: %d impacts on the body' % (scenario, ts['body_nImpact'][-1]),
             failures)
    # Sensor series exist, parse and end with the summary values
    for s in SENSORS:
        f = os.path.join(d, 'postProcessing/snowSensors/0', s + '.dat')
        rows = [l.split() for l in open(f) if not l.startswith('#')]
        # 11 columns, 12 more (melt water, heat, heater power) where a
        # wall melts grains, and the last two: largestContribution_kg
        # (w_M) and tailDominated
        nCol = 25 if scenario.endswith('heatedRadar') else 13
        sr.check(len(rows) == len(ts['Time']) and len(rows[-1]) == nCol,
                 '%s: sensor series %s parses (%d rows)'
                 % (scenario, s, len(rows)), failures)
    # VTK deposition maps of the body and stilts at the write times
    vtks = sorted(glob.glob(os.path.join(d, 'VTK', 'snowDeposit_*.vtk')))
    ok = bool(vtks)
    for v in vtks:
        t = open(v).read()
        nPoly = int(re.search(r'POLYGONS (\d+)', t).group(1))
        nCell = int(re.search(r'CELL_DATA (\d+)', t).group(1))
        # 8 fields; snowMelted and snowMeltHeatFlux where a wall melts
        nField = 10 if scenario.endswith('heatedRadar') else 8
        ok = ok and nPoly == nCell and nPoly > 100 and \
            t.count('SCALARS') == nField
    sr.check(ok, '%s: %d VTK maps parse' % (scenario, len(vtks)), failures)
    # The dispersion model: snowCRW near-wall, or (-stock) in stock mode
    log = open(os.path.join(d, 'log.snowParcelFoam')).read()
    want = ('snowCRW: stock mode (stochasticDispersionRAS)'
            if scenario.endswith('-stock') else 'snowCRW: near-wall CRW,'
            ' interception false')
    sr.check(want in log, '%s: dispersion %s' % (scenario, want), failures)
    # The impact statistics (snowImpactStats) count the impacts the wall
    # model counts (snowInteraction.dat), on the body and on the stilts
    ist = sr.time_series(os.path.join(
        d, 'postProcessing/lagrangian/kinematicCloud/impactStats/0/'
        'impactStats.dat'))
    for p in ('body', 'stilts'):
        sr.check(len(ist['Time']) == len(ts['Time']) and
                 ist[p + '_n'][-1] == ts[p + '_nImpact'][-1] and
                 (ist[p + '_n'][-1] == 0 or ist[p + '_meanVn'][-1] > 0),
                 '%s: impact statistics: %d impacts on %s (wall model %d),'
                 ' mean V_n %.3g m/s' % (scenario, ist[p + '_n'][-1], p,
                                         ts[p + '_nImpact'][-1],
                                         ist[p + '_meanVn'][-1]), failures)

# Where the physics says snow sticks (thesis sect. 1.1, 5.3): third-party
# grains hit the front at up to the road speed, 25 m/s; the largest (1 mm)
# stick there by collisional melting (e_n = 0 at 25 m/s for R = 0.5 mm on
# ABS, snowRegimeMap), so the front radar is hit and the body gets snow.
# Self-contamination spray reaches the body; in the short test mode it
# rarely sticks (11 of 28000 body impacts in the full run), so only the
# impacts are required there.
tsTp = sr.interaction_series(os.path.join(case, 'snow-thirdParty'))
sr.check(tsTp['body_massStick'][-1] > 0,
         'thirdParty: snow sticks to the body (%.3e kg)'
         % tsTp['body_massStick'][-1], failures)
radar = [l.split() for l in open(os.path.join(
    case, 'snow-thirdParty/postProcessing/snowSensors/0/frontRadar.dat'))
    if not l.startswith('#')]
sr.check(float(radar[-1][3]) > 0, 'thirdParty: %s impacts on the front radar'
         % radar[-1][3], failures)
rem = sr.interaction_series(os.path.join(case, 'snow-thirdParty-depositPhysics'))
sr.check(max(rem['massBalanceError']) <= 1e-10,
         'thirdParty with deposit physics: mass balance closes', failures)

# w_M with resuspension: a resuspended parcel (typeId -2) carries a
# deposit's mass, already extrapolated, and is booked once when it lands
# again, so w_M is the larger of F x the injectors' largest parcel (that
# of the run without deposit physics: the same source) and the largest
# resuspended parcel, which is at most all the mass removed (the former
# code multiplied it by F = 600 too: 0.09 kg against 5e-4 kg removed in
# the full self-contamination run)
for sc in ('self', 'thirdParty'):
    base = sr.interaction_series(os.path.join(case, 'snow-' + sc))
    dp = sr.interaction_series(os.path.join(case, 'snow-%s-depositPhysics'
                                            % sc))
    removed = sum(v[-1] for k, v in dp.items() if k.endswith('_massRemoved'))
    wBase, wDp = base['largestContribution'][-1], dp['largestContribution'][-1]
    sr.check(wBase*(1 - 1e-9) <= wDp <= max(wBase, removed)*(1 + 1e-9),
             '%s-depositPhysics: w_M %.4g kg between that of %s (%.4g kg) and'
             ' the larger of it and the mass removed (%.4g kg)'
             % (sc, wDp, sc, wBase, removed), failures)

# The heated radar cover (275 K, every face of the sensor): nothing sticks,
# every grain that hits melts; the heat per kg is the sensible heat from
# 261 K to 273.15 K, the integral of c_ice = 185 + 6.89 T J/(kg K) (Yen
# 1981, CRREL 81-10), plus L_f = 3.337e5 J/kg (docs/physics.md), and the
# heater power is that heat per second of driving
Tg, Tm = 261.0, 273.15
q = 185*(Tm - Tg) + 6.89/2*(Tm**2 - Tg**2) + 3.337e5
hr = sr.time_series(os.path.join(
    case, 'snow-thirdParty-heatedRadar/postProcessing/snowSensors/0/'
    'frontRadar.dat'))
sr.check(hr['stuck'][-1] == 0 and hr['mass_kg'][-1] == 0 and
         hr['melted_kg'][-1] > 0,
         'heated radar: nothing stuck, %.3e kg melted' % hr['melted_kg'][-1],
         failures)
sr.check(abs(hr['meltHeat_J'][-1] - q*hr['melted_kg'][-1])
         <= 1e-6*q*hr['melted_kg'][-1],
         'heated radar: melt heat %.4e J = %.1f J/kg x melt water'
         % (hr['meltHeat_J'][-1], q), failures)
P = hr['meltHeat_J'][-1]/hr['drivingTime_s'][-1]
sr.check(abs(hr['heatPower_W'][-1] - P) <= 1e-6*P and
         hr['heatPowerLow95_W'][-1] < P < hr['heatPowerHigh95_W'][-1],
         'heated radar: heater power %.4g W = heat / driving time, inside its'
         ' interval [%.3g, %.3g] W' % (hr['heatPower_W'][-1],
                                       hr['heatPowerLow95_W'][-1],
                                       hr['heatPowerHigh95_W'][-1]), failures)

# The agglomerate runs: the option acts on the body (ABS), not on the
# opted-out steel stilts, and the summary compares them with the
# single-grain runs
for r in ('self-agglomerate', 'thirdParty-agglomerate'):
    log = open(os.path.join(case, 'snow-' + r, 'log.snowParcelFoam')).read()
    body = re.search(r'^ +body: snow on ABS .*$', log, re.M)
    stilts = re.search(r'^ +stilts: snow on steel .*$', log, re.M)
    sr.check(body is not None and 'agglomerates of 5e-05 m grains, Z(N) of BAM1'
             in body.group(0) and stilts is not None and
             'agglomerate' not in stilts.group(0),
             '%s: agglomerates on the body, single grains on the stilts' % r,
             failures)

png = os.path.join(case, 'results/sensorMass.png')
sr.check(os.path.exists(png) and open(png, 'rb').read(8) == b'\x89PNG\r\n\x1a\n',
         'sensor mass plot is a PNG', failures)

# The summary: every sensor of every run with its interval or upper bound
# (multi-shot: the exposure in driving time), the on/off and half-shot
# differences with their significance
summary = open(os.path.join(case, 'results/summary.txt')).read()
for r in runs:
    m = re.search(r'^== %s: ([0-9.e+]+) s .* of driving$' % re.escape(r),
                  summary, re.M)
    sr.check(m is not None and float(m.group(1)) > 10,
             'summary: %s reports its driving exposure (%s s)'
             % (r, m.group(1) if m else '?'), failures)
rowsOk = len(re.findall(r'^  (frontRadar|rearCamera|sideLidar|rearWindow|base)'
                        r' +[0-9.e+-]+ +(\[[0-9.e+-]+, [0-9.e+-]+\]|'
                        r'< [0-9.e+-]+ \(none stuck\))', summary, re.M))
sr.check(rowsOk == len(SENSORS)*len(runs),
         'summary: %d of %d sensor rows carry an interval or an upper bound'
         % (rowsOk, len(SENSORS)*len(runs)), failures)
# Near-wall vs stock dispersion per scenario: body, stilts, base and the
# sensors, each a difference with its interval and significance (or none
# stuck in either run), the impacts with z
for sc in ('self', 'thirdParty'):
    m = re.search(r'^== Dispersion, %s: .*?(?=^==|^Intervals)' % sc, summary,
                  re.M | re.S)
    block = m.group(0) if m else ''
    EST = (r'([0-9.e+-]+ \[[0-9.e+-]+, [0-9.e+-]+\]|'
           r'< [0-9.e+-]+ \(none stuck\))')
    DIFF = (r'new %s, stock %s .*new - stock [0-9.e+-]+, 95 %% '
            r'\[[0-9.e+-]+, [0-9.e+-]+\], z = \S+: (not )?significant'
            % (EST, EST))
    rows = [r for r in ('body (patch)', 'stilts (patch)') + SENSORS
            if re.search(r'^  %s +(%s|no parcel stuck in either run)'
                         % (re.escape(r), DIFF), block, re.M)]
    imp = [r for r in ('body impacts', 'base impacts')
           if re.search(r'^  %s +(%s|no impact in either run)' % (r, DIFF),
                        block, re.M)]
    sr.check(len(rows) == 2 + len(SENSORS) and len(imp) == 2,
             'summary: dispersion %s, new vs stock: %d of %d deposits and %d'
             ' of 2 impact counts with interval and significance'
             % (sc, len(rows), 2 + len(SENSORS), len(imp)), failures)
sr.check(summary.count('significant') >= 3 and
         'Multi-shot convergence' in summary and
         summary.count('Agglomerates (50 um grains, BAM1) vs single') == 2 and
         re.search(r'heater power .*: [0-9.e+]+ W, 95 % \[', summary),
         'summary: on/off and half-shot differences with significance',
         failures)

# Replicas (bin/snowReplicas, Allrun.snow -test: R = 3) of the compared
# runs; the on/off and half-shot comparisons are of the replica means with
# Welch's interval, and the deposit-physics runs say "use: replica"
repRuns = ['self', 'self-depositPhysics', 'thirdParty',
           'thirdParty-depositPhysics', 'thirdParty-depositPhysics-halfShot']
uses = {}
for r in repRuns:
    p = os.path.join(case, 'snow-%s/replicas/replicas.dat' % r)
    uses[r] = next((l.split()[2] for l in open(p) if l.startswith('# use:')),
                   None) if os.path.exists(p) else None
sr.check(all(uses[r] == ('replica' if 'depositPhysics' in r else 'parcel')
             for r in repRuns),
         'replicas of the compared runs, the interval to use: %s' % uses,
         failures)
head = ('(replica means; paired 95 % intervals where both ran the same'
        ' seeds, else Welch)')
sr.check(summary.count(head) == 3,
         'summary: the on/off and half-shot comparisons use the replica'
         ' means (%d of 3)' % summary.count(head), failures)

# Common random numbers: the compared runs replicate with the same seeds,
# so every comparison row with a deposit is a paired one; its difference
# and variance gain recomputed here from the replicas' own deposits
# (values.dat): mean of d_k = b_k - a_k, and (s_a^2 + s_b^2)/s_d^2
def replicaValues(r):
    vals = {}
    for line in open(os.path.join(case, 'snow-%s/replicas/values.dat' % r)):
        w = line.split()
        if len(w) >= 5 and not line.startswith('#'):
            vals.setdefault(w[1] + (' (patch)' if w[0] == 'patch' else ''),
                            []).append((int(w[2]), int(w[3]), float(w[4])))
    return {k: sorted(v) for k, v in vals.items()}


def variance(xs):
    m = sum(xs)/len(xs)
    return sum((x - m)**2 for x in xs)/(len(xs) - 1)


nPaired = 0
for block in summary.split('\n== ')[1:]:
    m = re.match(r'.*: (\S+) minus (\S+) \(replica means; paired', block)
    if not m:
        continue
    b, a = m.group(1), m.group(2)
    va, vb = replicaValues(a), replicaValues(b)
    for line in block.splitlines()[2:]:
        row = re.match(r'  (.+?) +(\S+) kg \(.*paired seeds\), 95 % \['
                       r'.*variance gain of the pairing (\S+)', line)
        if not row:
            continue
        key = row.group(1)
        seedsA = [x[1] for x in va[key]]
        ok = seedsA == [x[1] for x in vb[key]]
        xa = [x[2] for x in va[key]]
        xb = [x[2] for x in vb[key]]
        d = [y - x for x, y in zip(xa, xb)]
        dMean = sum(d)/len(d)
        okDiff = abs(float(row.group(2)) - dMean) <= 6e-3*max(
            abs(dMean), 1e-300)
        vd = variance(d)
        gain = (variance(xa) + variance(xb))/vd if vd > 0 else None
        okGain = (row.group(3) == 'inf' if gain is None
                  else abs(float(row.group(3)) - gain) <= 6e-3*gain)
        sr.check(ok and okDiff and okGain,
                 'paired %s minus %s, %s: seeds %s, difference %s (from the'
                 ' replicas %.4g), gain %s (from the replicas %s)'
                 % (b, a, key, seedsA, row.group(2), dMean, row.group(3),
                    gain), failures)
        nPaired += 1
sr.check(nPaired >= 3, 'paired (common random numbers) comparison rows: %d'
         % nPaired, failures)

# The rendered deposition maps (python3-vtk9 off screen): PNGs of the
# expected size that are not blank (bin/snowCheckImage)
checker = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                       '../../../bin/snowCheckImage')
# (the front, where the third-party snow sticks, must show coloured
# deposit faces; the rear may show the bare grey body only)
for view, extra in (('front', []), ('rear', ['-min-coloured', '0'])):
    img = os.path.join(case, 'results/thirdParty_%s.png' % view)
    ok = os.path.exists(img) and subprocess.run(
        [checker] + extra + [img]).returncode == 0
    sr.check(ok, 'deposition map %s is a non-blank PNG' % view, failures)

# Serial vs -np 2 (no dispersion, so both runs are deterministic)
a = sr.interaction_series(os.path.join(serial))
b = sr.interaction_series(os.path.join(parallel))
for col in ('body_nImpact', 'body_nStick', 'ground_nImpact'):
    sr.check(a[col][-1] == b[col][-1], 'serial vs -np 2: %s %d = %d'
             % (col, a[col][-1], b[col][-1]), failures)
for col in ('body_massStick', 'massAirborne', 'massInjected'):
    x, y = a[col][-1], b[col][-1]
    sr.check(abs(x - y) <= 1e-9*max(abs(x), abs(y), 1e-30),
             'serial vs -np 2: %s %.6e = %.6e' % (col, x, y), failures)

# Decomposed by the measured work: each scenario's serial work run wrote
# the measured time of its parcel steps per cell as cellWeight
# (snowParcelWork measure time), and every run used them and reports its
# parcel steps per rank
WORK = re.compile(r'Parcel work of cloud \S+ \(\S+\): (\S+) parcel steps in'
                  r' (\d+) cells.*?\n\s+per processor(?: \(measured time'
                  r' \[ns\]\))?: min (\S+), max (\S+), imbalance max/mean'
                  r' (\S+)')
MEASURED = re.compile(r'written as cellWeight \(measured time of the steps:'
                      r' (\S+) s, the weights in ns per cell\)')
for sc in ('self', 'thirdParty'):
    d = os.path.join(case, 'work-' + sc)
    text = open(os.path.join(d, 'log.snowParcelFoam')).read()
    w, m = WORK.findall(text), MEASURED.findall(text)
    times = [t for t in os.listdir(d) if re.match(r'^[0-9.]+$', t)
             and os.path.exists(os.path.join(d, t, 'cellWeight'))]
    sr.check(w and float(w[-1][0]) > 0 and m and float(m[-1]) > 0 and times,
             'work run %s: %s parcel steps in %s cells, their measured time'
             ' %s s written as cellWeight (%s)'
             % (sc, w[-1][0] if w else '?', w[-1][1] if w else '?',
                m[-1] if m else '?', ', '.join(times)), failures)
# Cyclic slabs (Allrun.snow -slabs, default auto: 1-8 slabs chosen from 8
# time windows of the work run): the work run wrote the
# manual decomposition, its per-rank measured work adds up to the run's
# (snowParcelWork, the time of the steps in ns), and every run was
# decomposed with it
SLABS = re.compile(r'cyclic slabs: (\d+) processors x (\d+) slabs along [xyz],'
                   r' written as .*cellDecomposition.*; measured work \[ns\]'
                   r' per processor \d+\((\S+) (\S+)\), imbalance max/mean'
                   r' (\S+)')
for sc in ('self', 'thirdParty'):
    text = open(os.path.join(case, 'work-' + sc, 'log.snowParcelFoam')).read()
    m, c = MEASURED.findall(text), SLABS.findall(text)
    total = 1e9*float(m[-1]) if m else float('nan')
    ok = bool(m and c) and 'cyclic slabs chosen from 8 time windows' in text \
        and 1 <= int(c[-1][1]) <= 8 and abs(
        float(c[-1][2]) + float(c[-1][3]) - total) <= 1e-6*total
    sr.check(ok, 'work run %s: cyclic slabs %s x %s, measured work %s + %s = '
             '%.6g ns, imbalance %s' % ((sc,) + (c[-1][:4] if c else ('?',) * 4)
                                        + (total,)
                                        + (c[-1][4] if c else '?',)), failures)
for r in runs:
    log = os.path.join(case, 'snow-' + r, 'log.decomposePar')
    text = open(log).read() if os.path.exists(log) else ''
    sr.check('decompositionMethod manual' in text,
             '%s: decomposePar used the cyclic slabs (manual)' % r, failures)
for r in runs:
    text = open(os.path.join(case, 'results/sensors-%s.txt' % r)).read()
    w = WORK.findall(text)
    sr.check('# Decomposition weights: work' in text and w and
             float(w[-1][2]) > 0,
             '%s: decomposed by the measured work; parcel steps per rank min'
             ' %s, max %s, imbalance max/mean %s'
             % ((r,) + (tuple(w[-1][2:]) if w else ('?', '?', '?'))),
             failures)
# The measured work of the twins: the same to the tracking's round-off
# (tests/cases/rankAgreement)
ws = WORK.findall(open(os.path.join(serial, 'log.snowParcelFoam')).read())
wp = WORK.findall(open(glob.glob(os.path.join(parallel,
                                              'log.snowParcelFoam.parallel*'))[0]).read())
x, y = (float(ws[-1][0]), float(wp[-1][0])) if ws and wp else (0.0, 1.0)
sr.check(x > 0 and abs(x - y) <= 1e-2*x,
         'serial vs -np 2: parcel steps %d = %d (relative %.1e)'
         % (x, y, abs(x - y)/max(x, 1)), failures)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
