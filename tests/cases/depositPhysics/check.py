#!/usr/bin/env python3
# snowFoam test depositPhysics | GPL-3.0-or-later (see LICENSE)
# Usage: check.py removal SERIAL PARALLEL RESTART STOCK | contact CASE |
#        wallState ON OFF
import json
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
import snowResults as sr

T = '0.1'
failures = []


def series(case, start='0'):
    return sr.interaction_series(case, start)


def field(case, name):
    return sr.patch_values(case, T, 'kinematicCloud:' + name, 'floor')


def close(a, b, rel=1e-10, absol=1e-25):
    return abs(a - b) <= absol + rel*max(abs(a), abs(b))


def surface_sum(case):
    """(time, sum) rows of the surfaceFieldValue function object."""
    path = os.path.join(case, 'postProcessing', 'floorDeposit', '0',
                        'surfaceFieldValue.dat')
    return [tuple(float(x) for x in l.split()[:2]) for l in open(path)
            if l.strip() and not l.startswith('#')]


if sys.argv[1] == 'removal':
    serial, parallel, restart, stock = sys.argv[2:6]
    e = json.load(open(os.path.join(serial, 'expected.json')))
    tau = field(serial, 'snowWallShearStress')
    # Linear profile: tau = rho nu gamma exactly (snGrad of U = gamma)
    sr.check(all(close(t, e['tau'], 1e-9) for t in tau),
             'wall shear stress = rho nu gamma = %g Pa on every face'
             % e['tau'], failures)
    mass = field(serial, 'snowMass')
    removed = field(serial, 'snowRemoved')
    nRemoved = 0
    for i, f in enumerate(e['faces']):
        # snowFoam's decision (the snowRemoved field) against the two
        # predictions of setup.py, neither taken from the code: the direct
        # criterion (O'Neill 1968 moment >= rolling resistance (4.11), or
        # drag >= sliding friction (2.21)) and the closed-form threshold
        # d_c of docs/physics.md
        got = removed[i] > 0
        sr.check(got == f['criterion'] and got == (f['d'] > e['dc']),
                 'face %d: %.0f um grains %s by snowParcelFoam; criterion:'
                 ' %s, closed form (d_c = %.1f um): %s'
                 % (i, f['d']*1e6, 'removed' if got else 'kept',
                    'roll/slide' if f['criterion'] else 'stay', e['dc']*1e6,
                    'roll' if f['d'] > e['dc'] else 'stay'), failures)
        if f['removed']:
            nRemoved += 1
            ok = close(removed[i], f['mass'], 1e-9) and abs(mass[i]) <= 1e-12*f['mass']
        else:
            ok = close(mass[i], f['mass'], 1e-9) and removed[i] == 0
        sr.check(ok, 'face %d: %.0f um grains %s (deposit %.3e, removed %.3e kg)'
                 % (i, f['d']*1e6, 'removed' if f['removed'] else 'stay',
                    mass[i], removed[i]), failures)
    sr.check(0 < nRemoved < len(e['faces']),
             'large grains removed, small ones stay (%d of %d faces)'
             % (nRemoved, len(e['faces'])), failures)
    ts = series(serial)
    sr.check(ts['floor_nRemoved'][-1] == nRemoved,
             'time series counts %d removals' % ts['floor_nRemoved'][-1],
             failures)
    sr.check(max(ts['massBalanceError']) <= 1e-10,
             'mass balance closes with removal on (max %.1e)'
             % max(ts['massBalanceError']), failures)
    # the removed snow is airborne again
    mRem = sum(f['mass'] for f in e['faces'] if f['removed'])
    sr.check(close(ts['massAirborne'][-1], mRem, 1e-9),
             'removed mass %.4e kg is airborne' % mRem, failures)
    # removal happened at step 60 (interval), i.e. after the restart time
    ok = all(m == 0 for t, m in zip(ts['Time'], ts['floor_massRemoved'])
             if t < 0.0595)
    sr.check(ok, 'removal only at the interval step t = 0.06 s', failures)

    tp = series(parallel)
    tr = series(restart, '0.05')
    for name, other in (('-np 2', tp), ('restart', tr)):
        for col in ('floor_nStick', 'floor_nRemoved', 'floor_massRemoved',
                    'massAirborne', 'massDeposited'):
            sr.check(close(ts[col][-1], other[col][-1], 1e-10),
                     '%s: %s equals serial' % (name, col), failures)
        sr.check(max(other['massBalanceError']) <= 1e-10,
                 '%s: mass balance closes' % name, failures)
    # The stock solver: the same shear stress (rho and mu of its perfect
    # gas give rho nu to 1e-9) and the same removal, face by face
    tk = series(stock)
    sr.check(all(close(t, e['tau'], 1e-8) for t in field(stock,
                                                          'snowWallShearStress')),
             'uncoupledKinematicParcelFoam: wall shear stress %g Pa' % e['tau'],
             failures)
    for col in ('floor_nStick', 'floor_nRemoved', 'floor_massRemoved',
                'massAirborne', 'massDeposited'):
        sr.check(close(ts[col][-1], tk[col][-1], 1e-10),
                 'uncoupledKinematicParcelFoam: %s equals snowParcelFoam (%g)'
                 % (col, tk[col][-1]), failures)

    # surfaceFieldValue sum of snowMass over the floor = deposited mass of
    # the balance, at every step
    rows = surface_sum(serial)
    dep = dict(zip(ts['Time'], ts['massDeposited']))
    matched = [(t, m) for t, m in rows if t in dep]
    sr.check(len(matched) >= 90 and
             all(close(m, dep[t], 1e-9) for t, m in matched),
             'surfaceFieldValue sum(snowMass) on the floor equals the'
             ' deposited mass at %d steps' % len(matched), failures)

    for name, case in (('-np 2', parallel), ('restart', restart),
                       ('stock solver', stock)):
        for fld in ('snowMass', 'snowRemoved', 'snowMass_c3', 'snowNumber_c4'):
            a, b = field(serial, fld), field(case, fld)
            sr.check(len(a) == len(b) and
                     all(close(x, y, 1e-10) for x, y in zip(a, b)),
                     '%s: %s equals serial face by face' % (name, fld),
                     failures)
elif sys.argv[1] == 'contact':
    # The contact of a resting grain: snowParcelFoam's removal, face by
    # face, against the closed forms at the contact temperature T_c of the
    # interface rule (setup.py, from the documented material data), which
    # on this cold steel floor differ from those at the air temperature T
    case = sys.argv[2]
    e = json.load(open(os.path.join(case, 'expected.json')))
    print('T = %g K, Twall = %g K, e_ice = %.1f, e_steel = %.1f: T_c = %.3f K;'
          ' E* = %.4g Pa at T_c, %.4g Pa at T; d_c = %.3f um at T_c, %.3f um'
          ' at T' % (e['T'], e['Twall'], e['eIce'], e['eWall'], e['Tc'],
                     e['Estar'], e['EstarAir'], e['dc']*1e6, e['dcAir']*1e6))
    tau = field(case, 'snowWallShearStress')
    sr.check(all(close(t, e['tau'], 1e-9) for t in tau),
             'wall shear stress = rho nu gamma = %g Pa on every face'
             % e['tau'], failures)
    ts = series(case)
    n = len(e['faces'])
    sr.check(ts['floor_nStick'][-1] == n,
             'every parcel stuck at its impact (%d of %d)'
             % (ts['floor_nStick'][-1], n), failures)
    mass = field(case, 'snowMass')
    removed = field(case, 'snowRemoved')
    nRemoved = 0
    for i, f in enumerate(e['faces']):
        got = removed[i] > 0
        sr.check(got == f['criterion'] and got == f['removed'],
                 'face %d: %.1f um grains %s by snowParcelFoam; at T_c:'
                 ' criterion %s, closed form %s (at T: %s)%s'
                 % (i, f['d']*1e6, 'removed' if got else 'kept',
                    'roll/slide' if f['criterion'] else 'stay',
                    'roll' if f['removed'] else 'stay',
                    'roll' if f['removedAir'] else 'stay',
                    '' if f['removed'] == f['removedAir']
                    else ' <- between the thresholds'), failures)
        if f['removed']:
            nRemoved += 1
            ok = (close(removed[i], f['mass'], 1e-9)
                  and abs(mass[i]) <= 1e-12*f['mass'])
        else:
            ok = close(mass[i], f['mass'], 1e-9) and removed[i] == 0
        sr.check(ok, 'face %d: deposit %.4e kg, removed %.4e kg'
                 % (i, mass[i], removed[i]), failures)
    sr.check(ts['floor_nRemoved'][-1] == nRemoved,
             'time series counts %d removals' % ts['floor_nRemoved'][-1],
             failures)
    sr.check(max(ts['massBalanceError']) <= 1e-10,
             'mass balance closes (max %.1e)' % max(ts['massBalanceError']),
             failures)
    got = [r > 0 for r in removed]
    print('removal agrees with the contact temperature on %d, with the air'
          ' temperature on %d of %d faces'
          % (sum(g == f['removed'] for g, f in zip(got, e['faces'])),
             sum(g == f['removedAir'] for g, f in zip(got, e['faces'])), n))
else:
    on, off = sys.argv[2:4]
    for case, label in ((on, 'on'), (off, 'off')):
        e = json.load(open(os.path.join(case, 'expected.json')))
        stuck = field(case, 'snowStuck')
        cover = field(case, 'snowCoverage')
        nB = 0
        for i, f in enumerate(e['faces']):
            # parcels stuck on the face: batch A (if any) + B if it sticks
            nA = 1 if f['cover'] > 0 else 0
            expect = nA + (1 if f['stickB'] else 0)
            nB += 1 if f['stickB'] else 0
            sr.check(stuck[i] == expect,
                     'snowOnSnow %s, face %d (coverage %.2f): B at %.4f m/s'
                     ' vs V_s %.4f -> %s' % (label, i, f['cover'], f['vB'],
                                             f['VsB'], 'sticks' if f['stickB']
                                             else 'rebounds'), failures)
        frac = nB/len(e['faces'])
        print('snowOnSnow %s: stuck fraction of stream B %.2f' % (label, frac))
        ts = series(case)
        sr.check(max(ts['massBalanceError']) <= 1e-10,
                 'snowOnSnow %s: mass balance closes' % label, failures)
        if label == 'on':
            # design: 5 fully covered faces + 2 half covered below V_s(0.5)
            sr.check(frac == 7/10, 'snow on snow: 7 of 10 B grains stick '
                     '(V_s of ice on ice %.4f, blended at f = 0.5 %.4f, '
                     'ABS %.4f m/s)' % (e['VsIce'], e['VsHalf'], e['VsWall']),
                     failures)
            # coverage written: >= 1 where covered twice over, 0.5 (+ one B
            # grain) where half covered, 0 on the bare face
            sr.check(all(c == 1 for c in cover[:5]) and
                     all(0.5 <= c < 0.51 for c in cover[5:9]) and cover[9] == 0,
                     'coverage field: 1, 0.5 and 0 where built', failures)
        else:
            sr.check(frac == 0, 'bare-wall model: no B grain sticks', failures)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
