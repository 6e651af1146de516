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

\*---------------------------------------------------------------------------*/

#include "snowDictionary.H"
#include "error.H"
#include "ITstream.H"
#include "OStringStream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include <functional>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::wordList builtinNames()
{
    Foam::wordList names;
    for (const std::string& n : snowPhysics::builtinMaterialNames())
    {
        names.append(Foam::word(n));
    }
    return names;
}


bool inRange
(
    const Foam::scalar value,
    const Foam::scalar lower,
    const Foam::scalar upper,
    const bool lowerStrict,
    const bool upperStrict
)
{
    return
        std::isfinite(value)
     && (lowerStrict ? value > lower : value >= lower)
     && (upperStrict ? value < upper : value <= upper);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::wordList& Foam::snowDict::parameterKeys()
{
    static const wordList keys
    ({
        "highSpeedModel", "xi", "C", "G0", "epsilon", "eqe",
        "plastic", "py", "VsScale"
    });
    return keys;
}


void Foam::snowDict::checkNotDict(const dictionary& dict, const word& key)
{
    if (dict.isDict(key))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is a dictionary { ... }; a value is expected here"
            << " (key value;)" << nl << exit(FatalIOError);
    }
}


void Foam::snowDict::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const string& what
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (!allowed.found(key))
        {
            const string where
            (
                what.size() ? "for " + what + " in dictionary " : "in "
            );
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "' " << where.c_str()
                << dict.name() << nl
                << "    Valid entries: " << allowed << nl
                << exit(FatalIOError);
        }
    }
}


Foam::string Foam::snowDict::rangeText
(
    const scalar lower,
    const scalar upper,
    const bool lowerStrict,
    const bool upperStrict
)
{
    OStringStream range;
    range<< (lowerStrict ? "(" : "[") << lower << ", ";
    if (upper >= unbounded)
    {
        range<< "infinity)";
    }
    else
    {
        range<< upper << (upperStrict ? ")" : "]");
    }
    return range.str();
}


Foam::scalar Foam::snowDict::getBounded
(
    const dictionary& dict,
    const word& key,
    const scalar lower,
    const scalar upper,
    const bool lowerStrict,
    const bool upperStrict
)
{
    // get<scalar> stops on a missing entry, a word or excess tokens
    const scalar value = snowDict::get<scalar>(dict, key);

    if (!inRange(value, lower, upper, lowerStrict, upperStrict))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value
            << " in dictionary " << dict.name() << " is out of range."
            << nl << "    Valid range: "
            << rangeText(lower, upper, lowerStrict, upperStrict).c_str()
            << nl << exit(FatalIOError);
    }

    return value;
}


Foam::scalar Foam::snowDict::readBounded
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lower,
    const scalar upper,
    const bool lowerStrict,
    const bool upperStrict
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getBounded(dict, key, lower, upper, lowerStrict, upperStrict);
}


Foam::label Foam::snowDict::readLabelAtLeast
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lower
)
{
    const label value =
        snowDict::getOrDefault<label>(dict, key, deflt);
    if (value < lower)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value
            << " in dictionary " << dict.name() << " is out of range."
            << nl << "    Valid range: [" << lower << ", infinity)"
            << nl << exit(FatalIOError);
    }
    return value;
}


Foam::label Foam::snowDict::readChoice
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& choices
)
{
    const word value = snowDict::getOrDefault<word>(dict, key, deflt);
    const label i = choices.find(value);
    if (i < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' " << value << " in dictionary "
            << dict.name() << " is not valid: valid choices are " << choices
            << exit(FatalIOError);
    }
    return i;
}


snowPhysics::Material Foam::snowDict::readMaterial
(
    const dictionary& dict,
    const word& key,
    const word& deflt
)
{
    if (dict.isDict(key))
    {
        const dictionary& mDict = dict.subDict(key);
        checkKeywords
        (
            mDict,
            wordList({"E", "nu", "gammaD", "gammaP", "k", "rho", "c"}),
            "a user-defined material"
        );

        for (const char* k : {"E", "nu", "gammaD"})
        {
            if (!mDict.found(k, keyType::LITERAL))
            {
                FatalIOErrorInFunction(mDict)
                    << "Missing entry '" << k << "' of the user-defined"
                    << " material in entry '" << key << "' of dictionary "
                    << dict.name() << nl
                    << "    Needed: { E <Pa>; nu <->; gammaD <J/m2>;"
                    << " gammaP <J/m2> (optional, default 0); }" << nl
                    << exit(FatalIOError);
            }
        }

        const scalar E = getBounded(mDict, "E", 0, unbounded, true);
        const scalar nu = getBounded(mDict, "nu", 0, 0.5, false, true);
        const scalar gD = getBounded(mDict, "gammaD", 0, unbounded, true);
        const scalar gP = readBounded(mDict, "gammaP", 0, 0, unbounded);

        // Thermal properties (a warm wall's contact temperature): all three
        // or none
        label nThermal = 0;
        for (const char* k : {"k", "rho", "c"})
        {
            nThermal += mDict.found(k, keyType::LITERAL);
        }
        if (nThermal != 0 && nThermal != 3)
        {
            FatalIOErrorInFunction(mDict)
                << "The user-defined material in entry '" << key
                << "' of dictionary " << dict.name() << " gives "
                << nThermal << " of its 3 thermal properties." << nl
                << "    Give all of k <W/(m K)>; rho <kg/m3>; c <J/(kg K)>;"
                << " (needed by contactTemperature interface) or none."
                << nl << exit(FatalIOError);
        }

        try
        {
            if (nThermal == 3)
            {
                return snowPhysics::userMaterial
                (
                    mDict.dictName(), E, nu, gD, gP,
                    getBounded(mDict, "k", 0, unbounded, true),
                    getBounded(mDict, "rho", 0, unbounded, true),
                    getBounded(mDict, "c", 0, unbounded, true)
                );
            }
            return snowPhysics::userMaterial(mDict.dictName(), E, nu, gD, gP);
        }
        catch (const snowPhysics::InputError& err)
        {
            FatalIOErrorInFunction(mDict)
                << "Entry '" << err.parameter() << "' of material "
                << key << ": " << err.what() << nl << exit(FatalIOError);
        }
    }

    word name(deflt);
    if (deflt.empty() || dict.found(key, keyType::LITERAL))
    {
        name = snowDict::get<word>(dict, key);
    }

    try
    {
        return snowPhysics::builtinMaterial(name);
    }
    catch (const snowPhysics::InputError&)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown material '" << name << "' in entry '" << key
            << "' of dictionary " << dict.name() << nl
            << "    Valid built-in materials: " << builtinNames() << nl
            << "    or a dictionary { E <Pa>; nu <->; gammaD <J/m2>;"
            << " gammaP <J/m2>; } (optionally with k <W/(m K)>;"
            << " rho <kg/m3>; c <J/(kg K)>;)" << nl
            << exit(FatalIOError);
    }

    return snowPhysics::Material();
}


bool Foam::snowDict::readNumberOrWord
(
    const dictionary& dict,
    const word& key,
    scalar& value,
    word& name,
    const string& what
)
{
    const entry* ePtr = dict.findEntry(key, keyType::LITERAL);
    if (!ePtr || ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << (ePtr ? "Entry '" : "Missing entry '") << key << "' in"
            << " dictionary " << dict.name()
            << (ePtr ? " is a dictionary; expected " : ": expected ")
            << what.c_str() << nl << exit(FatalIOError);
    }

    ITstream& is = ePtr->stream();
    const token tok(is);
    if (is.nRemainingTokens())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " has " << is.nRemainingTokens() << " excess token(s) after "
            << tok << ": expected " << what.c_str() << ", no unit." << nl
            << exit(FatalIOError);
    }
    if (tok.isNumber())
    {
        value = tok.number();
        return true;
    }
    if (tok.isWord())
    {
        name = tok.wordToken();
        return false;
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in dictionary " << dict.name()
        << " must be " << what.c_str() << ", not " << tok << nl
        << exit(FatalIOError);
    return false;
}


void Foam::snowDict::checkDuplicateKeys
(
    const fileName& file,
    const dictionary& coeffs
)
{
    if (file.empty() || !isFile(file))
    {
        return;
    }

    // Read the file once more with duplicates as errors; the reader stops
    // at the first duplicate of the file
    const entry::inputMode oldMode = entry::globalInputMode;
    const bool oldThrow = FatalIOError.throwExceptions(true);
    entry::globalInputMode = entry::inputMode::ERROR;

    string message, key;
    try
    {
        // dictionary::read keeps the global mode (the Istream constructor
        // would reset it)
        IFstream is(file);
        dictionary d;
        d.name() = file;
        d.read(is);
    }
    catch (const IOerror& err)
    {
        message = err.message();
        const string::size_type i = message.find("duplicate entry: ");
        if (i != string::npos)
        {
            key = message.substr(i + 17);
            key.removeTrailing(' ');
        }
        if (err.ioFileName().size())
        {
            OStringStream where;
            where
                << " (file " << err.ioFileName().c_str() << ", line "
                << err.ioStartLineNumber() << ")";
            message += where.str();
        }
    }

    entry::globalInputMode = oldMode;
    FatalIOError.throwExceptions(oldThrow);

    // Is key a keyword of the coefficients, at any depth?
    std::function<bool(const dictionary&)> inCoeffs =
        [&](const dictionary& d)
        {
            for (const entry& e : d)
            {
                if (e.keyword() == key || (e.isDict() && inCoeffs(e.dict())))
                {
                    return true;
                }
            }
            return false;
        };

    if (key.size() && inCoeffs(coeffs))
    {
        FatalIOErrorInFunction(coeffs)
            << "Duplicate entry in " << file << ": " << message.c_str()
            << nl << "    A keyword given twice in one dictionary (e.g. a"
            << " patch listed twice in 'patches') would be merged silently"
            << " into the first; give each entry once." << nl
            << exit(FatalIOError);
    }
}


snowPhysics::ContactTemperatureRule
Foam::snowDict::readContactTemperatureRule
(
    const dictionary& dict,
    const word& key
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return snowPhysics::ContactTemperatureRule::grain;
    }
    const word name(snowDict::get<word>(dict, key));
    try
    {
        return snowPhysics::contactTemperatureRuleFromName(name);
    }
    catch (const snowPhysics::InputError&)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " rule '" << name << "' in dictionary "
            << dict.name() << nl
            << "    Valid choices: (grain interface): the grain temperature"
            << " (default), or the interface temperature of grain and wall"
            << " from their thermal effusivities (docs/physics.md)" << nl
            << exit(FatalIOError);
    }
    return snowPhysics::ContactTemperatureRule::grain;
}


snowPhysics::RegimeParameters Foam::snowDict::readParameters
(
    const dictionary& dict,
    const snowPhysics::RegimeParameters& base
)
{
    using namespace snowPhysics;
    RegimeParameters par(base);

    if (dict.found("highSpeedModel", keyType::LITERAL))
    {
        const word name(snowDict::get<word>(dict, "highSpeedModel"));
        try
        {
            par.highSpeed = highSpeedModelFromName(name);
        }
        catch (const InputError&)
        {
            FatalIOErrorInFunction(dict)
                << "Unknown highSpeedModel '" << name << "' in dictionary "
                << dict.name() << nl
                << "    Valid choices: (collisionalMelting higa none)" << nl
                << exit(FatalIOError);
        }
    }

    // The ranges are those of RegimeParameters::check() (snowPhysics.hpp),
    // which also keep every evaluation of the core finite
    par.xi = readBounded(dict, "xi", par.xi, 0, 1, false, true);
    par.C_Pas = readBounded(dict, "C", par.C_Pas, 0, Cmax_Pas, true);
    par.G0_eV = readBounded(dict, "G0", par.G0_eV, 0, G0max_eV, true);
    par.epsilon_m =
        readBounded(dict, "epsilon", par.epsilon_m, 0, unbounded, true);
    par.eqe = readBounded(dict, "eqe", par.eqe, 0, 1, true, false);
    par.plastic = snowDict::getOrDefault<bool>(dict, "plastic", par.plastic);
    if (par.plastic)
    {
        par.py_Pa = readBounded(dict, "py", par.py_Pa, 0, unbounded, true);
    }
    else if (dict.found("py", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'py' in dictionary " << dict.name()
            << " is used only with 'plastic true;'" << nl
            << exit(FatalIOError);
    }
    par.VsScale = readBounded(dict, "VsScale", par.VsScale, 0, unbounded);

    try
    {
        par.check();
    }
    catch (const InputError& err)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << err.parameter() << "': " << err.what() << nl
            << exit(FatalIOError);
    }

    return par;
}


// ************************************************************************* //
