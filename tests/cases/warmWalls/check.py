#!/usr/bin/env python3
# snowFoam test warmWalls | GPL-3.0-or-later (see LICENSE)
# Usage (in run/):
#   check.py walls uniform parallel restart field multiShot
#   check.py impact steelInterface steelGrain pcInterface steelCold
# Compares the finished runs with the equations (setup.py, setupImpact.py
# and docs/physics.md, "Warm and heated walls"); exits 1 on any failure.
import glob
import json
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr                # noqa: E402

failures = []
CLOUD = 'kinematicCloud:'


def close(a, b, rel=1e-9, absol=1e-30):
    return abs(a - b) <= absol + rel*max(abs(a), abs(b))


def field(case, time, name, patch, nFaces=4):
    """Patch values of a deposit field (a uniform value for every face)."""
    v = sr.patch_values(case, time, CLOUD + name, patch)
    return v*nFaces if len(v) == 1 else v


def fsum(case, time, name, patch):
    return sum(field(case, time, name, patch))


def sensor(case, name):
    return sr.sensor_rows(case, name)


def at(rows, t, key='Time'):
    """The row of time t."""
    for r in rows:
        if abs(r[key] - t) < 1e-9:
            return r
    raise KeyError('no row at %s = %g' % (key, t))


# ---------------------------------------------------------------------------
def walls(runs):
    uniform = runs[0]
    exp = json.load(open(os.path.join(uniform, 'expected.json')))
    tEnd = '0.2'
    M, H, q = exp['melt'], exp['heat'], exp['q']
    m0, N = exp['parcelMass'], exp['nParcels']

    # --- the uniform run against the equations
    c = uniform
    sr.check(close(fsum(c, tEnd, 'snowMelted', 'heated'), M),
             'heated: melt water %.9e kg = F A D = %.9e kg (snowMelted)'
             % (fsum(c, tEnd, 'snowMelted', 'heated'), M), failures)
    sr.check(fsum(c, tEnd, 'snowMeltedParcels', 'heated') == N
             and fsum(c, tEnd, 'snowImpacts', 'heated') == N,
             'heated: all %d parcels that hit it melted' % N, failures)
    sr.check(close(fsum(c, tEnd, 'snowMeltHeat', 'heated'), H),
             'heated: heat %.9g J = F A D (c_ice (T_m - T) + L_f) = %.9g J'
             ' (q = %.6g J/kg)' % (fsum(c, tEnd, 'snowMeltHeat', 'heated'),
                                   H, q), failures)
    sr.check(fsum(c, tEnd, 'snowMass', 'heated') == 0
             and fsum(c, tEnd, 'snowStuck', 'heated') == 0,
             'heated: nothing sticks (no dry-snow regime map)', failures)
    coldMelt = [fsum(c, tEnd, n, 'cold') for n in
                ('snowMelted', 'snowMeltHeat', 'snowMeltedParcels')]
    sr.check(coldMelt == [0, 0, 0]
             and fsum(c, tEnd, 'snowImpacts', 'cold') == N,
             'cold: %d impacts, no melt' % fsum(c, tEnd, 'snowImpacts', 'cold'),
             failures)
    # Heat flux field: heat per face area per second of driving since 0
    area = 0.05*0.05                    # 2 x 2 faces of the 0.1 m wall
    flux = field(c, tEnd, 'snowMeltHeatFlux', 'heated')
    heatF = field(c, tEnd, 'snowMeltHeat', 'heated')
    sr.check(len(flux) == 4 and all(
        close(fl, h/(area*0.2)) for fl, h in zip(flux, heatF)),
        'heated: snowMeltHeatFlux = snowMeltHeat/(area t) on each face '
        '(%s W/m2)' % ', '.join('%.1f' % f for f in flux), failures)
    sr.check(close(sum(f*area for f in flux), H/0.2),
             'heated: sum of the heat flux x area = heat/t = %.6g W' % (H/0.2),
             failures)
    # Standard errors from the parcel contributions (sum of squares)
    se = math.sqrt(fsum(c, tEnd, 'snowMeltHeatSqr', 'heated'))
    sr.check(abs(se/(q*m0*math.sqrt(N)) - 1) < 0.01,
             'heated: heat SE %.6g J = q m0 sqrt(N) = %.6g J within 1 %%'
             ' (equal parcels)' % (se, q*m0*math.sqrt(N)), failures)

    # Per-patch time series and the mass balance
    ts = sr.interaction_series(c)
    last = {k: v[-1] for k, v in ts.items()}
    sr.check(last['heated_nMelted'] == N and close(last['heated_massMelted'], M)
             and last['cold_nMelted'] == 0,
             'time series: heated_nMelted %d, heated_massMelted %.9e kg,'
             ' cold_nMelted %d' % (last['heated_nMelted'],
                                    last['heated_massMelted'],
                                    last['cold_nMelted']), failures)
    sr.check(close(last['heated_meltHeat'], H)
             and close(last['heated_heatPower'], H/0.2)
             and close(last['heated_heatFlux'], H/0.2/exp['Awall'])
             and close(last['heated_meltHeatStdErr'], se)
             and close(last['heated_heatPowerStdErr'], se/0.2),
             'time series: heated_meltHeat %.6g J, heatPower %.6g W,'
             ' heatFlux %.6g W/m2, power SE %.4g W'
             % (last['heated_meltHeat'], last['heated_heatPower'],
                last['heated_heatFlux'], last['heated_heatPowerStdErr']),
             failures)
    sr.check(last['heated_heatPowerLow95'] < last['heated_heatPower']
             < last['heated_heatPowerHigh95']
             and abs((last['heated_heatPowerHigh95']
                      - last['heated_heatPowerLow95'])
                     / (2*1.96*se/0.2) - 1) < 0.05,
             'time series: 95 %% interval of the power [%.4g, %.4g] W,'
             ' width 2 x 1.96 SE within 5 %%'
             % (last['heated_heatPowerLow95'], last['heated_heatPowerHigh95']),
             failures)
    sr.check('cold_meltHeat' not in ts,
             'time series: no melt columns for the unheated patch', failures)
    sr.check(max(ts['massBalanceError']) <= 1e-12
             and close(ts['massMelted'][-1], M),
             'mass balance closes with the melt term (max error %.2g)'
             % max(ts['massBalanceError']), failures)
    # The melt at every step against OpenFOAM's own record of the parcels
    # that reached 'heated' (stock patchPostProcessing, before the patch
    # interaction; every one of them melts): the mass balance's melt term
    # and the patch's column both equal the mass of the parcels recorded
    # up to that step (nParticle rho pi d^3/6 of each)
    hits = sr.patch_hits(c, 'heated')
    coldHits = sr.patch_hits(c, 'cold')
    hitMass = [sum(h['mass'] for h in hits if h['Time'] <= t + 1e-9)
               for t in ts['Time']]
    bad = [t for t, a, b, h in zip(ts['Time'], ts['massMelted'],
                                   ts['heated_massMelted'], hitMass)
           if not (close(a, h, 1e-9) and close(b, h, 1e-9))]
    sr.check(len(hits) == N == len(coldHits)
             and len(set((h['origProc'], h['origId']) for h in hits)) == N
             and not bad,
             'massMelted and heated_massMelted = mass of the %d parcels'
             ' patchPostProcessing recorded on heated, at all %d steps'
             ' (%d differ; %.9e kg at the end)'
             % (len(hits), len(ts['Time']), len(bad), hitMass[-1]), failures)
    sr.check(close(ts['massInjected'][-1], 2*M),
             'injected %.9e kg = 2 F A D' % ts['massInjected'][-1], failures)

    # Steady state: the heat flux while the snow arrives equals the snow
    # mass flux onto the wall times q (F q on the hit area, F q A/A_wall
    # over the wall); the cumulative sensor heat between 0.07 and 0.15 s
    # (arrivals from 0.056 to 0.156 s) is within one step's parcels
    rows = sensor(c, 'heatedAll')
    r1, r2 = at(rows, 0.07), at(rows, 0.15)
    slope = (r2['meltHeat_J'] - r1['meltHeat_J'])/(r2['Time'] - r1['Time'])
    tol = exp['power']*0.002/(r2['Time'] - r1['Time'])
    sr.check(abs(slope - exp['power']) <= tol,
             'steady heater power %.6g W = F A q = %.6g W (+-%.2g: one'
             ' step of parcels); heat flux over the wall %.6g W/m2 ='
             ' F q A/A_wall = %.6g W/m2'
             % (slope, exp['power'], tol, slope/exp['Awall'],
                exp['F']*q*exp['A']/exp['Awall']), failures)
    # The sensors: sums of the fields, power = heat/t, flux = power/area
    r = rows[-1]
    sr.check(close(r['melted_kg'], M) and close(r['meltHeat_J'], H)
             and close(r['heatPower_W'], H/0.2)
             and close(r['heatFlux_Wm2'], H/0.2/exp['Awall'])
             and close(r['meltHeatStdErr_J'], se)
             and close(r['heatPowerStdErr_W'], se/0.2),
             'sensor heatedAll: melt %.6g kg, heat %.6g J, power %.6g W,'
             ' flux %.6g W/m2, SE %.4g W' % (r['melted_kg'], r['meltHeat_J'],
                                              r['heatPower_W'],
                                              r['heatFlux_Wm2'],
                                              r['heatPowerStdErr_W']),
             failures)
    half = field(c, tEnd, 'snowMeltHeat', 'heated')
    rh = sensor(c, 'heatedHalf')[-1]
    sr.check(0 < rh['meltHeat_J'] < H and any(
        close(rh['meltHeat_J'], half[i] + half[j])
        for i in range(4) for j in range(i + 1, 4)),
        'sensor heatedHalf: %.6g J, the heat of two of the four faces'
        % rh['meltHeat_J'], failures)
    rc = sensor(c, 'coldAll')[-1]
    # Nothing melted: the one-sided 95 % bound -ln(0.05) m = 2.996 parcels
    # of the mean mass of the parcels that hit it
    sr.check(rc['melted_kg'] == 0 and rc['heatPower_W'] == 0
             and close(rc['meltedHigh95_kg'], -math.log(0.05)*m0, 1e-6)
             and close(rc['heatPowerHigh95_W'],
                       -math.log(0.05)*m0*q/0.2, 1e-6),
             'sensor coldAll: no melt; 95 %% bounds %.4g kg, %.4g W ='
             ' 2.996 parcels' % (rc['meltedHigh95_kg'],
                                 rc['heatPowerHigh95_W']), failures)
    powerStep = [x['heatPowerStep_W'] for x in rows
                 if 0.07 < x['Time'] <= 0.15]
    sr.check(abs(sum(powerStep)/len(powerStep) - exp['power'])
             <= tol,
             'sensor heatedAll: mean power per step %.6g W over the steady'
             ' part' % (sum(powerStep)/len(powerStep)), failures)
    log = open(os.path.join(c, 'log.snowParcelFoam')).read()
    sr.check('Melt water and heater power on the sensors' in log
             and 'melt heated: ' in log and ' + melted ' in log,
             'log: melt table, per-patch melt line, melted term', failures)
    vtks = sorted(glob.glob(os.path.join(c, 'VTK', 'snowDeposit_*.vtk')))
    sr.check(bool(vtks) and all('SCALARS snowMelted ' in open(v).read()
                                and 'SCALARS snowMeltHeatFlux '
                                in open(v).read() for v in vtks),
             '%d VTK maps carry snowMelted and snowMeltHeatFlux'
             % len(vtks), failures)

    # --- parallel, restart, field: the same parcels, the same result
    names = ['snowMelted', 'snowMeltedSqr', 'snowMeltedParcels',
             'snowMeltHeat', 'snowMeltHeatSqr', 'snowMeltHeatMax',
             'snowMeltHeatFlux', 'snowImpacts', 'snowStuck', 'snowMass']
    for run in runs[1:]:
        if run == 'multiShot':
            continue
        ok = True
        for patch in ('cold', 'heated'):
            for n in names:
                a, b = field(c, tEnd, n, patch), field(run, tEnd, n, patch)
                ok = ok and len(a) == len(b) == 4 and all(
                    close(x, y, 1e-10) for x, y in zip(a, b))
        tsr = sr.interaction_series(run, '0.1' if run == 'restart' else '0')
        ok = ok and close(tsr['heated_meltHeat'][-1], H) \
            and close(tsr['massMelted'][-1], M) \
            and max(tsr['massBalanceError']) <= 1e-12
        sr.check(ok, '%s: melt fields, counters and balance as uniform'
                 % run, failures)
    if 'field' in runs:
        log = open(os.path.join('field', 'log.snowParcelFoam')).read()
        sr.check('wall temperature of heated: [278, 278] K; 4 of 4 faces'
                 in log and 'wall temperature of cold: [261, 261] K; 0 of 4'
                 in log and os.path.exists('field/0.2/Twall'),
                 'field: Twall from the setFields field (4 heated faces),'
                 ' written at the write times', failures)
    if 'restart' in runs:
        log = open(os.path.join('restart', 'log.snowParcelFoam.1')).read()
        sr.check('Read deposit fields' in log
                 and 'Read the wall temperature field Twall from time 0.1'
                 in log, 'restart: deposit and Twall read back at 0.1',
                 failures)

    # --- multi-shot: booked F times, the same heater power in driving time
    if 'multiShot' in runs:
        ms = 'multiShot'
        Fx = 100.0
        sr.check(close(fsum(ms, tEnd, 'snowMelted', 'heated'), Fx*M)
                 and close(fsum(ms, tEnd, 'snowMeltHeat', 'heated'), Fx*H),
                 'multiShot: melt water and heat booked 100 times (%.6g kg,'
                 ' %.6g J)' % (fsum(ms, tEnd, 'snowMelted', 'heated'),
                               fsum(ms, tEnd, 'snowMeltHeat', 'heated')),
                 failures)
        tsm = sr.interaction_series(ms)
        sr.check(max(tsm['massBalanceError']) <= 1e-12
                 and close(tsm['massMelted'][-1], Fx*M)
                 and close(tsm['massExtrapolated'][-1],
                           (Fx - 1)*M + tsm['cold_massStick'][-1]*(Fx - 1)/Fx),
                 'multiShot: balance closes (max error %.2g) with melted'
                 ' %.6g kg and extrapolated %.6g kg'
                 % (max(tsm['massBalanceError']), tsm['massMelted'][-1],
                    tsm['massExtrapolated'][-1]), failures)
        rows = sensor(ms, 'heatedAll')
        r1, r2 = at(rows, 0.08), at(rows, 0.14)
        slope = (r2['meltHeat_J'] - r1['meltHeat_J']) \
            / (r2['drivingTime_s'] - r1['drivingTime_s'])
        tolm = exp['power']*0.002/(r2['Time'] - r1['Time'])
        td = 0.04 + Fx*0.16
        sr.check(abs(slope - exp['power']) <= tolm
                 and close(rows[-1]['drivingTime_s'], td)
                 and close(rows[-1]['heatPower_W'], Fx*H/td),
                 'multiShot: steady power in driving time %.6g W = F A q'
                 ' (+-%.2g); mean since 0 %.6g W over %.4g s of driving'
                 % (slope, tolm, rows[-1]['heatPower_W'], td), failures)


# ---------------------------------------------------------------------------
def impact(runs):
    """e_n from the rebound speeds against snowRegimeMap at the contact
    temperature of each run's rule, computed here from the thermal
    properties of docs/physics.md (independent of the code)."""
    results = {}
    for run in runs:
        exp = json.load(open(os.path.join(run, 'expected.json')))
        impacts = exp['impacts']
        Tc = exp['Tc']
        # snowRegimeMap's own contact temperature agrees with this one
        if exp['Twall'] is not None:
            hdr = [l for l in os.popen(
                'snowRegimeMap -R %g -T %g -material %s -Twall %g'
                ' -contactTemperature %s -speeds "(1)"'
                % (exp['R'], exp['T'], exp['wall'], exp['Twall'],
                   exp['rule']))
                if l.startswith('# snowRegimeMap')][0]
            TcMap = float(hdr.split('contact temperature (%s) '
                                    % exp['rule'])[1].split(' K')[0])
            sr.check(close(TcMap, Tc, 1e-8),
                     '%s: contact temperature %.6f K (snowRegimeMap %.6f K)'
                     % (run, Tc, TcMap), failures)
        rows = sr.regime_map(['-R', str(exp['R']), '-T', '%.17g' % Tc,
                              '-material', exp['wall'], '-speeds',
                              '(' + ' '.join('%.17g' % v for v in impacts)
                              + ')'])
        U = sr.lagrangian(run, exp['endTime'], field='U')
        ids = sr.lagrangian(run, exp['endTime'], field='typeId')
        byId = {int(i): u for i, u in zip(ids, U)}
        en = []
        ok = True
        for i, (v, row) in enumerate(zip(impacts, rows)):
            if row['regime'] == 'stick':
                ok = ok and i not in byId
                en.append(0.0)
            else:
                got = byId[i][0]/v if i in byId else -1
                ok = ok and abs(got - row['en']) <= 1e-6*row['en']
                en.append(got)
        sr.check(ok, '%s: e_n of %d impacts = snowRegimeMap at %.4f K'
                 ' (1e-6): %s' % (run, len(impacts), Tc,
                                  ' '.join('%.3f' % e for e in en)),
                 failures)
        results[run] = (exp, en)

    # The rule changes e_n as the equations say: grain gives e_n at the
    # grain temperature whatever the wall: the rebound speeds of the wall at
    # 270 K under the grain rule are those of the same wall with no wall
    # temperature at all (steelCold: the model never reads a Twall), a
    # second run of the solver, not a value this script set
    if 'steelGrain' in results and 'steelCold' in results:
        eg, ec = results['steelGrain'][1], results['steelCold'][1]
        nSame = sum(1 for a, b in zip(eg, ec)
                    if abs(a - b) <= 1e-12*max(abs(a), abs(b)))
        sr.check(len(eg) == len(ec) == nSame and any(a > 0 for a in eg),
                 'steel at 270 K, rule grain: e_n = e_n of the wall without'
                 ' Twall at %d of %d speeds (%s; without Twall %s)'
                 % (nSame, len(ec), ' '.join('%.3f' % e for e in eg),
                    ' '.join('%.3f' % e for e in ec)), failures)
    # Interface: e_n at the warmer contact temperature, which on steel
    # (e_w 6.6 e_g) is near the wall's and makes grains stick that rebound
    # at the grain temperature
    if 'steelGrain' in results and 'steelInterface' in results:
        eg, ei = results['steelGrain'][1], results['steelInterface'][1]
        nDiff = sum(1 for a, b in zip(eg, ei) if abs(a - b) > 0.05)
        nStickMore = sum(1 for a, b in zip(eg, ei) if a > 0 and b == 0)
        sr.check(nDiff >= 3 and nStickMore >= 2,
                 'steel at 270 K: interface changes e_n at %d speeds, %d'
                 ' rebound at 261 K and stick at %.2f K'
                 % (nDiff, nStickMore, results['steelInterface'][0]['Tc']),
                 failures)
    if 'pcInterface' in results and 'steelInterface' in results:
        tPC = results['pcInterface'][0]['Tc']
        tSt = results['steelInterface'][0]['Tc']
        sr.check(261 < tPC < 264 < 268 < tSt < 270,
                 'contact temperature on PC %.2f K (near the grain), on steel'
                 ' %.2f K (near the wall)' % (tPC, tSt), failures)


mode, runs = sys.argv[1], sys.argv[2:]
{'walls': walls, 'impact': impact}[mode](runs)
print('%s: %d failure(s)' % (mode, len(failures)))
sys.exit(1 if failures else 0)
