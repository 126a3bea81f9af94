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
    Foam::freeLidVelocityFvPatchVectorField

Description
    Velocity of a rigid, massless lid that slides freely along the patch:
    a uniform wall velocity (no normal component), set at every evaluation
    so that the net tangential viscous force of the phase on the lid is
    zero.  With the wall traction of face i, nu_i (U_lid - U_P,i) delta_i
    |S_i| (nu the kinematic viscosity of the phase at the wall, delta the
    inverse distance to the cell centre P), the condition sum_i = 0 gives
    the weighted mean of the velocities next to the wall:

        U_lid = sum_i w_i U_P,i / sum_i w_i,    w_i = nu_i delta_i |S_i|

    minus its normal part.  Unlike a slip wall, where every face moves with
    its own cell, the lid moves as one body: a part of the layer that is
    held back (above an obstacle) holds back the whole lid.  This is the
    glued top layer of the DEM of the 2DCylinderUniformGranularFlow
    reference (validation/yade, lid 'free'; that lid is also free to move
    vertically, this one keeps its height).  The lid has no inertia: its
    velocity follows the layer at once.

Usage
    \verbatim
    top
    {
        type            freeLidVelocity;
        nu              nuFra;              // optional
        value           uniform (0.01 0 0); // initial lid velocity
    }
    \endverbatim

    Where the entries mean:
    \table
        Property | Description                                | Required | Default
        type     | freeLidVelocity                            | yes      |
        nu       | kinematic viscosity field of the wall stress | no     | nuFra
        value    | lid velocity until the viscosity exists    | yes      |
    \endtable

    Until the field named by nu is registered (the first evaluation at
    start-up) the lid keeps its value.

SourceFiles
    freeLidVelocityFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef freeLidVelocityFvPatchVectorField_H
#define freeLidVelocityFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
              Class freeLidVelocityFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class freeLidVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    // Private Data

        //- Name of the kinematic viscosity of the wall stress
        word nuName_;


public:

    //- Runtime type information
    TypeName("freeLidVelocity");


    // Constructors

        //- Construct from patch and internal field
        freeLidVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        freeLidVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        freeLidVelocityFvPatchVectorField
        (
            const freeLidVelocityFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Copy construct
        freeLidVelocityFvPatchVectorField
        (
            const freeLidVelocityFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new freeLidVelocityFvPatchVectorField(*this)
            );
        }

        //- Copy construct setting internal field reference
        freeLidVelocityFvPatchVectorField
        (
            const freeLidVelocityFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new freeLidVelocityFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Set the lid velocity from the current internal field
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
