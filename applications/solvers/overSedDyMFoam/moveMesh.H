// Move the mesh (the 6-DoF body reads the forces of the current fields),
// then rebuild the phase fluxes on the moved faces: absolute from the face
// velocities, optionally made conservative (correctPhiSed.H), then made
// relative to the mesh motion (Eqs. 1-2, 30).

mesh.update();

// Inverted cells, a diverged body, a body outside the domain or beyond the
// travel limit of its morphing zone stop the run
if (mesh.moving())
{
    guard.checkMesh();
}
forAll(bodyMotions, bodyi)
{
    const sixDoFRigidBodyMotion& body = bodyMotions[bodyi].motion();
    guard.checkBody
    (
        bodyMotions[bodyi].bodyCentre(),
        body.v(),
        body.state().a(),
        runTime.deltaTValue()
    );
    guard.checkBodyFault(bodyMotions[bodyi].travelFault());
}
#include "stopOnFault.H"

if (mesh.changing())
{
    reconstructFlux.meshMoved();
    fringeInterpolation.meshMoved();

    gh = (g & mesh.C()) - ghRef;
    ghf = (g & mesh.Cf()) - ghRef;

    if (overset)
    {
        #include "setCellMask.H"
        #include "setInterpolatedCells.H"
        #include "correctPhiSedFaceMask.H"
    }
    else
    {
        phib = mesh.Sf() & Ubf();
        if (sedimentPresent)
        {
            phia = mesh.Sf() & Uaf();
        }
    }

    if (correctPhi)
    {
        #include "correctPhiSed.H"
    }

    fluxes.makeRelative();
    fluxes.setMixture(alpha);

    if (checkMeshCourantNo)
    {
        #include "meshCourantNo.H"
    }
}
