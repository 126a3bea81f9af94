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
    Foam::RASModels::twophaseMixingLength

Group
    grpRASTurbulence

Description
    sedFoam's mixing-length model of the fluid phase for a 1-D column
    along gravity (Revil-Baudard & Chauchat 2013, J. Geophys. Res. Oceans
    118, 619-634): Prandtl's eddy viscosity with a mixing length that grows
    with the height above the bottom of the column outside the dense bed,

        nu_t = l_m^2 |S|,   |S| = sqrt(2) |symm(grad U)|,
        l_m(z) = kappaLM int_0^z max(1 - min(alpha/alphaMaxLM, 1)^expoLM, 0) dz'

    integrated from the lowest face of the column to the cell centre (z
    along -g).  In clear water l_m = kappaLM z, the log law's mixing length
    for kappaLM = kappa.  k and epsilon are written as diagnostics of the
    local equilibrium (production = dissipation with nu_t = Cmu k^2/eps):
    k = nu_t |S|/sqrt(Cmu), epsilon = Cmu^(3/4) k^(3/2)/l_m.

    The model is 1-D: the mesh must be a single column of cells along
    gravity (one cell per height) and the run serial; otherwise it stops
    with a FatalError that says so.

Usage
    constant/turbulenceProperties.b:
    \verbatim
    simulationType  RAS;
    RAS
    {
        RASModel        twophaseMixingLength;
        turbulence      on;
        printCoeffs     on;
        twophaseMixingLengthCoeffs
        {
            expoLM       1.0;
            alphaMaxLM   0.55;
            kappaLM      0.225;
            Cmu          0.09;
        }
    }
    \endverbatim

    \table
        Property   | Description                                  | Required | Default
        kappaLM    | Slope of the mixing length, > 0              | no       | 0.225
        alphaMaxLM | Fraction at which l_m stops growing, > 0     | no       | 0.55
        expoLM     | Exponent of the damping in the bed, > 0      | no       | 1
        Cmu        | Coefficient of the k, epsilon diagnostics, > 0 | no     | 0.09
    \endtable

    The defaults are sedFoam's.  Field nut.b must be present; k.b and
    epsilon.b are written.

SourceFiles
    twophaseMixingLength.C

\*---------------------------------------------------------------------------*/

#ifndef twophaseMixingLength_H
#define twophaseMixingLength_H

#include "RASModel.H"
#include "eddyViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

template<class BasicTurbulenceModel>
class twophaseMixingLength
:
    public eddyViscosity<RASModel<BasicTurbulenceModel>>
{
    // Private Data

        //- Cells by height above the bottom of the column
        labelList columnOrder_;

        //- Height of each cell [m]
        scalarField cellHeight_;


    // Private Member Functions

        //- No copy construct
        twophaseMixingLength(const twophaseMixingLength&) = delete;

        //- No copy assignment
        void operator=(const twophaseMixingLength&) = delete;

        //- FatalIOError unless every coefficient lies in its range
        void checkCoeffs() const;

        //- Order the cells of the column; FatalError if it is not 1-D
        void setColumn();


protected:

    // Protected Data

        // Model coefficients

            dimensionedScalar kappaLM_;
            dimensionedScalar alphaMaxLM_;
            dimensionedScalar expoLM_;
            dimensionedScalar Cmu_;

        // Fields (diagnostics)

            volScalarField k_;
            volScalarField epsilon_;


    // Protected Member Functions

        //- nu_t from the mixing length and the shear rate
        virtual void correctNut();


public:

    typedef typename BasicTurbulenceModel::alphaField alphaField;
    typedef typename BasicTurbulenceModel::rhoField rhoField;
    typedef typename BasicTurbulenceModel::transportModel transportModel;


    //- Runtime type information
    TypeName("twophaseMixingLength");


    // Constructors

        //- Construct from components
        twophaseMixingLength
        (
            const alphaField& alpha,
            const rhoField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const transportModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~twophaseMixingLength() = default;


    // Member Functions

        //- Re-read the coefficients
        virtual bool read();

        //- Turbulent kinetic energy of the local equilibrium
        virtual tmp<volScalarField> k() const
        {
            return k_;
        }

        //- Its dissipation rate
        virtual tmp<volScalarField> epsilon() const
        {
            return epsilon_;
        }

        //- Correct nu_t (and the diagnostics) from the current velocity
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "twophaseMixingLength.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
