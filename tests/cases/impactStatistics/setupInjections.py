#!/usr/bin/env python3
# snowFoam test impactStatistics | GPL-3.0-or-later (see LICENSE)
# Writes, in the run copy (current directory), the injections of parcels
# fired at the stick wall x = 0 with known normal and tangential speeds
# (no forces act, so each hits once at exactly its injected velocity),
# constant/impactStatsDict (bins, classes, weight) and impacts.json, the
# impacts that check.py computes the expected statistics from.
import json
import sys

weight = sys.argv[1] if len(sys.argv) > 1 else 'mass'
D = [50e-6, 100e-6]                 # the two size classes [m]
NORMAL = [0.05, 0.1, 0.3, 1, 3, 10]         # bin edges [m/s]
TANGENTIAL = [0, 0.05, 0.2, 1, 5]

# (V_n, V_t, class, nParticle, hit time, hit point y): two groups, hits
# at 0.2 s (before the restart at 0.3 s) and at 0.5 s (after it); hit
# points on both sides of y = 1 (the two ranks: decomposeParDict n (1 2 1));
# speeds below the first normal edge (0.02) and above the last edges (20,
# 7); V_t in +y and -y
impacts = [
    (0.02, 0.0, 0, 1, 0.2, 0.15),
    (0.2, 0.1, 0, 2, 0.2, 0.55),
    (0.5, -0.3, 1, 1, 0.2, 1.25),
    (2.0, 0.5, 1, 3, 0.2, 1.65),
    (20.0, 7.0, 0, 1, 0.2, 0.85),
    (0.07, 0.02, 1, 1, 0.5, 0.35),
    (0.7, 0.15, 0, 5, 0.5, 1.05),
    (1.5, -2.0, 0, 1, 0.5, 1.45),
    (4.0, 0.0, 1, 2, 0.5, 1.85),
    (6.0, 0.6, 1, 1, 0.5, 0.65),
    (0.4, 3.0, 0, 1, 0.5, 1.15),
    (12.0, 0.25, 1, 4, 0.5, 0.25),
]

with open('constant/injections', 'w') as inj:
    for i, (vn, vt, c, npart, tHit, yHit) in enumerate(impacts):
        # flight of at most 11 m in x and 0.09 m in y (the hit cell's row)
        tf = min(tHit - 0.05, 11.0/vn, 0.09/abs(vt) if vt else 1e30)
        x0, y0 = vn*tf, yHit - vt*tf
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
    nParticle       %d;
    SOI             %.17g;
    positionsFile   "positions_%d";
    U0              (%.17g %.17g 0);
    sizeDistribution
    {
        type        fixedValue;
        fixedValueDistribution { value %.17g; }
    }
}
''' % (i, i, npart, tHit - tf, i, -vn, vt, D[c]))

with open('constant/impactStatsDict', 'w') as f:
    f.write('patches (wall);\nnormalBins (%s);\ntangentialBins (%s);\n'
            'weight %s;\ndiameters (%s);\n'
            % (' '.join('%g' % e for e in NORMAL),
               ' '.join('%g' % e for e in TANGENTIAL), weight,
               ' '.join('%g' % d for d in D)))

json.dump({'impacts': impacts, 'D': D, 'normal': NORMAL,
           'tangential': TANGENTIAL, 'weight': weight, 'rho': 917.0},
          open('impacts.json', 'w'), indent=1)
print('%d impacts, weight %s' % (len(impacts), weight))
