#!/usr/bin/env python3
# snowFoam test warmWalls | GPL-3.0-or-later (see LICENSE)
# Usage: setupImpact.py WALL RULE TWALL|none
# The impact case (impact/, as tests/cases/normalImpact): single grains of
# R = 0.25 mm at T = 261 K fired at the snow patch 'wall' of material WALL
# with wall temperature TWALL under contactTemperature RULE (none: no Twall
# entry, the wall at the grain temperature).  Writes the
# injections (tests/lib/impactCase.py), constant/snowCoeffs and
# expected.json with the contact temperature computed here from the
# thermal properties of docs/physics.md (not from the code):
#   ice: k = 9.828 exp(-0.0057 T) W/(m K), c = 185 + 6.89 T J/(kg K)
#        (Yen 1981), rho = 917 kg/m3;
#   steel: 50 W/(m K), 7800 kg/m3, 450 J/(kg K); PC: 0.20, 1200, 1200
#        (EN ISO 10456 Table 3);
#   T_c = (e_g T + e_w Twall)/(e_g + e_w), e = sqrt(k rho c) (two
#        semi-infinite bodies in contact, Carslaw & Jaeger 1959).
import json
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'lib'))
import impactCase                       # noqa: E402

wall, rule = sys.argv[1], sys.argv[2]
T, R = 261.0, 2.5e-4
Twall = None if sys.argv[3] == 'none' else float(sys.argv[3])
THERMAL = {'steel': (50.0, 7800.0, 450.0), 'PC': (0.20, 1200.0, 1200.0)}

eIce = math.sqrt(9.828*math.exp(-0.0057*T)*917.0*(185.0 + 6.89*T))
eWall = math.sqrt(THERMAL[wall][0]*THERMAL[wall][1]*THERMAL[wall][2])
if Twall is None:
    Tc = T
elif rule == 'interface':
    Tc = (eIce*T + eWall*Twall)/(eIce + eWall)
else:
    Tc = T

# Normal speeds through the collisional-melting regime, where e_n depends
# on the temperature (E(T) (4.10), the layer (5.1), the viscosity (5.3))
impacts = [(v, 0.0) for v in (0.05, 0.2, 0.4, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0)]
impactCase.R = R
impactCase.T = T
impactCase.WALL = wall
impactCase.write(impacts)
with open('constant/snowCoeffs', 'w') as f:
    f.write('''T       %g;
contactTemperature %s;
patches
{
    wall    { type snow; material %s; mu 0.3;%s }
    "(far|sides)" { type escape; }
}
''' % (T, rule, wall, '' if Twall is None else ' Twall %g;' % Twall))
json.dump(dict(T=T, R=R, wall=wall, rule=rule, Twall=Twall, Tc=Tc,
               eIce=eIce, eWall=eWall, endTime='0.55',
               impacts=[v for v, _ in impacts]),
          open('expected.json', 'w'), indent=1)
print('%s %s Twall %s K: T_c = %.6f K (e_ice %.1f, e_wall %.1f)'
      % (wall, rule, Twall, Tc, eIce, eWall))
