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

    Build and run (about 1 CPU minute per class of 10000 parcels):
        g++ -O2 -I../../src/lagrangian/snowInteraction/snowPhysics crw1d.cpp \
            ../../src/lagrangian/snowInteraction/snowPhysics/snowDispersion.cpp \
            ../../src/lagrangian/snowInteraction/snowPhysics/snowPhysics.cpp \
            -o crw1d
        ./crw1d TAUPLUS N TEND+ DT+ DRIFT LIFT
    DRIFT: 1 full, 2 x 1/(1 + tau+/T+), 0 none; LIFT: 0 off, 1 on.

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

    const double ReTau = 208, rhoRatio = 917/1.2;
    const double dp = std::sqrt(18*tau/rhoRatio);      // d+ from tau+

    std::mt19937_64 gen(1);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform;

    std::vector<double> y(N), vp(N), w(N), up(N), ws(N);
    std::vector<char> alive(N, 1);
    for (int i = 0; i < N; ++i)
    {
        y[i] = dp/2 + (ReTau - dp/2)*uniform(gen);
        const WallProfiles p = wallProfiles(y[i]);
        w[i] = normal(gen);
        ws[i] = normal(gen);
        vp[i] = p.rms.normal*w[i];
        up[i] = reichardt(y[i]) + p.rms.streamwise*ws[i];
    }

    const double t0 = std::max(20.0, 2*tau);
    long nAlive = N, n0 = -1;
    const double a = std::exp(-dt/tau);
    for (double t = 0; t < tEnd; t += dt)
    {
        if (n0 < 0 && t >= t0)
        {
            n0 = nAlive;
        }
        for (int i = 0; i < N; ++i)
        {
            if (!alive[i]) continue;
            const WallProfiles p0 = wallProfiles(std::min(y[i], ReTau));
            const double v = p0.rms.normal*w[i];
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
            }
            if (y[i] < dp/2)
            {
                alive[i] = 0;
                --nAlive;
                continue;
            }

            const WallProfiles p1 = wallProfiles(std::min(y[i], ReTau));
            const double T = p1.TLPlus;
            double drift = y[i] < 200 ? p1.normalSlope : 0;
            if (driftMode == 2) drift *= inertialDriftFactor(tau, T);
            if (driftMode == 0) drift = 0;
            const OUCoefficients c = ouCoefficients(dt, T);
            w[i] = langevinStep(w[i], c, drift*T, normal(gen));
            ws[i] = langevinStep(ws[i], c, 0, normal(gen));
        }
    }

    const long n = n0 - nAlive;
    const double Vp = -ReTau*std::log(double(nAlive)/n0)/(tEnd - t0);
    std::printf
    (
        "tau+ %g d+ %.3f N %d drift %d lift %d: deposited %ld of %ld in"
        " t+ [%g, %g], V+ %.3g (Papavergos & Hedley 3.5e-4 tau+^2 = %.3g)\n",
        tau, dp, N, driftMode, int(lift), n, n0, t0, tEnd, Vp,
        3.5e-4*tau*tau
    );
    return 0;
}


// ************************************************************************* //
