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

#include "granularSpeciesTransport.H"
#include "fvm.H"
#include "fvc.H"
#include "fvOptions.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularSpeciesTransport, 0);
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::addMagSum(const surfaceScalarField& F, scalarField& sumPhi)
{
    const fvMesh& mesh = F.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    forAll(own, facei)
    {
        const scalar m = mag(F[facei]);
        sumPhi[own[facei]] += m;
        sumPhi[nei[facei]] += m;
    }

    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const fvsPatchScalarField& Fp = F.boundaryField()[patchi];

        forAll(fc, i)
        {
            sumPhi[fc[i]] += mag(Fp[i]);
        }
    }
}


void Foam::netOutflow(const surfaceScalarField& F, scalarField& sumF)
{
    const fvMesh& mesh = F.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& FI = F.primitiveField();

    sumF = Zero;

    forAll(own, facei)
    {
        sumF[own[facei]] += FI[facei];
        sumF[nei[facei]] -= FI[facei];
    }

    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const scalarField& Fp = F.boundaryField()[patchi];

        forAll(fc, j)
        {
            sumF[fc[j]] += Fp[j];
        }
    }
}


// * * * * * * * * * * * * * * * * Controls  * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A control out of its range: fatal error naming the keyword and the file
template<class Type>
static void badControl
(
    const dictionary& dict,
    const word& key,
    const std::string& range,
    const Type& value
)
{
    FatalIOErrorInFunction(dict)
        << "Keyword '" << key << "' in " << dict.name() << " must be "
        << range.c_str() << ", found " << value << nl << exit(FatalIOError);
}

} // End namespace Foam


Foam::granularSpeciesTransport::controls::controls
(
    const fvMesh& mesh,
    const word& fieldName,
    const scalar fMax
)
:
    nLimiterIter(3),
    cAlpha(0),
    fCompression(fMax),
    maxSubCycleCo(1),
    maxSubCycles(100),
    semiImplicit(false),
    nStages(1),
    crankNicolson(0),
    nSpeciesCorr(1),
    nDriftCorr(3),
    semiImplicitSolver(),
    limiter(mesh.solverDict(fieldName)),
    driftScheme
    (
        mesh.schemesDict().subDict("divSchemes").found("div(phiDrift,f)")
    )
{
    const dictionary& dict = mesh.solverDict(fieldName);

    nLimiterIter = dict.getOrDefault<label>("nLimiterIter", nLimiterIter);
    cAlpha = dict.getOrDefault<scalar>("cAlpha", cAlpha);
    fCompression = dict.getOrDefault<scalar>("fCompression", fCompression);
    semiImplicit = dict.getOrDefault<bool>("MULESCorr", semiImplicit);
    nDriftCorr = dict.getOrDefault<label>("nDriftCorr", nDriftCorr);
    nSpeciesCorr = dict.getOrDefault<label>("nSpeciesCorr", nSpeciesCorr);
    crankNicolson =
        dict.getOrDefault<scalar>("crankNicolson", crankNicolson);
    {
        const word scheme(dict.getOrDefault<word>("timeScheme", "Euler"));
        if (scheme != "Euler" && scheme != "SSPRK2")
        {
            badControl(dict, "timeScheme", "Euler or SSPRK2", scheme);
        }
        if (scheme == "SSPRK2")
        {
            nStages = dict.getOrDefault<label>("nStages", 2);
            if (nStages < 2 || nStages > 20)
            {
                badControl(dict, "nStages", "in [2, 20] with SSPRK2", nStages);
            }
            if (semiImplicit)
            {
                badControl
                (
                    dict,
                    "timeScheme",
                    "Euler with MULESCorr yes (the semi-implicit"
                    " transport's time treatment is crankNicolson)",
                    scheme
                );
            }
        }
        else if (dict.found("nStages"))
        {
            badControl
            (
                dict, "nStages", "given with timeScheme SSPRK2 only",
                dict.get<label>("nStages")
            );
        }
    }
    maxSubCycles = dict.getOrDefault<label>("maxSubCycles", maxSubCycles);

    // Semi-implicit: bounded at any step, sub-cycled only on request
    const bool subCycleGiven = dict.found("maxSubCycleCo");
    maxSubCycleCo = dict.getOrDefault<scalar>("maxSubCycleCo", maxSubCycleCo);
    if (semiImplicit && !subCycleGiven)
    {
        maxSubCycleCo = GREAT;
    }

    if (semiImplicit)
    {
        semiImplicitSolver.set("solver", word("PBiCGStab"));
        semiImplicitSolver.set("preconditioner", word("DILU"));
        semiImplicitSolver.set
        (
            "tolerance",
            dict.getOrDefault<scalar>("tolerance", 1e-12)
        );
        semiImplicitSolver.set("relTol", scalar(0));
        semiImplicitSolver.merge(dict.subOrEmptyDict("semiImplicitSolver"));

        // A bad value: the error names the dictionary it came from
        const dictionary& sub = dict.subOrEmptyDict("semiImplicitSolver");
        const bool inSub = dict.isDict("semiImplicitSolver");

        const scalar tol = semiImplicitSolver.get<scalar>("tolerance");
        if (!(tol > 0 && tol <= 1e-6))
        {
            badControl
            (
                inSub && sub.found("tolerance") ? sub : dict,
                "tolerance",
                "in (0, 1e-6] with MULESCorr yes (the species' bounds and"
                " mass are kept to it)",
                tol
            );
        }
        const word solverType(semiImplicitSolver.get<word>("solver"));
        const auto& table = *lduMatrix::solver::asymMatrixConstructorTablePtr_;
        if (!table.found(solverType))
        {
            std::string valid;
            for (const word& w : table.sortedToc())
            {
                valid += (valid.empty() ? "" : ", ") + w;
            }
            badControl
            (
                sub,
                "solver",
                "an asymmetric matrix solver (" + valid + ")",
                solverType
            );
        }

        const scalar relTol = semiImplicitSolver.get<scalar>("relTol");
        if (relTol != 0)
        {
            badControl
            (
                sub,
                "relTol",
                "0 (a relative tolerance would leave the species unbounded)",
                relTol
            );
        }
    }

    if (!(crankNicolson >= 0 && crankNicolson <= 1))
    {
        badControl(dict, "crankNicolson", "in [0, 1]", crankNicolson);
    }
    if (nSpeciesCorr < 1)
    {
        badControl(dict, "nSpeciesCorr", ">= 1", nSpeciesCorr);
    }
    if (nDriftCorr < 0)
    {
        badControl(dict, "nDriftCorr", ">= 0", nDriftCorr);
    }
    if (nLimiterIter < 0)
    {
        badControl(dict, "nLimiterIter", ">= 0", nLimiterIter);
    }
    if (!(cAlpha >= 0 && cAlpha <= 10))
    {
        badControl(dict, "cAlpha", "in [0, 10] (interFoam uses 0-4)", cAlpha);
    }
    if (!(fCompression > 0 && fCompression <= fMax))
    {
        badControl(dict, "fCompression", "in (0, fMax = " + Foam::name(fMax) + "]", fCompression);
    }
    if (subCycleGiven && !(maxSubCycleCo > 0 && maxSubCycleCo < GREAT))
    {
        badControl(dict, "maxSubCycleCo", "> 0 and finite", maxSubCycleCo);
    }
    if (maxSubCycles < 1)
    {
        badControl(dict, "maxSubCycles", ">= 1", maxSubCycles);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularSpeciesTransport::granularSpeciesTransport
(
    granularMixture& mixture,
    const surfaceScalarField& phi
)
:
    mixture_(mixture),
    mesh_(mixture.mesh()),
    phi_(phi),
    segregation_
    (
        segregationFlux::New(mixture.subDict("segregationFlux"), mixture)
    ),
    segregationReadIndex_(mixture.readIndex()),
    controls_(mesh_, mixture.fi(0).name(), mixture.fMax()),
    air_
    (
        IOobject
        (
            "f.air",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        1 - mixture.f()
    ),
    alphaPhis_(mixture.nSpecies()),
    rhoPhi_
    (
        IOobject
        (
            "rhoPhi",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        fvc::interpolate(mixture.rho())*phi
    ),
    sumPhiMax_(mesh_.nCells(), Zero),
    subCycleWarned_(false),
    present_(mixture.nSpecies(), true)
{
    forAll(alphaPhis_, i)
    {
        alphaPhis_.set
        (
            i,
            new surfaceScalarField
            (
                IOobject
                (
                    "alphaPhi." + mixture.names()[i],
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                mesh_,
                dimensionedScalar(dimVolume/dimTime, Zero)
            )
        );
    }

    addMagSum(phi_, sumPhiMax_);

    // The diffusion step applies its matrix's face flux (fvMatrix::flux)
    forAll(mixture.fs(), i)
    {
        mesh_.setFluxRequired(mixture.fs()[i].name());
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::granularSpeciesTransport::correctAir()
{
    air_ = 1 - mixture_.f();
}


void Foam::granularSpeciesTransport::findPresent()
{
    const PtrList<volScalarField>& fs = mixture_.fs();
    fv::options& fvOptions = fv::options::New(mesh_);

    forAll(fs, i)
    {
        const volScalarField& fi = fs[i];
        bool present =
            gMax(mag(fi.primitiveField())()) > 0
         || fvOptions.appliesToField(fi.name());

        forAll(fi.boundaryField(), patchi)
        {
            const fvPatchScalarField& fp = fi.boundaryField()[patchi];
            if (fp.size() && max(mag(fp)) > 0)
            {
                present = true;
            }
        }

        present_[i] = returnReduce(present, orOp<bool>());
    }
}


Foam::tmp<Foam::scalarField>
Foam::granularSpeciesTransport::sourceRate(volScalarField& fi) const
{
    fv::options& fvOptions = fv::options::New(mesh_);

    if (!fvOptions.appliesToField(fi.name()))
    {
        return tmp<scalarField>();
    }

    // The options' matrix on the right-hand side of df/dt + ... = S:
    // S = (diag f - source)/V (fvOptions add no off-diagonal coefficients)
    tmp<fvScalarMatrix> tS(fvOptions(fi));
    const fvScalarMatrix& S = tS();

    tmp<scalarField> trate(new scalarField(-S.source()));
    if (S.hasDiag())
    {
        trate.ref() += S.diag()*fi.primitiveField();
    }
    trate.ref() /= mesh_.V();

    return trate;
}


void Foam::granularSpeciesTransport::applyFluxes
(
    const PtrList<surfaceScalarField>& F,
    const scalar deltaT
)
{
    PtrList<volScalarField>& fs = mixture_.fs();

    // The divergence of each flux summed into one work field (the sums of
    // fvc::surfaceIntegrate, no volField)
    scalarField divF(mesh_.nCells());
    const scalarField& V = mesh_.V();

    forAll(fs, i)
    {
        if (!present_[i])
        {
            continue;
        }
        volScalarField& fi = fs[i];

        netOutflow(F[i], divF);
        scalarField& fI = fi.primitiveFieldRef();
        forAll(fI, celli)
        {
            fI[celli] -= deltaT*(divF[celli]/V[celli]);
        }
        fi.correctBoundaryConditions();
        alphaPhis_[i] += F[i];
    }

    mixture_.correctDensity();
}


void Foam::granularSpeciesTransport::applySources
(
    const PtrList<scalarField>& sources,
    const scalar deltaT
)
{
    PtrList<volScalarField>& fs = mixture_.fs();
    bool any = false;

    forAll(fs, i)
    {
        if (sources.set(i))
        {
            fs[i].primitiveFieldRef() += deltaT*sources[i];
            fs[i].correctBoundaryConditions();
            any = true;
        }
    }

    if (any)
    {
        mixture_.correctDensity();
    }
}


Foam::packingLimiter::result Foam::granularSpeciesTransport::limit
(
    PtrList<surfaceScalarField>& F,
    const scalar deltaT
) const
{
    return packingLimiter::limit
    (
        mixture_.fs(),
        mixture_.f(),
        mixture_.fMax(),
        F,
        deltaT,
        present_,
        controls_.limiter
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularSpeciesTransport::CourantNumber() const
{
    const scalar deltaT = mesh_.time().deltaTValue();

    scalar Co = 0;
    forAll(sumPhiMax_, celli)
    {
        Co = max(Co, sumPhiMax_[celli]/mesh_.V()[celli]);
    }

    return 0.5*returnReduce(Co, maxOp<scalar>())*deltaT;
}


// ************************************************************************* //
