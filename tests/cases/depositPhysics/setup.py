#!/usr/bin/env python3
# snowFoam test depositPhysics | GPL-3.0-or-later (see LICENSE)
# Usage: setup.py removal | contact | wallStateOn | wallStateOff
# Writes 0/U, constant/injections, constant/snowCoeffs and expected.json
# for the run copy in the current directory.
import json
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '../../lib'))
from floorCase import *                 # noqa: F401,F403

mode = sys.argv[1]
rhoAir, nu = 1.2, 0.01                  # constant/transportProperties


xFace = [L/nx*(i + 0.5) for i in range(nx)]
Ww, Ew = props('ABS')
Wi, Ei = props('ice')
expected = {'mode': mode}
inj = ''

# O'Neill 1968 drag + torque: moment about the contact k pi R^3 tau
k = 1.7009*6 + 0.944*4
ft, dGamma = 0.3, 1.0


def removal_criterion(d, tau, W, E):
    """The flow removes a resting grain of diameter d: O'Neill's moment
    >= rolling resistance (4.11) x R, or drag >= sliding friction (2.21)."""
    R = d/2
    a0 = (9*math.pi*W*R**2/(2*E))**(1/3)                     # (2.12)
    Mh = k*math.pi*R**3*tau                                  # about contact
    Mroll = math.pi*W*a0/4*dGamma*R                          # (4.11) x R
    Fd = 1.7009*6*math.pi*R**2*tau
    Fslide = ft*2*1.5*math.pi*R*W                            # (2.21), (2.4)
    return Mh >= Mroll or Fd >= Fslide


def rolling_threshold(tau, W, E):
    """Closed form of the rolling threshold d_c (docs/physics.md): grains
    larger than d_c roll off."""
    c = (9*math.pi*W/(2*E))**(1/3)
    return 2*(W*dGamma*c/(4*k*tau))**0.75


resuspensionCoeffs = '''resuspension
{
    active      true;
    interval    60;         // first evaluation at step 60 (t = 0.06 s)
    dGammaRatio %g;
    ft          %g;
}
''' % (dGamma, ft)
Tair = T
wallSettings = 'material ABS;'
rule = ''

if mode == 'removal':
    # Wall shear stress tau = rho nu gamma: linear profile, |snGrad U| = gamma
    tau = 0.4
    gamma = tau/(rhoAir*nu)
    write_U(gamma)
    sizes = [40e-6, 100e-6, 150e-6, 220e-6, 400e-6]
    faces = []
    for i, x in enumerate(xFace):
        d = sizes[i % len(sizes)]
        criterion = removal_criterion(d, tau, Ww, Ew)
        v = 0.5*Vs(Ww, Ew, d/2)                              # sticks
        nP = 1000
        inj += injector('g%d' % i, x, d, v, nP, 0.02)
        faces.append({'x': x, 'd': d, 'criterion': criterion,
                      'mass': nP*rho*math.pi*d**3/6})
    # the closed form must agree with the criterion evaluated above
    dc = rolling_threshold(tau, Ww, Ew)
    for f in faces:
        f['removed'] = f['d'] > dc
    expected.update(tau=tau, dc=dc, faces=faces)
    coeffs = resuspensionCoeffs
elif mode == 'contact':
    # The contact of a resting grain (docs/physics.md, "Aerodynamic
    # removal"): a steel floor at Twall = 230 K (a cold-soaked part) under
    # snow and air at T = 272 K, rule interface.  Both the impact and the
    # removal are evaluated at the contact temperature
    #   T_c = (e_g T + e_w Twall)/(e_g + e_w),  e = sqrt(k rho c)
    # (docs/physics.md, "Warm and heated walls"; Carslaw & Jaeger 1959),
    # with the thermal data of the built-in materials (snowPhysics.cpp,
    # builtinTable; docs/physics.md): ice k = 9.828 exp(-5.7e-3 T) W/(m K),
    # c = 185 + 6.89 T J/(kg K) (Yen 1981, CRREL 81-10), rho 917 kg/m3 (the
    # grain's effusivity at its temperature T); steel k 50 W/(m K),
    # rho 7800 kg/m3, c 450 J/(kg K) (EN ISO 10456 Table 3).
    # E*(T) enters through the ice modulus (4.10): on steel (E = 210 GPa)
    # ice makes 96 % of 1/E* (2.13) and d_c ~ E*^(-1/4): the ice at T_c is
    # 3.8 % stiffer than at T, E* 3.6 % larger and d_c 0.9 % smaller.  Grains in that gap are removed
    # at the contact temperature and would stay at the air temperature.
    Tair, Twall = 272.0, 230.0
    eIce = math.sqrt(9.828*math.exp(-5.7e-3*Tair)*917.0*(185.0 + 6.89*Tair))
    eWall = math.sqrt(50.0*7800.0*450.0)
    Tc = (eIce*Tair + eWall*Twall)/(eIce + eWall)
    wallSettings = 'material steel; Twall %g;' % Twall
    rule = 'contactTemperature interface;\n'
    tau = 0.4
    gamma = tau/(rhoAir*nu)
    write_U(gamma)
    Wc, Ec = props('steel', Tc)             # the contact (new rule)
    Wa, Ea = props('steel', Tair)           # the air temperature (old)
    dc, dcAir = rolling_threshold(tau, Wc, Ec), rolling_threshold(tau, Wa, Ea)
    # 3 faces well clear of both thresholds, 2 just outside the gap
    # (0.4 %), 3 inside it and 2 large ones
    sizes = [60e-6, 80e-6, 93.6e-6, 94.2e-6, 94.4e-6, 94.6e-6, 95.2e-6,
             110e-6, 130e-6, 200e-6]
    faces = []
    for i, x in enumerate(xFace):
        d = sizes[i]
        # sticks at T_c (the impact) and at T alike
        v = 0.5*min(Vs(Wc, Ec, d/2), Vs(Wa, Ea, d/2))
        nP = 1000
        inj += injector('g%d' % i, x, d, v, nP, 0.02)
        faces.append({'x': x, 'd': d, 'mass': nP*rho*math.pi*d**3/6,
                      'criterion': removal_criterion(d, tau, Wc, Ec),
                      'removed': d > dc,
                      'criterionAir': removal_criterion(d, tau, Wa, Ea),
                      'removedAir': d > dcAir})
    nDiffer = sum(f['removed'] != f['removedAir'] for f in faces)
    if nDiffer == 0:
        sys.exit('setup.py contact: no face between d_c(T) and d_c(T_c)')
    expected.update(tau=tau, T=Tair, Twall=Twall, Tc=Tc, eIce=eIce,
                    eWall=eWall, dc=dc, dcAir=dcAir, Estar=Ec, EstarAir=Ea,
                    W=Wc, nDiffer=nDiffer, faces=faces)
    coeffs = resuspensionCoeffs
else:
    write_U(0.0)
    # Batch A (t = 0.01 s): 50 um grains below the ABS stick velocity build
    # a deposit of coverage 2 (faces 0-4, capped at 1) or 0.5 (faces 5-8);
    # face 9 stays bare.  Batch B (t = 0.05 s): 50 um grains at chosen speeds.
    dA = 50e-6
    mGrain = rho*math.pi*dA**3/6
    area = (L/nx)*0.01
    mono = 0.9069*(2/3)*rho*dA                  # one layer [kg/m2]
    VsWall = Vs(Ww, Ew, dA/2)
    VsIce = Vs(Wi, Ei, dA/2)

    def VsBlend(f):
        W = (1 - f)*Ww + f*Wi
        E = 1/((1 - f)/Ew + f/Ei)
        return Vs(W, E, dA/2)

    cover = [2, 2, 2, 2, 2, 0.5, 0.5, 0.5, 0.5, 0]
    vB = [0.5*(VsWall + VsIce)]*2 + [0.5*(VsWall + VsIce)]*3 \
        + [0.97*VsBlend(0.5)]*2 + [1.03*VsBlend(0.5)]*2 \
        + [0.5*(VsWall + VsIce)]
    on = mode == 'wallStateOn'
    faces = []
    for i, x in enumerate(xFace):
        if cover[i] > 0:
            nA = cover[i]*mono*area/mGrain
            inj += injector('A%d' % i, x, dA, 0.5*VsWall, nA, 0.01)
        inj += injector('B%d' % i, x, dA, vB[i], 1, 0.05)
        f = min(1, cover[i])
        vsHere = VsBlend(f) if on else VsWall
        faces.append({'x': x, 'cover': f, 'vB': vB[i], 'VsB': vsHere,
                      'stickB': vB[i] < vsHere})
    expected.update(faces=faces, VsWall=VsWall, VsIce=VsIce,
                    VsHalf=VsBlend(0.5), mGrain=mGrain)
    coeffs = '''snowOnSnow
{
    active      %s;
    coverage    0.9069;
}
''' % ('true' if on else 'false')

with open('constant/injections', 'w') as f:
    f.write(inj)
with open('constant/snowCoeffs', 'w') as f:
    f.write('T %g;\n%s%s\npatches\n{\n    floor { type snow; %s }\n'
            '    "(top|ends|sides)" { type escape; }\n}\n'
            % (Tair, rule, coeffs, wallSettings))
json.dump(expected, open('expected.json', 'w'), indent=1)
print(json.dumps({k: v for k, v in expected.items() if k != 'faces'}))
