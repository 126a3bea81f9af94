// Move the mesh (the 6-DoF body reads the forces of the current fields),
// then rebuild the phase fluxes on the moved faces: absolute from the face
// velocities, optionally made conservative (correctPhiSed.H), then made
// relative to the mesh motion (Eqs. 1-2, 30).

mesh.update();

// Inverted cells or a body outside the domain stop the run
if (mesh.moving())
{
    guard.checkMesh();
}
if (bodyMotion)
{
    const sixDoFRigidBodyMotion& body = bodyMotion->motion();
    guard.checkBody
    (
        body.centreOfMass(),
        body.v(),
        body.state().a(),
        runTime.deltaTValue()
    );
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

    fvc::makeRelative(phib, Ub);
    if (sedimentPresent)
    {
        fvc::makeRelative(phia, Ua);
        phi = mixtureFlux(fvc::interpolate(alpha));
    }
    else
    {
        phia = phib;
        phi = phib;
    }

    if (checkMeshCourantNo)
    {
        #include "meshCourantNo.H"
    }
}
