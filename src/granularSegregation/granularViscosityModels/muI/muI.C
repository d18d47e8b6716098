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

#include "muI.H"
#include "granularMixture.H"
#include "inputChecks.H"
#include "fvcGrad.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{
    defineTypeNameAndDebug(muI, 0);
    addToRunTimeSelectionTable(granularViscosityModel, muI, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar readCoeff
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar deflt,
    const Foam::scalar lower,
    const bool strict,
    const Foam::scalar upper
)
{
    return Foam::inputChecks::getOrDefault
    (
        dict, key, deflt, Foam::inputChecks::range(lower, upper, strict)
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::granularViscosityModels::muI::muJop(const scalar I) const
{
    return (mus_*I0_ + mu2_*I + muInf_*I*I)/(I0_ + I);
}


Foam::scalar Foam::granularViscosityModels::muI::dMuJop(const scalar I) const
{
    return
        ((mu2_ + 2*muInf_*I)*(I0_ + I) - (mus_*I0_ + mu2_*I + muInf_*I*I))
       /sqr(I0_ + I);
}


void Foam::granularViscosityModels::muI::calcBarkerGray()
{
    // C1 matching of sqrt(alpha/ln(A/I)) to the law at I_1:
    //     mu'(I_1) = mu(I_1)^3/(2 alpha I_1),  ln(A/I_1) = alpha/mu(I_1)^2
    // g(I) = 2 alpha I mu'(I) - mu(I)^3 is -mu_s^3 at I = 0: take its first
    // root on a logarithmic scan, refined by bisection
    auto g = [this](const scalar I)
    {
        return 2*alpha_*I*dMuJop(I) - pow3(muJop(I));
    };

    scalar lo = 1e-12;
    scalar hi = -1;
    for (scalar I = lo; I < 1e3; I *= 1.1)
    {
        if (g(I) > 0)
        {
            hi = I;
            break;
        }
        lo = I;
    }

    if (hi < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "regularisation BarkerGray: no I_1 with a continuous slope for"
            << " alpha " << alpha_ << " in " << coeffs_.name()
            << " (alpha too small for mus, mu2, I0)" << nl
            << exit(FatalIOError);
    }

    for (label iter = 0; iter < 200; ++iter)
    {
        const scalar mid = 0.5*(lo + hi);
        (g(mid) > 0 ? hi : lo) = mid;
    }

    I1_ = 0.5*(lo + hi);
    A_ = I1_*Foam::exp(alpha_/sqr(muJop(I1_)));
}


void Foam::granularViscosityModels::muI::calc
(
    const scalarField& gammaDot,
    const scalarField& ps,
    const scalarField& d,
    const scalarField& rhos,
    scalarField& I,
    scalarField& eta
) const
{
    forAll(eta, i)
    {
        const scalar pi = ps[i];

        if (pi <= 0)
        {
            // No confinement: no granular stress
            I[i] = GREAT;
            eta[i] = 0;
            continue;
        }

        I[i] = gammaDot[i]*d[i]/Foam::sqrt(pi/rhos[i]);

        const scalar tau = mu(I[i])*pi;

        // eta = max(min(tau/gammaDot, muMax), muMin) without dividing by
        // zero
        eta[i] =
            (tau < muMax_*gammaDot[i])
          ? max(tau/gammaDot[i], muMin_)
          : muMax_;
    }
}


void Foam::granularViscosityModels::muI::updateMeans()
{
    // The species change once per time step (first outer corrector)
    const label timeIndex = mixture_.mesh().time().timeIndex();
    if (timeIndex == meansTimeIndex_)
    {
        return;
    }
    meansTimeIndex_ = timeIndex;

    // Volume-weighted means; empty cells take the unweighted means (eps
    // keeps the division finite)
    const scalar eps = 1e-9;
    const label nCells = mixture_.mesh().nCells();
    scalarField sfd(nCells, Zero);
    scalarField sfr(nCells, Zero);
    scalar dSum = 0;
    scalar rSum = 0;
    forAll(mixture_.fs(), i)
    {
        const scalarField& fi = mixture_.fi(i).primitiveField();
        sfd += fi*mixture_.d(i).value();
        sfr += fi*mixture_.rhoSpecies(i).value();
        dSum += mixture_.d(i).value();
        rSum += mixture_.rhoSpecies(i).value();
    }
    const scalarField fe(mixture_.f().primitiveField() + mixture_.nSpecies()*eps);
    dMean_ = (sfd + eps*dSum)/fe;
    rhoMean_ = (sfr + eps*rSum)/fe;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModels::muI::muI
(
    const dictionary& dict,
    const granularMixture& mixture
)
:
    granularViscosityModel(typeName, dict, mixture),
    mus_(readCoeff(coeffs_, "mus", 0.382, 0, true, 10)),
    mu2_(readCoeff(coeffs_, "mu2", 0.643, mus_, true, 10)),
    I0_(readCoeff(coeffs_, "I0", 0.279, 0, true, 100)),
    muInf_(readCoeff(coeffs_, "muInf", 0, 0, false, 10)),
    muMax_(readCoeff(coeffs_, "muMax", 100, 0, true, 1e10)),
    muMin_(readCoeff(coeffs_, "muMin", 0, 0, false, muMax_)),
    barkerGray_(false),
    alpha_(readCoeff(coeffs_, "alpha", 1.9, 0, true, 100)),
    I1_(0),
    A_(0),
    fDense_(readCoeff(coeffs_, "fDense", 0.5*mixture.fMax(), 0, true, 1)),
    pRef_(readCoeff(coeffs_, "pRef", 0, -1e9, false, 1e9)),
    pName_(coeffs_.getOrDefault<word>("p", "p")),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    I_
    (
        IOobject
        (
            "granularViscosity:I",
            mixture.mesh().time().timeName(),
            mixture.mesh(),
            IOobject::NO_READ,
            coeffs_.getOrDefault("writeFields", false)
          ? IOobject::AUTO_WRITE
          : IOobject::NO_WRITE
        ),
        mixture.mesh(),
        dimensionedScalar("zero", dimless, 0)
    ),
    mu_
    (
        IOobject
        (
            "granularViscosity:mu",
            mixture.mesh().time().timeName(),
            mixture.mesh(),
            IOobject::NO_READ,
            I_.writeOpt()
        ),
        mixture.mesh(),
        dimensionedScalar("muMax", dimDynamicViscosity, muMax_)
    ),
    dMean_(mixture.mesh().nCells(), Zero),
    rhoMean_(mixture.mesh().nCells(), Zero),
    meansTimeIndex_(-1)
{
    inputChecks::checkKeywords
    (
        coeffs_,
        wordList
        ({
            "mus", "mu2", "I0", "muInf", "muMax", "muMin", "regularisation",
            "alpha",
            "fDense", "pRef", "p", "U", "writeFields"
        }),
        inputChecks::strict()
    );

    if (fDense_ > mixture.fMax())
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'fDense' in " << coeffs_.name() << " must be <= fMax "
            << mixture.fMax() << ", found " << fDense_ << nl
            << exit(FatalIOError);
    }

    const word reg(coeffs_.getOrDefault<word>("regularisation", "none"));
    if (reg == "BarkerGray")
    {
        barkerGray_ = true;
        calcBarkerGray();
    }
    else if (reg != "none")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'regularisation' in " << coeffs_.name()
            << ": unknown value " << reg << ", expected none or BarkerGray"
            << nl << exit(FatalIOError);
    }

    Info<< "    mu(I): mu_s " << mus_ << ", mu_2 " << mu2_ << ", I_0 " << I0_
        << ", mu_inf " << muInf_ << ", cap " << muMax_ << " Pa s, floor "
        << muMin_ << " Pa s, fDense "
        << fDense_;
    if (barkerGray_)
    {
        Info<< ", Barker-Gray alpha " << alpha_ << ": I_1 " << I1_
            << ", A " << A_;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularViscosityModels::muI::mu(const scalar I) const
{
    if (barkerGray_ && I < I1_)
    {
        return (I > 0) ? Foam::sqrt(alpha_/Foam::log(A_/I)) : 0;
    }
    return muJop(I);
}


Foam::tmp<Foam::volScalarField>
Foam::granularViscosityModels::muI::muGran() const
{
    return tmp<volScalarField>::New("muGran", mu_);
}


Foam::tmp<Foam::volScalarField>
Foam::granularViscosityModels::muI::solidsWeight() const
{
    return tmp<volScalarField>::New
    (
        "solidsWeight",
        min(mixture_.f()/fDense_, scalar(1))
    );
}


void Foam::granularViscosityModels::muI::correct()
{
    const fvMesh& mesh = mixture_.mesh();

    if
    (
        !mesh.foundObject<volVectorField>(UName_)
     || !mesh.foundObject<volScalarField>(pName_)
    )
    {
        // Start-up, before U and p exist: keep the rigid initial state
        return;
    }

    const volVectorField& U = mesh.lookupObject<volVectorField>(UName_);
    const volScalarField& p = mesh.lookupObject<volScalarField>(pName_);

    const volScalarField gammaDot
    (
        "gammaDot",
        Foam::sqrt(2.0)*mag(symm(fvc::grad(U)))
    );

    const scalarField ps(max(p.primitiveField() - pRef_, scalar(0)));

    updateMeans();

    calc
    (
        gammaDot.primitiveField(),
        ps,
        dMean_,
        rhoMean_,
        I_.primitiveFieldRef(),
        mu_.primitiveFieldRef()
    );

    // Boundary values: those of the wall cells.  A face value from the
    // face pressure would vanish on a free surface at p = 0 and remove the
    // normal viscous coupling of the surface cells, which lets a spurious
    // normal velocity grow under a capped layer
    forAll(mu_.boundaryField(), patchi)
    {
        if (!mu_.boundaryField()[patchi].coupled())
        {
            mu_.boundaryFieldRef()[patchi] =
                mu_.boundaryField()[patchi].patchInternalField();
            I_.boundaryFieldRef()[patchi] =
                I_.boundaryField()[patchi].patchInternalField();
        }
    }
    mu_.correctBoundaryConditions();
    I_.correctBoundaryConditions();
}


// ************************************************************************* //
