/*---------------------------------------------------------------------------*\
  overSedDyMFoam: two-phase sediment transport with moving rigid bodies
  on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of overSedDyMFoam.

    overSedDyMFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See the file LICENSE.

Class
    Foam::timeWriteMark

Description
    A mark that a time directory is being written: the file
    \<time\>/writeInProgress exists from before the first field of the time
    is written until the last one is, in each processor directory of its
    own.  A directory left with the mark (the run killed, or the write
    failed) is thereby recognisable, and a restart from it is refused with
    the directory named and the time to restart from.

    A write that fails, or that leaves the file system without free space,
    stops the run with a FatalError that says how much space is left (a
    full disk is reported as such); the mark stays.

    Usage, around every write of a time:
    \verbatim
        timeWriteMark mark(runTime);
        mark.complete(mark.write(runTime, now));
    \endverbatim

    No dictionary.  Used by the solver around every write of a time
    (the write interval, writeNow on a signal or at the end, the last good
    time of a failed step).

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef timeWriteMark_H
#define timeWriteMark_H

#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"
#include <sys/statvfs.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class timeWriteMark
{
    // Private Data

        const Time& runTime_;

        //- The mark of the time written
        const fileName mark_;

        //- OpenFOAM's message of a file that could not be written
        string writeError_;


    // Private Member Functions

        //- Bytes available on the file system of path (-1: unknown)
        static double bytesFree(const fileName& path)
        {
            struct statvfs fs;
            if (::statvfs(path.c_str(), &fs) != 0)
            {
                return -1;
            }
            return double(fs.f_bavail)*double(fs.f_frsize);
        }


public:

    //- Name of the mark file
    static word markName()
    {
        return "writeInProgress";
    }


    // Constructors

        //- Mark the current time directory of runTime as being written
        explicit timeWriteMark(const Time& runTime)
        :
            runTime_(runTime),
            mark_(runTime.timePath()/markName()),
            writeError_()
        {
            mkDir(runTime.timePath());
            OFstream os(mark_);
            os  << "Time " << runTime.timeName() << " is being written;"
                << " a directory that keeps this file was left incomplete"
                << nl;
        }


    // Member Functions

        //- runTime.write(), or writeNow() when now; false, instead of
        //- OpenFOAM's FatalIOError, when a file could not be written
        bool write(Time& runTime, const bool now)
        {
            const bool throwing = FatalIOError.throwExceptions();
            bool written = false;
            try
            {
                written = now ? runTime.writeNow() : runTime.write();
            }
            catch (const IOerror& err)
            {
                writeError_ = err.message();
            }
            FatalIOError.throwExceptions(throwing);
            return written;
        }

        //- Remove the mark after a write that succeeded on every
        //- processor; FatalError naming the directory and the free space
        //- otherwise
        void complete(const bool written) const
        {
            const double available = bytesFree(runTime_.timePath());
            const bool full = (available >= 0 && available < 4096);
            if (!returnReduce(written && !full, andOp<bool>()))
            {
                FatalErrorInFunction
                    << "Writing time " << runTime_.timeName() << " to "
                    << runTime_.timePath() << " failed";
                if (full)
                {
                    FatalError
                        << ": the disk is full (" << available
                        << " bytes free)";
                }
                else if (available >= 0)
                {
                    FatalError
                        << " (" << available/1e6 << " MB free)";
                }
                if (writeError_.size())
                {
                    FatalError
                        << nl << "    " << writeError_.c_str();
                }
                FatalError
                    << nl << "    The directory keeps its mark "
                    << markName() << " (incomplete); free space and restart"
                    << " from the time before it" << nl
                    << exit(FatalError);
            }
            rm(mark_);
        }


        //- FatalIOError when the start time of runTime is a directory left
        //- incomplete, naming it and the time before it
        static void checkStart(const Time& runTime)
        {
            const fileName mark(runTime.timePath()/markName());
            if (!returnReduce(isFile(mark), orOp<bool>()))
            {
                return;
            }

            word before("none");
            for (const instant& t : runTime.times())
            {
                if (t.value() < runTime.value() - 0.5*SMALL)
                {
                    before = t.name();
                }
            }

            FatalIOErrorInFunction(runTime.controlDict())
                << "The start time " << runTime.timeName() << " ("
                << runTime.timePath() << ") was left incomplete by a write"
                << " that did not finish (it has the mark " << markName()
                << ")" << nl
                << "    valid: restart from a complete time, e.g. the one"
                << " before it, " << before << " (startFrom startTime;"
                << " startTime " << before << ";), or remove "
                << runTime.timeName() << nl
                << exit(FatalIOError);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
