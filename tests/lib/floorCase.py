#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Module
#     tests/lib/floorCase.py
#
# Description
#     The channel-floor cases of depositPhysics and multiShot: material data,
#     the stick velocity (2.18), a frozen linear shear flow and single-parcel
#     injectors that hit the floor at a chosen time and speed (standard
#     library only).
#------------------------------------------------------------------------------
import math

T, rho = 261.0, 917.0
nx, ny, L, H = 10, 10, 0.2, 0.05
K1 = 0.935503                           # (2.14), computed by the core

# Material data of docs/physics.md (E [Pa], nu, gamma_d, gamma_p [J/m2]),
# with their sources there: ice E from (4.10), nu Gold 1958, gamma Ketcham &
# Hobbs 1969 / van Oss et al. 1992; ABS typical data sheet / Owens-Wendt;
# steel EN 1993-1-1, gamma Foods 2021 10:611 Tab. 2
MATERIALS = {
    'ice': (None, 0.31, 0.030, 0.079),
    'ABS': (2.3e9, 0.35, 0.035, 0.004),
    'steel': (210e9, 0.30, 0.0410, 0.0003),
}


def youngs(material, T_K=None):
    """Young's modulus [Pa]; ice by (4.10) at T_K (default: T)."""
    E = MATERIALS[material][0]
    if E is None:                       # (4.10), t in deg C
        t = (T if T_K is None else T_K) - 273.15
        E = 1e11/(10.40*(1 + 1.07e-3*t + 1.87e-6*t*t))
    return E


def props(material, T_K=None):
    """W [J/m2] of ice on material, Fowkes (2.7), and E* [Pa] (2.13) at
    the contact temperature T_K (default: T)."""
    _, nu, gd, gp = MATERIALS[material]
    _, nuI, gdI, gpI = MATERIALS['ice']
    W = 2*(math.sqrt(gd*gdI) + math.sqrt(gp*gpI))
    E = 1/((1 - nuI**2)/youngs('ice', T_K)
           + (1 - nu**2)/youngs(material, T_K))
    return W, E


def Vs(W, E, R):
    """Stick velocity on a wall (2.18, dimensionally consistent form)."""
    return 3*math.sqrt(3)/4*math.sqrt(K1/rho) \
        * (math.pi**2*W**5/(R**5*E**2))**(1/6)


def write_U(gamma):
    cells = []
    for k in range(1):
        for j in range(ny):
            for i in range(nx):
                cells.append((gamma*(j + 0.5)*H/ny, 0, 0))
    with open('0/U', 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class volVectorField;'
                ' object U; }\ndimensions [0 1 -1 0 0 0 0];\n'
                'internalField nonuniform List<vector> %d (\n' % len(cells))
        for c in cells:
            f.write('(%.17g %g %g)\n' % c)
        f.write(');\nboundaryField\n{\n'
                '    floor { type noSlip; }\n'
                '    top   { type fixedValue; value uniform (%.17g 0 0); }\n'
                '    ends  { type zeroGradient; }\n'
                '    sides { type zeroGradient; }\n}\n' % (gamma*H))


def injector(name, x, d, v, nParticle, tHit):
    """One parcel of nParticle grains of diameter d hitting the floor under
    x at normal speed v at time tHit (no forces act on it)."""
    y0 = v*tHit
    with open('constant/pos_%s' % name, 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class vectorField;'
                ' object pos_%s; }\n(\n    (%.17g %.17g 0.005)\n)\n'
                % (name, x, y0))
    return '''%s
{
    type            manualInjection;
    massTotal       0;
    parcelBasisType fixed;
    nParticle       %.17g;
    SOI             0;
    positionsFile   "pos_%s";
    U0              (0 %.17g 0);
    sizeDistribution
    {
        type        fixedValue;
        fixedValueDistribution { value %.17g; }
    }
}
''' % (name, nParticle, name, -v, d)


