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

Description
    Check of the velocity conditions on the moving bodies, included after
    the fields are created: U.b (and U.a with sediment) on every patch of a
    body must be movingWallVelocity (no slip) or movingSlipWallVelocity
    (slip); any other condition would hold the wall still while the body
    moves.  A FatalIOError names the field file, the patch and the valid
    conditions.

\*---------------------------------------------------------------------------*/

// A moving body's walls move with it: the velocities on its patches
// take the wall velocity (no slip) or its normal part (slip)
{
    const wordList movingWallTypes
    ({
        "movingWallVelocity",
        movingSlipWallVelocityFvPatchVectorField::typeName
    });

    UPtrList<const volVectorField> velocities(sedimentPresent ? 2 : 1);
    velocities.set(0, &Ub);
    if (sedimentPresent)
    {
        velocities.set(1, &Ua);
    }

    for (const sixDoFRigidBodyMotionSedSolver& body : bodyMotions)
    {
        const labelList bodyPatches
        (
            mesh.boundaryMesh().patchSet(body.patches()).sortedToc()
        );
        for (const volVectorField& Uphase : velocities)
        {
            for (const label patchi : bodyPatches)
            {
                const word& type = Uphase.boundaryField()[patchi].type();
                if (!movingWallTypes.found(type))
                {
                    FatalIOError
                    (
                        FUNCTION_NAME, __FILE__, __LINE__,
                        Uphase.objectPath(), -1, -1
                    )
                        << "Velocity condition '" << type << "' of "
                        << Uphase.name() << " on patch '"
                        << mesh.boundaryMesh()[patchi].name()
                        << "' (boundaryField) of the moving body of"
                        << " patches " << flatOutput(body.patches())
                        << " does not move with the body" << nl
                        << "    valid: " << movingWallTypes[0]
                        << " (no slip) or " << movingWallTypes[1]
                        << " (slip)" << nl
                        << exit(FatalIOError);
                }
            }
        }
    }
}
