/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "granularDischarge.H"
#include "granularMixture.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularDischarge, 0);
    addToRunTimeSelectionTable(functionObject, granularDischarge, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::granularDischarge::writeFileHeader(Ostream& os)
{
    const granularMixture& mix =
        mesh_.lookupObject<granularMixture>("granularProperties");

    writeHeader(os, "Granular discharge: masses [kg] and outflow fractions");
    writeCommented(os, "time");
    for (const word& s : mix.names())
    {
        os << tab << "mass." << s;
    }
    for (const word& s : mix.names())
    {
        for (const word& p : patchNames_)
        {
            os << tab << "out." << s << "." << p;
        }
    }
    os << tab << "dischargedFraction";
    for (const word& s : mix.names())
    {
        os << tab << "inst." << s;
    }
    for (const word& s : mix.names())
    {
        os << tab << "cum." << s;
    }
    os << tab << "outOther" << tab << "balanceError" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::granularDischarge::granularDischarge
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    initialMass_(0),
    other_(0),
    lastTimeIndex_(-1)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::granularDischarge::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    patchNames_ = dict.get<wordList>("patches");
    patchIDs_.setSize(patchNames_.size());

    forAll(patchNames_, i)
    {
        patchIDs_[i] = mesh_.boundaryMesh().findPatchID(patchNames_[i]);

        if (patchIDs_[i] < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Keyword 'patches' in " << dict.name() << ": no patch '"
                << patchNames_[i] << "'; patches are "
                << mesh_.boundaryMesh().names() << nl << exit(FatalIOError);
        }
    }

    const granularMixture& mix =
        mesh_.lookupObject<granularMixture>("granularProperties");

    cumulative_.setSize(mix.nSpecies());
    forAll(cumulative_, i)
    {
        cumulative_[i].setSize(patchNames_.size(), Zero);
        forAll(patchNames_, j)
        {
            getProperty
            (
                "out." + mix.names()[i] + "." + patchNames_[j],
                cumulative_[i][j]
            );
        }
    }

    other_ = 0;
    getProperty("outOther", other_);

    if (!getProperty("initialMass", initialMass_))
    {
        initialMass_ = 0;
        forAll(cumulative_, i)
        {
            initialMass_ += mix.mass(i);
        }
        setProperty("initialMass", initialMass_);
    }

    lastTimeIndex_ = mesh_.time().timeIndex();

    if (writeToFile())
    {
        writeFileHeader(file());
    }

    return true;
}


bool Foam::functionObjects::granularDischarge::execute()
{
    const Time& time = mesh_.time();

    if (time.timeIndex() == lastTimeIndex_)
    {
        return true;
    }
    lastTimeIndex_ = time.timeIndex();

    const granularMixture& mix =
        mesh_.lookupObject<granularMixture>("granularProperties");
    const label N = mix.nSpecies();
    const scalar deltaT = time.deltaTValue();

    scalarList inst(N, Zero);
    scalar instTotal = 0;
    scalar inventory = 0;
    scalar discharged = 0;
    scalarList masses(N, Zero);

    forAll(cumulative_, i)
    {
        const surfaceScalarField& alphaPhi =
            mesh_.lookupObject<surfaceScalarField>
            (
                "alphaPhi." + mix.names()[i]
            );

        forAll(patchIDs_, j)
        {
            const scalar dm =
                mix.rhoSpecies(i).value()*deltaT
               *gSum(alphaPhi.boundaryField()[patchIDs_[j]]);

            cumulative_[i][j] += dm;
            inst[i] += dm;
            discharged += cumulative_[i][j];

            setProperty
            (
                "out." + mix.names()[i] + "." + patchNames_[j],
                cumulative_[i][j]
            );
        }

        forAll(mesh_.boundary(), patchi)
        {
            if (!patchIDs_.found(patchi) && !mesh_.boundary()[patchi].coupled())
            {
                other_ +=
                    mix.rhoSpecies(i).value()*deltaT
                   *gSum(alphaPhi.boundaryField()[patchi]);
            }
        }

        instTotal += inst[i];
        masses[i] = mix.mass(i);
        inventory += masses[i];
    }

    setProperty("outOther", other_);

    if (Pstream::master() && writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);

        for (label i = 0; i < N; ++i)
        {
            os << tab << masses[i];
        }
        forAll(cumulative_, i)
        {
            forAll(patchIDs_, j)
            {
                os << tab << cumulative_[i][j];
            }
        }

        os << tab << discharged/max(initialMass_, VSMALL);

        for (label i = 0; i < N; ++i)
        {
            os << tab << (mag(instTotal) > VSMALL ? inst[i]/instTotal : 0);
        }
        for (label i = 0; i < N; ++i)
        {
            scalar cumi = 0;
            forAll(patchIDs_, j)
            {
                cumi += cumulative_[i][j];
            }
            os << tab << (mag(discharged) > VSMALL ? cumi/discharged : 0);
        }

        os  << tab << other_ << tab
            << (inventory + discharged + other_ - initialMass_)
              /max(initialMass_, VSMALL)
            << endl;
    }

    return true;
}


bool Foam::functionObjects::granularDischarge::write()
{
    return true;
}


// ************************************************************************* //
