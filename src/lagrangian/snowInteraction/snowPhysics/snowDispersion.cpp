/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | snowFoam: snow deposition on vehicles
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 snowFoam developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of snowFoam, an add-on to OpenFOAM.

    snowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    snowFoam is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with snowFoam.  If not, see <http://www.gnu.org/licenses/>.

Description
    Implementation of snowDispersion.hpp: the near-wall profiles, their
    blend with the RANS values, the crossing-trajectory time scale and the
    exact Langevin step of the snowCRW dispersion model.

\*---------------------------------------------------------------------------*/

#include "snowDispersion.hpp"
#include "snowPhysics.hpp"
#include "snowInputChecks.hpp"

#include <algorithm>
#include <cmath>

namespace snowPhysics
{
namespace dispersion
{

// * * * * * * * * * * * * * * * Profiles  * * * * * * * * * * * * * * * * //

RmsPlus wallRmsPlus(double yPlus)
{
    checkNonNegative("yPlus", yPlus);

    // Dehbi 2008, eqs. 9-11
    RmsPlus r;
    r.streamwise = 0.4*yPlus/(1 + 0.0239*std::pow(yPlus, 1.496));
    r.normal =
        0.0116*yPlus*yPlus
       /(1 + 0.203*yPlus + 0.0014*std::pow(yPlus, 2.421));
    r.spanwise = 0.19*yPlus/(1 + 0.0361*std::pow(yPlus, 1.322));
    return r;
}


double wallNormalRmsPlusSlope(double yPlus)
{
    checkNonNegative("yPlus", yPlus);

    // d/dy of N/D, N = 0.0116 y^2, D = 1 + 0.203 y + 0.0014 y^2.421
    const double N = 0.0116*yPlus*yPlus;
    const double dN = 0.0232*yPlus;
    const double D = 1 + 0.203*yPlus + 0.0014*std::pow(yPlus, 2.421);
    const double dD = 0.203 + 0.0014*2.421*std::pow(yPlus, 1.421);
    return (dN*D - N*dD)/(D*D);
}


double lagrangianTimePlus(double yPlus)
{
    checkNonNegative("yPlus", yPlus);

    // Kallio & Reeks 1989
    if (yPlus <= 5)
    {
        return 10;
    }
    const double y = std::min(yPlus, 200.0);
    return 7.122 + 0.5731*y - 0.00129*y*y;
}


WallProfiles wallProfiles(double yPlus)
{
    checkNonNegative("yPlus", yPlus);

    WallProfiles w;
    if (yPlus <= 0)
    {
        w.rms = {0, 0, 0};
        w.normalSlope = 0;
        w.TLPlus = 10;
        return w;
    }

    // y^a = exp(a ln y): the powers of Dehbi 2008, eqs. 9-11
    const double L = std::log(yPlus);
    const double p1496 = std::exp(1.496*L);
    const double p2421 = std::exp(2.421*L);
    const double p1322 = std::exp(1.322*L);

    w.rms.streamwise = 0.4*yPlus/(1 + 0.0239*p1496);
    const double N = 0.0116*yPlus*yPlus;
    const double D = 1 + 0.203*yPlus + 0.0014*p2421;
    w.rms.normal = N/D;
    w.rms.spanwise = 0.19*yPlus/(1 + 0.0361*p1322);

    // d/dy of N/D (y^1.421 = y^2.421/y)
    const double dN = 0.0232*yPlus;
    const double dD = 0.203 + 0.0014*2.421*p2421/yPlus;
    w.normalSlope = (dN*D - N*dD)/(D*D);

    // Kallio & Reeks 1989
    if (yPlus <= 5)
    {
        w.TLPlus = 10;
    }
    else
    {
        const double y = std::min(yPlus, 200.0);
        w.TLPlus = 7.122 + 0.5731*y - 0.00129*y*y;
    }
    return w;
}


ValueSlope smoothStep(double x, double x0, double x1)
{
    if (!(x0 >= 0 && x1 > x0))
    {
        throwOutOfRange
        (
            "yPlusOuter", x1, "(yPlusInner = " + numberString(x0) + ", inf)"
        );
    }
    if (x <= x0)
    {
        return {0, 0};
    }
    if (x >= x1)
    {
        return {1, 0};
    }
    const double s = (x - x0)/(x1 - x0);
    return {s*s*(3 - 2*s), 6*s*(1 - s)/(x1 - x0)};
}


void checkBlendParameters(const BlendParameters& b)
{
    checkNonNegative("yPlusInner", b.yPlusInner);
    if (!(b.yPlusOuter > b.yPlusInner))
    {
        throwOutOfRange
        (
            "yPlusOuter", b.yPlusOuter,
            "(yPlusInner = " + numberString(b.yPlusInner) + ", inf)"
        );
    }
    checkPositive("CL", b.CL);
}


LocalTurbulence localTurbulence
(
    double y_m,
    double uTau_mps,
    double nu_m2ps,
    double k_m2ps2,
    double epsilon_m2ps3,
    double dSigmaRans_dy_1ps,
    const BlendParameters& b
)
{
    checkNonNegative("y_m", y_m);
    checkPositive("nu_m2ps", nu_m2ps);
    checkNonNegative("k_m2ps2", k_m2ps2);

    const double tiny = 1e-300;
    const double sigmaRans = std::sqrt(2*k_m2ps2/3);
    const double TRans = b.CL*k_m2ps2/std::max(epsilon_m2ps3, tiny);

    LocalTurbulence t;
    t.sigmaStreamwise_mps = sigmaRans;
    t.sigmaNormal_mps = sigmaRans;
    t.sigmaSpanwise_mps = sigmaRans;
    t.dSigmaNormal_dy_1ps = dSigmaRans_dy_1ps;
    t.T_s = TRans;
    if (!(uTau_mps > 0))
    {
        return t;
    }

    const double lPlus = nu_m2ps/uTau_mps;         // viscous length [m]
    const double yPlus = y_m/lPlus;
    const ValueSlope f = smoothStep(yPlus, b.yPlusInner, b.yPlusOuter);
    if (ransOnly(y_m, uTau_mps, nu_m2ps, b))
    {
        // y+ >= yPlusOuter: the RANS values; there f = 1 and f' = 0, so the
        // terms of the fits below are exactly zero (the result is the same
        // to the bit); most parcels of a vehicle case fly here, and the
        // fits' one log and three exp are skipped
        return t;
    }
    const double g = 1 - f.value;

    // Beyond the end of the fits (y+ 200) only the RANS values are used
    // (f = 1 there since yPlusOuter <= 200 is not required: clip the fit)
    const double yFit = std::min(yPlus, 200.0);
    const WallProfiles wp = wallProfiles(yFit);
    const RmsPlus& r = wp.rms;
    const double rSlope = yPlus < 200 ? wp.normalSlope : 0;

    t.sigmaStreamwise_mps = g*uTau_mps*r.streamwise + f.value*sigmaRans;
    t.sigmaNormal_mps = g*uTau_mps*r.normal + f.value*sigmaRans;
    t.sigmaSpanwise_mps = g*uTau_mps*r.spanwise + f.value*sigmaRans;

    // d sigma_n/dy = g u_tau d(v+)/dy+ /l+ + f dsigmaRans/dy
    //              + (df/dy+)/l+ (sigmaRans - u_tau v+)
    t.dSigmaNormal_dy_1ps =
        g*uTau_mps*rSlope/lPlus
      + f.value*dSigmaRans_dy_1ps
      + f.slope/lPlus*(sigmaRans - uTau_mps*r.normal);

    t.T_s =
        g*wp.TLPlus*lPlus/uTau_mps + f.value*TRans;

    return t;
}


double langevinStep
(
    double w,
    double dt_s,
    double T_s,
    double drift_1ps,
    double xi
)
{
    checkPositive("T_s", T_s);
    checkNonNegative("dt_s", dt_s);

    const double a = std::exp(-dt_s/T_s);
    const double wInf = drift_1ps*T_s;
    return wInf + (w - wInf)*a + std::sqrt(std::max(0.0, 1 - a*a))*xi;
}


OUCoefficients ouCoefficients(double dt_s, double T_s)
{
    checkPositive("T_s", T_s);
    checkNonNegative("dt_s", dt_s);

    const double a = std::exp(-dt_s/T_s);
    return {a, std::sqrt(std::max(0.0, 1 - a*a))};
}


double crossingTrajectoryTime
(
    double T_s,
    double slip_mps,
    double sigma_mps,
    double cosTheta,
    double beta
)
{
    checkPositive("T_s", T_s);
    checkNonNegative("slip_mps", slip_mps);
    checkNonNegative("beta", beta);
    if (!(sigma_mps > 0))
    {
        return T_s;
    }
    const double c2 = std::min(1.0, cosTheta*cosTheta);
    const double ci = 4 - 3*c2;
    const double x = beta*slip_mps/sigma_mps;
    return T_s/std::sqrt(1 + ci*x*x);
}


double inertialDriftFactor(double tauP_s, double T_s)
{
    checkNonNegative("tauP_s", tauP_s);
    checkPositive("T_s", T_s);
    return 1/(1 + tauP_s/T_s);
}


HermiteTransform hermiteTransform(double h)
{
    if (!(h >= 0 && h <= 1))
    {
        throwOutOfRange("hermiteH", h, "[0, 1]");
    }
    return {h, 1/std::sqrt(1 + 6*h + 15*h*h)};
}


double hermiteFlatness(double h)
{
    hermiteTransform(h);

    // E[(w + h w^3)^4] and E[(w + h w^3)^2] from E[w^2k] = (2k - 1)!!
    const double m4 =
        3 + 60*h + 630*h*h + 3780*h*h*h + 10395*h*h*h*h;
    const double m2 = 1 + 6*h + 15*h*h;
    return m4/(m2*m2);
}


double hermiteInverse(double s, const HermiteTransform& t)
{
    const double x = s/t.c;
    if (t.h <= 0)
    {
        return x;
    }
    // h w^3 + w - x = 0: w^3 + p w - q' = 0 with one real root (Cardano),
    // p = 1/h > 0
    const double p3 = 1/(3*t.h);
    const double q2 = x/(2*t.h);
    const double r = std::sqrt(q2*q2 + p3*p3*p3);
    return std::cbrt(q2 + r) + std::cbrt(q2 - r);
}


double thomsonHermiteDrift
(
    double u_mps,
    double sigma_mps,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t
)
{
    checkPositive("sigma_mps", sigma_mps);
    checkPositive("T_s", T_s);

    const double h = t.h, c = t.c;
    const double w = hermiteInverse(u_mps/sigma_mps, t);
    const double w2 = w*w;
    const double g = w + h*w*w2;
    const double q = 1 + 3*h*w2;

    // (C0 eps/2) d ln P/du with C0 eps = 2 sigma^2/T, P = N(w)/(sigma c q)
    const double relax = -sigma_mps/(c*T_s)*w*(1 + 6*h + 3*h*w2)/(q*q);

    // phi/P (Thomson 1987), phi = -d/dy|_u int_{-inf}^u u' P du'
    const double phiP =
        sigma_mps*dSigma_dy_1ps*c*c*(q*(1 + h*(w2 + 2)) + g*g);

    return relax + phiP;
}


double hermiteHFromFlatness(double F)
{
    const double Fmax = hermiteFlatness(1);
    if (!(F >= 3 && F <= Fmax))
    {
        throwOutOfRange("flatness", F, "[3, " + numberString(Fmax) + "]");
    }
    // Exactly 0 for the Gaussian (the bisection alone would end at a tiny
    // h > 0, and snowCRW would then take the non-Gaussian Euler step)
    if (F == 3)
    {
        return 0;
    }
    // hermiteFlatness rises monotonically from 3 (h 0) to Fmax (h 1)
    double lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i)
    {
        const double mid = 0.5*(lo + hi);
        (hermiteFlatness(mid) < F ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


HermiteCoefficients hermiteNormalisedCoefficients
(
    double z,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t
)
{
    checkPositive("T_s", T_s);

    const double h = t.h, c = t.c;
    const double z2 = z*z;
    const double q = 1 + 3*h*z2;
    HermiteCoefficients r;
    r.drift_1ps =
        -z*(1 + 12*h + 3*h*z2)/(c*c*T_s*q*q*q)
      + dSigma_dy_1ps*c*(1 + h*(z2 + 2));
    r.noise_1psqrt = std::sqrt(2/T_s)/(c*q);
    return r;
}


double hermiteNormalisedStep
(
    double z,
    double dt_s,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t,
    double xi
)
{
    checkNonNegative("dt_s", dt_s);
    const HermiteCoefficients r =
        hermiteNormalisedCoefficients(z, dSigma_dy_1ps, T_s, t);
    return z + r.drift_1ps*dt_s + r.noise_1psqrt*std::sqrt(dt_s)*xi;
}


double stokesTime(double rhoP_kgpm3, double d_m, double mu_Pas)
{
    checkPositive("rhoP_kgpm3", rhoP_kgpm3);
    checkPositive("d_m", d_m);
    checkPositive("mu_Pas", mu_Pas);
    return rhoP_kgpm3*d_m*d_m/(18*mu_Pas);
}

} // End namespace dispersion
} // End namespace snowPhysics

// ************************************************************************* //
