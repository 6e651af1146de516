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

#include "snowImportanceSampling.H"
#include "snowInjectionSource.H"
#include "snowDictionary.H"
#include "Tuple2.H"

#include <utility>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

snowPhysics::sampling::SizeDistribution
Foam::snowImportanceSampling::readSizeDistribution(const dictionary& dict)
{
    using snowPhysics::sampling::SizeDistribution;

    const dictionary& sd = dict.subDict("sizeDistribution");
    const wordList types({"RosinRammler", "uniform", "fixedValue"});
    const word type(snowDict::get<word>(sd, "type"));
    if (!types.found(type))
    {
        FatalIOErrorInFunction(sd)
            << "Unknown size distribution type '" << type
            << "' in dictionary " << sd.name() << nl
            << "    Valid types (with a closed-form cdf, needed for the"
            << " importance weights): " << types << nl
            << exit(FatalIOError);
    }

    const word subName(type + "Distribution");
    if (!sd.isDict(subName))
    {
        FatalIOErrorInFunction(sd)
            << "Missing sub-dictionary '" << subName << "' in dictionary "
            << sd.name() << nl << exit(FatalIOError);
    }
    const dictionary& p = sd.subDict(subName);

    const wordList keys
    (
        type == "RosinRammler" ? wordList({"minValue", "maxValue", "d", "n"})
      : type == "uniform" ? wordList({"minValue", "maxValue"})
      : wordList({"value"})
    );
    for (const entry& e : p)
    {
        if (!keys.found(e.keyword()))
        {
            FatalIOErrorInFunction(p)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << p.name() << nl << "    Valid entries: " << keys << nl
                << exit(FatalIOError);
        }
    }

    try
    {
        if (type == "RosinRammler")
        {
            return SizeDistribution::rosinRammler
            (
                snowDict::get<scalar>(p, "minValue"),
                snowDict::get<scalar>(p, "maxValue"),
                snowDict::get<scalar>(p, "d"),
                snowDict::get<scalar>(p, "n")
            );
        }
        else if (type == "uniform")
        {
            return SizeDistribution::uniform
            (
                snowDict::get<scalar>(p, "minValue"),
                snowDict::get<scalar>(p, "maxValue")
            );
        }
        return SizeDistribution::fixedValue
        (
            snowDict::get<scalar>(p, "value")
        );
    }
    catch (const snowPhysics::InputError& err)
    {
        FatalIOErrorInFunction(p)
            << "Entry '" << err.parameter().c_str() << "' in dictionary "
            << p.name() << ": " << err.what() << nl << exit(FatalIOError);
    }
    return SizeDistribution::fixedValue(1);
}


snowPhysics::sampling::SizeSampler
Foam::snowImportanceSampling::readSizeSampler(const dictionary& dict)
{
    using namespace snowPhysics::sampling;

    const SizeDistribution p(readSizeDistribution(dict));

    if (!dict.found("sizeImportance", keyType::LITERAL))
    {
        return SizeSampler(p);
    }

    const dictionary& si = dict.subDict("sizeImportance");
    const wordList types({"powerLaw", "table"});
    const word type(snowDict::get<word>(si, "type"));
    if (!types.found(type))
    {
        FatalIOErrorInFunction(si)
            << "Unknown sizeImportance type '" << type << "' in dictionary "
            << si.name() << nl << "    Valid types: " << types << nl
            << exit(FatalIOError);
    }
    const wordList keys
    (
        type == "powerLaw"
      ? wordList({"type", "dRef", "beta", "defensiveFraction", "nBins"})
      : wordList({"type", "table", "defensiveFraction", "nBins"})
    );
    for (const entry& e : si)
    {
        if (!keys.found(e.keyword()))
        {
            FatalIOErrorInFunction(si)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << si.name() << nl << "    Valid entries: " << keys << nl
                << exit(FatalIOError);
        }
    }

    const scalar eps =
        snowDict::readBounded(si, "defensiveFraction", 0.1, 0, 1);
    const label nBins =
        label
        (
            snowDict::readBounded
            (
                si, "nBins", SizeSampler::defaultBins, 2, 1e7
            )
        );

    try
    {
        ImportanceFunction w;
        if (type == "powerLaw")
        {
            w = ImportanceFunction::powerLaw
            (
                snowDict::get<scalar>(si, "dRef"),
                snowDict::get<scalar>(si, "beta")
            );
        }
        else
        {
            const List<Tuple2<scalar, scalar>> tab
            (
                (
                    snowDict::checkNotDict(si, "table"),
                    si.get<List<Tuple2<scalar, scalar>>>("table")
                )
            );
            std::vector<std::pair<double, double>> dw;
            for (const auto& row : tab)
            {
                dw.push_back(std::make_pair(row.first(), row.second()));
            }
            w = ImportanceFunction::table(dw);
        }
        return SizeSampler(p, w, eps, int(nBins));
    }
    catch (const snowPhysics::InputError& err)
    {
        FatalIOErrorInFunction(si)
            << "Entry '" << err.parameter().c_str() << "' in dictionary "
            << si.name() << ": " << err.what() << nl << exit(FatalIOError);
    }
    return SizeSampler(p);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowImportanceSampling::snowImportanceSampling
(
    const dictionary& dict,
    const snowInjectionSource& source
)
:
    focusActive_(source.focusActive()),
    focusArea_(source.focusArea()),
    focus_(),
    sizeSampler_(readSizeSampler(dict))
{
    if (focusActive_)
    {
        const scalar fraction = snowDict::getBounded
        (
            dict.subDict("positionImportance"), "fraction", 0, 1, false, true
        );
        focus_ = snowPhysics::sampling::FocusMixture
        (
            source.area(), focusArea_, fraction
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::snowImportanceSampling::writeInfo(Ostream& os) const
{
    if (focusActive_)
    {
        os  << "        position importance: focus area " << focusArea_
            << " m2, fraction " << focus_.fraction() << ", weights "
            << focus_.weight(true) << " (focus) "
            << focus_.weight(false) << " (elsewhere)" << nl;
    }
    if (sizeSampler_.nBins() > 0)
    {
        os  << "        size importance: " << sizeSampler_.nBins()
            << " bins, weights in [" << sizeSampler_.minWeight() << ", "
            << sizeSampler_.maxWeight() << "]" << nl;
    }
}


// ************************************************************************* //
