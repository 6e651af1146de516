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
    Tests of the JKR adhesive-elastic part: K1 (2.14), the stick velocity
    (2.15)-(2.18), e_JKR (2.20), and the material data of sect. 4.2.

\*---------------------------------------------------------------------------*/

#include "testHelpers.hpp"

using namespace snowPhysics;
using namespace snowPhysicsTest;

namespace
{

// Antiderivative of (2.9) x d(2.10)/dx in x = a/a0 (derivation:
// (4x^3 - 4x^(3/2)) 6^(1/3) (4x - 2/3 x^(-1/2))
//   = 6^(1/3) (16x^4 - 56/3 x^(5/2) + 8/3 x))
double K1Antiderivative(double x)
{
    return std::cbrt(6.0)
       *(16.0/5.0*std::pow(x, 5) - 16.0/3.0*std::pow(x, 3.5) + 4.0/3.0*x*x);
}

// The stick velocity exactly as transcribed in (2.18): exponent 1/6 inside
// the square root (used only to show the typesetting error)
double VsWallTranscribed(double rho, double R, double W, double Es)
{
    return 0.75*std::sqrt(3.0)
       *std::sqrt
        (
            jkrK1()/rho
           *std::pow(pi*pi*std::pow(W, 5)/(std::pow(R, 5)*Es*Es), 1.0/6.0)
        );
}

// Typical inputs: ice on ABS at 261 K, R = 25 um (sect. 5.1)
const double R25 = 25e-6;
const double T261 = 261.0;

} // End anonymous namespace


TEST(Jkr, K1MatchesThesisValue)
{
    // (2.14): "K1 ~ 0.936"; to 0.1 %, the three digits the thesis quotes
    EXPECT_LT(relDiff(jkrK1(), 0.936), 1e-3);
}

TEST(Jkr, K1MatchesClosedFormIntegral)
{
    // Independent check of the quadrature: the integral of (2.9) over (2.10)
    // has a closed form (see K1Antiderivative) between x_D = 6^(-2/3)
    // (delta = -delta_c) and x_A = (2/3)^(2/3) (delta = 0)
    const double xD = std::pow(6.0, -2.0/3.0);
    const double xA = std::pow(2.0/3.0, 2.0/3.0);
    const double exact = std::abs(K1Antiderivative(xA) - K1Antiderivative(xD));
    EXPECT_NEAR(jkrK1(), exact, 1e-12);
    EXPECT_NEAR(exact, 0.935503, 1e-6);     // the value quoted in the brief
}

TEST(Jkr, DimensionlessCurvePoints)
{
    // Fig. 2.1: B (x = 1) is the zero-force point of (2.9)
    EXPECT_NEAR(jkrForceRatio(1.0), 0.0, 1e-15);
    // D: delta/delta_c = -1 at x = 6^(-2/3) (2.10)
    EXPECT_NEAR(jkrOverlapRatio(std::pow(6.0, -2.0/3.0)), -1.0, 1e-14);
    // A: delta = 0 at x = (2/3)^(2/3) (2.10)
    EXPECT_NEAR(jkrOverlapRatio(std::pow(2.0/3.0, 2.0/3.0)), 0.0, 1e-14);
    // D is the tear-off point: F_n/F_c = 4/36 - 4/6 = -5/9 (2.9)
    EXPECT_NEAR(jkrForceRatio(std::pow(6.0, -2.0/3.0)), -5.0/9.0, 1e-14);
}

TEST(Jkr, ContactQuantities)
{
    const double R = 1e-4, W = 0.1, Es = 2e9;
    // (2.4)
    EXPECT_DOUBLE_EQ(pullOffForce(R, W), 1.5*pi*R*W);
    // (2.12)
    const double a0 = equilibriumRadius(W, R, Es);
    EXPECT_LT(relDiff(a0*a0*a0, 9.0*pi*W*R*R/(2.0*Es)), 1e-14);
    // (2.11)
    EXPECT_LT
    (
        relDiff(criticalOverlap(a0, R), a0*a0/(2.0*std::cbrt(6.0)*R)), 1e-14
    );
    // (2.14) with (2.4), (2.11), (2.12): F_c delta_c
    //   = 9/8 (pi^5 W^5 R^4/E*^2)^(1/3) (derivation in docs/physics.md)
    const double closed = 9.0/8.0*jkrK1()
       *std::cbrt(std::pow(pi, 5)*std::pow(W, 5)*std::pow(R, 4)/(Es*Es));
    EXPECT_LT(relDiff(stickEnergy(R, W, Es), closed), 1e-12);
}

TEST(Jkr, EffectiveMass)
{
    // (2.16)
    EXPECT_DOUBLE_EQ(effectiveMass(2.0, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(effectiveMass(3.0, INFINITY), 3.0);
}

TEST(StickVelocity, WallEqualsEnergyBalance)
{
    // (2.15): 1/2 m V_s^2 = E_s with m = (A.1) for a wall (m* = m, (2.16))
    const Interaction in = iceOn("ABS");
    const double Es = in.Estar(T261);
    for (double R : {1e-6, 25e-6, 1e-3})
    {
        const double m = sphereMass(rhoIce, R);
        const double fromEs =
            std::sqrt(2.0*stickEnergy(R, in.Wadh_Jm2, Es)/m);
        EXPECT_LT
        (
            relDiff(stickVelocityWall(rhoIce, R, in.Wadh_Jm2, Es), fromEs),
            1e-12
        );
        // (2.17) corrected with m* = m gives the same
        EXPECT_LT
        (
            relDiff(stickVelocityParticle(m, R, in.Wadh_Jm2, Es), fromEs),
            1e-12
        );
    }
}

TEST(StickVelocity, ParticleParticleEqualsEnergyBalance)
{
    // (2.15)-(2.16) for two equal spheres: m* = m/2, R* = R/2 (2.3)
    const double R = 50e-6, W = 0.218, Es = 5.4e9;
    const double mstar = effectiveMass(sphereMass(rhoIce, R), sphereMass(rhoIce, R));
    const double fromEs = std::sqrt(2.0*stickEnergy(R/2, W, Es)/mstar);
    EXPECT_LT(relDiff(stickVelocityParticle(mstar, R/2, W, Es), fromEs), 1e-12);
}

TEST(StickVelocity, PowerLaws)
{
    // Sect. 2.2 below (2.18): V_s ~ R^(-5/6) W^(5/6) E*^(-1/3); doubling each
    const double R = 25e-6, W = 0.1, Es = 2.1e9;
    const double V0 = stickVelocityWall(rhoIce, R, W, Es);
    EXPECT_NEAR(stickVelocityWall(rhoIce, 2*R, W, Es)/V0, std::pow(2.0, -5.0/6.0), 1e-12);
    EXPECT_NEAR(stickVelocityWall(rhoIce, R, 2*W, Es)/V0, std::pow(2.0, 5.0/6.0), 1e-12);
    EXPECT_NEAR(stickVelocityWall(rhoIce, R, W, 2*Es)/V0, std::pow(2.0, -1.0/3.0), 1e-12);
    // and rho^(-1/2) from (2.15) with (A.1)
    EXPECT_NEAR(stickVelocityWall(2*rhoIce, R, W, Es)/V0, std::pow(2.0, -0.5), 1e-12);
}

TEST(StickVelocity, ImplementedFormIsNotTheTranscribedOne)
{
    // Typesetting correction 1 (docs/physics.md): (2.18) as transcribed,
    // with the 1/6 inside the square root, scales as R^(-5/12) and does not
    // satisfy (2.15).  The core's stickVelocityWall must satisfy (2.15),
    // V_s = sqrt(2 E_s/m), at every radius, and so differ from the
    // transcribed form by a factor that grows as R^(-5/12): by 40^(-5/12)
    // between 25 um and 1 mm (a core that implemented the transcription
    // would give the factor 1)
    const double W = 0.1, Es = 2.1e9;
    auto fromEs = [&](double r)
    {
        return std::sqrt(2.0*stickEnergy(r, W, Es)/sphereMass(rhoIce, r));
    };
    auto coreOverTranscribed = [&](double r)
    {
        return stickVelocityWall(rhoIce, r, W, Es)
            /VsWallTranscribed(rhoIce, r, W, Es);
    };
    const double R1 = 25e-6, R2 = 1e-3;
    EXPECT_NEAR
    (
        coreOverTranscribed(R2)/coreOverTranscribed(R1),
        std::pow(40.0, -5.0/12.0),
        1e-9
    );
    EXPECT_LT(relDiff(stickVelocityWall(rhoIce, R1, W, Es), fromEs(R1)), 1e-12);
    EXPECT_LT(relDiff(stickVelocityWall(rhoIce, R2, W, Es), fromEs(R2)), 1e-12);
}


TEST(StickVelocity, IceOnAbsPaperI)
{
    // Sect. 5.1: V_s = 0.056 m/s for R = 25 um on ABS polymer at 261 K.
    // Material values (built-in table, sources in snowPhysics.cpp):
    // ice E(261 K) from (4.10), nu 0.31, gamma_d 0.030, gamma_p 0.079;
    // ABS E 2.3 GPa, nu 0.35, gamma_d 0.035, gamma_p 0.004 J/m2.
    const Material ice = builtinMaterial("ice");
    const Material abs = builtinMaterial("ABS");
    EXPECT_DOUBLE_EQ(abs.E_Pa, 2.3e9);
    EXPECT_DOUBLE_EQ(abs.nu, 0.35);
    EXPECT_DOUBLE_EQ(ice.nu, 0.31);
    const Interaction in = makeInteraction(ice, abs);
    const double Vs = stickVelocityWall(rhoIce, R25, in.Wadh_Jm2, in.Estar(T261));
    // Near the thesis's 0.056 m/s: within 20 %, since the material data are
    // the documented literature values, not the thesis's, and give
    // 0.0477 m/s, 15 % below it (docs/physics.md); the exact value is the
    // hand calculation below
    EXPECT_LT(relDiff(Vs, 0.056), 0.20);
    // Hand calculation with the values above: W = 2(sqrt(0.030*0.035)
    // + sqrt(0.079*0.004)) = 0.10036 J/m2, E* = 2.108 GPa
    EXPECT_NEAR(in.Wadh_Jm2, 0.10036, 1e-5);
    EXPECT_NEAR(in.Estar(T261), 2.108e9, 1e6);
    EXPECT_NEAR(Vs, 0.0477, 0.0001);
}

TEST(StickVelocity, MaterialOrdering)
{
    // Sect. 5.3.1, ch. 6, ch. 7, Fig. 5.1: glass has the highest E*, the
    // polymer the lowest; ice particles adhere more readily to the polymer
    // than to glass or steel, and the adhesive loss is highest on ice
    const double Eg = iceOn("glass").Estar(T261);
    const double Ea = iceOn("ABS").Estar(T261);
    const double Ei = iceOn("ice").Estar(T261);
    EXPECT_GT(Eg, Ei);
    EXPECT_GT(Ei, Ea);
    EXPECT_GT(iceOn("steel").Estar(T261), Ea);

    auto Vs = [](const char* w)
    {
        const Interaction in = iceOn(w);
        return stickVelocityWall(rhoIce, R25, in.Wadh_Jm2, in.Estar(T261));
    };
    EXPECT_GT(Vs("ice"), Vs("ABS"));
    EXPECT_GT(Vs("ABS"), Vs("glass"));
    EXPECT_GT(Vs("ABS"), Vs("steel"));
}

TEST(Jkr, RestitutionCurve)
{
    // (2.20) and Fig. 2.3
    EXPECT_EQ(eJKR(0.5, 1.0), 0.0);
    EXPECT_EQ(eJKR(1.0, 1.0), 0.0);
    EXPECT_NEAR(eJKR(2.0, 1.0), std::sqrt(0.75), 1e-15);
    EXPECT_GT(eJKR(100.0, 1.0), 0.9999);
    EXPECT_LE(eJKR(1e6, 1.0), 1.0);
}

TEST(Materials, IceYoungsModulus)
{
    // (4.10) hand-evaluated at 261 K: 1e11/(10.40 (1 - 0.0130005
    // + 0.000276)) = 9.7393 GPa
    EXPECT_NEAR(iceYoungsModulus(261.0), 9.7393e9, 1e6);
    // Typesetting note 5 (docs/physics.md): the thesis text quotes
    // E(263 K) = 9.67 GPa and E(253 K) = 9.98 GPa, which (4.10) as printed
    // does not give (9.719 and 9.820 GPa)
    EXPECT_NEAR(iceYoungsModulus(263.0), 9.719e9, 1e6);
    EXPECT_NEAR(iceYoungsModulus(253.0), 9.820e9, 1e6);
    EXPECT_GT(relDiff(iceYoungsModulus(253.0), 9.98e9), 0.01);
    // Sect. 4.2: E only changes weakly and rises as T falls
    EXPECT_GT(iceYoungsModulus(253.0), iceYoungsModulus(263.0));
}

TEST(Materials, EffectiveModulusAndAdhesion)
{
    // (2.13) with identical partners: E* = E/(2(1 - nu^2))
    EXPECT_DOUBLE_EQ(effectiveModulus(10e9, 0.3, 10e9, 0.3), 10e9/(2*(1 - 0.09)));
    // (2.7) of identical parts equals (2.5) with gamma = gd + gp
    EXPECT_NEAR
    (
        workOfAdhesionFowkes(0.03, 0.079, 0.03, 0.079),
        workOfAdhesionSame(0.109), 1e-15
    );
    // (2.8): zero polar parts
    EXPECT_DOUBLE_EQ(workOfAdhesionFowkes(0.04, 0, 0.01, 0), 2*0.02);
    // Ice on ice: W = 2 x 0.109 J/m2 (Ketcham & Hobbs 1969 total energy)
    EXPECT_NEAR(iceOn("ice").Wadh_Jm2, 0.218, 1e-12);
}

TEST(Materials, BuiltinTable)
{
    // The built-in table has ice, hardened glass, steel, ABS, PC and PMMA,
    // each valid and with a source
    const std::vector<std::string> names = builtinMaterialNames();
    for (const char* n : {"ice", "glass", "steel", "ABS", "PC", "PMMA"})
    {
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    }
    for (const std::string& n : names)
    {
        const Material m = builtinMaterial(n);
        EXPECT_NO_THROW(m.check()) << n;
        EXPECT_FALSE(m.source.empty()) << n;
        EXPECT_EQ(m.iceLike, n == "ice") << n;
    }
    // An ice-like material follows (4.10)
    EXPECT_DOUBLE_EQ(builtinMaterial("ice").youngsModulus(261.0), iceYoungsModulus(261.0));
    EXPECT_DOUBLE_EQ(builtinMaterial("glass").youngsModulus(261.0), 70e9);
}


// ************************************************************************* //
