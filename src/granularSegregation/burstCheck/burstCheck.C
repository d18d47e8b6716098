/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularSegregationFoam contributors
-------------------------------------------------------------------------------
License
    This file is part of granularSegregationFoam, which derives from and
    links OpenFOAM (https://www.openfoam.com).

    granularSegregationFoam is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or (at
    your option) any later version.

    granularSegregationFoam is distributed in the hope that it will be
    useful, but WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General
    Public License for more details.

    You should have received a copy of the GNU General Public License along
    with granularSegregationFoam (the file LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.
\*---------------------------------------------------------------------------*/

#include "burstCheck.H"
#include "granularMixture.H"
#include "granularSpeciesTransport.H"
#include "inputChecks.H"
#include "runState.H"
#include "wallPolyPatch.H"
#include "fixedValueFvPatchFields.H"
#include "uniformDimensionedFields.H"
#include "wordRes.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList Foam::burstCheck::defaultPatches
(
    const dictionary& controlDict
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    if (!controlDict.isDict("functions"))
    {
        return labelList();
    }

    // The outlets: the patches of every granularDischarge
    boolList outlet(pbm.size(), false);
    bool found = false;
    for (const entry& e : controlDict.subDict("functions"))
    {
        if
        (
            !e.isDict()
         || e.dict().getOrDefault<word>("type", word::null)
         != "granularDischarge"
         || !e.dict().getOrDefault("enabled", true)
        )
        {
            continue;
        }
        found = true;
        const wordRes names(e.dict().getOrDefault("patches", wordRes()));
        forAll(pbm, patchi)
        {
            if (names.match(pbm[patchi].name()))
            {
                outlet[patchi] = true;
            }
        }
    }

    if (!found)
    {
        return labelList();
    }

    DynamicList<label> open;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if
        (
            !outlet[patchi]
         && !pp.coupled()
         && !isA<wallPolyPatch>(pp)
         && !polyPatch::constraintType(pp.type())
        )
        {
            open.append(patchi);
        }
    }
    return labelList(std::move(open));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::burstCheck::burstCheck
(
    const fvMesh& mesh,
    const granularMixture& mixture
)
:
    mesh_(mesh),
    nSpecies_(mixture.nSpecies()),
    patches_(),
    maxLostFraction_(1e-4),
    maxSpeedRatio_(100),
    inventory0_(0),
    lost_(),
    freeFallSpeed_(0)
{
    const dictionary& cd = mesh.time().controlDict();

    if (cd.found("burstCheck") && !cd.isDict("burstCheck"))
    {
        FatalIOErrorInFunction(cd)
            << "Keyword 'burstCheck' in " << cd.name()
            << " must be a dictionary" << nl << exit(FatalIOError);
    }

    const dictionary& dict = cd.optionalSubDict("burstCheck");

    if (&dict != &cd)
    {
        inputChecks::checkKeywords
        (
            dict,
            wordList({"patches", "maxLostFraction", "maxSpeedRatio"}),
            true
        );
    }

    maxLostFraction_ = inputChecks::getOrDefault
    (
        dict, "maxLostFraction", 1e-4, inputChecks::range(0, 1, true)
    );
    maxSpeedRatio_ = inputChecks::getOrDefault
    (
        dict, "maxSpeedRatio", 100, inputChecks::nonNegative(1e10)
    );

    if (&dict != &cd && dict.found("patches"))
    {
        const wordRes names(dict.get<wordRes>("patches"));
        const labelHashSet set(mesh.boundaryMesh().patchSet(names, false));
        for (const wordRe& name : names)
        {
            bool matched = false;
            for (const label patchi : set)
            {
                if (name.match(mesh.boundaryMesh()[patchi].name()))
                {
                    matched = true;
                }
            }
            if (!matched)
            {
                FatalIOErrorInFunction(dict)
                    << "Keyword 'patches' in " << dict.name() << ": no patch "
                    << name << "; the patches are "
                    << mesh.boundaryMesh().names() << nl
                    << exit(FatalIOError);
            }
        }
        patches_ = set.sortedToc();
    }
    else
    {
        patches_ = defaultPatches(cd);
    }

    lost_.setSize(patches_.size(), Zero);

    inventory0_ = gSum(mixture.f().primitiveField()*mesh.V().field());

    // The domain's height along g
    const objectRegistry& db = mesh.time();
    if (db.foundObject<uniformDimensionedVectorField>("g"))
    {
        const vector g
        (
            db.lookupObject<uniformDimensionedVectorField>("g").value()
        );
        const scalar magG = mag(g);
        if (magG > VSMALL)
        {
            const scalarField h(mesh.points() & (g/magG));
            const scalar H = returnReduce(max(h), maxOp<scalar>())
              - returnReduce(min(h), minOp<scalar>());
            freeFallSpeed_ = Foam::sqrt(2*magG*H);
        }
    }

    Info<< "Burst check: patches "
        << UIndirectList<word>(mesh.boundaryMesh().names(), patches_)
        << ", maxLostFraction " << maxLostFraction_ << ", maxSpeedRatio "
        << maxSpeedRatio_ << " (free-fall speed " << freeFallSpeed_
        << " m/s)" << endl;
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * //

void Foam::burstCheck::check
(
    const granularSpeciesTransport& species,
    const volVectorField& U,
    const bool checkSpeed
)
{
    const Time& runTime = mesh_.time();
    const scalar dt = runTime.deltaTValue();

    forAll(patches_, k)
    {
        const label patchi = patches_[k];
        scalar out = 0;
        for (label i = 0; i < nSpecies_; ++i)
        {
            const scalarField& ap = species.alphaPhi(i).boundaryField()[patchi];
            forAll(ap, facei)
            {
                out += max(ap[facei], scalar(0));
            }
        }
        lost_[k] += returnReduce(out, sumOp<scalar>())*dt;

        if (inventory0_ > VSMALL && lost_[k] > maxLostFraction_*inventory0_)
        {
            FatalErrorInFunction
                << "Burst at time " << runTime.timeName() << ": solids were"
                << " thrown out of patch '"
                << mesh_.boundaryMesh()[patchi].name() << "', "
                << lost_[k]/inventory0_ << " of the solids at the start of"
                << " the run (maxLostFraction " << maxLostFraction_
                << " in burstCheck of system/controlDict).  The bulk flow"
                << " erupted; nothing was written for this time, the last"
                << " written time " << runState::lastWritten()
                << " stays the restart point." << nl << exit(FatalError);
        }
    }

    if (!checkSpeed || maxSpeedRatio_ <= 0)
    {
        return;
    }

    // Fastest boundary that imposes its speed: moving walls and fixed
    // inflows (not the open patches, whose speed follows the flow).  A wall
    // imposes its speed only with a fixed value (noSlip, a moving or
    // rotating wall): a slipping wall's (coulombWallFriction, slip,
    // partialSlip) is the flow's, and a runaway along it would raise its
    // own reference (measured: 6759 m/s on the Coulomb walls of the 5 mm
    // hopper at a fixed step of 0.05 s, where free fall gives 1.7 m/s)
    scalar Ub = 0;
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& pU = U.boundaryField()[patchi];
        const bool imposed =
            isA<wallPolyPatch>(pU.patch().patch())
          ? bool(isA<fixedValueFvPatchVectorField>(pU))
          : (pU.fixesValue() && !pU.assignable());
        if (imposed && !pU.coupled() && pU.size())
        {
            Ub = max(Ub, max(mag(pU)));
        }
    }
    reduce(Ub, maxOp<scalar>());

    const scalar Uref = freeFallSpeed_ + Ub;
    if (Uref <= VSMALL)
    {
        return;
    }

    const scalarField magU(mag(U.primitiveField()));
    label celli = -1;
    scalar Umax = 0;
    forAll(magU, i)
    {
        if (magU[i] > Umax)
        {
            Umax = magU[i];
            celli = i;
        }
    }

    // The fastest cell over all ranks
    const scalar gUmax = returnReduce(Umax, maxOp<scalar>());
    if (gUmax <= maxSpeedRatio_*Uref)
    {
        return;
    }

    vector where(vector::uniform(-GREAT));
    if (celli >= 0 && Umax == gUmax)
    {
        where = mesh_.C()[celli];
    }
    reduce(where, maxOp<vector>());

    FatalErrorInFunction
        << "Runaway flow at time " << runTime.timeName() << ": speed "
        << gUmax << " m/s at " << where << ", " << gUmax/Uref
        << " times the reference speed " << Uref << " m/s (free fall over"
        << " the domain's height " << freeFallSpeed_ << " m/s + fastest"
        << " wall or fixed inflow " << Ub << " m/s; maxSpeedRatio "
        << maxSpeedRatio_ << " in burstCheck of system/controlDict), a"
        << " runaway that collapses the time step (deltaT " << dt
        << " s).  Nothing was written for this time, the last written time "
        << runState::lastWritten()
        << " stays the restart point." << nl << exit(FatalError);
}


// ************************************************************************* //
