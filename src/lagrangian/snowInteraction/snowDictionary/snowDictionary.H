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
    Foam::snowDict

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Dictionary helpers shared by the snow models: strict reading of entries
    with FatalIOErrors that name the file, the entry and the valid range or
    choices.  Nothing is clamped, excess tokens are errors.

SourceFiles
    snowDictionary.C

\*---------------------------------------------------------------------------*/

#ifndef snowDictionary_H
#define snowDictionary_H

#include "dictionary.H"
#include "snowPhysics.hpp"
#include "snowThermal.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace snowDict
{

//- Upper bound that stands for "no upper bound" in readBounded
constexpr scalar unbounded = 1e300;

//- FatalIOError naming the file and the entry if entry key of dict is a
//  dictionary where a value is wanted (OpenFOAM itself would abort)
void checkNotDict(const dictionary& dict, const word& key);

//- dict.get<T>(key) (literal key) that refuses a dictionary
template<class T>
T get(const dictionary& dict, const word& key)
{
    checkNotDict(dict, key);
    return dict.get<T>(key, keyType::LITERAL);
}

//- dict.getOrDefault<T>(key, deflt) (literal key) that refuses a dictionary
template<class T>
T getOrDefault(const dictionary& dict, const word& key, const T& deflt)
{
    checkNotDict(dict, key);
    return dict.getOrDefault<T>(key, deflt, keyType::LITERAL);
}

//- FatalIOError naming the file, the entry and the valid entries for any
//  entry of dict that is not in allowed; what (optional) says what the
//  dictionary describes
void checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const string& what = string::null
);

//- The valid range as text: "[lower, upper)", "(0, infinity)", ...
string rangeText
(
    const scalar lower,
    const scalar upper,
    const bool lowerStrict,
    const bool upperStrict
);

//- Read a scalar entry (or use its default) and check lower <= value <= upper (strict where requested);
//  FatalIOError naming the entry, the file and the valid range otherwise.
//  Excess tokens (xi 0.1 0.2;) are an error.
scalar readBounded
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lower,
    const scalar upper,
    const bool lowerStrict = false,
    const bool upperStrict = false
);

//- As readBounded, for a mandatory entry
scalar getBounded
(
    const dictionary& dict,
    const word& key,
    const scalar lower,
    const scalar upper,
    const bool lowerStrict = false,
    const bool upperStrict = false
);

//- A label entry (or its default) of at least lower
label readLabelAtLeast
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lower
);

//- The index in choices of the word entry key (or of its default);
//  FatalIOError naming the entry, the file and the valid choices otherwise
label readChoice
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& choices
);

//- Read entry key of dict, which must be one number or one word (no
//  unit, no excess tokens): returns true and sets value for a number,
//  false and sets name for a word; FatalIOError naming the file and the
//  entry otherwise.  what describes the number (e.g. "a uniform
//  temperature [K]") and the word (e.g. "the name of a volScalarField
//  [K]") in the messages.
bool readNumberOrWord
(
    const dictionary& dict,
    const word& key,
    scalar& value,
    word& name,
    const string& what
);

//- Material from an entry that is a built-in name or a dictionary with E,
//  nu, gammaD, gammaP and, optionally, the thermal properties k, rho, c
//  (all three or none); FatalIOError listing the choices
snowPhysics::Material readMaterial
(
    const dictionary& dict,
    const word& key,
    const word& deflt = word::null
);

//- Read regime-map parameters from dict, defaults from base
snowPhysics::RegimeParameters readParameters
(
    const dictionary& dict,
    const snowPhysics::RegimeParameters& base
);

//- The entries readParameters reads
const wordList& parameterKeys();

//- FatalIOError if the dictionary file has a keyword given twice in one
//  dictionary where the keyword is one of coeffs (at any depth): the
//  dictionary reader would merge the two silently.  A file may repeat
//  other keywords (e.g. subModels) on purpose.  Nothing if file is empty
//  or not a file.
void checkDuplicateKeys(const fileName& file, const dictionary& coeffs);

//- The contact-temperature rule of entry key (grain or interface; default
//  grain); FatalIOError listing the choices
snowPhysics::ContactTemperatureRule readContactTemperatureRule
(
    const dictionary& dict,
    const word& key = "contactTemperature"
);

} // End namespace snowDict
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
