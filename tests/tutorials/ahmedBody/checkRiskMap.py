#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam tutorial test: snowRiskMap on snowParcelFoam/ahmedBody | GPL-3.0-or-later
#
# checkRiskMap.py MAPDIR RERUNDIR
#
# Checks the test-mode risk map (snowRiskMap -test) of the tutorial:
#  1. the table: every (speed, temperature, sensor, material) once, the
#     interval around the rate, the blocking time m_b/r with its interval
#     [m_b/r_high, m_b/r_low] (docs/riskMap.md);
#  2. the heat map's values equal the single runs' values: recomputed here
#     from each run's sensor series (mass / area / driving time) and the
#     cover material read from the run's kinematicCloudProperties; and one
#     run redone from scratch (RERUNDIR) gives the map's front-radar
#     deposit exactly (the same seeds: the run is deterministic);
#  3. the scaled flows: U of flow-<V> is s = V/V_ref times the base's U
#     (Reynolds-independent scaling), k s^2 times, omega s times;
#  4. the material ordering at the front radar agrees with the regime
#     map's prediction at road speed: the predicted stuck mass fraction of
#     the injected Rosin-Rammler grains (d 250 um, n 1.3, 20 um - 1 mm; a
#     mass distribution) at a normal impact at the road speed, from
#     snowRegimeMap (the thesis's e_n map, eq. 5.5: a grain sticks if
#     V_i <= V_s or e_n = 0); every pair of materials whose measured rates
#     differ significantly (95 %, independent-runs interval: conservative)
#     must be ordered as predicted, and at least one pair must be decided
#     (else the map is too small to test anything: a failure);
#  5. the pictures exist and are not blank (bin/snowCheckImage).
# Exits non-zero on any failure.
#------------------------------------------------------------------------------
import csv
import math
import os
import re
import subprocess
import sys

Z95 = 1.959963984540054
mapDir, rerun = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    print('%s: %s' % ('PASS' if ok else 'FAIL', what))
    if not ok:
        failures.append(what)


def series(path):
    names, last, area = None, None, None
    for line in open(path):
        m = re.match(r'# Sensor \S+: area (\S+) m2', line)
        if m:
            area = float(m.group(1))
        if line.startswith('# Time'):
            names = line[1:].split()
        elif line.strip() and not line.startswith('#'):
            last = line
    v = dict(zip(names, [float(x) for x in last.split()]))
    v['area'] = area
    return v


def foam(entry, path):
    return subprocess.run(['foamDictionary', '-entry', entry, '-value', path],
                          stdout=subprocess.PIPE, universal_newlines=True,
                          check=True).stdout.strip()


# 1. The table -----------------------------------------------------------------
rows = list(csv.DictReader(open(os.path.join(mapDir, 'riskMap.csv'))))
keys = [(r['scenario'], float(r['speed_kmh']), float(r['T_K']), r['sensor'],
         r['material']) for r in rows]
speeds = sorted({k[1] for k in keys})
temps = sorted({k[2] for k in keys})
sensors = sorted({k[3] for k in keys})
mats = sorted({k[4] for k in keys})
check(len(speeds) == 2 and len(temps) == 2 and len(mats) == 2,
      'test map is 2 speeds x 2 temperatures x 2 materials (%s, %s, %s)'
      % (speeds, temps, mats))
check(len(set(keys)) == len(keys) == len(speeds)*len(temps)*len(mats)
      * len(sensors), 'every combination once (%d rows)' % len(keys))
mb = 0.3
for r in rows:
    rate, lo, hi = (float(r[c]) for c in ('rate_kgm2h', 'low95_kgm2h',
                                          'high95_kgm2h'))
    ok = 0 <= lo <= rate <= hi
    tb, tbl, tbh = (float(r[c]) for c in ('tBlock_h', 'tBlockLow95_h',
                                          'tBlockHigh95_h'))
    if rate > 0:
        ok = ok and abs(tb - mb/rate) <= 1e-4*tb
    ok = ok and abs(tbl - mb/hi) <= 1e-4*tbl
    ok = ok and (math.isinf(tbh) if lo == 0 else abs(tbh - mb/lo) <= 1e-4*tbh)
    if not ok:
        check(False, 'row %s: interval or blocking time inconsistent' % r)
check(all(r['flow'] == 'scaled' for r in rows),
      'the test speeds (50, 130 km/h) use the scaled 90 km/h flow, and say so')
summary = open(os.path.join(mapDir, 'summary.txt')).read()
check('scaled from the case\'s flow at 90 km/h' in summary,
      'the summary names the flow used')

# 2. Heat map = single runs -----------------------------------------------------
runsDir = os.path.join(mapDir, 'runs')
single = {}
for name in os.listdir(runsDir):
    d = os.path.join(runsDir, name)
    sc = name.split('-')[0]
    T = float(foam('subModels/snowInteractionCoeffs/T',
                   os.path.join(d, 'constant', 'kinematicCloudProperties')))
    V = float(re.search(r'-V([0-9.]+)-', name).group(1))
    for s in sensors:
        mat = foam('subModels/snowInteractionCoeffs/patches/cover_%s/material'
                   % s, os.path.join(d, 'constant',
                                     'kinematicCloudProperties'))
        v = series(os.path.join(d, 'postProcessing', 'snowSensors', '0',
                                s + '.dat'))
        single[(sc, V, T, s, mat)] = (v['mass_kg']/v['area']
                                      / v['drivingTime_s']*3600, v)
nCells = 0
for s in sensors:
    dat = os.path.join(mapDir, 'heatmap_thirdParty_%s.dat' % s)
    for line in open(dat):
        if line.startswith('#'):
            continue
        i, j, val, mat = line.split()
        V, T = speeds[int(i)], temps[int(j)]
        cands = [(single[k][0], k[4]) for k in single
                 if k[:4] == ('thirdParty', V, T, s)]
        best = min(cands)
        ok = abs(float(val) - best[0]) <= 1e-5*max(best[0], 1e-30) \
            and (mat == best[1] or float(val) == 0)
        nCells += 1
        if not ok:
            check(False, 'heat map %s %g km/h %g K: %s %s, the runs give %s'
                  % (s, V, T, val, mat, best))
check(nCells == len(sensors)*len(speeds)*len(temps),
      'heat maps: %d cells, each the single runs\' best rate' % nCells)
for r in rows:
    k = (r['scenario'], float(r['speed_kmh']), float(r['T_K']), r['sensor'],
         r['material'])
    if abs(float(r['rate_kgm2h']) - single[k][0]) > 1e-5*single[k][0]:
        check(False, 'CSV %s: %s, the run gives %g' % (k, r['rate_kgm2h'],
                                                      single[k][0]))
rerunName = os.path.basename(rerun.rstrip('/'))
orig = series(os.path.join(runsDir, rerunName, 'postProcessing',
                           'snowSensors', '0', 'frontRadar.dat'))
again = series(os.path.join(rerun, 'postProcessing', 'snowSensors', '0',
                            'frontRadar.dat'))
check(orig['mass_kg'] == again['mass_kg'] and orig['stuck'] == again['stuck']
      and orig['impacts'] == again['impacts'],
      'run %s redone from scratch: front radar %g kg, %d stuck, %d impacts'
      ' (map: %g kg, %d, %d)' % (rerunName, again['mass_kg'], again['stuck'],
                                 again['impacts'], orig['mass_kg'],
                                 orig['stuck'], orig['impacts']))

# 3. Scaled flows ---------------------------------------------------------------
num = re.compile(r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?')


def internal(path, n=300):
    text = open(path).read()
    block = text.split('internalField', 1)[1].split('boundaryField', 1)[0]
    vals = num.findall(block)
    return [float(x) for x in vals[2:2 + n]]     # after the type and count


for V in speeds:
    s = V/90.0
    for f, e in (('U', 1), ('k', 2), ('omega', 1)):
        a = internal(os.path.join(mapDir, 'base', '0', f))
        b = internal(os.path.join(mapDir, 'flow-%g' % V, '0', f))
        err = max(abs(y - x*s**e) for x, y in zip(a, b))
        scale = max(abs(x*s**e) for x in a)
        check(len(a) == len(b) > 100 and err <= 1e-12*scale,
              'flow-%g/%s = s^%d x base (s = %.4g), max error %.2g'
              % (V, f, e, s, err))

# 4. Ordering at the front radar vs the regime map ------------------------------


def stuckFraction(mat, T, V):
    """Mass fraction of the Rosin-Rammler grains that stick at V (normal)"""
    dmin, dmax, dbar, n = 20e-6, 1e-3, 250e-6, 1.3
    N = 24
    edges = [dmin*(dmax/dmin)**(i/N) for i in range(N + 1)]
    F = [1 - math.exp(-(d/dbar)**n) for d in edges]
    tot = F[-1] - F[0]
    frac = 0
    for i in range(N):
        d = math.sqrt(edges[i]*edges[i + 1])
        out = subprocess.run(['snowRegimeMap', '-R', repr(d/2), '-T', repr(T),
                              '-material', mat, '-speeds', '(%r)' % V],
                             stdout=subprocess.PIPE, universal_newlines=True,
                             check=True).stdout
        row = [l for l in out.splitlines() if l.strip()
               and not l.startswith('#')][-1].split()
        if row[9] == 'stick' or float(row[7]) == 0:
            frac += (F[i + 1] - F[i])/tot
    return frac


decided = 0
for V in speeds:
    for T in temps:
        pred = {m: stuckFraction(m, T, V/3.6) for m in mats}
        meas = {m: single[('thirdParty', V, T, 'frontRadar', m)] for m in mats}
        for a in mats:
            for b in mats:
                if a >= b:
                    continue
                va, vb = meas[a][1], meas[b][1]
                d = meas[b][0] - meas[a][0]
                f = 3600/va['area']/va['drivingTime_s']
                se = math.hypot(va['massStdErr_kg'], vb['massStdErr_kg'])*f
                sig = abs(d) > Z95*se
                dp = pred[b] - pred[a]
                line = ('front radar %g km/h %g K: %s - %s = %.3g +- %.3g'
                        ' kg/m2/h (%s); predicted stuck fraction %.3f vs %.3f'
                        % (V, T, b, a, d, Z95*se, 'significant' if sig
                           else 'not significant', pred[b], pred[a]))
                if sig and abs(dp) > 0.01:
                    decided += 1
                    check((d > 0) == (dp > 0), 'ordering as predicted: '
                          + line)
                else:
                    print('  (not decided) ' + line)
check(decided >= 1, 'at least one material pair at the front radar decided'
      ' (%d)' % decided)

# 5. Pictures -------------------------------------------------------------------
# the front radar's (it collects snow) with the default thresholds, the
# others (no snow in the test map: bars of upper bounds only) less
tool = os.path.join(os.environ['SNOWFOAM_PROJECT'], 'bin', 'snowCheckImage')
front = [os.path.join(mapDir, '%s_thirdParty_frontRadar.png' % p)
         for p in ('heatmap', 'materials')]
others = [os.path.join(mapDir, '%s_thirdParty_%s.png' % (p, s))
          for p in ('heatmap', 'materials') for s in sensors
          if s != 'frontRadar']
r1 = subprocess.run([tool, '-min-coloured', '0'] + front)
r2 = subprocess.run([tool, '-min-coloured', '0', '-min-foreground', '0.02']
                    + others)
check(r1.returncode == 0 and r2.returncode == 0,
      '%d pictures, not blank' % (len(front) + len(others)))

print('checkRiskMap: %d failure(s)' % len(failures))
sys.exit(1 if failures else 0)
