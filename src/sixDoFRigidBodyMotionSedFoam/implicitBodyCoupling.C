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

\*---------------------------------------------------------------------------*/

#include "implicitBodyCoupling.H"
#include "sixDoFRigidBodyMotionConstraint.H"
#include "pointConstraint.H"
#include "sedimentChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tensor Foam::implicitBodyCoupling::freeTranslation
(
    const dictionary& coeffs,
    const sixDoFRigidBodyMotion& motion
)
{
    // As sixDoFRigidBodyMotion::addConstraints (its tensor is private)
    pointConstraint translation;
    point centreOfRotation(motion.centreOfRotation());
    const dictionary& constraints = coeffs.subOrEmptyDict("constraints");
    for (const entry& dEntry : constraints)
    {
        if (dEntry.isDict())
        {
            autoPtr<sixDoFRigidBodyMotionConstraint> constraint
            (
                sixDoFRigidBodyMotionConstraint::New
                (
                    dEntry.keyword(),
                    dEntry.dict(),
                    motion
                )
            );
            constraint->setCentreOfRotation(centreOfRotation);
            constraint->constrainTranslation(translation);
        }
    }

    return translation.constraintTransformation();
}


void Foam::implicitBodyCoupling::read(const dictionary& coeffs)
{
    const dictionary* dictPtr = coeffs.findDict("implicitCoupling");
    active_ = dictPtr || addedMassCoefficient_ > 0;

    const dictionary& dict =
        dictPtr ? *dictPtr : dictionary::null;

    sediment::checkKnownKeys
    (
        dict,
        {"stiffness", "damping", "relaxationTime", "tolerance"}
    );

    stiffness_ =
        sediment::readNonNegative(dict, "stiffness", dimForce/dimLength, 0);
    damping_ =
        sediment::readNonNegative(dict, "damping", dimForce/dimVelocity, 0);
    relaxationTime_ =
        sediment::readPositive(dict, "relaxationTime", dimTime, GREAT);
    tolerance_ =
        sediment::readInOpenRange(dict, "tolerance", dimless, 0, 1, 1e-3);

    const dictionary& solverDict = coeffs.subDict("solver");
    const word solverType(solverDict.get<word>("type"));
    const scalar aDamp =
        coeffs.lookupOrDefault<scalar>("accelerationDamping", 1);

    if (solverType == "Newmark")
    {
        // v = v0 + aDamp dt ((1 - gamma) a0 + gamma a),
        // x = x0 + dt v0 + aDamp dt^2 ((0.5 - beta) a0 + beta a)
        const scalar gamma = solverDict.lookupOrDefault<scalar>("gamma", 0.5);
        const scalar beta =
            solverDict.lookupOrDefault<scalar>
            (
                "beta",
                0.25*sqr(gamma + 0.5)
            );
        vPerA_ = aDamp*gamma;
        vPerA0_ = aDamp*(1 - gamma);
        xPerA_ = aDamp*beta;
        xPerA0_ = aDamp*(0.5 - beta);
    }
    else if (solverType == "CrankNicolson")
    {
        // v = v0 + aDamp dt ((1 - aoc) a0 + aoc a),
        // x = x0 + dt ((1 - voc) v0 + voc v)
        const scalar aoc = solverDict.lookupOrDefault<scalar>("aoc", 0.5);
        const scalar voc = solverDict.lookupOrDefault<scalar>("voc", 0.5);
        vPerA_ = aDamp*aoc;
        vPerA0_ = aDamp*(1 - aoc);
        xPerA_ = voc*vPerA_;
        xPerA0_ = voc*vPerA0_;
    }
    else if (active_)
    {
        FatalIOErrorInFunction(coeffs)
            << "The implicit coupling of body " << bodyName_
            << " (implicitCoupling or addedMassCoefficient in "
            << coeffs.name() << ") needs an implicit body solver, not '"
            << solverType << "'" << nl
            << "    valid: solver { type Newmark; } or"
            << " solver { type CrankNicolson; }" << nl
            << exit(FatalIOError);
    }
}


void Foam::implicitBodyCoupling::checkEffectiveMass
(
    const word& what,
    const scalar value
) const
{
    if (!std::isfinite(value) || value < 0)
    {
        FatalErrorInFunction
            << "Body " << bodyName_ << ": invalid " << what << " " << value
            << " of the implicit coupling (effective mass M = A + gamma dt C"
            << " + beta dt^2 K of the medium)" << nl
            << "    valid: finite and >= 0, so that m + M > 0" << nl
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::implicitBodyCoupling::implicitBodyCoupling
(
    const word& bodyName,
    const dictionary& coeffs,
    const sixDoFRigidBodyMotion& motion,
    const scalar addedMassCoefficient,
    const dictionary& restartState
)
:
    bodyName_(bodyName),
    active_(false),
    addedMassCoefficient_(addedMassCoefficient),
    stiffness_(0),
    damping_(0),
    relaxationTime_(GREAT),
    tolerance_(1e-3),
    vPerA_(0.5),
    vPerA0_(0.5),
    xPerA_(0.25),
    xPerA0_(0.25),
    freeTranslation_(freeTranslation(coeffs, motion)),
    flowVelocity_
    (
        restartState.lookupOrDefault<vector>("couplingFlowVelocity", Zero)
    ),
    lastAcceleration_
    (
        restartState.lookupOrDefault<vector>
        (
            "couplingAcceleration",
            restartState.lookupOrDefault<vector>("a", Zero)
        )
    ),
    iteration_(0),
    residual_(0),
    previousResidual_(0),
    nNotConverged_(0)
{
    read(coeffs);

    if (active_)
    {
        Info<< "Implicit coupling of body " << bodyName_
            << ": addedMassCoefficient "
            << addedMassCoefficient_
            << ", stiffness " << stiffness_ << ", damping " << damping_
            << ", tolerance " << tolerance_ << ", free translations "
            << freeTranslation_ << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::implicitBodyCoupling::coupledForce
(
    const vector& F,
    const scalar mass,
    const scalar addedMass,
    const vector& g,
    const vector& stepStartVelocity,
    const scalar deltaT,
    const bool newTimeStep
)
{
    if (!active_)
    {
        lastAcceleration_ = F/mass;
        return F;
    }

    if (newTimeStep)
    {
        if (iteration_ > 1 && residual_ > tolerance_)
        {
            // The first one and every hundredth after it
            if (nNotConverged_++ % 100 == 0)
            {
                WarningInFunction
                    << "Body " << bodyName_ << " not converged in the last"
                    << " time step: residual " << residual_ << " > tolerance "
                    << tolerance_ << " after " << iteration_ << " outer"
                    << " correctors (" << nNotConverged_ << " such steps)"
                    << endl;
            }
        }
        iteration_ = 0;

        // Maxwell medium: the elastic part of its response follows the
        // body's velocity less its slow flow, the velocity relaxed over tau
        flowVelocity_ =
            stepStartVelocity
          + (flowVelocity_ - stepStartVelocity)*exp(-deltaT/relaxationTime_);
    }
    ++iteration_;

    // Derivatives of the end-of-step velocity and position with respect to
    // the new (a) and the step-start (a0) accelerations
    const scalar dvda = vPerA_*deltaT;
    const scalar dvda0 = vPerA0_*deltaT;
    const scalar dxda = xPerA_*sqr(deltaT);
    const scalar dxda0 = xPerA0_*sqr(deltaT);

    const scalar effectiveMass =
        addedMass + dvda*damping_ + dxda*stiffness_;
    checkEffectiveMass("effective mass", effectiveMass);

    const tensor& P = freeTranslation_;
    const vector aStar(lastAcceleration_);
    vector a(Zero);

    if (iteration_ == 1)
    {
        // The fields are those of the step-start state (x0, v0, a0 = a*):
        // m a = F - K (x(a) - x0 - vFlow dt) - C (v(a) - v0) - A (a - a*)
        a =
            P
          & (
                F
              + addedMass*aStar
              - stiffness_
               *(deltaT*(stepStartVelocity - flowVelocity_) + dxda0*aStar)
              - damping_*dvda0*aStar
            )/(mass + effectiveMass);
    }
    else
    {
        // The fields are those of the state x(a*), v(a*) of this time step
        // (the body moved in the last outer corrector): (m + M) a = F + M a*
        const vector residualForce(P & (F - mass*aStar));
        const scalar forceScale =
            mag(g) > VSMALL ? mass*mag(g) : max(mag(F), VSMALL);
        previousResidual_ = iteration_ > 2 ? residual_ : 0;
        residual_ = mag(residualForce)/forceScale;

        a = P & (aStar + residualForce/(mass + effectiveMass));

        Info<< "Implicit coupling " << bodyName_ << ": outer corrector "
            << iteration_ << ", residual " << residual_ << endl;
    }

    lastAcceleration_ = a;

    return mass*a;
}


void Foam::implicitBodyCoupling::writeState(dictionary& state) const
{
    if (active_)
    {
        state.set("couplingAcceleration", lastAcceleration_);
        state.set("couplingFlowVelocity", flowVelocity_);
    }
}


// ************************************************************************* //
