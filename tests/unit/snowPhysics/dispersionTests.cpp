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
    Tests of snowDispersion (the core of the snowCRW dispersion model): the
    near-wall rms fits against the channel-flow DNS of Kim, Moin & Moser
    (1987, J. Fluid Mech. 177, 133: u_rms+ peak 2.7 at y+ ~ 15, v_rms+ 0.9
    at y+ 50, w_rms+ 1.2 at y+ 30), the wall asymptote v_rms+ ~ y+^2, the
    analytic slope against finite differences, the Kallio & Reeks (1989)
    time scale, the blend, the exact Ornstein-Uhlenbeck step (stationary
    mean aT and variance 1), Csanady's crossing-trajectory factors, and a
    one-dimensional well-mixed test: tracers in a channel of Re_tau 208
    placed uniformly stay uniform within the counting error with the drift
    correction, and do not without it.

\*---------------------------------------------------------------------------*/

#include "snowDispersion.hpp"
#include "snowPhysics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace snowPhysics;
using namespace snowPhysics::dispersion;

TEST(Dispersion, RmsFitsAgainstChannelDNS)
{
    // Kim, Moin & Moser (1987), Re_tau 180, their fig. 6: peak u_rms+ 2.7
    // near y+ 15, v_rms+ 0.9 at y+ 50, w_rms+ 1.2 at y+ 30; the fits are
    // within 15 %
    double uMax = 0, yAtMax = 0;
    for (double y = 1; y < 100; y += 0.5)
    {
        const double u = wallRmsPlus(y).streamwise;
        if (u > uMax) { uMax = u; yAtMax = y; }
    }
    EXPECT_NEAR(uMax, 2.7, 0.15*2.7);
    EXPECT_GT(yAtMax, 10);
    EXPECT_LT(yAtMax, 25);
    EXPECT_NEAR(wallRmsPlus(50).normal, 0.9, 0.15*0.9);
    EXPECT_NEAR(wallRmsPlus(30).spanwise, 1.2, 0.15*1.2);

    // Kinematic wall condition: u, w ~ y+, v ~ y+^2
    EXPECT_NEAR(wallRmsPlus(1e-4).normal/1e-8, 0.0116, 1e-5);
    EXPECT_NEAR(wallRmsPlus(1e-4).streamwise/1e-4, 0.4, 1e-5);
    EXPECT_EQ(wallRmsPlus(0).normal, 0);
}


TEST(Dispersion, NormalSlopeIsTheDerivative)
{
    for (double y : {0.5, 2.0, 7.0, 20.0, 60.0, 150.0})
    {
        const double h = 1e-5*y;
        const double fd =
            (wallRmsPlus(y + h).normal - wallRmsPlus(y - h).normal)/(2*h);
        EXPECT_NEAR(wallNormalRmsPlusSlope(y), fd, 1e-7) << "y+ " << y;
    }
}


TEST(Dispersion, CombinedProfilesEqualTheSeparateFits)
{
    // wallProfiles (one log, three exp) is the same fits as wallRmsPlus,
    // wallNormalRmsPlusSlope and lagrangianTimePlus, to rounding
    for (double y : {0.0, 1e-6, 0.13, 1.0, 4.99, 5.0, 5.01, 17.0, 99.0, 199.0, 200.0})
    {
        const WallProfiles w = wallProfiles(y);
        const RmsPlus r = wallRmsPlus(y);
        EXPECT_NEAR(w.rms.streamwise, r.streamwise, 1e-12*(1 + r.streamwise)) << y;
        EXPECT_NEAR(w.rms.normal, r.normal, 1e-12*(1 + r.normal)) << y;
        EXPECT_NEAR(w.rms.spanwise, r.spanwise, 1e-12*(1 + r.spanwise)) << y;
        EXPECT_NEAR(w.normalSlope, wallNormalRmsPlusSlope(y), 1e-12) << y;
        EXPECT_EQ(w.TLPlus, lagrangianTimePlus(y)) << y;
    }
    EXPECT_THROW(wallProfiles(-1), InputError);
}


TEST(Dispersion, PrecomputedOUStepEqualsTheStep)
{
    for (double dt : {0.0, 1e-5, 1e-3, 0.1})
    {
        const OUCoefficients c = ouCoefficients(dt, 2e-3);
        EXPECT_NEAR
        (
            langevinStep(0.7, c, 150*2e-3, -1.3),
            langevinStep(0.7, dt, 2e-3, 150, -1.3),
            1e-14
        ) << dt;
    }
    EXPECT_THROW(ouCoefficients(1e-3, 0), InputError);
    EXPECT_THROW(ouCoefficients(-1, 1e-3), InputError);
}


TEST(Dispersion, KallioReeksTimeScale)
{
    EXPECT_EQ(lagrangianTimePlus(0), 10);
    EXPECT_EQ(lagrangianTimePlus(5), 10);
    // continuous at y+ 5 within the fit's rounding: 7.122 + 2.8655 - 0.03225
    EXPECT_NEAR(lagrangianTimePlus(5 + 1e-9), 9.95525, 1e-6);
    EXPECT_NEAR(lagrangianTimePlus(100), 7.122 + 57.31 - 12.9, 1e-9);
    EXPECT_NEAR(lagrangianTimePlus(300), lagrangianTimePlus(200), 1e-12);
}


TEST(Dispersion, BlendLimits)
{
    BlendParameters b;
    const double nu = 1.5e-5, uTau = 0.313;
    const double k = 0.05, eps = 2.0, dS = 0.7;

    // Deep in the wall layer: the fits
    const double y1 = 10*nu/uTau;
    const LocalTurbulence t1 = localTurbulence(y1, uTau, nu, k, eps, dS, b);
    EXPECT_NEAR(t1.sigmaNormal_mps, uTau*wallRmsPlus(10).normal, 1e-12);
    EXPECT_NEAR(t1.T_s, lagrangianTimePlus(10)*nu/(uTau*uTau), 1e-15);
    EXPECT_NEAR
    (
        t1.dSigmaNormal_dy_1ps,
        uTau*uTau/nu*wallNormalRmsPlusSlope(10),
        1e-9
    );

    // Beyond yPlusOuter: RANS
    const double y2 = 250*nu/uTau;
    const LocalTurbulence t2 = localTurbulence(y2, uTau, nu, k, eps, dS, b);
    EXPECT_NEAR(t2.sigmaSpanwise_mps, std::sqrt(2*k/3), 1e-14);
    EXPECT_NEAR(t2.T_s, b.CL*k/eps, 1e-14);
    EXPECT_NEAR(t2.dSigmaNormal_dy_1ps, dS, 1e-14);

    // No wall shear: RANS everywhere
    const LocalTurbulence t3 = localTurbulence(y1, 0, nu, k, eps, dS, b);
    EXPECT_NEAR(t3.sigmaNormal_mps, std::sqrt(2*k/3), 1e-14);

    // At and beyond yPlusOuter the RANS values to the bit (the fits are
    // skipped there), and continuous from below; also for a blend that
    // ends beyond the fits' end (y+ 200: the clipped fit is blended)
    for (const double outer : {200.0, 300.0})
    {
        BlendParameters bo;
        bo.yPlusInner = 150;
        bo.yPlusOuter = outer;
        const double sR = std::sqrt(2*k/3), TR = bo.CL*k/eps;
        for (const double yp : {outer, 1.5*outer, 1e5})
        {
            const LocalTurbulence t =
                localTurbulence(yp*nu/uTau, uTau, nu, k, eps, dS, bo);
            EXPECT_EQ(t.sigmaStreamwise_mps, sR) << "y+ " << yp;
            EXPECT_EQ(t.sigmaNormal_mps, sR) << "y+ " << yp;
            EXPECT_EQ(t.sigmaSpanwise_mps, sR) << "y+ " << yp;
            EXPECT_EQ(t.dSigmaNormal_dy_1ps, dS) << "y+ " << yp;
            EXPECT_EQ(t.T_s, TR) << "y+ " << yp;
        }
        // ransOnly marks exactly these points (the adapter evaluates one
        // end of a sub-step for both when it holds at both)
        EXPECT_TRUE(ransOnly(outer*nu/uTau, uTau, nu, bo)) << outer;
        EXPECT_FALSE(ransOnly(outer*(1 - 1e-9)*nu/uTau, uTau, nu, bo))
            << outer;
        EXPECT_TRUE(ransOnly(1e-6, 0, nu, bo)) << outer;
        const LocalTurbulence below =
            localTurbulence
            (
                outer*(1 - 1e-9)*nu/uTau, uTau, nu, k, eps, dS, bo
            );
        EXPECT_NEAR(below.sigmaNormal_mps, sR, 1e-9*sR) << outer;
        EXPECT_NEAR(below.T_s, TR, 1e-9*TR) << outer;
        EXPECT_NEAR(below.dSigmaNormal_dy_1ps, dS, 1e-5*dS) << outer;
    }

    // The blended normal slope is the derivative of the blended sigma_n
    // (with dSigmaRans/dy = 0: a uniform RANS field)
    for (double yp : {120.0, 150.0, 180.0})
    {
        const double y = yp*nu/uTau, h = 1e-6*y;
        const double fd =
            (
                localTurbulence(y + h, uTau, nu, k, eps, 0, b).sigmaNormal_mps
              - localTurbulence(y - h, uTau, nu, k, eps, 0, b).sigmaNormal_mps
            )/(2*h);
        EXPECT_NEAR
        (
            localTurbulence(y, uTau, nu, k, eps, 0, b).dSigmaNormal_dy_1ps,
            fd, 1e-4*std::abs(fd) + 1e-6
        ) << "y+ " << yp;
    }
}


TEST(Dispersion, OrnsteinUhlenbeckStationaryStatistics)
{
    // Stationary mean a T and variance 1 for any dt/T (exact update);
    // 2e5 correlated samples: the tolerances are > 5 standard errors
    std::mt19937_64 gen(12345);
    std::normal_distribution<double> N01;
    for (double dtOverT : {0.1, 1.0, 5.0})
    {
        const double T = 2e-3, a = 50.0, dt = dtOverT*T;
        double w = 0, s = 0, s2 = 0;
        const int n = 200000;
        for (int i = 0; i < 1000; ++i) w = langevinStep(w, dt, T, a, N01(gen));
        for (int i = 0; i < n; ++i)
        {
            w = langevinStep(w, dt, T, a, N01(gen));
            s += w; s2 += w*w;
        }
        const double mean = s/n, var = s2/n - mean*mean;
        EXPECT_NEAR(mean, a*T, 0.05) << "dt/T " << dtOverT;
        EXPECT_NEAR(var, 1.0, 0.05) << "dt/T " << dtOverT;
    }
    // dt = 0 leaves w unchanged
    EXPECT_EQ(langevinStep(0.7, 0, 1e-3, 10, 3.0), 0.7);
}


TEST(Dispersion, CsanadyCrossingTrajectories)
{
    const double T = 1e-3;
    EXPECT_EQ(crossingTrajectoryTime(T, 0, 0.3, 1, 1), T);
    // beta |u_r|/sigma = 1: along the slip 1/sqrt(2), normal 1/sqrt(5)
    EXPECT_NEAR(crossingTrajectoryTime(T, 0.3, 0.3, 1, 1), T/std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(crossingTrajectoryTime(T, 0.3, 0.3, 0, 1), T/std::sqrt(5.0), 1e-15);
    EXPECT_NEAR(stokesTime(917, 20e-6, 1.8e-5), 917*4e-10/(18*1.8e-5), 1e-15);
}


TEST(Dispersion, InertialDriftFactor)
{
    EXPECT_EQ(inertialDriftFactor(0, 1e-3), 1);
    EXPECT_NEAR(inertialDriftFactor(1e-3, 1e-3), 0.5, 1e-15);
    EXPECT_NEAR(inertialDriftFactor(9e-3, 1e-3), 0.1, 1e-15);
    EXPECT_THROW(inertialDriftFactor(-1, 1e-3), InputError);
    EXPECT_THROW(inertialDriftFactor(1e-3, 0), InputError);
}


TEST(Dispersion, BadInputNamesTheParameter)
{
    try
    {
        wallRmsPlus(-1);
        FAIL() << "no InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), "yPlus");
    }
    BlendParameters b;
    b.yPlusOuter = 50;
    try
    {
        checkBlendParameters(b);
        FAIL() << "no InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), "yPlusOuter");
    }
    EXPECT_THROW(langevinStep(0, 1e-4, 0, 0, 0), InputError);
}


namespace
{

//- Concentration of tracers at wall distances yPlus in the bands [0,5),
//  [5,15), [15,40), [40,100), [100,Re_tau] over the mean concentration
std::vector<double> bandConcentrations
(
    const std::vector<double>& yPlus,
    const double ReTau
)
{
    const double edges[] = {0, 5, 15, 40, 100, ReTau};
    std::vector<double> c(5, 0);
    for (const double y : yPlus)
    {
        for (int j = 0; j < 5; ++j)
        {
            if (y >= edges[j] && y < edges[j + 1]) { c[j] += 1; break; }
        }
    }
    for (int j = 0; j < 5; ++j)
    {
        c[j] /= yPlus.size()*(edges[j + 1] - edges[j])/ReTau;
    }
    return c;
}


//- One-dimensional well-mixed experiment in wall units (nu = u_tau = 1):
//  nTracer tracers uniform in [0, 2 Re_tau], Langevin in y with reflecting
//  walls, nStep steps of dt+; returns the concentration in the bands
//  [0,5), [5,15), [15,40), [40,100), [100,Re_tau] of the nearest wall,
//  relative to the mean.  drift = false omits d sigma/dy.
std::vector<double> wellMixed(bool drift, int nTracer, int nStep, double dtPlus)
{
    const double ReTau = 208;
    const double k = 0.8, eps = 0.8/(0.3*60);   // RANS near the centre
    BlendParameters b;
    std::mt19937_64 gen(2026);
    std::uniform_real_distribution<double> U01;
    std::normal_distribution<double> N01;

    std::vector<double> y(nTracer), w(nTracer);
    for (int i = 0; i < nTracer; ++i)
    {
        y[i] = 2*ReTau*U01(gen);
        w[i] = N01(gen);
    }
    for (int n = 0; n < nStep; ++n)
    {
        for (int i = 0; i < nTracer; ++i)
        {
            const bool upper = y[i] > ReTau;
            const double yw = upper ? 2*ReTau - y[i] : y[i];
            const double sgn = upper ? -1 : 1;   // wall-normal = +y below
            const LocalTurbulence t =
                localTurbulence(yw, 1, 1, k, eps, 0, b);
            // w is along the wall normal pointing into the fluid
            const double a = drift ? t.dSigmaNormal_dy_1ps : 0;
            w[i] = langevinStep(w[i], dtPlus, t.T_s, a, N01(gen));
            y[i] += sgn*t.sigmaNormal_mps*w[i]*dtPlus;
            if (y[i] < 0) { y[i] = -y[i]; w[i] = -w[i]; }
            if (y[i] > 2*ReTau) { y[i] = 4*ReTau - y[i]; w[i] = -w[i]; }
        }
    }
    for (double& yi : y)
    {
        yi = std::min(yi, 2*ReTau - yi);
    }
    return bandConcentrations(y, ReTau);
}

} // End anonymous namespace


TEST(Dispersion, WellMixedWithDriftOnly)
{
    // 16000 tracers, 1000 steps of dt+ 1 (1000 t+, 5 turnover times
    // h/u_tau = 208 t+; fixed seed): the smallest band holds 2.4 % (385
    // tracers, counting error 5 %): within 15 % (3 counting errors) with
    // the drift; without it the tracers leave the high-sigma buffer layer
    // for the quiet viscous sublayer (Thomson 1987)
    const std::vector<double> c = wellMixed(true, 16000, 1000, 1.0);
    const std::vector<double> c0 = wellMixed(false, 16000, 1000, 1.0);
    double worst = 0;
    for (std::size_t j = 0; j < c.size(); ++j)
    {
        std::printf("band %zu: with drift %.3f, without %.3f\n", j, c[j], c0[j]);
        EXPECT_NEAR(c[j], 1.0, 0.15) << "band " << j;
        worst = std::max(worst, std::abs(c0[j] - 1));
    }
    EXPECT_GT(worst, 0.3) << "no drift correction and still well mixed";
}

// ************************************************************************* //


// * * * * * * * * * * * Non-Gaussian velocity seen (h24)  * * * * * * * * * //

TEST(Dispersion, HermiteTransformMoments)
{
    // Winterstein (1988): u = c (w + h w^3) has unit variance and the
    // flatness F(h); checked against 10^6 samples (fixed seed; standard
    // error of the sample flatness about 0.2 % at h 0.05, 1 % at h 0.1)
    EXPECT_DOUBLE_EQ(hermiteFlatness(0), 3);
    std::mt19937_64 gen(24);
    std::normal_distribution<double> N01;
    for (double h : {0.05, 0.1})
    {
        const HermiteTransform t = hermiteTransform(h);
        double m2 = 0, m4 = 0;
        const int n = 1000000;
        for (int i = 0; i < n; ++i)
        {
            const double w = N01(gen);
            const double u = t.c*(w + h*w*w*w);
            m2 += u*u;
            m4 += u*u*u*u;
        }
        m2 /= n;
        m4 /= n;
        EXPECT_NEAR(m2, 1, 0.01) << "h " << h;
        EXPECT_NEAR(m4/(m2*m2), hermiteFlatness(h), 0.05*hermiteFlatness(h))
            << "h " << h;
    }
    // F(0.1) = (3 + 6 + 6.3 + 3.78 + 1.0395)/1.75^2 = 20.1195/3.0625
    EXPECT_NEAR(hermiteFlatness(0.1), 6.5696, 1e-4);
    EXPECT_THROW(hermiteTransform(-0.1), InputError);
}


TEST(Dispersion, HermiteInverseIsTheRoot)
{
    for (double h : {0.0, 0.05, 0.3, 1.0})
    {
        const HermiteTransform t = hermiteTransform(h);
        for (double w : {-6.0, -1.5, -1e-3, 0.0, 0.7, 4.0})
        {
            const double s = t.c*(w + h*w*w*w);
            EXPECT_NEAR(hermiteInverse(s, t), w, 1e-9*(1 + std::abs(w)))
                << "h " << h << " w " << w;
        }
    }
}


TEST(Dispersion, ThomsonDriftGaussianLimit)
{
    // h = 0: Thomson's (1987) Gaussian drift -u/T + (1/2)(1 + u^2/s^2)
    // d s^2/dy
    const HermiteTransform t = hermiteTransform(0);
    const double s = 0.3, ds = 40, T = 2e-3;
    for (double u : {-0.9, -0.1, 0.0, 0.45})
    {
        const double expected = -u/T + s*ds*(1 + u*u/(s*s));
        EXPECT_NEAR(thomsonHermiteDrift(u, s, ds, T, t), expected,
            1e-12*std::abs(expected) + 1e-12);
    }
    EXPECT_THROW(thomsonHermiteDrift(0, 0, 1, 1, t), InputError);
}


namespace
{

//- One-dimensional well-mixed experiment in wall units of Thomson's model
//  with the Hermite pdf (flatness hermiteFlatness(h)) of the wall-normal
//  velocity, sigma_n(y+) of Dehbi (2008), T_L+ of Kallio & Reeks (1989):
//  nTracer tracers uniform in (0, Re_tau], reflected at the wall and at
//  the centre, explicit Euler steps of dt+; the concentration in the
//  bands [0,5), [5,15), [15,40), [40,100), [100,Re_tau] over the mean.
//  phi = false leaves out Thomson's phi/P (only the relaxation term).
std::vector<double> wellMixedHermite
(
    double h,
    bool phi,
    int nTracer,
    int nStep,
    double dt
)
{
    const double ReTau = 208;
    const HermiteTransform t = hermiteTransform(h);
    std::mt19937_64 gen(2412);
    std::uniform_real_distribution<double> U01;
    std::normal_distribution<double> N01;

    std::vector<double> y(nTracer), u(nTracer);
    for (int i = 0; i < nTracer; ++i)
    {
        y[i] = ReTau*U01(gen);
        const double w = N01(gen);
        u[i] = wallRmsPlus(y[i]).normal*t.c*(w + h*w*w*w);
    }
    for (int n = 0; n < nStep; ++n)
    {
        for (int i = 0; i < nTracer; ++i)
        {
            y[i] += u[i]*dt;
            if (y[i] < 0) { y[i] = -y[i]; u[i] = -u[i]; }
            if (y[i] > ReTau) { y[i] = 2*ReTau - y[i]; u[i] = -u[i]; }
            const WallProfiles p = wallProfiles(y[i]);
            const double s = p.rms.normal;
            if (!(s > 0)) continue;
            const double sp = phi ? p.normalSlope : 0;
            u[i] +=
                thomsonHermiteDrift(u[i], s, sp, p.TLPlus, t)*dt
              + s*std::sqrt(2*dt/p.TLPlus)*N01(gen);
        }
    }
    return bandConcentrations(y, ReTau);
}

} // End anonymous namespace


TEST(Dispersion, WellMixedNonGaussianThomson)
{
    // 10000 tracers, 1600 steps of dt+ 0.5 (800 t+, fixed seed), flatness
    // 6.6 (h 0.1): the smallest band [0, 5) holds 2.4 % (240 tracers,
    // counting error 6.5 %): within 20 % (3 counting errors) with Thomson's
    // phi term; without it the tracers gather in the viscous sublayer
    const std::vector<double> c = wellMixedHermite(0.1, true, 10000, 1600, 0.5);
    const std::vector<double> c0 = wellMixedHermite(0.1, false, 10000, 1600, 0.5);
    double worst = 0;
    for (std::size_t j = 0; j < c.size(); ++j)
    {
        std::printf("band %zu: Thomson %.3f, without phi %.3f\n", j, c[j], c0[j]);
        EXPECT_NEAR(c[j], 1.0, 0.2) << "band " << j;
        worst = std::max(worst, std::abs(c0[j] - 1));
    }
    EXPECT_GT(worst, 0.3) << "no phi term and still well mixed";
}


TEST(Dispersion, HermiteHFromFlatnessRoundTrip)
{
    // exactly 0: snowCRW's default (flatness 3) is then the Gaussian model
    // with its exact OU step, not the Euler step of the option
    EXPECT_EQ(hermiteHFromFlatness(3), 0);
    for (double h : {0.01, 0.05, 0.3, 1.0})
    {
        EXPECT_NEAR(hermiteHFromFlatness(hermiteFlatness(h)), h, 1e-9);
    }
    EXPECT_THROW(hermiteHFromFlatness(2.9), InputError);
    EXPECT_THROW(hermiteHFromFlatness(40), InputError);
}


TEST(Dispersion, NormalisedHermiteGaussianLimit)
{
    // h = 0: dz = (-z/T + d sigma/dy) dt + sqrt(2/T) dW, snowCRW's
    // normalised Langevin equation (Iliopoulos & Hanratty 1999)
    const HermiteTransform t = hermiteTransform(0);
    const double ds = 40, T = 2e-3;
    for (double z : {-2.0, 0.0, 0.7})
    {
        const HermiteCoefficients r =
            hermiteNormalisedCoefficients(z, ds, T, t);
        EXPECT_NEAR(r.drift_1ps, -z/T + ds, 1e-9*(1 + std::abs(z/T)));
        EXPECT_NEAR(r.noise_1psqrt, std::sqrt(2/T), 1e-12);
    }
}


namespace
{

//- The well-mixed experiment of wellMixedHermite for the normalised
//  non-Gaussian model: z by hermiteNormalisedStep, u = sigma c g(z);
//  gaussianNoise = true uses the Gaussian noise sqrt(2/T) instead of
//  sqrt(2/T)/(c q) (the transform of the drift alone: not well mixed)
std::vector<double> wellMixedNormalisedHermite
(
    double h,
    bool gaussianNoise,
    int nTracer,
    int nStep,
    double dt,
    int& nWild
)
{
    nWild = 0;
    const double ReTau = 208;
    const HermiteTransform t = hermiteTransform(h);
    std::mt19937_64 gen(2413);
    std::uniform_real_distribution<double> U01;
    std::normal_distribution<double> N01;

    std::vector<double> y(nTracer), z(nTracer);
    for (int i = 0; i < nTracer; ++i)
    {
        y[i] = ReTau*U01(gen);
        z[i] = N01(gen);
    }
    for (int n = 0; n < nStep; ++n)
    {
        for (int i = 0; i < nTracer; ++i)
        {
            const WallProfiles p0 = wallProfiles(y[i]);
            const double zi = z[i];
            y[i] += p0.rms.normal*t.c*(zi + h*zi*zi*zi)*dt;
            if (y[i] < 0) { y[i] = -y[i]; z[i] = -z[i]; }
            if (y[i] > ReTau) { y[i] = 2*ReTau - y[i]; z[i] = -z[i]; }
            if (!(y[i] >= 0 && y[i] <= ReTau) || std::abs(z[i]) > 50)
            {
                // A runaway (a step longer than the channel): count it and
                // start the tracer afresh
                ++nWild;
                y[i] = ReTau*U01(gen);
                z[i] = N01(gen);
            }
            const WallProfiles p = wallProfiles(y[i]);
            const double xi = N01(gen);
            if (gaussianNoise)
            {
                const HermiteCoefficients r =
                    hermiteNormalisedCoefficients(z[i], p.normalSlope, p.TLPlus, t);
                z[i] += r.drift_1ps*dt + std::sqrt(2*dt/p.TLPlus)*xi;
            }
            else
            {
                z[i] = hermiteNormalisedStep(z[i], dt, p.normalSlope, p.TLPlus, t, xi);
            }
        }
    }
    return bandConcentrations(y, ReTau);
}

} // End anonymous namespace


TEST(Dispersion, WellMixedNormalisedHermite)
{
    // snowCRW's option flatness 4.5 (h 0.05): 10000 tracers, 3200 steps of
    // dt+ 0.25 (800 t+, fixed seed), counting error of the smallest band
    // 6.5 %: within 20 % and no runaway; with the Gaussian noise instead
    // of sqrt(2/T)/(c q) the tracers gather at the wall
    int nWild = 0, nWild0 = 0;
    const std::vector<double> c =
        wellMixedNormalisedHermite(0.05, false, 10000, 3200, 0.25, nWild);
    const std::vector<double> c0 =
        wellMixedNormalisedHermite(0.05, true, 10000, 3200, 0.25, nWild0);
    std::printf("runaways: %d, with Gaussian noise %d\n", nWild, nWild0);
    EXPECT_EQ(nWild, 0);
    double worst = 0;
    for (std::size_t j = 0; j < c.size(); ++j)
    {
        std::printf("band %zu: normalised Hermite %.3f, Gaussian noise %.3f\n", j, c[j], c0[j]);
        EXPECT_NEAR(c[j], 1.0, 0.2) << "band " << j;
        worst = std::max(worst, std::abs(c0[j] - 1));
    }
    EXPECT_GT(worst, 0.3) << "Gaussian noise and still well mixed";
}
