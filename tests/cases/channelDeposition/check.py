#!/usr/bin/env python3
# snowFoam test: channelDeposition | GPL-3.0-or-later (see LICENSE)
#
# check.py deposition CASE [--expect pass|fail] [--out FILE]
#     V+ = V_d/u_tau of each inertial size class from the decay of the
#     airborne count, N(t) = N(t0) exp(-(V_d/h)(t - t0)) in the channel of
#     half-height h (two walls, volume 2h per unit wall area... per wall
#     h), so V_d = h ln(N(t0)/N(t1))/(t1 - t0), against the correlations
#     of the measured pipe/duct deposition data:
#       Papavergos & Hedley 1984 (Chem. Eng. Res. Des. 62, 275):
#         V+ = 3.5e-4 tau+^2   0.2 < tau+ < 20
#         V+ = 0.18            20 <= tau+ <= 100
#       Wood 1981 (J. Aerosol Sci. 12, 275):
#         V+ = 4.5e-4 tau+^2, capped at 0.13
#     The band is [min, max] of the two.  tau+ = tau_p u_tau^2/nu with
#     tau_p = rho_p d^2/(18 mu) (Stokes) and the measured mean wall u_tau.
#     95 % interval: Wilson score interval of the deposited fraction
#     (counting statistics).  --expect pass: every class with tau+ >=
#     --assertFrom (default 0) must have at least 10 deposits and V+ within
#     a factor 2 of the band (classes below are reported only);
#     --expect fail: at least one class must miss (the stock model).
#     --csv FILE appends "case tau+ V+ lo hi deposits" lines (for plots).
# check.py wellmixed CASE [--expect mixed|notmixed] [--out FILE]
#     The tracer class (0): airborne count per y+ band, averaged over the
#     write times after the first, relative to a uniform concentration
#     (the band's share of the half-height Re_tau in wall units).  mixed:
#     every band within +-10 %; notmixed: some band off by more than
#     10 % + 3 counting errors.
# check.py interception CASE [--out FILE]
#     snowCRW hands the parcels whose centre comes within d/2 of a wall to
#     the wall model: the last step's "snowCRW: intercepted parcels N,
#     mass M" must be N >= 10, snowInteraction's stuck number and mass (the
#     walls stick every impact) at least N and M, and the mass balance
#     (snowMassBalance.dat) closed to 1e-8 at every step.
import math, os, re, sys

h, nu, rhoAir, rhoP = 0.01, 1.5e-5, 1.2, 917.0
mu = nu*rhoAir


def ph(tp):
    if 0.2 < tp < 20:
        return 3.5e-4*tp*tp
    if 20 <= tp <= 100:
        return 0.18
    return None


def wood(tp):
    return min(4.5e-4*tp*tp, 0.13)


def band(tp):
    v = [x for x in (ph(tp), wood(tp)) if x is not None]
    return min(v), max(v)


def wilson(n, N, z=1.96):
    p = n/N
    c = (p + z*z/(2*N))/(1 + z*z/N)
    w = z*math.sqrt(p*(1 - p)/N + z*z/(4*N*N))/(1 + z*z/N)
    return max(0.0, c - w), min(1.0, c + w)


def statsDir(case):
    d = os.path.join(case, "postProcessing", "lagrangian", "kinematicCloud",
                     "depositionStats")
    return os.path.join(d, sorted(os.listdir(d), key=float)[0])


def readTable(path):
    header, rows = [], []
    for line in open(path):
        if line.startswith("#"):
            header.append(line)
        elif line.strip():
            rows.append([float(x) for x in line.split()])
    return header, rows


def diameters(header):
    s = header[0]
    s = s[s.index("d [m] = ") + 8:]
    s = s[s.index("(") + 1:s.index(")")]
    return [float(x) for x in s.split()]


def uTau(case):
    _, rows = readTable(os.path.join(statsDir(case), "yPlusBands.dat"))
    return rows[-1][-1]


args = sys.argv[1:]
what, case = args[0], args[1]
expect = args[args.index("--expect") + 1] if "--expect" in args else None
out = open(args[args.index("--out") + 1], "a") if "--out" in args else None
csv = open(args[args.index("--csv") + 1], "a") if "--csv" in args else None
assertFrom = float(args[args.index("--assertFrom") + 1]) if "--assertFrom" in args else 0.0


def say(s):
    print(s)
    if out:
        out.write(s + "\n")


ut = uTau(case)
ReTau = h*ut/nu
say("== %s %s: u_tau %.4f m/s (mean wall shear), Re_tau %.1f" % (what, case, ut, ReTau))

if what == "deposition":
    header, rows = readTable(os.path.join(statsDir(case), "airborne.dat"))
    ds = diameters(header)
    nc = len(ds)
    t1 = rows[-1][0]
    say("window [t0, %g] s, t0 = max(0.02 s, 2 tau_p); correlation band: Papavergos & Hedley 1984, Wood 1981" % t1)
    say("| tau+ | d [um] | N(t0) | deposited | V+ measured [95 %] | band | measured/band | V+ [t1/2, t1] |")
    say("|---|---|---|---|---|---|---|---|")
    ok = True
    anyMiss = False
    rh = min(rows, key=lambda r: abs(r[0] - 0.5*t1))
    for c in range(1, nc):
        tauP = rhoP*ds[c]**2/(18*mu)
        tp = tauP*ut*ut/nu
        r0 = min(rows, key=lambda r: abs(r[0] - max(0.02, 2*tauP)))
        t0 = r0[0]
        N0, N1 = r0[1 + c], rows[-1][1 + c]
        n = N0 - N1
        lo, hi = wilson(n, N0)
        conv = lambda f: -h*math.log(1 - f)/(t1 - t0)/ut if f < 1 else float("inf")
        V = conv(n/N0) + 0.0
        Nh = rh[1 + c]
        Vh = -h*math.log(N1/Nh)/(t1 - rh[0])/ut if N1 > 0 and Nh > 0 else float("nan")
        bl, bh = band(tp)
        ratio = V/bh if V > bh else (V/bl if V < bl else 1.0)
        inside = n >= 10 and bl/2 <= V <= 2*bh
        anyMiss = anyMiss or not inside
        asserted = tp >= assertFrom
        ok = ok and (inside or not asserted)
        if csv:
            csv.write("%s %.4g %.4g %.4g %.4g %d\n" % (case, tp, V, conv(lo), conv(hi), n))
        say("| %.2f | %.2f | %d | %d | %.3g [%.3g, %.3g] | %.3g-%.3g | %.2f | %.3g |%s" % (
            tp, 1e6*ds[c], N0, n, V, conv(lo), conv(hi), bl, bh, ratio, Vh,
            "" if inside else " MISS (factor 2, >= 10 deposits)%s" % ("" if asserted else ", not asserted")))
    if expect == "pass" and not ok:
        sys.exit("check.py: V+ not within a factor 2 of the correlation band")
    if expect == "fail" and not anyMiss:
        sys.exit("check.py: expected at least one class outside the band")
elif what == "wellmixed":
    header, rows = readTable(os.path.join(statsDir(case), "yPlusBands.dat"))
    hb = header[0]
    edges = [float(x) for x in hb[hb.index("(") + 1:hb.index(")")].split()]
    tr = [r for r in rows if int(r[1]) == 0]
    times = sorted(set(r[0] for r in tr))[1:]
    use = [r for r in tr if r[0] in times]
    total = sum(sum(r[2:-1]) for r in use)/len(use)
    say("tracer class 0 averaged over t = %s s; %d tracers airborne" % (times, total))
    say("| y+ band | share | concentration / mean | counting error |")
    say("|---|---|---|---|")
    worst, worstSig = 0.0, 0.0
    for j in range(len(edges) - 1):
        a, b = edges[j], min(edges[j + 1], ReTau)
        share = (b - a)/ReTau
        n = sum(r[2 + j] for r in use)/len(use)
        c = n/(total*share)
        err = 1/math.sqrt(max(total*share*len(use), 1))
        worst = max(worst, abs(c - 1))
        worstSig = max(worstSig, abs(c - 1) - 0.10 - 3*err)
        say("| %g-%g | %.3f | %.3f | %.3f |" % (a, b, share, c, err))
    if expect == "mixed" and worst > 0.10:
        sys.exit("check.py: tracers not well mixed (worst band %.3f off)" % worst)
    if expect == "notmixed" and worstSig <= 0:
        sys.exit("check.py: expected a band off by more than 10 %% + 3 counting errors")
elif what == "interception":
    log = open(os.path.join(case, "log.snowParcelFoam")).read()
    ic = re.findall(r"snowCRW: intercepted parcels (\d+), mass (\S+) kg", log)
    si = re.findall(r"Snow interaction \(impacts.*?\): (.*) / (.*)", log)
    if not ic or not si:
        sys.exit("check.py: no snowCRW interception or snowInteraction line in " + case)
    nI, mI = int(ic[-1][0]), float(ic[-1][1])
    nums = [float(x) for x in si[-1][0].split(",")]
    mass = [float(x) for x in si[-1][1].split(",")]
    d = os.path.join(case, "postProcessing", "lagrangian", "kinematicCloud", "snowMassBalance")
    _, mb = readTable(os.path.join(d, sorted(os.listdir(d), key=float)[0], "snowMassBalance.dat"))
    err = max(r[-1] for r in mb)
    say("intercepted %d parcels (%.4g kg); wall model: %d impacts, %d stuck (%.4g kg); mass balance error <= %.2g over %d steps" % (
        nI, mI, nums[0], nums[1], mass[1], err, len(mb)))
    if nI < 10 or nums[1] < nI or mass[1] < mI*(1 - 1e-12):
        sys.exit("check.py: intercepted parcels not booked by the wall model")
    if err > 1e-8:
        sys.exit("check.py: mass balance not closed (%g)" % err)
else:
    sys.exit("check.py: deposition, wellmixed or interception, not " + what)
