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
    Foam::functionObjects::forcesSed

Group
    grpForcesFunctionObjects

Description
    Force and moment on a rigid body immersed in the two-phase
    (fluid b, sediment a) mixture, split into the six contributions of the
    paper's Eqs. 17-22:

    \verbatim
        fluidPressure     f_f    = sum_f  p^f Sf                    (Eq. 17)
        particlePressure  f_p    = sum_f  p^s Sf                    (Eq. 18)
        viscous           f_nu   = sum_f  Sf & tau_b,
                          tau_b  = -muEff dev(twoSymm(grad(U.b)))   (Eq. 19)
        frictional        f_fric = sum_f  Sf & tau_a,
                          tau_a  = -muFra dev(twoSymm(grad(U.a)))   (Eq. 20)
        buoyancy          f_b    = -rho^f g V                       (Eq. 21)
        gravity           f_g    = m g                              (Eq. 22)
    \endverbatim

    and their sum F (Eq. 23).  muEff is the solver's rho_b nu^eff: the
    mixture viscosity of the fluidViscosityModel (Eq. 7) plus, with a
    turbulence model of the fluid (constant/turbulenceProperties.b), its
    eddy viscosity nu_t, so that f_nu then integrates the viscous and the
    Reynolds stress of the eddy-viscosity model, with the wall functions'
    nu_t on the body's wall faces (the normal gradient of U.b there is the
    face's snGrad).  The sums run over the faces of the selected
    patches, whose face-area vectors Sf point out of the fluid, i.e. into the
    body; the stresses are the boundary values of the cell fields
    (the gradients are the boundary values of fvc::grad).  The moments are
    taken about the centre of rotation CofR: (Cf - CofR)^f per face for the
    surface contributions, (centroid - CofR)^f for buoyancy and gravity.

    The centre of rotation is given as OpenFOAM's forces function object
    reads it (OpenFOAM's coordinateSystem): \c CofR (global axes), or
    \c origin with a \c coordinateRotation (or \c rotation) dictionary or
    \c e1/e2/e3 entries (sedFoam's form), or a \c coordinateSystem
    dictionary (its origin and rotation; also a name of
    constant/coordinateSystems).  With a rotation other than the identity
    the files and the log give the components in the local axes, as
    OpenFOAM's forces does; the programmatic results (force(), moment(),
    forceTotal(), ...) are always global.

    The body volume V and centroid follow from the patch geometry by the
    divergence theorem, restricted to the nD geometric directions of the mesh
    (relative to a reference point x0, the area-weighted patch centre):

    \verbatim
        V          = -1/nD     sum_f (Cf - x0)_g & Sf
        V x_c,i    = -1/(nD+1) sum_f (Cf - x0)_i ((Cf - x0)_g & Sf)  (+ V x0_i)
    \endverbatim

    with ()_g the geometric components.  The empty direction of a
    one-cell-deep 2-D mesh takes the patch's mean coordinate, and V is the
    volume of the slab of body inside the domain.  The patches must form a
    closed surface (in 2-D: closed in the plane) for V, the centroid, the
    buoyancy and the gravity to be meaningful; otherwise a warning is issued
    once.

    Without \c mass and \c rhoObject the gravity contribution is zero (e.g.
    when the motion solver adds the weight itself).

    Results are written to postProcessing/\<name\>/\<startTime\>:
    - force.dat   : total and the six forces, one column per component
    - moment.dat  : total and the six moments about CofR
    - surfaceStress_\<time\>.dat (with writeSurfaceStress, at the write
      times): per body face x y z, the unit normal n out of the body,
      pS, the normal particle stress sigmaN = pS - n.tau_s.n
      (compression positive), the magnitude of the tangential particle
      traction tauT and the excess pore pressure p_rbgh

    The header line of both files reads
    \verbatim
        # Time total_x total_y total_z fluidPressure_x ... gravity_z
    \endverbatim

    Fields looked up in the registry (names overridable, see below):
    \verbatim
        p_rbgh  excess pore pressure p^f                [Pa]
        pS      particle pressure p^s                   [Pa]
        U.a     sediment velocity                       [m/s]
        U.b     fluid velocity                          [m/s]
        muEff   effective fluid dynamic viscosity       [Pa s]
        muFra   frictional dynamic viscosity rho_a nu^s [Pa s]
        g       gravity (uniformDimensionedVectorField); read from constant/g
                when not registered
    \endverbatim
    A missing (or wrongly dimensioned) field is a FatalError that names the
    field and the function object.

Usage
    Example of function object specification in system/controlDict:
    \verbatim
    forcesSphere
    {
        type            forcesSed;
        libs            ("libforcesSed.so");
        writeControl    timeStep;
        writeInterval   1;
        log             yes;

        patches         (sphere);
        CofR            (0 0 0.08);
        // or sedFoam's form:
        //  origin      (0 0 0.08);
        //  coordinateRotation { type axesRotation; e1 (1 0 0); e3 (0 0 1); }
        // or:
        //  coordinateSystem
        //  {
        //      origin  (0 0 0.08);
        //      rotation { type axes; e1 (1 0 0); e3 (0 0 1); }
        //  }
        rhoObject       1120;       // or: mass 2.0e-3; (or neither)
        rhoFluid        970;        // default: phaseb/rho of
                                    // constant/transportProperties
        rhoSolid        2500;       // default: phasea/rho there

        // Optional field names
        p               p_rbgh;
        pS              pS;
        Ua              U.a;
        Ub              U.b;
        muEff           muEff;
        muFra           muFra;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property  | Description                            | Required | Default
        type      | Type name: forcesSed                   | yes      |
        libs      | Library: ("libforcesSed.so")           | yes      |
        patches   | Body patches (names, regular expressions or groups) | yes |
        CofR      | Centre of rotation (global axes)       | one of 3 |
        origin    | Centre of rotation; local axes from coordinateRotation, rotation or e1/e2/e3 | one of 3 |
        coordinateSystem | Dictionary: origin and rotation | one of 3 |
        rhoObject | Body density [kg/m3], > 0: mass = rhoObject V | no | none
        mass      | Body mass [kg], > 0 (not with rhoObject) | no     | none
        rhoFluid  | Fluid density rho^f [kg/m3], > 0       | no | phaseb/rho
        rhoSolid  | Sediment density rho^s [kg/m3], > 0 (medium density around the body) | no | phasea/rho, else rhoFluid
        alpha     | Sediment volume fraction field         | no       | alpha.a
        p         | Excess pore pressure field             | no       | p_rbgh
        pS        | Particle pressure field                | no       | pS
        Ua        | Sediment velocity field                | no       | U.a
        Ub        | Fluid velocity field                   | no       | U.b
        muEff     | Effective fluid viscosity field        | no       | muEff
        muFra     | Frictional viscosity field             | no       | muFra
        log       | Write the forces to standard output    | no       | yes
        writeToFile | Write force.dat and moment.dat       | no       | yes
        writePrecision | Precision of the output files   | no | writePrecision
        writeSurfaceStress | Per-face particle stress at write times | no | no
    \endtable

    A keyword that is neither in the table nor a function-object control
    is a FatalIOError with the nearest valid one; the keywords of
    OpenFOAM's forces and of sedFoam's forcesSed without a meaning here
    (rho, rhoInf, pRef, porosity, directForceDensity, fD, binData,
    writeFields, U, p_hyd, p_rbgh, alpha.a, and timeInterval, which
    sedFoam's cases give beside writeControl timeStep) are listed in the
    log as ignored.

    The usual function-object controls (writeControl, writeInterval > 0,
    executeControl, ...) apply: the forces are computed in execute() and
    one row per write() is appended to the files.

    From code (e.g. a motion solver), without any file output; the last
    constructor argument is the default of \c log:
    \verbatim
        typedef functionObjects::forcesSed forcesSed;
        forcesSed f("forcesSed", mesh, dict, false);
        f.calcForcesMoment();
        const vector F = f.forceTotal();
        const vector Mb = f.moment(forcesSed::contribution::buoyancy);
    \endverbatim

Note
  - \c mass and \c rhoObject together are a FatalIOError, as is more
    (or less) than one of \c CofR, \c origin and \c coordinateSystem.
  - In a 2-D case \c mass is the mass of the slab of body inside the domain.
  - A patch entry that matches no patch (nor patch group) is a FatalIOError
    listing the valid patch names.  Processor patches are never included.
  - Wedge (axisymmetric) meshes are not supported for V and the centroid.

See also
    Foam::functionObjects::forces
    Foam::functionObjects::fvMeshFunctionObject
    Foam::functionObjects::writeFile

SourceFiles
    forcesSed.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_forcesSed_H
#define functionObjects_forcesSed_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFieldsFwd.H"
#include "point.H"
#include "uniformDimensionedFields.H"
#include "OFstream.H"
#include "FixedList.H"
#include "Enum.H"
#include "cartesianCS.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                          Class forcesSed Declaration
\*---------------------------------------------------------------------------*/

class forcesSed
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    // Public Data Types

        //- The contributions of Eqs. 17-22, in output order
        enum class contribution
        {
            fluidPressure,      //!< Eq. 17, excess pore pressure p^f
            particlePressure,   //!< Eq. 18, particle pressure p^s
            viscous,            //!< Eq. 19, fluid viscous stress
            frictional,         //!< Eq. 20, granular frictional stress
            buoyancy,           //!< Eq. 21, -rho^f g V
            gravity             //!< Eq. 22, m g
        };

        //- Names of the contributions (also the column prefixes)
        static const Enum<contribution> contributionNames;

        //- Number of contributions
        static constexpr label nContributions = 6;

        //- Number of surface integrals (Eqs. 17-20), the first contributions
        static constexpr label nSurfaceContributions = 4;

        //- Sum of a value per contribution (the totals of Eq. 23)
        static vector total(const FixedList<vector, nContributions>& values);


private:

    // Private Data

        // Settings

            //- Default of the log keyword (constructor argument)
            const bool logDefault_;

            //- Body patches
            labelList patchIDs_;

            //- Centre of rotation (origin) and axes of the output
            coordSystem::cartesian coordSys_;

            //- Whether the output is in local axes (rotation not identity)
            bool localAxes_ = false;

            //- Sediment density rho^s (rho^f without a sediment phase)
            scalar rhoSolid_ = 0;

            //- Fluid density rho^f
            scalar rhoFluid_ = 0;

            //- Body mass, when given directly (-1: not given)
            scalar mass_ = -1;

            //- Body density, mass = rhoObject*V (-1: not given)
            scalar rhoObject_ = -1;

            //- Field names
            word alphaName_{"alpha.a"};
            word pName_{"p_rbgh"};
            word pSName_{"pS"};
            word UaName_{"U.a"};
            word UbName_{"U.b"};
            word muEffName_{"muEff"};
            word muFraName_{"muFra"};


        // Results of calcForcesMoment

            //- Forces per contribution
            FixedList<vector, nContributions> force_ =
                FixedList<vector, nContributions>(Zero);

            //- Moments about CofR per contribution
            FixedList<vector, nContributions> moment_ =
                FixedList<vector, nContributions>(Zero);

            //- Body volume from the patch geometry
            scalar V_ = 0;

            //- Body centroid from the patch geometry
            point centroid_ = Zero;


        //- Gravity read from constant/g when none is registered
        autoPtr<uniformDimensionedVectorField> gPtr_;

        //- Whether the open-surface warning was issued
        bool closureWarned_ = false;

        //- Write the particle stress on every body face at write times
        bool writeSurfaceStress_ = false;

        //- Output files
        autoPtr<OFstream> forceFilePtr_;
        autoPtr<OFstream> momentFilePtr_;


    // Private Member Functions

        //- Add the face forces of a surface contribution and their moments
        //- (face moment arms) to sums: the force at index c, the moment at
        //- nSurfaceContributions + c
        static void addSurfaceContribution
        (
            const contribution c,
            const vectorField& faceForces,
            const vectorField& arms,
            vectorField& sums
        );

        //- Names of the body patches
        wordList patchNames() const;

        //- Set patchIDs_ from the patches entry, FatalIOError for entries
        //- that match nothing
        void readPatches(const dictionary& dict);

        //- Set coordSys_ from CofR, origin (+ rotation) or
        //- coordinateSystem, as OpenFOAM's forces function object does
        void readCoordinateSystem(const dictionary& dict);

        //- The values in the output axes (local when localAxes_)
        FixedList<vector, nContributions> outputValues
        (
            const FixedList<vector, nContributions>& values
        ) const;

        //- FatalIOError for a keyword that is not in the table above;
        //- the keywords of OpenFOAM's forces and of sedFoam's forcesSed
        //- that have no meaning here are logged as ignored
        void checkKeywords(const dictionary& dict) const;

        //- Read rhoFluid, default phaseb/rho of transportProperties
        void readRhoFluid(const dictionary& dict);

        //- Density of a phase: keyword key of dict, else phase/rho of
        //- constant/transportProperties; deflt when neither is there and
        //- deflt >= 0, else FatalIOError
        scalar readPhaseDensity
        (
            const dictionary& dict,
            const word& key,
            const word& phase,
            const scalar deflt
        ) const;

        //- The registered field, FatalError (naming the field, the keyword
        //- and the function object) when missing or wrongly dimensioned
        template<class FieldType>
        const FieldType& lookupField
        (
            const word& fieldName,
            const word& keyword,
            const dimensionSet& dims
        ) const;

        //- Gravitational acceleration: registered g, else constant/g
        const uniformDimensionedVectorField& gravitationalAcceleration();

        //- Create the files and write their headers (master only)
        void createFiles();

        //- Write the header of one file
        void writeFileHeader(const word& title, Ostream& os) const;

        //- Write one row: time, total, the contributions
        void writeRow
        (
            Ostream& os,
            const FixedList<vector, nContributions>& values
        ) const;

        //- Write surfaceStress_<time>.dat: per body face the position,
        //- the outward normal, pS, the normal particle stress
        //- sigma_N = pS - n.tau_s.n, the tangential particle traction and
        //- the excess pore pressure (master writes, all faces gathered)
        void writeSurfaceStress();

        //- Print one set of contributions to Info
        void logValues
        (
            const word& title,
            const FixedList<vector, nContributions>& values
        ) const;

        //- No copy construct
        forcesSed(const forcesSed&) = delete;

        //- No copy assignment
        void operator=(const forcesSed&) = delete;


public:

    //- Runtime type information
    TypeName("forcesSed");


    // Constructors

        //- Construct from Time and dictionary (function-object table).
        //  log is the default of the log keyword.
        forcesSed
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict,
            bool log = true
        );

        //- Construct from objectRegistry (the mesh) and dictionary, e.g. in
        //- a motion solver.  Nothing is written unless write() is called;
        //  log is the default of the log keyword.
        forcesSed
        (
            const word& name,
            const objectRegistry& obr,
            const dictionary& dict,
            bool log = true
        );


    //- Destructor
    virtual ~forcesSed() = default;


    // Member Functions

        // Results (after calcForcesMoment)

            //- Force of one contribution
            const vector& force(contribution c) const
            {
                return force_[static_cast<label>(c)];
            }

            //- Moment about CofR of one contribution
            const vector& moment(contribution c) const
            {
                return moment_[static_cast<label>(c)];
            }

            //- Sum of the six forces (Eq. 23)
            vector forceTotal() const;

            //- Sum of the six moments
            vector momentTotal() const;

            //- Fluid density rho^f
            scalar rhoFluid() const
            {
                return rhoFluid_;
            }

            //- Density of the medium around the body: the area-weighted
            //- mean over the body faces of alpha rho^s + (1 - alpha) rho^f
            //- (rho^f without a registered alpha field)
            scalar mediumDensity() const;

            //- Body volume from the patch geometry
            scalar bodyVolume() const
            {
                return V_;
            }

            //- Body centroid from the patch geometry
            const point& bodyCentroid() const
            {
                return centroid_;
            }

            //- Centre of rotation
            const point& CofR() const
            {
                return coordSys_.origin();
            }

            //- Coordinate system of the output (origin: CofR)
            const coordSystem::cartesian& coordSys() const
            {
                return coordSys_;
            }


        // Evaluation

            //- Compute all contributions, the volume and the centroid
            //- (parallel-reduced)
            void calcForcesMoment();


        // Function object interface

            //- Read the settings
            virtual bool read(const dictionary& dict);

            //- Compute the forces and moments
            virtual bool execute();

            //- Log the forces and moments and append them to the files
            virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
