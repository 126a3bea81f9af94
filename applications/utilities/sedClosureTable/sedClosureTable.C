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

Application
    sedClosureTable

Description
    Tabulates the closures of a case (constant/transportProperties,
    interfacialProperties, ppProperties, granularRheologyProperties) at a
    list of states, one state per mesh cell, exactly as overSedDyMFoam
    evaluates them.  Useful to check a parameter set before a run, and used
    by the closure tests.

Usage
    sedClosureTable [-dict system/closureStates]

    system/closureStates:
    \verbatim
    alpha   (0 0.1 0.3 0.56 0.6);  // volume fraction
    magUr   (0 0.01 0.01 0.01 0);  // |U_a - U_b| [m/s]
    magS    (0 1 10 1 0);          // shear rate sqrt(2 S:S) [1/s]
    pS      (0 0 1 10 100);        // particle pressure for mu(I) [Pa]
    \endverbatim

    \table
        Property | Description                          | Required | Default
        alpha    | Sediment volume fractions            | yes      |
        magUr    | Relative speeds                      | yes      |
        magS     | Shear rates of the particle phase    | yes      |
        pS       | Particle pressures given to mu(I)    | yes      |
    \endtable
    All four lists have one entry per cell of the mesh (a 1-D blockMesh of
    N cells does).  The table has one row per state with the columns
    alpha magUr magS pS K pff pffPrime nuEff I muI nuFra pInf.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sedimentPhase.H"
#include "interfacialDrag.H"
#include "ppModel.H"
#include "granularRheology.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

IOdictionary readConstantDict(const fvMesh& mesh, const word& name)
{
    return IOdictionary
    (
        IOobject
        (
            name,
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
}


volScalarField stateField
(
    const fvMesh& mesh,
    const dictionary& states,
    const word& name,
    const dimensionSet& dims
)
{
    const scalarList values(states.get<scalarList>(name));

    if (values.size() != mesh.nCells())
    {
        FatalIOErrorInFunction(states)
            << "List '" << name << "' has " << values.size()
            << " entries; the mesh has " << mesh.nCells() << " cells"
            << exit(FatalIOError);
    }

    volScalarField field
    (
        IOobject(name, mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dims, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    field.primitiveFieldRef() = values;
    field.correctBoundaryConditions();

    return field;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Tabulate the closures of the case at listed states"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict",
        "file",
        "States dictionary (default system/closureStates)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const IOdictionary states
    (
        IOobject
        (
            args.opt<fileName>("dict", "system/closureStates"),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const IOdictionary transportProperties
    (
        readConstantDict(mesh, "transportProperties")
    );
    const sediment::phase phasea(transportProperties, "a", true);
    const sediment::phase phaseb(transportProperties, "b", false);

    const sediment::interfacialDrag drag
    (
        readConstantDict(mesh, "interfacialProperties"),
        phasea,
        phaseb
    );
    const autoPtr<sediment::ppModel> contactPressure
    (
        sediment::ppModel::New(readConstantDict(mesh, "ppProperties"))
    );
    const sediment::granularRheology rheology
    (
        readConstantDict(mesh, "granularRheologyProperties"),
        phasea,
        phaseb
    );

    const volScalarField alpha(stateField(mesh, states, "alpha", dimless));
    const volScalarField magUr
    (
        stateField(mesh, states, "magUr", dimVelocity)
    );
    const volScalarField magS(stateField(mesh, states, "magS", inv(dimTime)));
    const volScalarField pS(stateField(mesh, states, "pS", dimPressure));

    const volScalarField K(drag.K(alpha, magUr));
    const volScalarField pff(contactPressure->pff(alpha));
    const volScalarField pffPrime(contactPressure->pffPrime(alpha));
    const volScalarField nuEff(rheology.fluidViscosity().nuEff(alpha));
    const volScalarField I(rheology.friction().I(pS, magS));
    const volScalarField muI(rheology.friction().muI(pS, magS));
    const volScalarField nuFra(rheology.friction().nuFra(pS, magS, muI));
    const volScalarField pInf(rheology.pPressure().pInf(alpha, magS));

    const List<const volScalarField*> columns
    ({
        &alpha, &magUr, &magS, &pS, &K, &pff, &pffPrime, &nuEff,
        &I, &muI, &nuFra, &pInf
    });
    const wordList columnNames
    ({
        "alpha", "magUr", "magS", "pS", "K", "pff", "pffPrime", "nuEff",
        "I", "muI", "nuFra", "pInf"
    });

    Info<< nl << "# closureTable";
    for (const word& name : columnNames)
    {
        Info<< ' ' << name;
    }
    Info<< nl;

    IOstream::defaultPrecision(17);
    Sout.precision(17);
    forAll(alpha, celli)
    {
        Sout<< "closureRow";
        for (const volScalarField* column : columns)
        {
            Sout<< ' ' << (*column)[celli];
        }
        Sout<< nl;
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
