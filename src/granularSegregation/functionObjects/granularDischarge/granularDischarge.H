/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::granularDischarge

Description
    \brief Mass bookkeeping of a granular discharge, one row per time step.

    Columns of postProcessing/<name>/<startTime>/granularDischarge.dat:
    - time
    - mass.<species>: mass of each species in the domain [kg]
    - out.<species>.<patch>: cumulative mass of each species through each
      listed patch [kg], outflow positive
    - dischargedFraction: cumulative solids through the patches over the
      initial solids inventory
    - inst.<species>: mass fraction of each species in this step's outflow
      (through all listed patches; 0 when nothing leaves)
    - cum.<species>: mass fraction of each species in the cumulative outflow
    - outOther: cumulative solids mass through all other boundary patches
      [kg] (zero when every open patch is listed)
    - balanceError: (inventory + discharged + outOther - initial)/initial

    Outflow is computed from the species fluxes the solver applied in the
    step (alphaPhi.<species>), so the balance closes to round-off.  The
    initial inventory and the cumulative totals are kept in the function
    object's state (uniform/functionObjects/functionObjectProperties), so a
    restart continues the columns.

Usage
    \verbatim
    functions
    {
        discharge
        {
            type        granularDischarge;
            libs        ("libgranularSegregation.so");
            patches     (orifice);
        }
    }
    \endverbatim

    \table
        Property | Description                       | Required | Default
        type     | granularDischarge                 | yes |
        patches  | outflow patches to account        | yes |
    \endtable

SourceFiles
    granularDischarge.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_granularDischarge_H
#define functionObjects_granularDischarge_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class granularDischarge Declaration
\*---------------------------------------------------------------------------*/

class granularDischarge
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Patch indices and names
        labelList patchIDs_;
        wordList patchNames_;

        //- Initial solids inventory [kg]
        scalar initialMass_;

        //- Cumulative outflow per species and patch [kg]
        List<scalarList> cumulative_;

        //- Cumulative solids outflow through the other patches [kg]
        scalar other_;

        //- Time index last accounted
        label lastTimeIndex_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("granularDischarge");


    // Constructors

        granularDischarge
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        granularDischarge(const granularDischarge&) = delete;


    //- Destructor
    virtual ~granularDischarge() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Account the last time step and write a row
        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
