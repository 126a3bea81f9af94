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
    Foam::implicitBodyCoupling

Description
    Implicit coupling of a rigid body with the surrounding medium (fluid and
    dense packing) in the translational update of Eq. 23, m a = F.

    Over a time step the force F of forcesSed changes with the body's motion:
    the added mass A of the fluid, and, in a packing, the stiffness
    K = -dF/dx of its contact pressure (bulk modulus alpha dp_c/dalpha) and
    the damping C = -dF/dv of the drag, the Darcy flow and the mu(I)
    stress.  The explicit update m a = F(x0, v0) uses the force of the step
    start: with the stiffness of a packing it oscillates at sqrt(K/m) and
    diverges once K dt^2 or C dt exceed the body's mass (the ~300 Hz
    oscillation of the freed cylinder of 2DCylinderUniformGranularFlow).

    Here the force is linearised about the state that the fields were
    computed with.  The packing is elastic at short times and flows at long
    ones (a Maxwell medium): its elastic force follows the body's
    displacement relative to the slow flow of the grains around it, whose
    velocity v_f is the body velocity relaxed over the medium's relaxation
    time tau (v_f = v0 + (v_f - v0) exp(-dt/tau) at each new step), so
    that
    \f[
        F \approx F^* - K (x - x_0 - v_f \Delta t) - C (v - v_0)
                   - A (a - a^*)
    \f]
    at the first call of a time step (fields of the step start), with
    Newmark's v = v0 + aDamp dt ((1 - gamma) a0 + gamma a) and
    x = x0 + dt v0 + aDamp dt^2 ((0.5 - beta) a0 + beta a):
    \f[
        (m + M) a = F^* + A a_0 - K ((v_0 - v_f) \Delta t
                  + aDamp (0.5 - \beta) \Delta t^2 a_0)
                  - C aDamp (1 - \gamma) \Delta t a_0,
        \quad M = A + aDamp \gamma \Delta t C + aDamp \beta \Delta t^2 K,
    \f]
    and (m + M) a = F^* + M a^* at the next outer correctors when the body
    moves in each of them (PIMPLE moveMeshOuterCorrectors: F^* then belongs
    to the state x(a^*), v(a^*) of the same step).  This is the implicit
    treatment of a spring and damper in Newmark's method (Hughes 2000, The
    Finite Element Method, Sec. 9.1) applied to the medium's response, as
    the added-mass and added-damping partitioned schemes do (Banks,
    Henshaw, Schwendeman & Tang 2017, J. Comput. Phys. 343, 469-500).  A
    steady motion (a = 0, v0 = v_f) has the force balance of the fields:
    K and C act on changes of the motion only.  Without the relaxation
    (tau infinite: an elastic solid) a steady motion keeps the imbalance
    K v dt (measured: the freed cylinder's rise velocity 3-6 % low at
    dt = 2e-3 s); with tau = 0 the stiffness acts only within the step and
    the cylinder oscillates again.  Unlike a damper restraint (-c v),
    acceleration damping or relaxation (more inertia, a delayed force), the
    slow motion is not slowed.

    K, C and tau are estimates of the medium's response, given by the case:
    - K: the bulk modulus B = alpha dp_c/dalpha of the packing at the body
      (Eq. 9) times the body's length for a 2-D body, or its diameter for a
      3-D one; or m omega^2 of the oscillation of the explicit update;
    - C: the quasi-static resistance of the medium (force excess per
      velocity of a steady motion);
    - tau = C/K, the time over which the medium's elastic stress relaxes
      into flow.
    Convergence within the time step is the force residual
    |F(a*) - m a*| along the free directions relative to the body's weight
    m |g| (|F| where g = 0), logged at every outer corrector after the
    first; steps that end above the tolerance are warned about (the first
    and every hundredth).  With PIMPLE bodyCouplingControl yes (fvSolution)
    the solver ends the outer correctors of a step once the residuals of
    the last two updates are within the tolerance (converged()).  Rotations are updated as by OpenFOAM
    (explicitly).

Usage
    In sixDoFRigidBodyMotionCoeffs of constant/dynamicMeshDict, with
    accelerationRelaxation 1 and, for the outer-corrector convergence,
    PIMPLE { moveMeshOuterCorrectors yes; nOuterCorrectors 3; }:
    \verbatim
    implicitCoupling
    {
        stiffness       150;        // K [N/m]
        damping         1.65;       // C [N s/m]
        relaxationTime  0.011;      // tau [s]
        tolerance       1e-3;       // residual force / weight
    }
    \endverbatim

    \table
        Property  | Description                                      | Required | Default
        stiffness | K = -dF/dx of the medium [N/m], >= 0, finite     | no       | 0
        damping   | C = -dF/dv of the medium [N s/m], >= 0, finite   | no       | 0
        relaxationTime | tau of the medium's elastic response [s], > 0 | no    | infinite (elastic)
        tolerance | Force residual of the body relative to its weight at convergence (warnings; the end of the outer correctors with PIMPLE bodyCouplingControl yes), in (0, 1) | no | 1e-3
    \endtable
    Without the dictionary and with addedMassCoefficient 0 the update is
    OpenFOAM's explicit one, m a = F (the pure-fluid tutorials).  The
    flow velocity and the last acceleration are kept in the restart state
    (\<time\>/uniform/sixDoFRigidBodyMotionState).

    Needs the Newmark (gamma, beta) or CrankNicolson (aoc, voc) body solver:
    the symplectic solver has no implicit form.

SourceFiles
    implicitBodyCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef implicitBodyCoupling_H
#define implicitBodyCoupling_H

#include "sixDoFRigidBodyMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class implicitBodyCoupling Declaration
\*---------------------------------------------------------------------------*/

class implicitBodyCoupling
{
private:

    // Private Data

        //- Name of the body (its patches), for messages
        word bodyName_;

        //- Coupling active (dictionary given or added mass)
        bool active_;

        //- Added-mass coefficient C_a (A = C_a rho_f V)
        scalar addedMassCoefficient_;

        //- Stiffness and damping of the medium (initial estimates)
        scalar stiffness_;
        scalar damping_;

        //- Relaxation time of the medium's elastic response [s]
        scalar relaxationTime_;

        //- Residual force relative to the weight at convergence
        scalar tolerance_;

        //- Derivatives of the end-of-step velocity (per dt) and position
        //- (per dt^2) with respect to the new and the step-start
        //- accelerations, of the body solver
        scalar vPerA_;
        scalar vPerA0_;
        scalar xPerA_;
        scalar xPerA0_;

        //- Projector on the free translations
        tensor freeTranslation_;

        //- Slow velocity of the medium's flow with the body: the body
        //- velocity relaxed over relaxationTime
        vector flowVelocity_;

        //- Acceleration of the last update, with which the current fields
        //- were computed
        vector lastAcceleration_;

        //- Call within the current time step (0: none yet)
        label iteration_;

        //- Relative residual of the last call
        scalar residual_;

        //- Relative residual of the call before (0 before the third call
        //- of a time step)
        scalar previousResidual_;

        //- Time steps that ended with a residual above tolerance
        label nNotConverged_;


    // Private Member Functions

        //- The free-translation projector of the body's constraints
        static tensor freeTranslation
        (
            const dictionary& coeffs,
            const sixDoFRigidBodyMotion& motion
        );

        //- Read and check the coefficients
        void read(const dictionary& coeffs);

        //- Stop on a negative, infinite or NaN effective mass
        void checkEffectiveMass(const word& what, const scalar value) const;


public:

    // Constructors

        //- From the body coefficients, the body and its restart state
        implicitBodyCoupling
        (
            const word& bodyName,
            const dictionary& coeffs,
            const sixDoFRigidBodyMotion& motion,
            const scalar addedMassCoefficient,
            const dictionary& restartState
        );


    // Member Functions

        //- Coupling in use
        bool active() const
        {
            return active_;
        }

        //- Relative force residual of the last update that has one (the
        //- second and later updates of a time step)
        scalar residual() const
        {
            return residual_;
        }

        //- Residual at convergence
        scalar tolerance() const
        {
            return tolerance_;
        }

        //- The body has converged within the time step: the residuals of
        //- its last two updates within tolerance.  One is not enough: the
        //- residual of the sub-iterations alternates (measured on the
        //- freed cylinder: 1.4e-2, 2.9e-4, 1.1e-2), and a single small
        //- value can be a crossing
        bool converged() const
        {
            return
                active_
             && iteration_ > 2
             && residual_ <= tolerance_
             && previousResidual_ <= tolerance_;
        }

        //- The force to hand to sixDoFRigidBodyMotion::update so that the
        //- linearised Eq. 23 holds for the translation; addedMass is
        //- A = C_a rho_f V of the current fluid and body volume,
        //- stepStartVelocity v0 (used at the first call of a time step)
        vector coupledForce
        (
            const vector& F,
            const scalar mass,
            const scalar addedMass,
            const vector& g,
            const vector& stepStartVelocity,
            const scalar deltaT,
            const bool newTimeStep
        );

        //- Write the state a restart needs into the motion state
        void writeState(dictionary& state) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
