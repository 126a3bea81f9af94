// Material properties -------------------------------------------------------

Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

// Sediment (a) may have zero molecular viscosity, the fluid (b) may not
const sediment::phase phasea(transportProperties, "a", true);
const sediment::phase phaseb(transportProperties, "b", false);

const dimensionedScalar& rhoa = phasea.rho();
const dimensionedScalar& rhob = phaseb.rho();
const dimensionedScalar& nua = phasea.nu();
const dimensionedScalar& nub = phaseb.nu();

// Cap of the frictional viscosity and floor of alpha in divisions by alpha
const dimensionedScalar nuMax
(
    "nuMax",
    dimViscosity,
    sediment::readPositive(transportProperties, "nuMax", dimViscosity, 1e3)
);
const scalar alphaSmall
(
    sediment::readPositive(transportProperties, "alphaSmall", dimless, 1e-6)
);
// Optional numerical diffusivity of alpha [m2/s]
const dimensionedScalar alphaDiffusion
(
    "alphaDiffusion",
    dimViscosity,
    sediment::readNonNegative
    (
        transportProperties,
        "alphaDiffusion",
        dimViscosity,
        0
    )
);
sediment::checkKeywords
(
    transportProperties,
    {"phasea", "phaseb", "nuMax", "alphaSmall", "alphaDiffusion"},
    sediment::acceptedKeywords::transportProperties
);

// sedFoam's driving force and dilute-sediment clip (optional file)
const sediment::forceProperties forcing(mesh, phasea, phaseb, alphaSmall);


// Closures ------------------------------------------------------------------

IOdictionary interfacialProperties
(
    IOobject
    (
        "interfacialProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
const sediment::interfacialDrag drag(interfacialProperties, phasea, phaseb);

IOdictionary ppProperties
(
    IOobject
    (
        "ppProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
const autoPtr<sediment::ppModel> contactPressure
(
    sediment::ppModel::New(ppProperties)
);
const scalar alphaMax = contactPressure->alphaMax();

IOdictionary granularRheologyProperties
(
    IOobject
    (
        "granularRheologyProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
const sediment::granularRheology rheology
(
    granularRheologyProperties,
    phasea,
    phaseb
);
const sediment::frictionModel& friction = rheology.friction();
const sediment::pPressureModel& shearPressure = rheology.pPressure();
const sediment::fluidViscosityModel& fluidViscosity =
    rheology.fluidViscosity();


// Solved fields -------------------------------------------------------------

Info<< "Reading field alpha.a\n" << endl;
volScalarField alpha
(
    IOobject
    (
        "alpha.a",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
sediment::checkDimensions(alpha, alpha.dimensions(), dimless);
#include "checkAlpha.H"

// Is there sediment anywhere, now or through a boundary?  Without it the
// solver is a single-phase PIMPLE solver for the fluid and evaluates none
// of the particle-phase terms.
const bool sedimentPresent =
    gMax(alpha.primitiveField()) > 0
 || returnReduce
    (
        [&]()
        {
            forAll(alpha.boundaryField(), patchi)
            {
                if (max(alpha.boundaryField()[patchi]) > 0)
                {
                    return true;
                }
            }
            return false;
        }(),
        orOp<bool>()
    );

// The sediment stress (Eqs. 13-16) of the sediment momentum equation
const bool sedimentStress = friction.active() || nua.value() > 0;

#include "checkInputs.H"

volScalarField beta
(
    IOobject
    (
        "alpha.b",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    scalar(1) - alpha
);

Info<< "Reading field U.a\n" << endl;
volVectorField Ua
(
    IOobject
    (
        "U.a",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
sediment::checkDimensions(Ua, Ua.dimensions(), dimVelocity);

Info<< "Reading field U.b\n" << endl;
volVectorField Ub
(
    IOobject
    (
        "U.b",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
sediment::checkDimensions(Ub, Ub.dimensions(), dimVelocity);

Info<< "Reading field p_rbgh\n" << endl;
volScalarField p_rbgh
(
    IOobject
    (
        "p_rbgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
sediment::checkDimensions(p_rbgh, p_rbgh.dimensions(), dimPressure);

// Phase volumetric fluxes, held relative to the mesh motion between the
// pressure corrections (as the mixture flux of pimpleFoam)
surfaceScalarField phia
(
    IOobject
    (
        "phi.a",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    fvc::flux(Ua)
);

surfaceScalarField phib
(
    IOobject
    (
        "phi.b",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    fvc::flux(Ub)
);

// Mixture flux, Eq. 30 (relative to the mesh motion), set by phaseFluxes
surfaceScalarField phi
(
    IOobject
    (
        "phi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    phib
);

// The phase fluxes, the mixture flux and the fluid-only branch of each
phaseFluxes fluxes(phia, Ua, phib, Ub, phi, sedimentPresent);
fluxes.setMixture(alpha);

// Mixture velocity, Eq. 28
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    alpha*Ua + beta*Ub
);


// Gravity and the hydrostatic fluid pressure --------------------------------

#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

volScalarField p_hyd
(
    IOobject
    (
        "p_hyd",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    rhob*gh
);

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell(p_rbgh, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rbgh.name());
mesh.setFluxRequired(alpha.name());


// Closure fields ------------------------------------------------------------

// Drag coefficient K of f_a = alpha beta K (U_b - U_a)
volScalarField K
(
    IOobject("K", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero)
);

// The closure fields of a written time are read back with the sediment:
// the first body update of a step takes its force from them, and they
// belong to the last outer corrector of the step that wrote them (the
// velocities have been corrected since), so a restart cannot recompute them
// and would otherwise start with no particle pressure or stresses
const IOobject::readOption closureRead =
    sedimentPresent ? IOobject::READ_IF_PRESENT : IOobject::NO_READ;

// Contact pressure p_c^s (Eq. 9)
volScalarField pff
(
    IOobject
    (
        "pff",
        runTime.timeName(),
        mesh,
        closureRead,
        contactPressure->active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);
sediment::checkDimensions(pff, pff.dimensions(), dimPressure);

// Its derivative dp_c^s/dalpha, for the implicit flux in the alpha equation
volScalarField pffPrime
(
    IOobject("pffPrime", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);

// Shear-induced particle pressure p_s^s (Eqs. 10-12)
volScalarField pa
(
    IOobject
    (
        "pa",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        shearPressure.active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);
sediment::checkDimensions(pa, pa.dimensions(), dimPressure);

// Total particle pressure p^s = p_c^s + p_s^s (Eq. 8)
volScalarField pS
(
    IOobject
    (
        "pS",
        runTime.timeName(),
        mesh,
        closureRead,
        IOobject::AUTO_WRITE
    ),
    pff + pa,
    zeroGradientFvPatchScalarField::typeName
);
sediment::checkDimensions(pS, pS.dimensions(), dimPressure);

// Shear rate |S| = sqrt(2 S:S) of the particle phase
volScalarField magSa
(
    IOobject("magS.a", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(inv(dimTime), Zero)
);

// Friction coefficient mu(I) (Eq. 14)
volScalarField muI
(
    IOobject
    (
        "muI",
        runTime.timeName(),
        mesh,
        closureRead,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero)
);
sediment::checkDimensions(muI, muI.dimensions(), dimless);

// Frictional kinematic viscosity nu_s (Eq. 16) and rho_a nu_s
volScalarField nuFra
(
    IOobject("nuFra", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimViscosity, Zero)
);

volScalarField muFra
(
    IOobject
    (
        "muFra",
        runTime.timeName(),
        mesh,
        closureRead,
        IOobject::AUTO_WRITE
    ),
    rhoa*nuFra
);
sediment::checkDimensions(muFra, muFra.dimensions(), dimDynamicViscosity);
nuFra = muFra/rhoa;

// Effective fluid viscosity nu^eff (Eq. 7) and rho_b nu^eff
volScalarField nuEffb
(
    IOobject("nuEff.b", runTime.timeName(), mesh),
    mesh,
    nub
);

volScalarField muEff
(
    IOobject
    (
        "muEff",
        runTime.timeName(),
        mesh,
        closureRead,
        IOobject::AUTO_WRITE
    ),
    rhob*nuEffb
);
sediment::checkDimensions(muEff, muEff.dimensions(), dimDynamicViscosity);

// Turbulence of the fluid phase (constant/turbulenceProperties.b), or none
sediment::fluidTurbulence turbulence
(
    alpha, beta, Ua, Ub, phib, K, rhoa, rhob, nub, g
);
if (turbulence.active())
{
    #include "effectiveFluidViscosity.H"
}

// Diffusivity of the implicit contact-pressure flux in the alpha equation,
// set by each pressure correction for the alpha equation of the next time
// step.  It is written and read back so that a restart continues the run
// it was written by to the last digit.
surfaceScalarField alphaPpDiffusivity
(
    IOobject
    (
        "alphaPpDiffusivity",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        contactPressure->active() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimViscosity, Zero)
);

if (!sedimentPresent)
{
    Info<< "No sediment in alpha.a (interior and boundaries are 0):"
        << " solving the fluid phase only" << nl << endl;
    fluxes.followFluid();
}

// Least-squares reconstruction of cell vectors from face fluxes
fluxReconstructor reconstructFlux(mesh);

// Face forces per unit mass of the sediment: buoyancy-reduced gravity and
// the particle-pressure gradient (the callers add the pressure gradient)
const sedimentFaceForce sedimentForceFlux
(
    alpha,
    pS,
    Ua,
    rhoa,
    rhob,
    g,
    contactPressure->active() || shearPressure.active(),
    alphaSmall,
    turbulence
);

// Checks that stop a failing run cleanly (solutionGuard.H)
solutionGuard guard(mesh, runTime.controlDict());
