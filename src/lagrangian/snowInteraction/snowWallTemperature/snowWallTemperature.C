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

#include "snowWallTemperature.H"
#include "snowTemperature.H"
#include "snowDictionary.H"
#include "fvMesh.H"
#include "surfaceFields.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowWallTemperature::snowWallTemperature
(
    const dictionary& coeffs,
    const fvMesh& mesh,
    const snowPatchSettingsList& patches,
    const snowTemperature& T,
    const snowPhysics::Material& particle
)
:
    rule_(snowDict::readContactTemperatureRule(coeffs)),
    particle_(particle),
    Tw_(patches.size()),
    meltingFace_(patches.size()),
    heated_(patches.size(), false),
    area_(patches.size(), Zero)
{
    const polyBoundaryMesh& bMesh = mesh.boundaryMesh();

    forAll(patches.patches(), ri)
    {
        const label patchi = patches.patches()[ri];
        area_[ri] = gSum(mesh.magSf().boundaryField()[patchi]);

        const snowPatchSettings& s = patches[ri];
        if (!s.hasWallTemperature())
        {
            continue;
        }

        Tw_[ri] = s.wallTemperature(mesh, patchi);
        const scalarField& Tw = Tw_[ri];
        meltingFace_[ri].setSize(Tw.size(), false);
        const labelUList& cells = bMesh[patchi].faceCells();
        const vectorField& Cf = mesh.Cf().boundaryField()[patchi];

        forAll(Tw, facei)
        {
            // A heated face melts every grain: no contact temperature
            if
            (
                std::isfinite(Tw[facei])
             && snowPhysics::meltsGrains(s.parameters().ice, Tw[facei])
            )
            {
                meltingFace_[ri][facei] = true;
                heated_[ri] = true;
                continue;
            }
            try
            {
                snowPhysics::checkWallTemperature
                (
                    rule_, s.parameters(), particle_, T[cells[facei]],
                    s.material(), Tw[facei]
                );
            }
            catch (const snowPhysics::InputError& err)
            {
                FatalIOErrorInFunction(s.dict())
                    << "Entry 'Twall' for patch " << bMesh[patchi].name()
                    << " in dictionary " << s.dict().name() << ", face "
                    << facei << " at " << Cf[facei] << ": " << err.what()
                    << nl << "    contactTemperature "
                    << snowPhysics::contactTemperatureRuleName(rule_)
                    << " (entry 'contactTemperature' of " << coeffs.name()
                    << "); grain temperature T = " << T.description().c_str()
                    << nl << exit(FatalIOError);
            }
        }
    }
    Pstream::listCombineGather(heated_, orEqOp<bool>());
    Pstream::listCombineScatter(heated_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::snowWallTemperature::print
(
    const polyBoundaryMesh& bMesh,
    const snowPatchSettingsList& patches,
    const snowTemperature& T,
    Ostream& os
) const
{
    forAll(Tw_, ri)
    {
        const scalarField& Tw = Tw_[ri];
        if (returnReduce(Tw.empty(), andOp<bool>()))
        {
            continue;
        }
        const snowPatchSettings& s = patches[ri];
        label nMelting = 0;
        scalar coldMin = VGREAT;
        scalar coldMax = -VGREAT;
        forAll(Tw, facei)
        {
            if (melts(ri, facei))
            {
                ++nMelting;
            }
            else
            {
                coldMin = min(coldMin, Tw[facei]);
                coldMax = max(coldMax, Tw[facei]);
            }
        }
        reduce(coldMin, minOp<scalar>());
        reduce(coldMax, maxOp<scalar>());
        os  << "      wall temperature of "
            << bMesh[patches.patches()[ri]].name() << ": [" << gMin(Tw)
            << ", " << gMax(Tw) << "] K; "
            << returnReduce(nMelting, sumOp<label>()) << " of "
            << returnReduce(Tw.size(), sumOp<label>()) << " faces at or"
            << " above " << s.parameters().ice.Tm_K << " K melt the grains";
        if (T.uniform() && coldMin <= coldMax)
        {
            // The contact temperature of the faces below the melting point
            const scalar Tg = T.min();
            os  << "; contact temperature ("
                << snowPhysics::contactTemperatureRuleName(rule_)
                << ") of the others ["
                << snowPhysics::contactTemperature
                   (
                       rule_, particle_, Tg, s.material(), coldMin
                   )
                << ", "
                << snowPhysics::contactTemperature
                   (
                       rule_, particle_, Tg, s.material(), coldMax
                   )
                << "] K";
        }
        os  << nl;
    }
}


// ************************************************************************* //
