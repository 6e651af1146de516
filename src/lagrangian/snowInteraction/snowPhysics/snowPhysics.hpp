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
    snowPhysics

Description
    The snow-impact physics core: normal coefficient of restitution of an
    ice particle hitting a massive wall (a regime map of JKR adhesive-elastic
    sticking, a quasi-static plateau and collisional melting), and the
    tangential part of an oblique impact.

    Plain C++11, no OpenFOAM types, SI units throughout (names carry the
    unit where it is not obvious: _K, _Pa, _m, _eV ...).

    Equation numbers (x.y) refer to
        T. Eidevaag, "Snow contamination of cars: collisions of ice particles
        with surfaces", Licentiate thesis, Chalmers University of
        Technology, Gothenburg, 2020.
    Corrections of typesetting errors in the transcribed thesis are listed
    in docs/physics.md.

    Input checking: the check*() functions and the constructors of the
    set-up structures throw snowPhysics::InputError naming the parameter and
    the valid range.  The hot-path functions (evaluate, tangentialRebound)
    do not allocate and do not throw; they assume checked input.

SourceFiles
    snowPhysics.cpp

\*---------------------------------------------------------------------------*/

#ifndef snowPhysics_hpp
#define snowPhysics_hpp

#include <stdexcept>
#include <string>
#include <vector>

namespace snowPhysics
{

// * * * * * * * * * * * * * * * * Constants  * * * * * * * * * * * * * * * //

//- Bulk melting temperature of ice at P_m [K]
constexpr double Tmelt_K = 273.15;

//- Boltzmann constant [eV/K]
constexpr double kB_eVperK = 8.617333262e-5;

//- Boltzmann constant [J/K]
constexpr double kB_JperK = 1.380649e-23;


// * * * * * * * * * * * * * * * * * Errors * * * * * * * * * * * * * * * * //

//- Bad input: what() names the parameter, the value and the valid range
class InputError
:
    public std::invalid_argument
{
    std::string parameter_;

public:

    InputError(const std::string& parameter, const std::string& message);

    //- The name of the offending parameter
    const std::string& parameter() const { return parameter_; }
};

//- A number as text with 10 significant digits, for the messages of
//  InputError (not on the hot path)
std::string numberString(double v);

//- Throw InputError unless value > 0 (and finite)
void checkPositive(const char* parameter, double value);

//- Throw InputError unless value >= 0 (and finite)
void checkNonNegative(const char* parameter, double value);

//- Throw InputError unless lower <= value < upper
void checkRange(const char* parameter, double value, double lower, double upper);

//- Throw InputError unless 0 < T_K < Tmelt_K
void checkTemperature(const char* parameter, double T_K);

//- Check the arguments of evaluate(): Vi >= 0, R > 0, rho > 0 (finite) and
//  0 < T < Tmelt_K; throws InputError naming "Vi_ms", "R_m", "rho_kgm3" or
//  "T_K"
void checkImpactInput(double Vi_ms, double R_m, double rho_kgm3, double T_K);


// * * * * * * * * * * * * * * * * Materials  * * * * * * * * * * * * * * * //

//- Young's modulus of polycrystalline ice [Pa] at temperature T [K] (4.10)
double iceYoungsModulus(double T_K);

//- Poisson's ratio of ice, temperature independent (thesis sect. 4.2, Gold)
double icePoissonRatio();

//- Effective Young's modulus E* [Pa] of a contact (2.13)
double effectiveModulus(double E1_Pa, double nu1, double E2_Pa, double nu2);

//- Work of adhesion [J/m2] of two surfaces of the same material (2.5)
double workOfAdhesionSame(double gamma_Jm2);

//- Work of adhesion [J/m2], Fowkes combination of dispersive and polar
//  (acid-base) parts (2.7); with zero polar parts it reduces to (2.8)
double workOfAdhesionFowkes
(
    double gammaD1_Jm2, double gammaP1_Jm2,
    double gammaD2_Jm2, double gammaP2_Jm2
);

//- Elastic and surface properties of a material
struct Material
{
    std::string name;

    //- Young's modulus [Pa]; ignored if iceLike (then (4.10) at T)
    double E_Pa = 0;

    //- Poisson's ratio [-]
    double nu = 0;

    //- Dispersive part of the surface energy [J/m2]
    double gammaD_Jm2 = 0;

    //- Polar (acid-base) part of the surface energy [J/m2]
    double gammaP_Jm2 = 0;

    //- E follows the ice law (4.10) at the impact temperature, and the
    //  thermal conductivity and specific heat follow the ice fits of
    //  snowThermal.hpp at the material's temperature
    bool iceLike = false;

    //- Where the values come from (for documentation and -help output)
    std::string source;

    // Thermal properties (the contact temperature of a warm wall,
    // snowThermal.hpp); optional for a user material

        //- The thermal properties below are given
        bool thermal = false;

        //- Thermal conductivity [W/(m K)]; ignored if iceLike
        double k_WmK = 0;

        //- Density [kg/m3]
        double rho_kgm3 = 0;

        //- Specific heat capacity [J/(kg K)]; ignored if iceLike
        double c_JkgK = 0;

        //- Where the thermal values come from
        std::string thermalSource;

    //- Young's modulus [Pa] at temperature T_K
    double youngsModulus(double T_K) const;

    //- Throws InputError naming the bad property (the thermal ones too,
    //  if given)
    void check() const;
};

//- Names of the built-in materials (ice, glass, steel, ABS, ...)
std::vector<std::string> builtinMaterialNames();

//- Built-in material by name; throws InputError listing the valid names
Material builtinMaterial(const std::string& name);

//- A user-defined material; throws InputError naming the bad property
Material userMaterial
(
    const std::string& name,
    double E_Pa,
    double nu,
    double gammaD_Jm2,
    double gammaP_Jm2
);

//- A user-defined material with thermal properties: conductivity k
//  [W/(m K)], density rho [kg/m3] and specific heat c [J/(kg K)], all
//  > 0; throws InputError naming the bad property
Material userMaterial
(
    const std::string& name,
    double E_Pa,
    double nu,
    double gammaD_Jm2,
    double gammaP_Jm2,
    double k_WmK,
    double rho_kgm3,
    double c_JkgK
);


// * * * * * * * * * * * * * JKR adhesive-elastic contact  * * * * * * * * * //

//- JKR pull-off force F_c [N] (2.4)
double pullOffForce(double Rstar_m, double W_Jm2);

//- JKR equilibrium contact radius a_0 [m] (2.12)
double equilibriumRadius(double W_Jm2, double Rstar_m, double Estar_Pa);

//- Critical (tear-off) overlap delta_c [m] (2.11)
double criticalOverlap(double a0_m, double Rstar_m);

//- Dimensionless JKR force F_n/F_c at x = a/a_0 (2.9)
double jkrForceRatio(double x);

//- Dimensionless JKR overlap delta/delta_c at x = a/a_0 (2.10)
double jkrOverlapRatio(double x);

//- K1 of (2.14): the integral of (2.9) over (2.10) from the tear-off point
//  D (delta = -delta_c) to the first-contact point A (delta = 0); computed
//  once by quadrature and cached (about 0.9355; the thesis quotes 0.936)
double jkrK1();

//- Stick energy E_s = K1 F_c delta_c [J] (2.14)
double stickEnergy(double Rstar_m, double W_Jm2, double Estar_Pa);

//- Effective mass m* [kg] (2.16); m2 = infinity (a wall) gives m1
double effectiveMass(double m1_kg, double m2_kg);

//- Stick velocity [m/s], particle-particle, from (2.15)-(2.17)
double stickVelocityParticle
(
    double mstar_kg, double Rstar_m, double W_Jm2, double Estar_Pa
);

//- Stick velocity V_s [m/s] of a sphere of density rho and radius R on a
//  massive wall (2.18, dimensionally corrected: see docs/physics.md)
double stickVelocityWall
(
    double rho_kgm3, double R_m, double W_Jm2, double Estar_Pa
);

//- JKR coefficient of restitution (2.20); 0 for Vi <= Vs
double eJKR(double Vi_ms, double Vs_ms);


// * * * * * * * * * * * * Quasi-static and plastic regimes  * * * * * * * * //

//- Higa et al. critical velocity V_c [m/s] (3.19), R in metres, T > 229 K
double higaCriticalVelocity(double T_K, double R_m);

//- Higa et al. empirical restitution (3.18), natural logarithm as written
double higaRestitution(double Vi_ms, double Vc_ms, double eqe);

//- Thornton and Ning plastic restitution (2.24), limited to at most 1
//  (below the yield velocity the impact is elastic)
double thorntonNingRestitution
(
    double py_Pa, double Estar_Pa, double rho_kgm3, double Vi_ms
);


// * * * * * * * * * * * * * * Collisional melting  * * * * * * * * * * * * //

//- Physical constants of water and ice used by the melting model
struct IceConstants
{
    //- Density of the solid (ice) [kg/m3]
    double rhoS_kgm3 = 917.0;

    //- Density of the liquid layer [kg/m3]
    double rhoL_kgm3 = 1000.0;

    //- Latent heat of fusion [J/kg]
    double qm_Jkg = 3.337e5;

    //- Bulk melting temperature [K]
    double Tm_K = Tmelt_K;

    //- Bulk melting pressure (the pressure at which Tm holds) [Pa]
    double Pm_Pa = 101325.0;
};

//- Maximum Hertz contact radius a_d [m] (A.3)
double hertzMaxContactRadius
(
    double rho_kgm3, double Vi_ms, double Estar_Pa, double R_m
);

//- Maximum Hertz contact pressure P_d [Pa] (A.5)
double hertzMaxPressure(double rho_kgm3, double Vi_ms, double Estar_Pa);

//- Damage pressure P = xi P_d [Pa] (A.4)
double damagePressure(double xi, double Pd_Pa);

//- Bulk driving term of the premelting balance [Pa] (the denominator of
//  (A.6)): rhoL qm/Tm (Tm - T) + (rhoL - rhoS)/rhoS (Pm - P).
//  Zero or negative means pressure melting of the contact.
double meltingDrivingPressure(const IceConstants& ice, double T_K, double P_Pa);

//- Damage-induced liquid-layer thickness d [m] (5.1)/(A.8).
//  Returns +infinity where the driving pressure is zero or negative.
double collisionalLayerThickness
(
    const IceConstants& ice,
    double xi, double R_m, double Vi_ms, double Estar_Pa, double T_K
);

//- As above, with the particle density rhoP [kg/m3] used in E_i (A.2),
//  a_d (A.3) and P_d (A.5); ice.rhoS stays the solid density of the
//  thermodynamic term.  The form above is this one with rhoP = ice.rhoS.
double collisionalLayerThickness
(
    const IceConstants& ice, double rhoP_kgm3,
    double xi, double R_m, double Vi_ms, double Estar_Pa, double T_K
);

//- Arrhenius viscosity factor exp(G0+/(kB T)) of (5.3)
double arrheniusFactor(double G0_eV, double T_K);

//- Viscous energy loss E_v [J] (5.4)
double viscousLoss
(
    double C_Pas, double G0_eV, double T_K,
    double Vi_ms, double R_m, double d_m, double epsilon_m
);

//- Largest argument of std::exp with a finite double result,
//  ln(DBL_MAX) = 709.78: the range limit of every exponential of the model
double maxExpArgument();

//- Whether viscousLoss() with these arguments evaluates without overflow
//  (the Arrhenius factor, d/eps and every partial product of (5.4) below
//  DBL_MAX; judged in logarithms, so the check itself cannot overflow);
//  false for non-positive or non-finite arguments (G0_eV >= 0 allowed)
bool viscousLossIsFinite
(
    double C_Pas, double G0_eV, double T_K,
    double Vi_ms, double R_m, double d_m, double epsilon_m
);

//- Collisional-melting restitution e_cm (5.2); 0 where the radicand is
//  negative (the particle sticks), never NaN
double eCollisionalMelting(double Ei_J, double Ev_J, double xi);

//- Kinetic energy E_i [J] of a sphere hitting a wall (A.2)
double impactEnergy(double rho_kgm3, double R_m, double Vi_ms);


// * * * * * * * * * * * * * * * * Premelting * * * * * * * * * * * * * * * //

//- Hamaker coefficient A_H [J] from Delta gamma [J/m2] and sigma [m] (3.11)
double hamakerFromSpreading(double deltaGamma_Jm2, double sigma_m);

//- Equilibrium quasi-liquid-layer thickness d [m] (3.8) at pressure P
double equilibriumQLLThickness
(
    const IceConstants& ice, double AH_J, double T_K, double P_Pa
);

//- General premelting balance (3.15)-(3.16) with the van der Waals and
//  damage terms (no salt, no electrostatics), solved for d [m] by a
//  bracketed root finder.  Not for the impact hot path.
double generalQLLThickness
(
    const IceConstants& ice,
    double AH_J, double xi, double Ei_J, double ad_m, double T_K, double P_Pa
);

//- generalQLLThickness at a normal impact: with E_i (A.2), a_d (A.3) and the
//  damage pressure xi P_d (A.4)-(A.5) of a sphere of density rho [kg/m3],
//  radius R [m] and speed Vi [m/s] on a wall of effective modulus E* [Pa],
//  as collisionalLayerThickness uses them.  Not for the impact hot path.
double impactGeneralQLLThickness
(
    const IceConstants& ice, double AH_J, double xi,
    double rho_kgm3, double R_m, double Vi_ms, double Estar_Pa, double T_K
);


// * * * * * * * * * * * * * * * * Regime map * * * * * * * * * * * * * * * //

//- The model for the velocity-dependent high-speed loss
enum class HighSpeedModel
{
    collisionalMelting,   //!< (5.1)-(5.4), the thesis's model (default)
    higa,                 //!< the empirical fit (3.18)-(3.19)
    none                  //!< JKR and plateau only
};

//- Which contribution limits e_n (argmin of the factors of (5.5))
enum class Regime
{
    stick,                //!< Vi <= Vs or e_n = 0: the particle adheres
    jkrRising,            //!< e_JKR is the smallest factor
    quasiStatic,          //!< the plateau factor is the smallest
    plastic,              //!< Thornton-Ning is the smallest factor
    collisionalMelting    //!< the velocity-dependent melting loss
};

//- Name of a regime ("stick", "jkrRising", ...)
const char* regimeName(Regime r);

//- Name of a high-speed model and its inverse (throws InputError)
const char* highSpeedModelName(HighSpeedModel m);
HighSpeedModel highSpeedModelFromName(const std::string& name);

//- Upper bound of the viscous-loss constant C [Pa s] accepted by check():
//  the thesis's value is 0.5e-10 (sect. 5.2); with G0max_eV and
//  TminModel_K it keeps C exp(G0/(kB T)) of (5.3)-(5.4) below 1e102
constexpr double Cmax_Pas = 1.0;

//- Upper bound of the viscosity energy barrier G0+ [eV] accepted by
//  check(): the thesis's value is 0.5 eV (sect. 5.2)
constexpr double G0max_eV = 2.0;

//- Lowest temperature [K] of the collisionalMelting and none models: the
//  cold end of the data the validation compares with (Bridges et al.
//  1984, docs/validation.md); below it exp(G0/(kB T)) is meaningless
constexpr double TminModel_K = 100.0;

//- Lowest temperature [K] of the Higa fit (3.19) (thesis sect. 3.4)
constexpr double TminHiga_K = 229.0;

//- The range of impacts the regime map was derived and validated for
//  (docs/physics.md, "Validity range"): grain diameters from continuum
//  JKR contact (a0 >> molecular size) to the largest snow grains and the
//  Higa spheres (thesis sect. 3.1, 3.4), normal speeds up to well above
//  road speed
constexpr double dMinValid_m = 1e-6;
constexpr double dMaxValid_m = 1e-2;
constexpr double VnMaxValid_ms = 100.0;

//- An impact of a grain of diameter d [m] at normal speed Vn [m/s] is
//  inside the validity range above
inline bool insideValidRange(double d_m, double Vn_ms)
{
    return d_m >= dMinValid_m && d_m <= dMaxValid_m && Vn_ms <= VnMaxValid_ms;
}

//- Free parameters of the regime map, with the thesis's defaults
struct RegimeParameters
{
    HighSpeedModel highSpeed = HighSpeedModel::collisionalMelting;

    //- Damage fraction of the impact energy, [0, 1) (3.14); thesis 0.1-0.2
    double xi = 0.15;

    //- Viscous-loss constant C [Pa s] of (5.4); thesis sect. 5.2: 0.5e-10
    double C_Pas = 0.5e-10;

    //- Viscosity energy barrier G0+ [eV] of (5.3); thesis sect. 5.2: 0.5
    double G0_eV = 0.5;

    //- Roughness length epsilon [m] of (5.4) (not stated in the thesis):
    //  least-squares match of (5.2)/(5.4) to the Higa fit (3.18)-(3.19),
    //  ice on ice, R = 0.82 mm, 261 K (fitRoughnessToHiga; docs/physics.md)
    double epsilon_m = 1.85e-6;

    //- Quasi-static restitution factor e_qe (3.18), (0, 1]
    double eqe = 1.0;

    //- Include Thornton-Ning plastic dissipation (2.24)
    bool plastic = false;

    //- Limiting contact pressure p_y [Pa] for (2.24)
    double py_Pa = 0;

    //- Multiplier on the JKR stick velocity (1 = theory)
    double VsScale = 1.0;

    IceConstants ice;

    //- Throws InputError naming the bad parameter
    void check() const;

    //- Lowest valid temperature [K] (exclusive): TminHiga_K for the higa
    //  model, else TminModel_K; the highest (exclusive) is ice.Tm_K
    double Tmin_K() const;

    //- Throws InputError naming parameter unless Tmin_K() < T_K < Tm_K
    void checkTemperature(const char* parameter, double T_K) const;
};

//- A particle-material/wall-material pair, prepared once (no allocation at
//  impact time).  E* and W are re-evaluated cheaply if T changes.
struct Interaction
{
    double Wadh_Jm2 = 0;       //!< work of adhesion W (2.7)
    double Ep_Pa = 0;          //!< particle modulus at Tref (if not iceLike)
    double nup = 0;
    bool particleIceLike = true;
    double Ew_Pa = 0;          //!< wall modulus (if not iceLike)
    double nuw = 0;
    bool wallIceLike = false;

    //- Effective modulus at temperature T (2.13) with (4.10) for ice
    double Estar(double T_K) const;
};

//- Prepare an interaction: particle material (normally ice) on a wall
Interaction makeInteraction(const Material& particle, const Material& wall);

//- Result of one impact evaluation
struct ImpactResult
{
    double en = 0;             //!< normal restitution (5.5), in [0, 1]
    double Vs = 0;             //!< stick velocity [m/s] (2.18)
    double eJKR = 0;           //!< (2.20)
    double ePlateau = 1;       //!< e_qe sqrt(1 - xi) (melting) or e_qe
    double eHighSpeed = 1;     //!< velocity-dependent part: e_cm/sqrt(1-xi)
                               //   or the Higa factor
    double ePlastic = 1;       //!< (2.24) or 1
    double eCm = 1;            //!< high-speed restitution without JKR and
                               //   e_qe: e_cm (5.2) for collisionalMelting,
                               //   the Higa factor (3.18) for higa, 1 for
                               //   none
    double dLayer_m = 0;       //!< liquid layer thickness (5.1), 0 if unused
    Regime regime = Regime::stick;
    bool stick = true;         //!< the particle adheres
};

//- Calibration of the roughness length epsilon (not given in the thesis):
//  the epsilon [m] minimising the squared difference between the
//  collisional-melting e_cm (5.2)/(5.4) and the Higa et al. fit (3.18)-(3.19)
//  with e_qe = sqrt(1 - xi), on nV log-spaced speeds in [Vmin, Vmax], for
//  an ice sphere of radius R on an ice wall at T (golden-section search on
//  log10 epsilon in [1e-9, 1e-3] m).  Not for the hot path; documented in
//  docs/physics.md.  par.epsilon_m is ignored.
double fitRoughnessToHiga
(
    const RegimeParameters& par,
    double R_m, double T_K,
    double Vmin_ms = 0.01, double Vmax_ms = 10.0, int nV = 200
);

//- Evaluate the regime map for a normal impact speed Vi [m/s] of a
//  particle of radius R [m] and density rho [kg/m3] at temperature T [K].
//  Closed forms only; no allocation, no exceptions.
ImpactResult evaluate
(
    const Interaction& inter,
    const RegimeParameters& par,
    double Vi_ms, double R_m, double rho_kgm3, double T_K
);


//- The same with the work of adhesion W [J/m2] and effective modulus E*
//  [Pa] given directly (e.g. blended for a partly snow-covered wall)
ImpactResult evaluateWith
(
    double W_Jm2, double Estar_Pa,
    const RegimeParameters& par,
    double Vi_ms, double R_m, double rho_kgm3, double T_K
);


// * * * * * * * * * * * * * * Tangential impulse  * * * * * * * * * * * * * //

//- Result of the tangential part of an oblique impact
struct TangentialResult
{
    double vtOut_ms = 0;       //!< tangential speed after impact (>= 0)
    bool sliding = false;      //!< sliding throughout the contact
};

//- Hard-sphere impulse model for a non-rotating sphere with Coulomb
//  friction mu (documented in the implementation and docs/physics.md):
//  vt_ms >= 0 tangential speed, vn_ms > 0 normal impact speed.
TangentialResult tangentialRebound
(
    double vt_ms, double vn_ms, double en, double mu
);


// * * * * * * * * * * * * * * * Deposit physics * * * * * * * * * * * * * * //
// Not in the thesis's impact model: the thesis names both effects as what
// decides real sensor contamination (ch. 7 and 8); see docs/physics.md.

//- Work of adhesion [J/m2] of a wall whose area fraction f in [0, 1] is
//  covered by deposited snow: area-weighted mixture of the bare-wall and
//  the ice-ice values
double blendedWorkOfAdhesion(double Wwall_Jm2, double Wice_Jm2, double f);

//- Effective modulus [Pa] of the same mixture: compliances 1/E* mix
//  linearly with the covered fraction f
double blendedEffectiveModulus(double EstarWall_Pa, double EstarIce_Pa, double f);

//- Mass per area [kg/m2] of one layer of spheres of diameter d with area
//  coverage (0.9069 for hexagonal packing): coverage (2/3) rho d
double monolayerMassPerArea(double rho_kgm3, double d_m, double coverage);

//- Rolling resistance force [N] (4.11): (pi W a_0 / 4)(dgamma/gamma)
double rollingResistanceForce(double W_Jm2, double a0_m, double dGammaRatio);

//- Hydrodynamic load on a sphere resting on a wall in linear shear flow
//  (O'Neill 1968, Chem. Eng. Sci. 23:1293)
struct ShearLoad
{
    double drag_N = 0;        //!< 1.7009 (6 pi mu R U_c), U_c = R tau/mu
    double torque_Nm = 0;     //!< 0.944 (4 pi mu R^3 tau/mu)
    double moment_Nm = 0;     //!< about the contact point: drag R + torque
};

//- O'Neill's drag, torque and moment for radius R [m], shear stress tau [Pa]
ShearLoad wallShearLoad(double R_m, double tau_Pa);

//- The flow removes a resting grain: it rolls (moment >= F_roll R, 4.11)
//  or slides (drag >= ft 2 F_c, 2.21 with no external normal load)
bool removedByShear
(
    double R_m, double tau_Pa, double W_Jm2, double Estar_Pa,
    double dGammaRatio, double ft
);

//- Grain radius [m] above which the flow rolls grains off (closed form of
//  the rolling criterion of removedByShear)
double criticalRollingRadius
(
    double tau_Pa, double W_Jm2, double Estar_Pa, double dGammaRatio
);


// ************************************************************************* //

} // End namespace snowPhysics

#endif

// ************************************************************************* //
