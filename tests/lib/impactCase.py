#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Module
#     tests/lib/impactCase.py
#
# Description
#     The impact test shared by normalImpact and cloudTypes: parcels of one
#     size fired at the snow patch 'wall' (x = 0) at given normal and
#     tangential speeds, with no forces, so that each hits once at exactly
#     its speed (write), and the comparison of the finished run with the
#     physics core (check):
#     - the parcels below V_s (or with e_n = 0) stuck, every other rebounded
#       with rebound speed / impact speed = e_n (5.5) within 1e-6;
#     - oblique: tangential speed after impact from the impulse model
#       (docs/physics.md: sliding vt - mu(1+e)vn if vt >= 3.5 mu (1+e) vn,
#       else 5/7 vt; Crowe, Sommerfeld & Tsuji 1998);
#     - time-series counts; deposited mass = number stuck x rho pi d^3/6
#       (nParticle = 1) in the snowMass field and in the time series at
#       every step (none before the hits at T_HIT); the snowStuck and
#       snowImpacts fields;
#     - the mass balance closes to 1e-10 at every step.
#------------------------------------------------------------------------------
import math
import snowResults as sr

R, T, WALL, MU, RHO = 25e-6, 261.0, 'ABS', 0.3, 917.0
T_HIT = 0.5             # every parcel reaches the wall at t = 0.5 s


def stick_velocity():
    """V_s of the impacts (2.18) from the physics core."""
    return sr.regime_map(['-R', str(R), '-T', str(T), '-material', WALL,
                          '-speeds', '(1)'])[0]['Vs']


def write(impacts, Tentry='%g' % T, yStep=0.12):
    """constant/injections, positions_*, snowCoeffs and impacts.txt for
    impacts [(vn, vt)] in the current (run) directory."""
    with open('constant/injections', 'w') as inj, \
            open('impacts.txt', 'w') as imp:
        for i, (vn, vt) in enumerate(impacts):
            # fast parcels start later, from at most 11 m away
            x0, y0 = min(vn*T_HIT, 11.0), 0.1 + yStep*i
            soi = T_HIT - x0/vn
            with open('constant/positions_%d' % i, 'w') as f:
                f.write('FoamFile { version 2.0; format ascii; class '
                        'vectorField; object positions_%d; }\n(\n'
                        '    (%.17g %.17g 0.5)\n)\n' % (i, x0, y0))
            inj.write('''impact%d
{
    type            manualInjection;
    injectorID      %d;
    massTotal       0;
    parcelBasisType fixed;
    nParticle       1;
    SOI             %.17g;
    positionsFile   "positions_%d";
    U0              (%.17g %.17g 0);
    sizeDistribution
    {
        type        fixedValue;
        fixedValueDistribution { value %.17g; }
    }
}
''' % (i, i, soi, i, -vn, vt, 2*R))
            imp.write('%.17g %.17g\n' % (vn, vt))

    with open('constant/snowCoeffs', 'w') as f:
        f.write('''T       %s;
patches
{
    wall    { type snow; material %s; mu %g; }
    "(far|sides)" { type escape; }
}
''' % (Tentry, WALL, MU))


def check(endTime):
    """Compare the finished run in the current directory with the core;
    returns the list of failed checks."""
    impacts = [tuple(float(x) for x in l.split()) for l in open('impacts.txt')]
    speeds = '(' + ' '.join('%.17g' % vn for vn, vt in impacts) + ')'
    rows = sr.regime_map(['-R', str(R), '-T', str(T), '-material', WALL,
                          '-speeds', speeds])
    failures = []

    U = sr.lagrangian('.', endTime, field='U')
    ids = sr.lagrangian('.', endTime, field='typeId')     # = injectorID
    byId = {int(i): u for i, u in zip(ids, U)}

    nStuck = 0
    for i, ((vn, vt), row) in enumerate(zip(impacts, rows)):
        en = row['en']
        if row['regime'] == 'stick':
            nStuck += 1
            sr.check(i not in byId, 'impact %d: Vn = %.4g m/s (Vs = %.4g) '
                     'sticks' % (i, vn, row['Vs']), failures)
            continue
        if i not in byId:
            sr.check(False, 'impact %d: Vn = %.4g m/s should rebound'
                     % (i, vn), failures)
            continue
        u = byId[i]
        ratio = u[0]/vn
        sr.check(abs(ratio - en) <= 1e-6*en,
                 'impact %d: Vn = %.4g m/s: Vr/Vi = %.9f, e_n = %.9f'
                 % (i, vn, ratio, en), failures)
        if vt > 0:
            th = 3.5*MU*(1 + en)*vn
            vtExp = vt - MU*(1 + en)*vn if vt >= th else 5.0/7.0*vt
            sr.check(abs(u[1] - vtExp) <= 1e-9 + 1e-6*vtExp,
                     'impact %d: oblique (%s) vt_out = %.9f, expected %.9f'
                     % (i, 'sliding' if vt >= th else 'rolling', u[1],
                        vtExp), failures)

    # No leak through the wall and no sticking to it after a rebound: every
    # parcel left is in front of the wall, moving away, no further than its
    # rebound speed allows since the hit (at T_HIT, or one time step of
    # 0.01 s earlier: the injection step's start); one impact each is
    # checked with the time series below
    pos = sr.lagrangian('.', endTime, field='positions')
    ok = len(pos) == len(U) and all(
        u[0] > 0 and 0 < p[0] <= u[0]*(float(endTime) - T_HIT + 0.01)*(1 + 1e-9)
        for p, u in zip(pos, U))
    sr.check(ok, 'all %d rebounded parcels in front of the wall, moving away'
             % len(U), failures)

    nImp = len(impacts)
    sr.check(3 <= nStuck < nImp,
             '%d of %d impacts stick (both regimes present)' % (nStuck, nImp),
             failures)

    ts = sr.interaction_series('.')
    for col, n in (('nImpact', nImp), ('nStick', nStuck),
                   ('nRebound', nImp - nStuck)):
        got = ts['wall_' + col][-1]
        sr.check(got == n, 'time series wall_%s = %g (expected %d)'
                 % (col, got, n), failures)

    mParcel = RHO*math.pi*(2*R)**3/6
    mass = sum(sr.patch_values('.', endTime, 'kinematicCloud:snowMass',
                               'wall'))
    sr.check(abs(mass - nStuck*mParcel) <= 1e-9*nStuck*mParcel,
             'deposited mass %.6e kg = %d x %.6e kg' % (mass, nStuck, mParcel),
             failures)
    # The time series' deposit at every step against the kinematics: none
    # before the hits at T_HIT, all after: the stuck parcels, each
    # rho pi d^3/6 (nParticle 1), whose count is the regime map's and whose
    # absence from the cloud was checked above.  A parcel is booked in the
    # step that ends at T_HIT, or (the injection step's start, see above)
    # in the one before
    dep = nStuck*mParcel
    t0, t1 = T_HIT - 0.015, T_HIT + 0.005
    bad = [t for t, m in zip(ts['Time'], ts['wall_massStick'])
           if not ((t < t0 and m == 0)
                   or (t0 <= t <= t1 and 0 <= m <= dep*(1 + 1e-9))
                   or (t > t1 and abs(m - dep) <= 1e-9*dep))]
    sr.check(not bad and abs(ts['wall_massStick'][-1] - dep) <= 1e-9*dep,
             'time series deposited mass: 0 before t = %g s, %.6e kg = %d x'
             ' %.6e kg after (%d of %d steps differ)'
             % (T_HIT, dep, nStuck, mParcel, len(bad), len(ts['Time'])),
             failures)
    for field, n in (('snowStuck', nStuck), ('snowImpacts', nImp)):
        got = sum(sr.patch_values('.', endTime, 'kinematicCloud:' + field,
                                  'wall'))
        sr.check(got == n, '%s field sums to %g' % (field, got), failures)

    err = max(ts['massBalanceError'])
    sr.check(err <= 1e-10 and len(ts['Time']) >= 50,
             'mass balance closes at every one of %d steps (max error %.2e)'
             % (len(ts['Time']), err), failures)
    return failures
