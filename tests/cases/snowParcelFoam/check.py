#!/usr/bin/env python3
# snowFoam test snowParcelFoam | GPL-3.0-or-later (see LICENSE)
# Usage: check.py serial parallel restart   (run directories)
# Compares the outputs of snowParcelFoam in one run directory and between
# the serial, parallel (-np 2, reconstructed) and restarted runs.
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '../../lib'))
import snowResults as sr

serial, parallel, restart = sys.argv[1:4]
T = '0.2'
failures = []
fields = ['kinematicCloud:snowMass', 'kinematicCloud:snowStuck',
          'kinematicCloud:snowImpacts']


def series(case, start='0'):
    return sr.interaction_series(case, start)


def sensor(case, name, start='0'):
    rows = [l.split() for l in open(os.path.join(
        case, 'postProcessing/snowSensors', start, name + '.dat'))
        if not l.startswith('#')]
    return [[float(x) for x in r] for r in rows]


def close(a, b, rel=1e-10, absol=1e-30):
    return abs(a - b) <= absol + rel*max(abs(a), abs(b))


NPLATE = 64     # faces of the plate (system/blockMeshDict: 8 x 8)


def same_faces(a, b):
    """Per-face lists of the plate equal face by face; a uniform value (a
    lost or never written field) is one item, not 64, and fails."""
    return len(a) == NPLATE and len(b) == NPLATE and \
        all(close(x, y, 1e-10) for x, y in zip(a, b))


# --- one run: balance, sensors, fields, VTK --------------------------------
ts = series(serial)
err = max(ts['massBalanceError'])
sr.check(err <= 1e-10, 'serial: mass balance closes every step (max %.2e)'
         % err, failures)
mField = sum(sr.patch_values(serial, T, fields[0], 'plate'))
sr.check(mField > 0, 'serial: snow deposits on the plate (%.4e kg)' % mField,
         failures)
# The deposit against OpenFOAM's own parcel data: a parcel that the stock
# patchPostProcessing recorded on the plate, that never reached an escape
# patch (inlet, sides) and is not in the cloud written at the end
# (origProc, origId) stuck; the sum of their masses nParticle rho pi d^3/6
# must be the deposit of the time series and of the field
hits = {p: sr.patch_hits(serial, p) for p in ('plate', 'inlet', 'sides')}


def ids(rows):
    return set((int(r['origProc']), int(r['origId'])) for r in rows)


airborne = set(zip((int(x) for x in sr.lagrangian(serial, T,
                                                   field='origProcId')),
                   (int(x) for x in sr.lagrangian(serial, T,
                                                  field='origId'))))
gone = ids(hits['plate']) - ids(hits['inlet']) - ids(hits['sides']) - airborne
stuckMass = sum({(int(r['origProc']), int(r['origId'])): r['mass']
                 for r in hits['plate']}[k] for k in gone)
sr.check(len(gone) > 0 and len(gone) == ts['plate_nStick'][-1]
         and close(ts['plate_massStick'][-1], stuckMass, 1e-9)
         and close(mField, stuckMass, 1e-9),
         'serial: %d parcels stuck by patchPostProcessing and the cloud,'
         ' %.9e kg = time series deposit %.9e kg = field deposit'
         % (len(gone), stuckMass, ts['plate_massStick'][-1]), failures)
sr.check(len(hits['plate']) == ts['plate_nImpact'][-1],
         'serial: %d plate hits recorded by patchPostProcessing = plate_nImpact'
         % len(hits['plate']), failures)
plateAll = sensor(serial, 'plateAll')
plateCentre = sensor(serial, 'plateCentre')
sr.check(close(plateAll[-1][1], mField, 1e-9),
         'serial: sensor plateAll mass = field deposit (%.4e kg)'
         % plateAll[-1][1], failures)
sr.check(0 < plateCentre[-1][1] < plateAll[-1][1],
         'serial: sensor plateCentre holds part of the deposit', failures)
plateZone = sensor(serial, 'plateZone')
sr.check(all(a == b for a, b in zip(plateZone, plateCentre))
         and len(plateZone) == len(plateCentre),
         'serial: faceZone sensor (topoSet) = box sensor over the same faces',
         failures)
sr.check(close(plateAll[-1][2], mField/0.16, 1e-9),
         'serial: plateAll mass per area = mass / 0.16 m2', failures)
# deposition rate is the time derivative of the mass series
rateOk = all(close(r1[5], (r1[1] - r0[1])/(r1[0] - r0[0]), 1e-6, 1e-15)
             for r0, r1 in zip(plateAll, plateAll[1:]))
sr.check(rateOk, 'serial: deposition rate = d(mass)/dt', failures)

vtk = open(os.path.join(serial, 'VTK', 'snowDeposit_0.2.vtk')).read()
m = re.search(r'POLYGONS (\d+)', vtk)
sr.check(m and int(m.group(1)) == 64,
         'serial: VTK map has the 64 faces of the plate', failures)
vals = vtk.split('SCALARS snowMass double 1\nLOOKUP_TABLE default\n')[1]
vtkMass = sum(float(x) for x in vals.split('SCALARS')[0].split())
sr.check(close(vtkMass, mField, 1e-8),
         'serial: VTK snowMass sums to the field deposit', failures)

# --- serial vs parallel ------------------------------------------------------
tp = series(parallel)
for col in ('plate_nImpact', 'plate_nStick', 'plate_nRebound',
            'sides_nEscape'):
    sr.check(ts[col][-1] == tp[col][-1], 'parallel: %s %d = serial %d'
             % (col, tp[col][-1], ts[col][-1]), failures)
for col in ('plate_massStick', 'sides_massEscape', 'massAirborne'):
    sr.check(close(ts[col][-1], tp[col][-1], 1e-10),
             'parallel: %s equals serial' % col, failures)
sr.check(max(tp['massBalanceError']) <= 1e-10,
         'parallel: mass balance closes every step', failures)
for f in fields:
    a = sr.patch_values(serial, T, f, 'plate')
    b = sr.patch_values(parallel, T, f, 'plate')
    sr.check(same_faces(a, b),
             'parallel: reconstructed %s equals serial face by face' % f,
             failures)
sr.check(close(sensor(parallel, 'plateCentre')[-1][1], plateCentre[-1][1],
               1e-10), 'parallel: sensor plateCentre equals serial', failures)

# --- restart at 0.1 ----------------------------------------------------------
tr = series(restart, '0.1')
for col in ('plate_nImpact', 'plate_nStick', 'sides_nEscape'):
    sr.check(ts[col][-1] == tr[col][-1], 'restart: %s %d = uninterrupted %d'
             % (col, tr[col][-1], ts[col][-1]), failures)
sr.check(close(ts['plate_massStick'][-1], tr['plate_massStick'][-1], 1e-10),
         'restart: deposited mass equals uninterrupted run', failures)
for f in fields:
    a = sr.patch_values(serial, T, f, 'plate')
    b = sr.patch_values(restart, T, f, 'plate')
    sr.check(same_faces(a, b),
             'restart: %s equals uninterrupted run face by face' % f, failures)
sr.check(close(sensor(restart, 'plateAll', '0.1')[-1][1], plateAll[-1][1],
               1e-10), 'restart: sensor series continues to the same mass',
         failures)
sr.check(max(tr['massBalanceError']) <= 1e-10,
         'restart: mass balance closes every step', failures)

print('%d checks failed' % len(failures))
sys.exit(1 if failures else 0)
