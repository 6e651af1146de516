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

Application
    crw1d

Description
    A one-dimensional (wall-normal) version of snowCRW in wall units, for
    quick experiments on the deposition velocity V+ against tau+ (minutes
    instead of hours of the 3-D channel): the same core functions
    (snowPhysics::dispersion::wallProfiles, ouCoefficients, langevinStep)
    for the wall-normal fluid velocity seen, w = v/sigma_n(y+), the
    parcel's velocity and position integrated exactly over a step with the
    fluid seen frozen (Stokes drag), deposition when the centre comes
    within d+/2 of the wall (interception), a mirror at the channel centre
    y+ = Re_tau.  Optional: the drift off or reduced by 1/(1 + tau+/T+)
    (Bocksell & Loth 2006), and the Saffman (1965) shear lift with Mei's
    (1992) correction (as OpenFOAM's SaffmanMeiLiftForce) from the mean
    velocity of Reichardt (1951),
        U+ = ln(1 + 0.41 y+)/0.41 + 7.8 (1 - e^(-y+/11) - y+/11 e^(-y+/3)),
    with the streamwise fluctuation of the same Langevin model.
    V+ = Re_tau ln(N(t0)/N(t1))/(t1 - t0) (one wall per half-channel),
    t0 = max(20, 2 tau+); ice in air, rho_p/rho = 917/1.2.

    Diagnostics (h24), printed per run after the V+ line, over t+ [t0, TEND+]:
    - the wall-ward flux through y+ = 5, 2, 1 (crossings of that level
      towards the wall per unit time, in wall units: crossings/(n/Re_tau)/
      t+, the same normalisation as V+) beside the deposition flux, which
      shows where the flux dies;
    - the concentration per y+ band over the mean (the well-mixedness;
      snapshots every 5 t+), and the particle's wall-normal velocity rms
      over the local sigma_n of the fluid in each band.
    DRIFT 3 (h24): instead of the normalised Langevin equation of snowCRW,
    Thomson's (1987) well-mixed model for the wall-normal velocity seen u
    itself, du = a(u, y) dt + sqrt(2 sigma_n^2/T) dW (explicit Euler), with
    a Gaussian pdf (HERMITE 0) or the symmetric non-Gaussian Hermite pdf of
    flatness F(HERMITE) (snowPhysics::dispersion::thomsonHermiteDrift; 3
    for 0, 4.5 for 0.05, 6.6 for 0.1, 11.1 for 0.2), the same for tracers
    (both keep them well mixed) but not for inertial parcels: in the
    normalised form the velocity seen is sigma_n at the parcel's own
    position times w, so a parcel that outruns the fluid towards the wall
    sees it slow down with sigma_n(y); in the u form it keeps u.
    DRIFT 4 (h24): snowCRW's option flatness: the same model in the
    normalised variable z, u = sigma_n(y_parcel) c (z + h z^3)
    (snowPhysics::dispersion::hermiteNormalisedStep, explicit Euler),
    the velocity seen of an inertial parcel scaled with sigma_n at its own
    position as in DRIFT 1 (which it equals for HERMITE 0).
    Optional arguments TLSCALE (T_L+ multiplied by it, default 1),
    TLWALL (the Kallio & Reeks T_L+ below y+ 5, default 10) and SIGMASCALE
    (sigma_n+ and its slope multiplied by it, default 1) for the
    sensitivity study of docs/validation.md.

    Build and run (about 1 CPU minute per class of 10000 parcels):
        g++ -O2 -I../../src/lagrangian/snowInteraction/snowPhysics crw1d.cpp \
            ../../src/lagrangian/snowInteraction/snowPhysics/snowDispersion.cpp \
            ../../src/lagrangian/snowInteraction/snowPhysics/snowPhysics.cpp \
            -o crw1d
        ./crw1d TAUPLUS N TEND+ DT+ DRIFT LIFT [TLSCALE [TLWALL [SIGMASCALE [HERMITE]]]]
    DRIFT: 1 full, 2 x 1/(1 + tau+/T+), 0 none, 3 Thomson in u (HERMITE h),
    4 Thomson normalised (HERMITE h, snowCRW's flatness);
    LIFT: 0 off, 1 on.

\*---------------------------------------------------------------------------*/

#include "snowDispersion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace snowPhysics::dispersion;

static double reichardt(double y)
{
    return std::log(1 + 0.41*y)/0.41
      + 7.8*(1 - std::exp(-y/11) - (y/11)*std::exp(-y/3));
}

static double reichardtSlope(double y)
{
    return 1/(1 + 0.41*y)
      + 7.8*(std::exp(-y/11)/11 - std::exp(-y/3)/11 + (y/33)*std::exp(-y/3));
}

// The core's profiles with the sensitivity factors of the study: T_L+ =
// max(TLWALL, Kallio & Reeks) below y+ 5 (TLWALL alone there), times
// TLSCALE; sigma_n+ and its slope times SIGMASCALE
static WallProfiles profiles
(
    double y,
    double tlScale,
    double tlWall,
    double sigmaScale
)
{
    WallProfiles p = wallProfiles(y);
    p.rms.normal *= sigmaScale;
    p.normalSlope *= sigmaScale;
    p.TLPlus = tlScale*(y <= 5 ? tlWall : p.TLPlus);
    return p;
}

int main(int argc, char* argv[])
{
    if (argc < 7)
    {
        std::fprintf(stderr, "usage: crw1d TAUPLUS N TEND+ DT+ DRIFT(0|1|2) LIFT(0|1)\n");
        return 1;
    }
    const double tau = std::atof(argv[1]);
    const int N = std::atoi(argv[2]);
    const double tEnd = std::atof(argv[3]);
    const double dt = std::atof(argv[4]);
    const int driftMode = std::atoi(argv[5]);
    const bool lift = std::atoi(argv[6]) != 0;
    const double tlScale = argc > 7 ? std::atof(argv[7]) : 1;
    const double tlWall = argc > 8 ? std::atof(argv[8]) : 10;
    const double sigmaScale = argc > 9 ? std::atof(argv[9]) : 1;
    const HermiteTransform hermite =
        hermiteTransform(argc > 10 ? std::atof(argv[10]) : 0);
    if (!(tlScale > 0 && tlWall > 0 && sigmaScale > 0))
    {
        std::fprintf(stderr, "crw1d: TLSCALE, TLWALL and SIGMASCALE must be > 0\n");
        return 1;
    }

    const double ReTau = 208, rhoRatio = 917/1.2;
    const double dp = std::sqrt(18*tau/rhoRatio);      // d+ from tau+

    std::mt19937_64 gen(1);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform;

    std::vector<double> y(N), vp(N), w(N), up(N), ws(N), vf(N);
    std::vector<char> alive(N, 1);
    for (int i = 0; i < N; ++i)
    {
        y[i] = dp/2 + (ReTau - dp/2)*uniform(gen);
        const WallProfiles p = profiles(y[i], tlScale, tlWall, sigmaScale);
        w[i] = normal(gen);
        ws[i] = normal(gen);
        vp[i] = p.rms.normal*w[i];
        vf[i] =
            p.rms.normal*hermite.c*(w[i] + hermite.h*w[i]*w[i]*w[i]);
        if (driftMode == 3 || driftMode == 4) vp[i] = vf[i];
        up[i] = reichardt(y[i]) + p.rms.streamwise*ws[i];
    }

    const double t0 = std::max(20.0, 2*tau);
    long nAlive = N, n0 = -1;
    const double a = std::exp(-dt/tau);

    // Diagnostics: wall-ward crossings of y+ 5, 2, 1; per band the count,
    // the sum of vp^2 and of sigma_n^2 at the snapshots
    const double level[3] = {5, 2, 1};
    double crossings[3] = {0, 0, 0};
    const int nBand = 7;
    const double edge[nBand + 1] = {0, 1, 2, 5, 10, 30, 100, ReTau};
    double count[nBand] = {0}, vp2[nBand] = {0}, sigma2[nBand] = {0};
    long nSnap = 0;

    for (double t = 0; t < tEnd; t += dt)
    {
        if (n0 < 0 && t >= t0)
        {
            n0 = nAlive;
        }
        const bool counting = n0 >= 0;
        const bool snapshot = counting && std::fmod(t - t0, 5.0) < dt;
        for (int i = 0; i < N; ++i)
        {
            if (!alive[i]) continue;
            const double yOld = y[i];
            const WallProfiles p0 =
                profiles(std::min(y[i], ReTau), tlScale, tlWall, sigmaScale);
            const double v =
                driftMode == 3 ? vf[i]
              : driftMode == 4
              ? p0.rms.normal*hermite.c*(w[i] + hermite.h*w[i]*w[i]*w[i])
              : p0.rms.normal*w[i];
            const double uf = reichardt(y[i]) + p0.rms.streamwise*ws[i];

            // Saffman-Mei lift (OpenFOAM's SaffmanMeiLiftForce, Stokes drag)
            double aL = 0;
            if (lift)
            {
                const double G = reichardtSlope(y[i]);
                const double Rep = std::max(std::fabs(uf - up[i])*dp, 1e-12);
                const double beta = 0.5*G*dp*dp/Rep;
                const double f =
                    Rep > 40
                  ? 0.0524*std::sqrt(beta*Rep)
                  : (1 - 0.3314*std::sqrt(beta))*std::exp(-Rep/10)
                  + 0.3314*std::sqrt(beta);
                aL = 6*1.615/M_PI/rhoRatio*(uf - up[i])*std::sqrt(G)*f/dp;
            }

            const double ve = v + aL*tau;
            const double y1 = y[i] + ve*dt + (vp[i] - ve)*tau*(1 - a);
            vp[i] = ve + (vp[i] - ve)*a;
            up[i] = uf + (up[i] - uf)*a;
            y[i] = y1;
            if (y[i] > ReTau)
            {
                y[i] = 2*ReTau - y[i];
                vp[i] = -vp[i];
                w[i] = -w[i];
                vf[i] = -vf[i];
            }
            if (counting)
            {
                for (int k = 0; k < 3; ++k)
                {
                    if (yOld > level[k] && y[i] <= level[k]) crossings[k] += 1;
                }
            }
            if (y[i] < dp/2)
            {
                alive[i] = 0;
                --nAlive;
                continue;
            }

            const WallProfiles p1 =
                profiles(std::min(y[i], ReTau), tlScale, tlWall, sigmaScale);
            const double T = p1.TLPlus;
            double drift = y[i] < 200 ? p1.normalSlope : 0;
            if (driftMode == 2) drift *= inertialDriftFactor(tau, T);
            if (driftMode == 0) drift = 0;
            const OUCoefficients c = ouCoefficients(dt, T);
            if (driftMode == 4)
            {
                const double sp = y[i] < 200 ? p1.normalSlope : 0;
                w[i] = hermiteNormalisedStep(w[i], dt, sp, T, hermite, normal(gen));
            }
            else if (driftMode == 3)
            {
                // Thomson (1987) in u, explicit Euler
                const double s = p1.rms.normal;
                const double sp = y[i] < 200 ? p1.normalSlope : 0;
                if (s > 0)
                {
                    vf[i] +=
                        thomsonHermiteDrift(vf[i], s, sp, T, hermite)*dt
                      + s*std::sqrt(2*dt/T)*normal(gen);
                    w[i] = hermiteInverse(vf[i]/s, hermite);
                }
            }
            else
            {
                w[i] = langevinStep(w[i], c, drift*T, normal(gen));
            }
            ws[i] = langevinStep(ws[i], c, 0, normal(gen));
            if (snapshot)
            {
                int b = 0;
                while (b < nBand - 1 && y[i] >= edge[b + 1]) ++b;
                count[b] += 1;
                vp2[b] += vp[i]*vp[i];
                sigma2[b] += p1.rms.normal*p1.rms.normal;
            }
        }
        if (snapshot) ++nSnap;
    }

    const long n = n0 - nAlive;
    const double Vp = -ReTau*std::log(double(nAlive)/n0)/(tEnd - t0);
    std::printf
    (
        "tau+ %g d+ %.3f N %d drift %d (Hermite h %g, flatness %.2f) lift %d: deposited %ld of %ld in"
        " t+ [%g, %g], V+ %.3g (Papavergos & Hedley 3.5e-4 tau+^2 = %.3g)\n",
        tau, dp, N, driftMode, hermite.h, hermiteFlatness(hermite.h),
        int(lift), n, n0, t0, tEnd, Vp,
        3.5e-4*tau*tau
    );

    // Fluxes in the units of V+: events/(mean airborne/Re_tau)/time
    const double nMean = 0.5*(n0 + nAlive), span = tEnd - t0;
    const double unit = nMean/ReTau*span;
    std::printf
    (
        "  wall-ward flux+ through y+ 5: %.3g, y+ 2: %.3g, y+ 1: %.3g;"
        " deposition flux+ %.3g (TLSCALE %g TLWALL %g SIGMASCALE %g)\n",
        crossings[0]/unit, crossings[1]/unit, crossings[2]/unit, n/unit,
        tlScale, tlWall, sigmaScale
    );
    std::printf("  y+ band: concentration/mean (vp rms/sigma_n):");
    for (int b = 0; b < nBand; ++b)
    {
        const double frac = nSnap > 0 ? count[b]/(nSnap*nMean) : 0;
        std::printf
        (
            " %g-%g %.2f (%.2f)", edge[b], edge[b + 1],
            frac/((edge[b + 1] - edge[b])/ReTau),
            sigma2[b] > 0 ? std::sqrt(vp2[b]/sigma2[b]) : 0
        );
    }
    std::printf("\n");
    return 0;
}


// ************************************************************************* //
