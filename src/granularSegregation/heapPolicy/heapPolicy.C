/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "heapPolicy.H"

#include <malloc.h>
#include <climits>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::heapPolicy::apply(const Time& runTime)
{
    const bool retain =
        runTime.controlDict().getOrDefault<bool>("retainFreedMemory", true);

    if (!retain)
    {
        Info<< "Heap: glibc defaults (retainFreedMemory no)" << nl;
        return false;
    }

    // No mmap for large blocks (they come from the heap and are reused),
    // and never trim the heap top
    const bool ok =
        mallopt(M_MMAP_MAX, 0) == 1
     && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;

    if (!ok)
    {
        WarningInFunction
            << "mallopt refused the heap policy; keeping glibc's defaults"
            << " (retainFreedMemory in " << runTime.controlDict().name()
            << ")" << endl;
        return false;
    }

    Info<< "Heap: freed memory retained for reuse (retainFreedMemory yes)"
        << nl;

    return true;
}


// ************************************************************************* //
