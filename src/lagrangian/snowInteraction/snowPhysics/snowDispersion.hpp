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

Namespace
    snowPhysics::dispersion

Description
    The plain-C++ core of the near-wall continuous random walk (CRW)
    dispersion model snowCRW: near-wall profiles of the rms fluid velocity
    and of the Lagrangian time scale from channel-flow DNS, their blend
    with the isotropic RANS values away from walls, the crossing-trajectory
    correction of the time scale, and the exact update of the normalised
    Langevin equation with its drift correction.

    Wall units: y+ = y u_tau/nu, u+ = u/u_tau, t+ = t u_tau^2/nu.

    Near-wall rms velocities (fits to channel-flow DNS, y+ < 200, as used by
    Dehbi 2008, Int. J. Multiphase Flow 34, 819-828, eqs. 9-11):
        u_rms+ = 0.4 y+/(1 + 0.0239 y+^1.496)                (streamwise)
        v_rms+ = 0.0116 y+^2/(1 + 0.203 y+ + 0.0014 y+^2.421) (wall-normal)
        w_rms+ = 0.19 y+/(1 + 0.0361 y+^1.322)               (spanwise)
    They give u_rms+ 2.5 at y+ 15, v_rms+ 1.0 at y+ 50, w_rms+ 1.3 at y+ 30
    (DNS of Kim, Moin & Moser 1987: 2.7, 0.9, 1.2), v_rms+ ~ y+^2 at the
    wall (the kinematic wall condition).

    Lagrangian time scale (Kallio & Reeks 1989, Int. J. Multiphase Flow 15,
    433-446, fit to the DNS-based values; used by Dehbi 2008, eq. 12):
        T_L+ = 10                                     y+ <= 5
        T_L+ = 7.122 + 0.5731 y+ - 0.00129 y+^2       5 < y+ <= 200

    Away from the wall the RANS values: sigma = sqrt(2k/3) in every
    direction and T_L = C_L k/epsilon.  The two are blended with a smooth
    step f(y+) (0 below yPlusInner, 1 above yPlusOuter, C1):
        sigma_i = (1 - f) u_tau sigma_i+(y+) + f sqrt(2k/3),
        T_L     = (1 - f) T_L+(y+) nu/u_tau^2 + f C_L k/epsilon.

    Normalised Langevin equation for the fluid velocity seen, w_i = u_i/
    sigma_i (Iliopoulos & Hanratty 1999, J. Aerosol Sci. 30, 1015; Bocksell
    & Loth 2006, Int. J. Multiphase Flow 32, 1234, eq. 19; Dehbi 2008,
    eq. 8):
        dw_i = -w_i dt/T_i + sqrt(2/T_i) dW_i + (d sigma_i/d x_i) dt,
    where only the wall-normal component has a drift (the statistics vary
    in y only).  For a tracer with Gaussian statistics this is Thomson's
    (1987) well-mixed model: a uniform concentration stays uniform.  Over a
    step dt with T and the drift a = d sigma/dy frozen it is an
    Ornstein-Uhlenbeck process whose exact solution is used
    (unconditionally stable, also for dt > T):
        w(t + dt) = aT + (w - aT) e^(-dt/T) + sqrt(1 - e^(-2dt/T)) xi,
    xi ~ N(0, 1).

    Inertial particles: the drift is a property of fluid tracers.  Bocksell
    & Loth (2006) note that applying it in full to inertial particles is
    not justified; snowCRW can reduce it by 1/(1 + St), St = tau_p/T_L (an
    option of this model, inertialDrift, off by default: on the channel
    benchmark it raises V+ at tau+ 30 from 0.16 to 0.20 and does not
    change the far too low V+ at tau+ 3, docs/validation.md).

    Crossing trajectories (Csanady 1963, J. Atmos. Sci. 20, 201, eqs. 12,
    13): a parcel that slips through the eddies at |u_r| sees them for
    shorter, by
        T_i = T_L/sqrt(1 + c_i (beta |u_r|/sigma)^2),
        c_i = 1 (component along the slip) .. 4 (normal to it),
        c_i = 4 - 3 cos^2(theta_i),
    theta_i the angle between the slip and the component's direction.

    Non-Gaussian velocity seen (h24, used by bench/channelDeposition/
    crw1d, not by snowCRW): the measured near-wall wall-normal velocity is
    far from Gaussian (flatness F(v) 27 at the wall, 12 at y+ 5, 6.6 at
    y+ 14, 3.8 at y+ 30; skewness +0.33 at the wall, -0.24 at y+ 14;
    Moser, Kim & Mansour 1999, Re_tau 178, files chan180.flat and
    chan180.skew).  A one-dimensional Lagrangian model that keeps tracers
    well mixed for any stationary pdf P(u; y) is Thomson's (1987, J. Fluid
    Mech. 180, 529, eqs. 8-10 in one dimension):
        du = a(u, y) dt + sqrt(C0 eps) dW,
        a P = (C0 eps/2) dP/du + phi,
        phi(u, y) = -d/dy int_{-inf}^{u} u' P(u', y) du',
    with C0 eps = 2 sigma^2/T (the Gaussian case is then the Langevin
    equation above with the drift (1/2)(1 + u^2/sigma^2) d sigma^2/dy).
    For a symmetric pdf of flatness F > 3 the velocity is the Hermite
    transform of a standard normal w (Winterstein 1988, J. Eng. Mech. 114,
    1772, the cubic "moment-based" transform):
        u = sigma c g(w),  g(w) = w + h w^3,  c = 1/sqrt(1 + 6h + 15h^2),
        F(h) = (3 + 60h + 630h^2 + 3780h^3 + 10395h^4)/(1 + 6h + 15h^2)^2,
    so that with h constant (int_{-inf}^{w} w' N dw' = -N(w),
    int_{-inf}^{w} w'^3 N dw' = -(w^2 + 2) N(w))
        a = -(sigma/(c T)) w (1 + 6h + 3h w^2)/q^2
            + sigma dsigma/dy c^2 (q (1 + h (w^2 + 2)) + g^2),
        q = 1 + 3h w^2,
    which is 1/T (-u) + sigma sigma' (1 + w^2) for h = 0.
    The same model in the normalised variable z (u = sigma(y) c g(z), the
    Ito transform for a tracer, v = u): snowCRW's option "flatness"
        dz = A dt + B dW,  B = sqrt(2/T)/(c q),
        A = -z (1 + 12h + 3h z^2)/(c^2 T q^3) + (d sigma/dy) c (1 + h (z^2 + 2)),
        q = 1 + 3h z^2,
    the normalised Langevin equation above for h = 0.  For an inertial
    parcel z follows the same equation and the velocity seen is
    sigma(y_parcel) c g(z) (as in the Gaussian case).  Explicit Euler step.

    Plain C++11, no OpenFOAM types; SI units.  Functions throw
    snowPhysics::InputError naming the parameter and its valid range.

SourceFiles
    snowDispersion.cpp

\*---------------------------------------------------------------------------*/

#ifndef snowDispersion_hpp
#define snowDispersion_hpp

namespace snowPhysics
{
namespace dispersion
{

//- rms fluid velocity fluctuations in wall units (u_rms/u_tau)
struct RmsPlus
{
    double streamwise;
    double normal;
    double spanwise;
};

//- Near-wall rms velocities in wall units (Dehbi 2008 fits), y+ >= 0
RmsPlus wallRmsPlus(double yPlus);

//- d(v_rms+)/d(y+) of the wall-normal fit, y+ >= 0
double wallNormalRmsPlusSlope(double yPlus);

//- Lagrangian time scale in wall units T_L+ (Kallio & Reeks 1989),
//  y+ >= 0 (constant beyond y+ = 200, the end of the fit)
double lagrangianTimePlus(double yPlus);

//- All near-wall profiles at one y+ (the fits above)
struct WallProfiles
{
    RmsPlus rms;             //!< rms velocities in wall units
    double normalSlope;      //!< d(v_rms+)/d(y+)
    double TLPlus;           //!< Lagrangian time scale in wall units
};

//- wallRmsPlus, wallNormalRmsPlusSlope and lagrangianTimePlus at once,
//  the same fits with one logarithm and three exponentials instead of
//  five powers (the per-sub-step cost of snowCRW), y+ >= 0
WallProfiles wallProfiles(double yPlus);

//- A value and its derivative
struct ValueSlope
{
    double value;
    double slope;
};

//- Smooth step f(x) (C1: 3s^2 - 2s^3, s = (x - x0)/(x1 - x0)) and df/dx;
//  0 <= x0 < x1
ValueSlope smoothStep(double x, double x0, double x1);

//- The local turbulence seen by a parcel
struct LocalTurbulence
{
    double sigmaStreamwise_mps;
    double sigmaNormal_mps;
    double sigmaSpanwise_mps;
    double dSigmaNormal_dy_1ps;   //!< wall-normal gradient of sigma_n [1/s]
    double T_s;                   //!< Lagrangian time scale [s]
};

//- Parameters of the blend of the near-wall fits and the RANS values
struct BlendParameters
{
    double yPlusInner = 100;   //!< pure near-wall fits below
    double yPlusOuter = 200;   //!< pure RANS above (the fits end at 200)
    double CL = 0.3;           //!< T_L = C_L k/epsilon (RANS)
};

//- Check the blend parameters (throws InputError)
void checkBlendParameters(const BlendParameters& b);

//- The blended local turbulence at wall distance y_m with friction
//  velocity uTau_mps, viscosity nu_m2ps, RANS k [m2/s2], epsilon [m2/s3]
//  and the wall-normal gradient of sqrt(2k/3), dSigmaRans_dy [1/s].
//  uTau <= 0 (no wall shear) or y+ >= yPlusOuter (ransOnly): the RANS
//  values, which depend on y only through that test.
LocalTurbulence localTurbulence
(
    double y_m,
    double uTau_mps,
    double nu_m2ps,
    double k_m2ps2,
    double epsilon_m2ps3,
    double dSigmaRans_dy_1ps,
    const BlendParameters& b
);

//- True where localTurbulence gives the RANS values: no wall shear
//  (uTau <= 0) or y+ = y uTau/nu >= yPlusOuter.  Two points of one cell
//  where it holds see the same turbulence (one evaluation serves both).
inline bool ransOnly
(
    double y_m,
    double uTau_mps,
    double nu_m2ps,
    const BlendParameters& b
)
{
    return !(uTau_mps > 0) || y_m/(nu_m2ps/uTau_mps) >= b.yPlusOuter;
}

//- Exact Ornstein-Uhlenbeck step of the normalised Langevin equation:
//  w(t + dt) for w(t) = w, time scale T_s > 0, drift a [1/s], xi ~ N(0,1)
double langevinStep(double w, double dt_s, double T_s, double drift_1ps, double xi);

//- The coefficients of the exact Ornstein-Uhlenbeck step over dt with
//  time scale T: decay e^(-dt/T) and noise sqrt(1 - e^(-2dt/T))
struct OUCoefficients
{
    double decay;
    double noise;
};

//- OU coefficients for dt_s >= 0, T_s > 0 (one exp and one sqrt, shared
//  by the components with the same time scale)
OUCoefficients ouCoefficients(double dt_s, double T_s);

//- langevinStep with precomputed coefficients and wInf = drift T:
//  wInf + (w - wInf) decay + noise xi
inline double langevinStep
(
    double w,
    const OUCoefficients& c,
    double wInf,
    double xi
)
{
    return wInf + (w - wInf)*c.decay + c.noise*xi;
}

//- Crossing-trajectory time scale (Csanady 1963) for a component at angle
//  theta to the slip (cosTheta in [-1, 1]), slip speed >= 0, sigma > 0,
//  beta >= 0
double crossingTrajectoryTime
(
    double T_s,
    double slip_mps,
    double sigma_mps,
    double cosTheta,
    double beta
);

//- Reduction of the drift correction for an inertial particle,
//  1/(1 + St), St = tauP/T (tauP >= 0, T > 0): 1 for a tracer, which the
//  drift keeps well mixed; -> 0 for a heavy particle, whose migration
//  down the gradient of the turbulence (turbophoresis) is physical and
//  which the drift of the fluid-tracer model would cancel
double inertialDriftFactor(double tauP_s, double T_s);

//- The Hermite transform u/sigma = c (w + h w^3) of a standard normal w
//  (Winterstein 1988): h >= 0 (0: Gaussian) and c = 1/sqrt(1 + 6h + 15h^2)
//  (unit variance)
struct HermiteTransform
{
    double h;
    double c;
};

//- The transform for h in [0, 1] (throws InputError naming "hermiteH")
HermiteTransform hermiteTransform(double h);

//- Flatness E[u^4]/E[u^2]^2 of the transformed normal (3 for h = 0)
double hermiteFlatness(double h);

//- w with c (w + h w^3) = s (the real root of the cubic; s for h = 0)
double hermiteInverse(double s, const HermiteTransform& t);

//- Thomson's (1987) well-mixed drift a(u, y) [m/s2] of
//  du = a dt + sqrt(2 sigma^2/T) dW for the stationary one-dimensional pdf
//  u = sigma(y) c (w + h w^3), w ~ N(0,1), h constant: fluid velocity u
//  [m/s], sigma > 0 [m/s], d sigma/dy [1/s], T > 0 [s]
double thomsonHermiteDrift
(
    double u_mps,
    double sigma_mps,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t
);

//- h of the Hermite transform with flatness F in [3, 30.7] (h in [0, 1];
//  bisection; throws InputError naming "flatness")
double hermiteHFromFlatness(double F);

//- Drift A [1/s] and noise B [1/sqrt(s)] of the normalised non-Gaussian
//  model dz = A dt + B dW (above): z, d sigma/dy [1/s], T > 0 [s]
struct HermiteCoefficients
{
    double drift_1ps;
    double noise_1psqrt;
};

HermiteCoefficients hermiteNormalisedCoefficients
(
    double z,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t
);

//- Explicit Euler step of the normalised non-Gaussian model:
//  z + A dt + B sqrt(dt) xi, xi ~ N(0, 1)
double hermiteNormalisedStep
(
    double z,
    double dt_s,
    double dSigma_dy_1ps,
    double T_s,
    const HermiteTransform& t,
    double xi
);

//- Stokes relaxation time rho_p d^2/(18 mu) [s]
double stokesTime(double rhoP_kgpm3, double d_m, double mu_Pas);

} // End namespace dispersion
} // End namespace snowPhysics

#endif

// ************************************************************************* //
