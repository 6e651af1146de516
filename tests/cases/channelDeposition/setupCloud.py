#!/usr/bin/env python3
# snowFoam test: channelDeposition | GPL-3.0-or-later (see LICENSE)
#
# setupCloud.py FLOWCASE CLOUDCASE MODE ENDTIME NTRACER [TAUPLUS:N ...]
#
# Makes the cloud case CLOUDCASE from the converged channel flow FLOWCASE
# (its mesh and latest time, as time 0) for snowParcelFoam: ice spheres
# (917 kg/m3) placed uniformly at random in the channel (at least d/2 off
# the walls), one manualInjection per size class, snowInteraction walls of
# type stick, the snowDispersionStats function object, and the dispersion
# model MODE: crw (snowCRW) or stock (snowCRW with stock true, i.e.
# OpenFOAM's stochasticDispersionRAS).  Class 0 is the tracer class
# (tau+ 0.01, NTRACER parcels), the others have the given tau+ and N
# parcels each (default 3:3000 10:1000 30:1000), with
# tau+ = tau_p u_tau^2/nu, tau_p = rho_p d^2/(18 mu) (Stokes) and the
# nominal u_tau 0.313 m/s of the note (the measured u_tau is used by
# check.py).
import os, random, shutil, sys

flow, case, mode = sys.argv[1], sys.argv[2], sys.argv[3]
endTime = float(sys.argv[4])
nTracer = int(sys.argv[5])
pairs = [a.split(":") for a in sys.argv[6:]] or [["3", "3000"], ["10", "1000"], ["30", "1000"]]
tauPlus = [float(t) for t, n in pairs]
counts = [nTracer] + [int(n) for t, n in pairs]
if mode not in ("crw", "stock"):
    sys.exit("setupCloud.py: MODE must be crw or stock, not " + mode)

h, Lx, Lz = 0.01, 0.06, 0.02
nu, rhoAir, rhoP, uTau = 1.5e-5, 1.2, 917.0, 0.313
mu = nu*rhoAir


def diameter(tp):
    tauP = tp*nu/uTau**2
    return (18*mu*tauP/rhoP)**0.5


classes = [0.01] + tauPlus
diameters = [diameter(t) for t in classes]

# The case: mesh and the last flow time as 0
times = [d for d in os.listdir(flow) if d.replace('.', '', 1).isdigit()]
last = max(times, key=float)
if os.path.exists(case):
    shutil.rmtree(case)
os.makedirs(os.path.join(case, "constant"))
shutil.copytree(os.path.join(flow, "constant", "polyMesh"),
                os.path.join(case, "constant", "polyMesh"))
for f in ("transportProperties", "turbulenceProperties", "g"):
    shutil.copy(os.path.join(flow, "constant", f), os.path.join(case, "constant"))
shutil.copytree(os.path.join(flow, last), os.path.join(case, "0"))
shutil.rmtree(os.path.join(case, "0", "uniform"), ignore_errors=True)
shutil.copytree(os.path.join(flow, "system"), os.path.join(case, "system"))
os.remove(os.path.join(case, "system", "fvOptions"))
# Transient tracking needs a transient ddt scheme
fvs = os.path.join(case, "system", "fvSchemes")
with open(fvs) as f:
    text = f.read()
with open(fvs, "w") as f:
    f.write(text.replace("default steadyState;", "default Euler;"))

header = ("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n"
          "    location \"%s\";\n    object %s;\n}\n\n")

with open(os.path.join(case, "system", "controlDict"), "w") as f:
    f.write(header % ("dictionary", "system", "controlDict"))
    f.write("""application     snowParcelFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          1e-4;      // dt+ = 0.65
writeControl    runTime;
writeInterval   %g;
purgeWrite      1;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable no;
""" % (endTime, endTime/4))

rng = random.Random(20 + len(classes))
injections = []
for i, (tp, d) in enumerate(zip(classes, diameters)):
    n = counts[i]
    name = "positions%d" % i
    with open(os.path.join(case, "constant", name), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField;"
                " object %s; }\n%d\n(\n" % (name, n))
        for _ in range(n):
            y = 0.5*d + (2*h - d)*rng.random()
            f.write("(%.9g %.9g %.9g)\n" % (Lx*rng.random(), y, Lz*rng.random()))
        f.write(")\n")
    injections.append("""        class%d    // tau+ %g
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0;
            positionsFile   "%s";
            U0              (5 0 0);
            sizeDistribution
            {
                type        fixedValue;
                fixedValueDistribution { value %.6e; }
            }
        }
""" % (i, tp, name, d))

# snowCRW's defaults (interception on: a parcel whose centre comes within
# d/2 of a wall hits the nearest wall face, decided and booked by
# snowInteraction)
coeffs = ("stock false;" if mode == "crw" else "stock true;")
with open(os.path.join(case, "constant", "kinematicCloudProperties"), "w") as f:
    f.write(header % ("dictionary", "constant", "kinematicCloudProperties"))
    f.write("""solution
{
    active          true;
    coupled         false;
    transient       yes;
    cellValueSourceCorrection off;
    maxCo           0.3;
    sourceTerms { schemes {} }
    interpolationSchemes
    {
        rho             cell;
        U               cellPoint;
        mu              cell;
        k               cell;
        epsilon         cell;
        omega           cell;
    }
    integrationSchemes { U analytical; }
}

constantProperties { rho0 %g; }

subModels
{
    particleForces { sphereDrag; }

    injectionModels
    {
%s    }

    dispersionModel         snowCRW;
    snowCRWCoeffs           { %s }
    patchInteractionModel   snowInteraction;
    surfaceFilmModel        none;
    stochasticCollisionModel none;

    snowInteractionCoeffs
    {
        T           261;
        patches
        {
            ".*Wall"    { type stick; }
            "(inlet|outlet|front|back)" { type none; }
        }
    }
}

cloudFunctions
{
    depositionStats
    {
        type        snowDispersionStats;
        diameters   (%s);
        yPlusBands  (0 10 30 70 140 250);
    }
}
""" % (rhoP, "".join(injections), coeffs,
       " ".join("%.6e" % d for d in diameters)))

print("cloud case %s: mode %s, classes tau+ %s, d [um] %s" % (
    case, mode, classes, ["%.2f" % (1e6*d) for d in diameters]))
