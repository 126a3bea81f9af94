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
    Foam::solutionGuard

Description
    Checks of a running overSedDyMFoam case that stop a failing run cleanly
    instead of letting it continue with NaN or crash later:

    - a solved field with a NaN, an Inf or a velocity above maxVelocity;
    - a cell of negative or zero volume after the mesh motion;
    - a rigid body whose centre of mass has left the mesh bounds, or whose
      velocity exceeds maxVelocity, or whose acceleration would reach it
      within one time step (or is not finite);
    - linear solves that reach their maximum number of iterations without
      converging during more than maxNonConvergedSteps consecutive time
      steps.

    Each failure records what happened and where (field, cell, position,
    value); the solver then writes the last good time step (the state at the
    start of the failed step, kept by lastGoodState at every step; with
    writeLastGood no nothing is kept or written and a restart starts from
    the last written time) and stops with a non-zero exit status.

    The dictionary is checked when the guard is built: an unknown keyword,
    or a value out of its range, is a FatalIOError naming the file, the
    keyword and what is valid.

    It also catches SIGTERM, SIGINT and SIGHUP (writeOnSignal): the solver
    writes the current time at the end of the step and stops, so that a
    killed run (or one whose terminal was closed) can be restarted from
    where it was.

    Under mpirun (Open MPI 4.1), a SIGTERM to mpirun stops it reading the
    ranks' output at once, sends them SIGTERM odls_base_sigkill_timeout
    seconds later and SIGKILL as long again after that (etc/bashrc sets 10 s
    through OMPI_MCA_odls_base_sigkill_timeout).  A rank blocked on a full
    output pipe would never reach the write, so in a parallel run the
    handler sends each rank's further output (stdout and stderr) to
    processor<N>/log.afterSignal.

Usage
    In system/controlDict:
    \verbatim
    solutionChecks
    {
        maxVelocity             100;    // m/s
        maxNonConvergedSteps    10;
        writeLastGood           yes;
    }
    writeOnSignal   yes;
    \endverbatim

    \table
        Property             | Description                        | Required | Default
        maxVelocity          | Velocity treated as divergence [m/s], > 0 | no | 1e3
        maxNonConvergedSteps | Consecutive steps with solves at maxIter, an integer >= 0 | no | 20
        writeLastGood        | Keep the state of each step start and write it on a failure (a copy of every written field per step) | no | yes
        writeOnSignal        | Write and stop on SIGTERM/SIGINT/SIGHUP (also a SIGTERM to mpirun) | no   | yes
    \endtable

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef solutionGuard_H
#define solutionGuard_H

#include "fvMesh.H"
#include "volFields.H"
#include "SolverPerformance.H"
#include "Switch.H"
#include "sedimentChecks.H"
#include <csignal>
#include <fcntl.h>
#include <unistd.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class solutionGuard
{
    // Private Data

        const fvMesh& mesh_;

        scalar maxVelocity_;

        label maxNonConvergedSteps_;

        //- Keep and write the last good time on a failure
        bool writeLastGood_;

        //- Consecutive time steps with a solve that hit maxIter
        label nNonConvergedSteps_;

        //- A solve of the current step hit maxIter
        bool nonConvergedThisStep_;

        //- Description of the failure ("" while all is well)
        string fault_;

        //- Signal received (0: none)
        static volatile std::sig_atomic_t signal_;

        //- Where a rank's output goes after a signal in a parallel run
        //- ("" in a serial run: the output stays where it is)
        static char outputAfterSignal_[4096];

        //- Record the signal; in a parallel run, move stdout and stderr off
        //- the pipe to mpirun, which no longer reads it (only
        //- async-signal-safe calls: open, dup2, close)
        static void recordSignal(int sig)
        {
            signal_ = sig;
            if (outputAfterSignal_[0])
            {
                const int fd =
                    ::open(outputAfterSignal_, O_WRONLY|O_CREAT|O_APPEND, 0644);
                if (fd >= 0)
                {
                    ::dup2(fd, STDOUT_FILENO);
                    ::dup2(fd, STDERR_FILENO);
                    ::close(fd);
                }
            }
        }

        //- Catch sig with recordSignal; an interrupted write is restarted
        //- (on the new descriptor after the redirection)
        static void catchSignal(int sig)
        {
            struct sigaction action;
            action.sa_handler = recordSignal;
            sigemptyset(&action.sa_mask);
            action.sa_flags = SA_RESTART;
            sigaction(sig, &action, nullptr);
        }


    // Private Member Functions

        //- Record a failure at a cell (the first one found on any processor
        //- is reported)
        void fail(const string& what, const label celli, const string& value)
        {
            OStringStream os;
            os.precision(Sout.precision());
            os  << what.c_str();
            if (celli >= 0)
            {
                os  << " in cell " << celli << " at " << mesh_.C()[celli]
                    << ": " << value.c_str();
            }
            if (Pstream::parRun())
            {
                os  << " (processor " << Pstream::myProcNo() << ")";
            }
            fault_ = os.str();
        }

        //- Make the failure known on all processors
        void syncFault()
        {
            List<string> faults(Pstream::nProcs());
            faults[Pstream::myProcNo()] = fault_;
            Pstream::gatherList(faults);
            Pstream::scatterList(faults);
            for (const string& f : faults)
            {
                if (!f.empty())
                {
                    fault_ = f;
                    return;
                }
            }
        }


public:

    // Constructors

        solutionGuard(const fvMesh& mesh, const dictionary& controlDict)
        :
            mesh_(mesh),
            maxVelocity_(1e3),
            maxNonConvergedSteps_(20),
            writeLastGood_(true),
            nNonConvergedSteps_(0),
            nonConvergedThisStep_(false)
        {
            const dictionary checks
            (
                controlDict.subOrEmptyDict("solutionChecks")
            );
            sediment::checkKnownKeys
            (
                checks,
                {"maxVelocity", "maxNonConvergedSteps", "writeLastGood"}
            );
            maxVelocity_ = sediment::readPositive(checks, "maxVelocity", 1e3);
            maxNonConvergedSteps_ =
                sediment::readCount(checks, "maxNonConvergedSteps", 0, 20);
            writeLastGood_ =
                checks.lookupOrDefault<Switch>("writeLastGood", true);

            if (controlDict.lookupOrDefault("writeOnSignal", true))
            {
                if (Pstream::parRun())
                {
                    const std::string path
                    (
                        mesh.time().path()/"log.afterSignal"
                    );
                    path.copy
                    (
                        outputAfterSignal_,
                        sizeof(outputAfterSignal_) - 1
                    );
                }
                catchSignal(SIGTERM);
                catchSignal(SIGINT);
                catchSignal(SIGHUP);
            }
        }


    // Member Functions

        //- Whether the state of each step start is kept for a failure
        bool writesLastGood() const
        {
            return writeLastGood_;
        }

        bool faulted() const
        {
            return !fault_.empty();
        }

        const string& fault() const
        {
            return fault_;
        }

        //- The signal received by any processor (0: none)
        static int signalReceived()
        {
            return returnReduce(label(signal_), maxOp<label>());
        }

        //- NaN, Inf, or (for velocities) a magnitude above maxVelocity
        template<class Type>
        bool check(const GeometricField<Type, fvPatchField, volMesh>& field)
        {
            const scalar limit =
                field.dimensions() == dimVelocity ? maxVelocity_ : GREAT;

            forAll(field, celli)
            {
                const scalar m = mag(field[celli]);
                if (!std::isfinite(m) || m > limit)
                {
                    OStringStream value;
                    value.precision(Sout.precision());
                    value << field[celli];
                    fail
                    (
                        std::isfinite(m)
                      ? "Field " + field.name() + " above maxVelocity "
                      + Foam::name(limit)
                      : "Field " + field.name() + " not finite",
                        celli,
                        value.str()
                    );
                    break;
                }
            }
            syncFault();
            return !faulted();
        }

        //- Cells with a non-positive volume after the mesh motion
        bool checkMesh()
        {
            const scalarField& V = mesh_.V();
            forAll(V, celli)
            {
                if (!(V[celli] > 0))
                {
                    fail
                    (
                        "Mesh motion made a cell volume non-positive",
                        celli,
                        "V = " + Foam::name(V[celli])
                    );
                    break;
                }
            }
            syncFault();
            return !faulted();
        }

        //- A diverged body (velocity above maxVelocity, an acceleration
        //- reaching it within one step, not finite) or a body centre
        //- outside the bounds of the mesh
        bool checkBody
        (
            const point& centre,
            const vector& velocity,
            const vector& acceleration,
            const scalar deltaT
        )
        {
            // An acceleration that would reach maxVelocity within one
            // time step is a diverged body update
            const scalar maxAcceleration = maxVelocity_/deltaT;

            OStringStream os;
            os.precision(Sout.precision());
            if (!std::isfinite(magSqr(velocity)) || mag(velocity) > maxVelocity_)
            {
                os  << "Body velocity " << velocity << " above maxVelocity "
                    << maxVelocity_ << " (or not finite): the body update"
                    << " diverged (a time step too large for its coupling"
                    << " with the medium, see implicitCoupling; or mesh"
                    << " folding of a long travel)";
            }
            else if
            (
                !std::isfinite(magSqr(acceleration))
             || mag(acceleration) > maxAcceleration
            )
            {
                os  << "Body acceleration " << acceleration << " above"
                    << " maxVelocity/deltaT " << maxAcceleration
                    << " (or not finite): the body update diverged (a time"
                    << " step too large for its coupling with the medium,"
                    << " see implicitCoupling)";
            }
            else if (!mesh_.bounds().contains(centre))
            {
                os  << "The body has left the domain: its centre "
                    << centre << " outside the mesh bounds " << mesh_.bounds();
            }
            if (!os.str().empty())
            {
                fault_ = os.str();
            }
            syncFault();
            return !faulted();
        }

        //- A fault that a body reports (e.g. the travel limit of its
        //- morphing zone); empty: none
        bool checkBodyFault(const string& bodyFault)
        {
            if (!bodyFault.empty() && fault_.empty())
            {
                fault_ = bodyFault;
            }
            syncFault();
            return !faulted();
        }

        //- Note the result of a linear solve: did it stop at maxIter
        //- (default 1000) of its solver dictionary?
        template<class Type>
        void solved(const SolverPerformance<Type>& performance)
        {
            const dictionary& solverDict =
                mesh_.solverDict(performance.fieldName());
            const label maxIter =
                solverDict.lookupOrDefault<label>("maxIter", 1000);

            for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
            {
                if (component(performance.nIterations(), d) >= maxIter)
                {
                    nonConvergedThisStep_ = true;
                }
            }
        }

        //- End of a time step: too many consecutive non-converged steps?
        bool checkConvergence(const word& timeName)
        {
            nonConvergedThisStep_ =
                returnReduce(nonConvergedThisStep_, orOp<bool>());

            nNonConvergedSteps_ =
                nonConvergedThisStep_ ? nNonConvergedSteps_ + 1 : 0;
            nonConvergedThisStep_ = false;

            if (nNonConvergedSteps_ > maxNonConvergedSteps_)
            {
                fault_ =
                    "Linear solvers did not converge (maximum iterations"
                    " reached) in " + Foam::name(nNonConvergedSteps_)
                  + " consecutive time steps, up to time " + timeName
                  + " (maxNonConvergedSteps "
                  + Foam::name(maxNonConvergedSteps_) + ")";
            }
            return !faulted();
        }
};

volatile std::sig_atomic_t solutionGuard::signal_ = 0;
char solutionGuard::outputAfterSignal_[4096] = {};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
