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
    Tests of the input checking: InputError names the parameter (the
    parameter() accessor) and what() gives the value and the valid range.

\*---------------------------------------------------------------------------*/

#include "testHelpers.hpp"

#include <functional>

using namespace snowPhysics;
using namespace snowPhysicsTest;

namespace
{

//- Expect f to throw InputError naming parameter, what() containing text
void expectInputError
(
    const std::function<void()>& f,
    const std::string& parameter,
    const std::string& text
)
{
    try
    {
        f();
        ADD_FAILURE() << "no InputError for " << parameter;
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), parameter);
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
            << e.what();
    }
}

} // End anonymous namespace


TEST(InputErrors, MessageFormat)
{
    // The message names the parameter, its value and the valid range, with
    // a closed "[" or open ")" bracket for each end
    try
    {
        checkRange("xi", 1.2, 0.0, 1.0);
        FAIL() << "no throw";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), "xi");
        EXPECT_STREQ(e.what(), "xi = 1.2 is out of range: valid range [0, 1)");
    }
    // InputError is an std::invalid_argument
    EXPECT_THROW(checkPositive("R_m", -1.0), std::invalid_argument);
}

TEST(InputErrors, Positive)
{
    for (double bad : {-1e-6, 0.0, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        expectInputError([&]{ checkPositive("R_m", bad); }, "R_m", "valid range (0, inf)");
    }
    EXPECT_NO_THROW(checkPositive("R_m", 1e-6));
    expectInputError([]{ checkNonNegative("Vi_ms", -1.0); }, "Vi_ms", "valid range [0, inf)");
    EXPECT_NO_THROW(checkNonNegative("Vi_ms", 0.0));
}

TEST(InputErrors, Temperature)
{
    // T must be in (0, 273.15) K; 273.15 itself is invalid
    expectInputError([]{ checkTemperature("T_K", 273.15); }, "T_K", "valid range (0, 273.15) K");
    expectInputError([]{ checkTemperature("T_K", 300.0); }, "T_K", "300");
    expectInputError([]{ checkTemperature("T_K", 0.0); }, "T_K", "valid range");
    EXPECT_NO_THROW(checkTemperature("T_K", 273.1));
}

TEST(InputErrors, ImpactInput)
{
    expectInputError([]{ checkImpactInput(1.0, 0.0, 917, 261); }, "R_m", "(0, inf)");
    expectInputError([]{ checkImpactInput(1.0, -1e-3, 917, 261); }, "R_m", "(0, inf)");
    expectInputError([]{ checkImpactInput(1.0, 1e-3, 0.0, 261); }, "rho_kgm3", "(0, inf)");
    expectInputError([]{ checkImpactInput(1.0, 1e-3, -917, 261); }, "rho_kgm3", "(0, inf)");
    expectInputError([]{ checkImpactInput(-1.0, 1e-3, 917, 261); }, "Vi_ms", "[0, inf)");
    expectInputError([]{ checkImpactInput(1.0, 1e-3, 917, 273.15); }, "T_K", "273.15");
    EXPECT_NO_THROW(checkImpactInput(0.0, 1e-3, 917, 261));
}

TEST(InputErrors, Materials)
{
    expectInputError([]{ userMaterial("x", -1e9, 0.3, 0.03, 0.01); }, "E_Pa", "(0, inf)");
    expectInputError([]{ userMaterial("x", 0.0, 0.3, 0.03, 0.01); }, "E_Pa", "(0, inf)");
    expectInputError([]{ userMaterial("x", 1e9, 0.5, 0.03, 0.01); }, "nu", "[0, 0.5)");
    expectInputError([]{ userMaterial("x", 1e9, 0.3, 0.0, 0.01); }, "gammaD_Jm2", "(0, inf)");
    expectInputError([]{ userMaterial("x", 1e9, 0.3, 0.03, -0.01); }, "gammaP_Jm2", "[0, inf)");
    EXPECT_NO_THROW(userMaterial("x", 1e9, 0.3, 0.03, 0.0));
    expectInputError([]{ builtinMaterial("unobtainium"); }, "material", "ABS");
    // makeInteraction checks both materials
    Material bad = builtinMaterial("glass");
    bad.gammaD_Jm2 = -1;
    expectInputError
    (
        [&]{ makeInteraction(builtinMaterial("ice"), bad); }, "gammaD_Jm2", "(0, inf)"
    );
}

TEST(InputErrors, RegimeParameters)
{
    EXPECT_NO_THROW(RegimeParameters().check());
    auto with = [](const std::function<void(RegimeParameters&)>& set)
    {
        return [set]{ RegimeParameters p; set(p); p.check(); };
    };
    expectInputError(with([](RegimeParameters& p){ p.xi = 1.2; }), "xi", "valid range [0, 1)");
    expectInputError(with([](RegimeParameters& p){ p.xi = 1.0; }), "xi", "valid range [0, 1)");
    expectInputError(with([](RegimeParameters& p){ p.xi = -0.1; }), "xi", "valid range [0, 1)");
    expectInputError(with([](RegimeParameters& p){ p.epsilon_m = 0; }), "epsilon_m", "(0, inf)");
    expectInputError(with([](RegimeParameters& p){ p.C_Pas = -1; }), "C_Pas", "(0, inf)");
    expectInputError(with([](RegimeParameters& p){ p.G0_eV = 0; }), "G0_eV", "(0, inf)");
    expectInputError(with([](RegimeParameters& p){ p.eqe = 0; }), "eqe", "(0, 1]");
    expectInputError(with([](RegimeParameters& p){ p.eqe = 1.1; }), "eqe", "(0, 1]");
    expectInputError
    (
        with([](RegimeParameters& p){ p.plastic = true; p.py_Pa = 0; }), "py_Pa", "(0, inf)"
    );
    expectInputError(with([](RegimeParameters& p){ p.VsScale = -1; }), "VsScale", "[0, inf)");
    expectInputError
    (
        with([](RegimeParameters& p){ p.ice.rhoS_kgm3 = 0; }), "rhoS_kgm3", "(0, inf)"
    );
    expectInputError
    (
        with([](RegimeParameters& p){ p.ice.rhoL_kgm3 = -1; }), "rhoL_kgm3", "(0, inf)"
    );
}

TEST(InputErrors, Names)
{
    expectInputError([]{ highSpeedModelFromName("fast"); }, "highSpeedModel", "higa");
}

TEST(InputErrors, GeneralQLL)
{
    const IceConstants ic;
    expectInputError
    (
        []{ generalQLLThickness(IceConstants(), 1e-20, 0.1, 1e-6, 1e-5, 261, 1e5); },
        "AH_J", "(-inf, 0]"
    );
    expectInputError
    (
        []{ generalQLLThickness(IceConstants(), -1e-20, 1.0, 1e-6, 1e-5, 261, 1e5); },
        "xi", "[0, 1)"
    );
    expectInputError
    (
        []{ generalQLLThickness(IceConstants(), -1e-20, 0.1, 1e-6, 0.0, 261, 1e5); },
        "ad_m", "(0, inf)"
    );
    (void)ic;
}


// ************************************************************************* //
