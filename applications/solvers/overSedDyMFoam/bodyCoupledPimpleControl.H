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
    Foam::bodyCoupledPimpleControl

Description
    OpenFOAM's pimpleControl whose outer loop may also end on the
    convergence of the bodies' implicit coupling (implicitBodyCoupling.H).

    A body coupled implicitly with a dense packing is sub-iterated once per
    outer corrector: each corrector's body update solves the linearised
    Eq. 23 with the force of the fields of the last one, and its relative
    force residual |F(a*) - m a*| / (m |g|) measures how far the body and
    the fields still are from each other.  With bodyCouplingControl the
    outer loop stops once every implicitly coupled body has converged (the
    residuals of its last two updates within the tolerance of its
    implicitCoupling dictionary: one small value can be a crossing of the
    alternating residual, implicitBodyCoupling::converged): the corrector
    after that is the final one (OpenFOAM's residualControl does the same
    for the fields' initial residuals), and nOuterCorrectors becomes the
    maximum.  A step then costs the correctors its coupling needs: few
    while the body moves steadily, more at a release or an impact, where a
    fixed number is either too few (a time-step error of the coupling) or
    too many everywhere else.

    The residual of a body exists from its second update of a time step on,
    so the earliest end is after four correctors.  With a residualControl
    for fields as well, both must be satisfied.  Steps that end at the
    maximum unconverged are warned about by the coupling.

Usage
    In system/fvSolution:
    \verbatim
    PIMPLE
    {
        moveMeshOuterCorrectors yes;
        nOuterCorrectors    20;     // maximum
        bodyCouplingControl yes;
    }
    \endverbatim

    \table
        Property  | Description                                      | Required | Default
        bodyCouplingControl | End the outer loop when the bodies' implicit coupling has converged (on/off); needs moveMeshOuterCorrectors yes and a body with implicitCoupling or addedMassCoefficient | no | off
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef bodyCoupledPimpleControl_H
#define bodyCoupledPimpleControl_H

#include "pimpleControl.H"
#include "sixDoFRigidBodyMotionSedSolver.H"
#include "sedimentChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class bodyCoupledPimpleControl Declaration
\*---------------------------------------------------------------------------*/

class bodyCoupledPimpleControl
:
    public pimpleControl
{
    // Private Data

        //- The 6-DoF bodies of the mesh
        const UPtrList<sixDoFRigidBodyMotionSedSolver>& bodies_;

        //- End the outer loop on the bodies' convergence
        bool bodyControl_;


    // Private Member Functions

        //- Number of bodies with an implicit coupling
        label nCoupledBodies() const
        {
            label n = 0;
            for (const sixDoFRigidBodyMotionSedSolver& body : bodies_)
            {
                if (body.coupling().active())
                {
                    ++n;
                }
            }
            return n;
        }

        //- Every implicitly coupled body has converged in this time step;
        //- the largest residual relative to its tolerance in worst
        bool bodiesConverged(scalar& worst) const
        {
            bool converged = true;
            worst = 0;
            for (const sixDoFRigidBodyMotionSedSolver& body : bodies_)
            {
                const implicitBodyCoupling& coupling = body.coupling();
                if (coupling.active())
                {
                    converged = converged && coupling.converged();
                    worst =
                        max(worst, coupling.residual()/coupling.tolerance());
                }
            }
            return converged;
        }


protected:

    // Protected Member Functions

        //- Read the PIMPLE controls and check bodyCouplingControl
        virtual bool read()
        {
            pimpleControl::read();

            const dictionary pimpleDict(dict());
            bodyControl_ =
                sediment::readSwitch(pimpleDict, "bodyCouplingControl", false);

            if (!bodyControl_)
            {
                return true;
            }

            if
            (
                !pimpleDict.lookupOrDefault("moveMeshOuterCorrectors", false)
            )
            {
                FatalIOErrorInFunction(pimpleDict)
                    << "bodyCouplingControl yes in " << pimpleDict.name()
                    << " needs moveMeshOuterCorrectors yes: the bodies are"
                    << " otherwise updated in the first outer corrector"
                    << " only, and their coupling has no residual" << nl
                    << exit(FatalIOError);
            }

            if (!nCoupledBodies())
            {
                FatalIOErrorInFunction(pimpleDict)
                    << "bodyCouplingControl yes in " << pimpleDict.name()
                    << " needs a body with implicitCoupling or"
                    << " addedMassCoefficient in constant/dynamicMeshDict;"
                    << " none of the " << bodies_.size() << " bodies of"
                    << " sixDoFRigidBodyMotionSed has one" << nl
                    << exit(FatalIOError);
            }

            return true;
        }

        //- The fields' residualControl (if any) and, with
        //- bodyCouplingControl, every coupled body's convergence
        virtual bool criteriaSatisfied()
        {
            if (!bodyControl_)
            {
                return pimpleControl::criteriaSatisfied();
            }

            if (corr_ == 1 || finalIter())
            {
                return false;
            }

            const bool fieldsConverged =
                residualControl_.empty()
             || pimpleControl::criteriaSatisfied();

            scalar worst = 0;
            const bool converged = bodiesConverged(worst) && fieldsConverged;

            if (converged)
            {
                Info<< algorithmName_ << ": bodies converged after "
                    << corr_ - 1 << " outer correctors (largest residual "
                    << worst << " of the tolerance)" << endl;
            }

            return converged;
        }


public:

    // Constructors

        //- For the mesh and its bodies (kept by reference)
        bodyCoupledPimpleControl
        (
            fvMesh& mesh,
            const UPtrList<sixDoFRigidBodyMotionSedSolver>& bodies
        )
        :
            pimpleControl(mesh),
            bodies_(bodies),
            bodyControl_(false)
        {
            read();

            if (bodyControl_)
            {
                Info<< algorithmName_ << ": the outer correctors end when"
                    << " the implicit coupling of the "
                    << nCoupledBodies() << " coupled bodies has converged"
                    << " (at most " << nCorrPIMPLE() << ")" << nl << endl;
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
