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

#include "inputChecks.H"
#include "functionObject.H"
#include "dlLibraryTable.H"
#include "solution.H"
#include "IOstreams.H"
#include "IFstream.H"
#include "polyMesh.H"
#include "fvMesh.H"
#include "gradScheme.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::inputChecks::range::contains(const scalar v) const
{
    if (!std::isfinite(v))
    {
        return false;
    }
    const bool aboveLo = loOpen ? (v > lo) : (v >= lo);
    const bool belowHi = hiOpen ? (v < hi) : (v <= hi);
    return aboveLo && belowHi;
}


Foam::string Foam::inputChecks::range::str() const
{
    OStringStream os;
    os.precision(6);
    os  << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
    return os.str();
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

namespace
{
    bool strict_ = false;
}


bool Foam::inputChecks::strict()
{
    return strict_;
}


void Foam::inputChecks::setStrict(const bool on)
{
    strict_ = on;
}


void Foam::inputChecks::check
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const range& r,
    const string& why
)
{
    if (!r.contains(value))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in " << dict.name() << " must be in "
            << r.str().c_str() << ", found " << value;
        if (why.size())
        {
            FatalIOError << " (" << why.c_str() << ")";
        }
        FatalIOError << nl << exit(FatalIOError);
    }
}


Foam::scalar Foam::inputChecks::get
(
    const dictionary& dict,
    const word& key,
    const range& r
)
{
    const scalar v = dict.get<scalar>(key);
    check(dict, key, v, r);
    return v;
}


Foam::scalar Foam::inputChecks::getOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const range& r
)
{
    const scalar v = dict.getOrDefault<scalar>(key, deflt);
    check(dict, key, v, r);
    return v;
}


Foam::label Foam::inputChecks::getOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
)
{
    const label v = dict.getOrDefault<label>(key, deflt);
    if (v < lo || v > hi)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in " << dict.name() << " must be an"
            << " integer in [" << lo << ", " << hi << "], found " << v << nl
            << exit(FatalIOError);
    }
    return v;
}


void Foam::inputChecks::checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const bool strict,
    const bool allowCoeffs
)
{
    wordList unknown;
    for (const entry& e : dict)
    {
        const word& k = e.keyword();
        if (k == "FoamFile" || valid.found(k) || k.startsWith("#"))
        {
            continue;
        }
        if (allowCoeffs && e.isDict() && k.endsWith("Coeffs"))
        {
            continue;
        }
        unknown.append(k);
    }

    if (unknown.empty())
    {
        return;
    }

    if (strict)
    {
        FatalIOErrorInFunction(dict)
            << "Unknown keyword" << (unknown.size() > 1 ? "s " : " ")
            << unknown << " in " << dict.name() << "; valid keywords: "
            << valid << (allowCoeffs ? " and <model>Coeffs dictionaries" : "")
            << " (strictKeywords yes in constant/granularProperties)" << nl
            << exit(FatalIOError);
    }

    IOWarningInFunction(dict)
        << "Unknown keyword" << (unknown.size() > 1 ? "s " : " ") << unknown
        << " in " << dict.name() << " ignored; valid keywords: " << valid
        << (allowCoeffs ? " and <model>Coeffs dictionaries" : "")
        << " (strictKeywords yes makes this fatal)" << endl;
}


namespace
{

// Write controls that the Time divides by
void checkWriteControls(const Foam::dictionary& cd)
{
    using namespace Foam::inputChecks;

    const Foam::word writeControl
    (
        cd.getOrDefault<Foam::word>("writeControl", "timeStep")
    );
    if (writeControl == "timeStep")
    {
        getOrDefault(cd, "writeInterval", Foam::label(1), 1, Foam::labelMax);
    }
    else
    {
        get(cd, "writeInterval", positive(Foam::GREAT));
    }
    getOrDefault(cd, "writePrecision", Foam::label(6), 6, 30);
}

} // End anonymous namespace


void Foam::inputChecks::checkControlDictFile(const argList& args)
{
    const fileName file
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    IFstream is(file);
    if (!is.good())
    {
        return;         // the Time says it is missing
    }
    dictionary cd(is);
    cd.name() = file;

    get(cd, "deltaT", positive(GREAT));
    checkWriteControls(cd);
}


void Foam::inputChecks::checkMeshFiles(const Time& runTime)
{
    const word instance
    (
        runTime.findInstance(polyMesh::meshSubDir, "points")
    );
    const fileName dir(runTime.path()/instance/polyMesh::meshSubDir);

    wordList missing;
    for (const word& f : {"points", "faces", "owner", "neighbour", "boundary"})
    {
        if (!isFile(dir/f) && !isFile(dir/(f + ".gz")))
        {
            missing.append(f);
        }
    }
    if (missing.size())
    {
        FatalErrorInFunction
            << "The mesh in " << dir << " lacks the file"
            << (missing.size() > 1 ? "s " : " ") << missing
            << ": make the mesh again (blockMesh, snappyHexMesh, gmshToFoam)"
            << nl << exit(FatalError);
    }
}


void Foam::inputChecks::checkControlDict(const Time& runTime)
{
    const dictionary& cd = runTime.controlDict();

    const scalar deltaT = get(cd, "deltaT", positive(GREAT));

    const word stopAt(cd.getOrDefault<word>("stopAt", "endTime"));
    if (stopAt == "endTime")
    {
        const scalar endTime = cd.get<scalar>("endTime");
        const scalar t0 = runTime.startTime().value();
        check
        (
            cd, "endTime", endTime, range(t0, GREAT),
            "not before the start time " + runTime.timeName()
        );
        if (endTime < t0 + 0.5*deltaT)
        {
            IOWarningInFunction(cd)
                << "Keyword 'endTime' " << endTime << " in " << cd.name()
                << ": the run starts at its end time " << runTime.timeName()
                << ", nothing is run" << endl;
        }
    }

    checkWriteControls(cd);
    getOrDefault(cd, "purgeWrite", label(0), 0, labelMax);

    if (cd.getOrDefault<bool>("adjustTimeStep", false))
    {
        const scalar maxCo = get(cd, "maxCo", range(0, 100, true));
        getOrDefault(cd, "maxSpeciesCo", maxCo, range(0, 100, true));
        getOrDefault(cd, "maxDeltaT", GREAT, positive(GREAT));
    }
    getOrDefault(cd, "minDeltaT", 1e-10, range(0, deltaT, true));
    getOrDefault(cd, "boundsTolerance", 1e-6, range(0, 1, true));
    getOrDefault(cd, "packingTolerance", 1e-4, range(0, 1, true));
}


void Foam::inputChecks::checkSolution
(
    const dictionary& pimpleDict,
    const dictionary& solutionDict,
    const wordList& fieldNames
)
{
    getOrDefault(pimpleDict, "nOuterCorrectors", label(1), 1, 1000);
    getOrDefault(pimpleDict, "nCorrectors", label(1), 1, 1000);
    getOrDefault(pimpleDict, "nNonOrthogonalCorrectors", label(0), 0, 1000);

    if (!solutionDict.isDict("solvers"))
    {
        return;
    }
    const dictionary& solvers = solutionDict.subDict("solvers");

    for (const word& name : fieldNames)
    {
        for (const word& n : {name, word(name + "Final")})
        {
            const entry* ePtr = solvers.findEntry(n, keyType::REGEX);
            if (!ePtr || !ePtr->isDict())
            {
                continue;
            }
            const dictionary& sd = ePtr->dict();
            getOrDefault(sd, "tolerance", 1e-6, range(0, 1, true, true));
            getOrDefault(sd, "relTol", 0, range(0, 1, false, true));
            getOrDefault(sd, "maxIter", label(1000), 1, labelMax);
            getOrDefault(sd, "minIter", label(0), 0, labelMax);
        }
    }
}


void Foam::inputChecks::checkGradSchemes(const fvMesh& mesh)
{
    const dictionary& gradDict = mesh.schemesDict().subDict("gradSchemes");

    for (const entry& e : gradDict)
    {
        if (!e.isStream())
        {
            continue;
        }
        ITstream& is = const_cast<entry&>(e).stream();
        is.rewind();
        fv::gradScheme<scalar>::New(mesh, is);
        is.rewind();
        fv::gradScheme<vector>::New(mesh, is);
        is.rewind();
    }
}


void Foam::inputChecks::checkFunctionObjects(const Time& runTime)
{
    const dictionary& cd = runTime.controlDict();
    if (!cd.isDict("functions"))
    {
        return;
    }
    const dictionary& functions = cd.subDict("functions");

    for (const entry& e : functions)
    {
        if (!e.isDict())
        {
            continue;
        }
        const dictionary& fd = e.dict();
        if (!fd.getOrDefault<bool>("enabled", true))
        {
            continue;
        }
        const word type(fd.get<word>("type"));

        // Its libraries, as functionObject::New loads them
        const auto finder =
            fd.csearchCompat("libs", {{"functionObjectLibs", 1612}});
        if
        (
            finder.found()
         && !const_cast<Time&>(runTime).libs().open
            (
                fd,
                finder.ref().keyword(),
                functionObject::dictionaryConstructorTablePtr_
            )
        )
        {
            FatalIOErrorInFunction(fd)
                << "Function object '" << e.keyword() << "' in "
                << cd.name() << ": cannot load its library "
                << fd.get<fileNameList>(finder.ref().keyword())
                << " (keyword '" << finder.ref().keyword() << "')" << nl
                << exit(FatalIOError);
        }

        if (!functionObject::dictionaryConstructorTablePtr_)
        {
            FatalIOErrorInFunction(fd)
                << "Function object '" << e.keyword() << "' in "
                << cd.name() << ": no function object library is loaded"
                << " (keyword 'libs')" << nl << exit(FatalIOError);
        }

        if (!functionObject::dictionaryConstructorTablePtr_->found(type))
        {
            FatalIOErrorInLookup
            (
                fd,
                "function object '" + e.keyword() + "' of type",
                type,
                *functionObject::dictionaryConstructorTablePtr_
            ) << exit(FatalIOError);
        }
    }
}


void Foam::inputChecks::checkFunctionObjectsCreated(const Time& runTime)
{
    const dictionary& cd = runTime.controlDict();
    if (!cd.isDict("functions") || !runTime.functionObjects().status())
    {
        // none, or switched off (-noFunctionObjects)
        return;
    }

    wordList missing;
    for (const entry& e : cd.subDict("functions"))
    {
        if
        (
            e.isDict()
         && e.dict().getOrDefault<bool>("enabled", true)
         && runTime.functionObjects().findObjectID(e.keyword()) < 0
        )
        {
            missing.append(e.keyword());
        }
    }

    if (missing.size())
    {
        FatalIOErrorInFunction(cd)
            << "Function object" << (missing.size() > 1 ? "s " : " ")
            << missing << " of " << cd.name() << " could not be created (the"
            << " warning above says why); the run would go on without them."
            << "  Nothing was run." << nl << exit(FatalIOError);
    }
}


void Foam::inputChecks::checkFieldDimensions
(
    const dimensionSet& found,
    const dimensionSet& expected,
    const fileName& file
)
{
    if (found != expected)
    {
        FatalErrorInFunction
            << "Keyword 'dimensions' in " << file << ": found " << found
            << ", expected " << expected << nl << exit(FatalError);
    }
}


// ************************************************************************* //
