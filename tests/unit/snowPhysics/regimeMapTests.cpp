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
    Tests of the regime map (5.5) as evaluated by evaluate(), its behaviour
    against the thesis's figures 5.4-5.7, robustness over the whole input
    range, and the calibration of the roughness length epsilon.

\*---------------------------------------------------------------------------*/

#include "testHelpers.hpp"

using namespace snowPhysics;
using namespace snowPhysicsTest;

namespace
{

ImpactResult at
(
    const char* wall, double V, double R, double T,
    const RegimeParameters& par = RegimeParameters()
)
{
    return evaluate(iceOn(wall), par, V, R, rhoIce, T);
}

} // End anonymous namespace


TEST(RegimeMap, Fig55Shape)
{
    // Fig. 5.5 / sect. 5.3: R = 100 um ice on ice at 261 K: stick below
    // V_s, a rising e_JKR, a quasi-static plateau, then a fall to zero in
    // the collisional-melting regime
    const double R = 100e-6, T = 261.0;
    const ImpactResult slow = at("ice", 0.01, R, T);
    EXPECT_GT(slow.Vs, 0.01);         // (2.18): V_s = 0.021 m/s here
    EXPECT_TRUE(slow.stick);
    EXPECT_EQ(slow.en, 0.0);
    EXPECT_EQ(slow.regime, Regime::stick);

    const ImpactResult rising = at("ice", 1.5*slow.Vs, R, T);
    EXPECT_FALSE(rising.stick);
    EXPECT_EQ(rising.regime, Regime::jkrRising);
    EXPECT_GT(rising.en, 0.0);

    // Plateau: within 2% of e_qe sqrt(1 - xi) = sqrt(0.85) (defaults)
    const RegimeParameters par;
    for (double V : {0.15, 0.3, 0.5})
    {
        const ImpactResult r = at("ice", V, R, T);
        EXPECT_LT(relDiff(r.en, par.eqe*std::sqrt(1.0 - par.xi)), 0.02) << V;
        EXPECT_EQ(r.regime, Regime::quasiStatic) << V;
        EXPECT_GT(r.en, rising.en) << V;
    }

    // Fall: monotone decrease beyond the plateau, zero at 20 m/s
    double ePrev = at("ice", 1.0, R, T).en;
    for (double V : {2.0, 5.0, 10.0, 15.0})
    {
        const ImpactResult r = at("ice", V, R, T);
        EXPECT_LT(r.en, ePrev) << V;
        ePrev = r.en;
    }
    EXPECT_EQ(at("ice", 10.0, R, T).regime, Regime::collisionalMelting);
    const ImpactResult fast = at("ice", 20.0, R, T);
    EXPECT_EQ(fast.en, 0.0);
    EXPECT_TRUE(fast.stick);
}

TEST(RegimeMap, ProductOfFactors)
{
    // (5.5) with (2.20) and (5.2): e_n = e_JKR e_qe e_cm
    RegimeParameters par;
    par.eqe = 0.9;
    const double R = 100e-6, T = 261.0, V = 3.0;
    const Interaction in = iceOn("ABS");
    const ImpactResult r = evaluate(in, par, V, R, rhoIce, T);
    const double Es = in.Estar(T);
    const double d = collisionalLayerThickness(par.ice, par.xi, R, V, Es, T);
    const double ecm = eCollisionalMelting
    (
        impactEnergy(rhoIce, R, V),
        viscousLoss(par.C_Pas, par.G0_eV, T, V, R, d, par.epsilon_m),
        par.xi
    );
    EXPECT_LT(relDiff(r.en, eJKR(V, r.Vs)*par.eqe*ecm), 1e-12);
    EXPECT_LT(relDiff(r.ePlateau*r.eHighSpeed, par.eqe*ecm), 1e-12);
    EXPECT_DOUBLE_EQ(r.dLayer_m, d);
    EXPECT_DOUBLE_EQ(r.ePlastic, 1.0);
}

TEST(RegimeMap, HighSpeedMaterialOrderingPaperII)
{
    // Sect. 5.3.1, ch. 6 (Paper II), ch. 7 and Fig. 5.4: at R = 0.82 mm in
    // the melting regime, glass gives the lowest e_n, the polymer the highest
    const double R = 0.82e-3, T = 261.0;
    for (double V : {2.0, 3.0, 4.0})
    {
        const double eg = at("glass", V, R, T).en;
        const double ei = at("ice", V, R, T).en;
        const double ea = at("ABS", V, R, T).en;
        EXPECT_LT(eg, ei) << V;
        EXPECT_LT(ei, ea) << V;
        EXPECT_LT(ea, 1.0) << V;
    }
}

TEST(RegimeMap, LowSpeedMaterialOrderingFig56)
{
    // Sect. 5.3.1 and ch. 7, Fig. 5.6 (R = 100 um, 261 K): in the
    // adhesive-elastic regime the loss is highest on ice, lowest on glass
    const double R = 100e-6, T = 261.0, V = 0.03;
    EXPECT_GT(at("glass", V, R, T).en, at("ABS", V, R, T).en);
    EXPECT_GT(at("ABS", V, R, T).en, at("ice", V, R, T).en);
}

TEST(RegimeMap, TemperatureFig57)
{
    // Fig. 5.7 / sect. 5.3.2: higher T gives lower e in the melting regime
    // (R = 100 um, ice wall; 261, 265, 269 K)
    const double R = 100e-6;
    for (double V : {3.0, 5.0})
    {
        const double e261 = at("ice", V, R, 261.0).en;
        const double e265 = at("ice", V, R, 265.0).en;
        const double e269 = at("ice", V, R, 269.0).en;
        EXPECT_GT(e261, e265) << V;
        EXPECT_GT(e265, e269) << V;
    }
}

TEST(RegimeMap, HigaModel)
{
    // (3.18)-(3.19) as the high-speed factor
    RegimeParameters par;
    par.highSpeed = HighSpeedModel::higa;
    par.eqe = 0.9;
    const double R = 0.82e-3, T = 261.0;
    const double Vc = higaCriticalVelocity(T, R);
    const ImpactResult below = at("ice", 0.5*Vc, R, T, par);
    EXPECT_DOUBLE_EQ(below.eHighSpeed, 1.0);
    EXPECT_DOUBLE_EQ(below.ePlateau, 0.9);
    const ImpactResult above = at("ice", 3.0*Vc, R, T, par);
    EXPECT_LT
    (
        relDiff(above.en, above.eJKR*higaRestitution(3.0*Vc, Vc, 0.9)), 1e-12
    );
    EXPECT_EQ(above.regime, Regime::collisionalMelting);
    EXPECT_EQ(above.dLayer_m, 0.0);
}

TEST(RegimeMap, NoHighSpeedModel)
{
    RegimeParameters par;
    par.highSpeed = HighSpeedModel::none;
    par.eqe = 0.8;
    const ImpactResult r = at("ABS", 50.0, 100e-6, 261.0, par);
    EXPECT_LT(relDiff(r.en, r.eJKR*0.8), 1e-14);
    EXPECT_EQ(r.regime, Regime::quasiStatic);
}

TEST(RegimeMap, PlasticFactor)
{
    // (2.24) included on request; limited to 1
    RegimeParameters par;
    par.highSpeed = HighSpeedModel::none;
    par.plastic = true;
    par.py_Pa = 1e7;
    const double R = 1e-3, T = 261.0, V = 10.0;
    const Interaction in = iceOn("glass");
    const ImpactResult r = evaluate(in, par, V, R, rhoIce, T);
    const double tn = thorntonNingRestitution(1e7, in.Estar(T), rhoIce, V);
    EXPECT_LT(tn, 1.0);
    EXPECT_DOUBLE_EQ(r.ePlastic, tn);
    EXPECT_EQ(r.regime, Regime::plastic);
    EXPECT_LT(relDiff(r.en, r.eJKR*r.ePlateau*tn), 1e-14);
}

TEST(RegimeMap, VsScale)
{
    RegimeParameters par;
    par.VsScale = 3.0;
    const ImpactResult a = at("ABS", 1.0, 25e-6, 261.0);
    const ImpactResult b = at("ABS", 1.0, 25e-6, 261.0, par);
    EXPECT_NEAR(b.Vs, 3.0*a.Vs, 1e-15);
    // a V just above V_s rebounds, but not with three times V_s
    EXPECT_FALSE(at("ABS", 1.1*a.Vs, 25e-6, 261.0).stick);
    EXPECT_TRUE(at("ABS", 1.1*a.Vs, 25e-6, 261.0, par).stick);
}

TEST(RegimeMap, PressureMeltingSticksWithoutNaN)
{
    // Driving pressure <= 0 at very high speed: d = inf, e = 0, stick
    const ImpactResult r = at("glass", 1e3, 1e-3, 261.0);
    EXPECT_TRUE(std::isinf(r.dLayer_m));
    EXPECT_EQ(r.en, 0.0);
    EXPECT_TRUE(r.stick);
    EXPECT_EQ(r.regime, Regime::stick);
}

TEST(RegimeMap, BoundedAndFiniteOverInputRange)
{
    // e_n in [0, 1] and finite over the whole valid input range: V
    // 1e-6..1e3 m/s, R 1 um..10 mm, T 230..273.1 K, every built-in wall,
    // every high-speed model
    std::vector<RegimeParameters> pars(4);
    pars[1].highSpeed = HighSpeedModel::higa;
    pars[2].highSpeed = HighSpeedModel::none;
    pars[3].plastic = true;
    pars[3].py_Pa = 5e7;
    int n = 0;
    for (const std::string& wall : builtinMaterialNames())
    {
        const Interaction in = iceOn(wall.c_str());
        for (const RegimeParameters& par : pars)
        {
            for (double lv = -6; lv <= 3.0001; lv += 0.25)
            for (double lr = -6; lr <= -1.9999; lr += 0.5)
            for (double T : {230.0, 250.0, 261.0, 269.0, 272.9, 273.1})
            {
                const double V = std::pow(10.0, lv), R = std::pow(10.0, lr);
                const ImpactResult r = evaluate(in, par, V, R, rhoIce, T);
                ASSERT_TRUE(std::isfinite(r.en)) << wall << V << " " << R << " " << T;
                ASSERT_GE(r.en, 0.0);
                ASSERT_LE(r.en, 1.0);
                ASSERT_TRUE(std::isfinite(r.Vs));
                ASSERT_EQ(r.stick, r.en == 0.0);
                ++n;
            }
        }
    }
    EXPECT_GT(n, 10000);
}

TEST(RegimeMap, ZeroSpeedSticks)
{
    // V_i = 0 (allowed by checkImpactInput): stick, no NaN anywhere
    const ImpactResult r = at("ice", 0.0, 1e-3, 261.0);
    EXPECT_TRUE(r.stick);
    EXPECT_EQ(r.en, 0.0);
    EXPECT_EQ(r.dLayer_m, 0.0);
    EXPECT_TRUE(std::isfinite(r.eHighSpeed));
}

TEST(RegimeMap, Names)
{
    EXPECT_STREQ(regimeName(Regime::stick), "stick");
    EXPECT_STREQ(regimeName(Regime::collisionalMelting), "collisionalMelting");
    for (HighSpeedModel m :
        {HighSpeedModel::collisionalMelting, HighSpeedModel::higa, HighSpeedModel::none})
    {
        EXPECT_EQ(highSpeedModelFromName(highSpeedModelName(m)), m);
    }
}

TEST(Roughness, DefaultIsTheHigaFit)
{
    // docs/physics.md: epsilon = least-squares match of (5.2)/(5.4) to
    // (3.18)-(3.19) with e_qe = sqrt(1 - xi), ice on ice, R = 0.82 mm
    // (Paper II size), 261 K, 200 speeds in 0.01-10 m/s (Higa's range)
    const RegimeParameters par;
    const double eps = fitRoughnessToHiga(par, 0.82e-3, 261.0);
    EXPECT_LT(relDiff(par.epsilon_m, eps), 0.01);
    // The fit hardly depends on the size over Higa's spheres
    // (radius 1.4-36 mm, data README): within 5%
    for (double R : {1.4e-3, 5e-3, 36e-3})
    {
        EXPECT_LT(relDiff(fitRoughnessToHiga(par, R, 261.0), eps), 0.05) << R;
    }
}

TEST(Roughness, FitIsAMinimum)
{
    // The calibrated epsilon beats half and twice its value: the cost
    // (sum of squares against (3.18)) is computed here independently
    const RegimeParameters par;
    const Interaction in = iceOn("ice");
    const double R = 0.82e-3, T = 261.0;
    const double Vc = higaCriticalVelocity(T, R);
    auto cost = [&](double eps)
    {
        RegimeParameters p = par;
        p.epsilon_m = eps;
        p.VsScale = 0;        // JKR off: compare e_qe e_cm with (3.18)
        double s = 0;
        for (int k = 0; k < 200; ++k)
        {
            const double V = 0.01*std::pow(1000.0, k/199.0);
            const double diff = evaluate(in, p, V, R, rhoIce, T).en
              - higaRestitution(V, Vc, std::sqrt(1.0 - p.xi));
            s += diff*diff;
        }
        return s;
    };
    const double c0 = cost(par.epsilon_m);
    EXPECT_LT(c0, cost(0.5*par.epsilon_m));
    EXPECT_LT(c0, cost(2.0*par.epsilon_m));
    // root-mean-square misfit of the calibrated model: 0.062 (sect. in
    // docs/physics.md); bound it at 0.07
    EXPECT_LT(std::sqrt(c0/200), 0.07);
}


// ************************************************************************* //
