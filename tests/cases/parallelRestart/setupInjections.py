#!/usr/bin/env python3
# snowFoam test parallelRestart | GPL-3.0-or-later (see LICENSE)
# Writes constant/injections, constant/positions_* and constant/snowCoeffs
# for the run copy in the current directory, and expected.txt: the per-patch
# totals at t2 predicted from the physics core (snowRegimeMap), with the sum
# of the squared stuck parcel masses and the largest one per patch.
#
# Ice parcels at 261 K, no drag, no gravity, no flow: a parcel flies along x
# at constant speed; at a snow wall it sticks if the regime map says so
# (V < V_s, eq. 2.18, or e_n = 0), else it leaves at e_n(V) V (eq. 5.5)
# towards the other wall, L = 0.2 m away.  manualInjection puts every parcel
# of an injector at its position at exactly SOI.  Parcels aimed at a wall
# start in the other half of the box, so every one crosses the processor
# boundary (x = 0.1 m) at least once.
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'lib'))
import snowResults as sr

T, rho, L, H = 261.0, 917.0, 0.2, 0.05
t2 = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0
walls = {'left': 'ABS', 'right': 'glass'}
other = {'left': 'right', 'right': 'left'}


def regime(R, wall, speeds):
    return sr.regime_map(['-R', repr(R), '-T', repr(T), '-material',
                          walls[wall], '-speeds',
                          '(' + ' '.join(repr(v) for v in speeds) + ')'])


def Vs(R, wall):
    return regime(R, wall, [1.0])[0]['Vs']


# name, radius [m], target ('left', 'right' or 'top'), speed [m/s], SOI [s]
injectors = [
    ('A', 25e-6, 'left', 0.6*Vs(25e-6, 'left'), 0.0),   # sticks
    ('B', 25e-6, 'left', 1.5*Vs(25e-6, 'left'), 0.0),   # rebounds
    ('C', 50e-6, 'right', 0.8*Vs(50e-6, 'right'), 0.0), # sticks
    ('D', 50e-6, 'right', 3.0*Vs(50e-6, 'right'), 1.3),
    ('E', 15e-6, 'left', 0.12, 0.7),      # rebounds, then sticks
    ('F', 15e-6, 'right', 2.0, 6.1),       # after t1 = 5 s, many rebounds
    ('G', 25e-6, 'top', 0.03, 0.2),        # escapes at top
]

# Positions: 4 x 5 x 5 per injector, off the cell faces (cells 10 x 12.5 x
# 25 mm); x0 in the half away from the target wall
xs = [0.1123 + 0.0171*i for i in range(4)]
ys = [H*(j + 0.5)/5 + 0.0007 for j in range(5)]
zs = [H*(k + 0.5)/5 + 0.0007 for k in range(5)]

expected = {p: dict(nImpact=0, nStick=0, nRebound=0, nEscape=0,
                    massImpact=0.0, massStick=0.0, massRebound=0.0,
                    massEscape=0.0, massStickSqr=0.0, massStickMax=0.0)
            for p in ('left', 'right', 'top', 'sides')}
margin = []                       # closest approach of an impact to t2 [s]


def book(patch, what, m):
    expected[patch]['n' + what] += 1
    expected[patch]['mass' + what] += m
    if what == 'Stick':
        # the deposit's variance estimate and largest parcel (nParticle 1):
        # the squares of the stuck parcel masses add up, the largest is a max
        expected[patch]['massStickSqr'] += m*m
        expected[patch]['massStickMax'] = max(expected[patch]['massStickMax'],
                                              m)


inj = open('constant/injections', 'w')
nParcels = 0
for k, (name, R, target, V, soi) in enumerate(injectors):
    m = rho*math.pi*(2*R)**3/6
    pos = []
    for x in xs:
        for y in ys:
            for z in zs:
                if target == 'left':
                    pos.append((x, y, z))
                elif target == 'right':
                    pos.append((L - x, y, z))
                else:
                    pos.append((L - x if k % 2 else x, y, z))
    nParcels += len(pos)
    with open('constant/positions_%s' % name, 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class vectorField;'
                ' object positions_%s; }\n%d\n(\n' % (name, len(pos)))
        for p in pos:
            f.write('    (%.17g %.17g %.17g)\n' % p)
        f.write(')\n')
    if target == 'top':
        U0 = (0, V, 0)
    else:
        U0 = (-V if target == 'left' else V, 0, 0)
    inj.write('''%s
{
    type            manualInjection;
    massTotal       0;
    parcelBasisType fixed;
    nParticle       1;
    SOI             %.17g;
    positionsFile   "positions_%s";
    U0              (%.17g %.17g %.17g);
    sizeDistribution
    {
        type        fixedValue;
        fixedValueDistribution { value %.17g; }
    }
}
''' % (name, soi, name, U0[0], U0[1], U0[2], 2*R))

    # The impact sequence of this injector (the same for all its parcels):
    # wall, impact speed, stick, rebound speed
    seq = []
    if target != 'top':
        wall, v = target, V
        while True:
            row = regime(R, wall, [v])[0]
            assert abs(v/row['Vs'] - 1) > 1e-6, 'impact too close to V_s'
            stick = row['regime'] == 'stick'
            vout = 0.0 if stick else row['en']*v
            seq.append((wall, v, stick, vout))
            if stick or L/vout > t2:
                break
            wall, v = other[wall], vout

    # Impacts of each parcel up to t2
    for p in pos:
        if target == 'top':
            t = soi + (H - p[1])/V
            margin.append(abs(t - t2))
            if t <= t2:
                book('top', 'Escape', m)
            continue
        t = soi + (p[0] if target == 'left' else L - p[0])/V
        for wall, v, stick, vout in seq:
            margin.append(abs(t - t2))
            if t > t2:
                break
            book(wall, 'Impact', m)
            book(wall, 'Stick' if stick else 'Rebound', m)
            if stick:
                break
            t += L/vout
inj.close()

# An impact within 1e-4 s of t2 could fall either side in the solver
assert min(margin) > 1e-4, 'an impact at %.6g s from t2' % min(margin)

with open('constant/snowCoeffs', 'w') as f:
    f.write('''T       %g;
patches
{
    left    { type snow; material %s; mu 0.3; }
    right   { type snow; material %s; mu 0.3; }
    "(top|sides)" { type escape; }
}
''' % (T, walls['left'], walls['right']))

with open('expected.txt', 'w') as f:
    for patch, d in expected.items():
        for key, val in d.items():
            f.write('%s_%s %.17g\n' % (patch, key, val))
print('%d parcels from %d injectors; expected at t2 = %g s:'
      % (nParcels, len(injectors), t2))
for patch, d in expected.items():
    print('    %-6s impacts %5d  stuck %4d  rebound %5d  escaped %4d'
          % (patch, d['nImpact'], d['nStick'], d['nRebound'], d['nEscape']))
