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
    forcesSedRunner

Description
    Test driver of the programmatic interface of forcesSed (as a motion
    solver uses it): reads every volScalarField and volVectorField of the
    start time, then for each sub-dictionary of system/forcesSedRunnerDict
    constructs functionObjects::forcesSed(name, mesh, dict, false), calls
    calcForcesMoment() and prints the results as lines

        RESULT <name> force <contribution|total> x y z
        RESULT <name> moment <contribution|total> x y z
        RESULT <name> volume V
        RESULT <name> centroid x y z

    Option -g '(x y z)' registers g on Time with that value (as the solvers
    do through meshObjects::gravity), overriding constant/g.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOobjectList.H"
#include "uniformDimensionedFields.H"
#include "forcesSed.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

template<class FieldType>
void readFields(const fvMesh& mesh, PtrList<FieldType>& fields)
{
    IOobjectList objects(mesh, mesh.time().timeName());
    const wordList names(objects.sortedNames(FieldType::typeName));

    fields.setSize(names.size());
    forAll(names, i)
    {
        fields.set
        (
            i,
            new FieldType
            (
                IOobject
                (
                    names[i],
                    mesh.time().timeName(),
                    mesh,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE
                ),
                mesh
            )
        );
    }
}


void printVector(const word& obj, const word& kind, const word& what,
    const vector& v)
{
    Info<< "RESULT " << obj << ' ' << kind << ' ' << what << ' '
        << v.x() << ' ' << v.y() << ' ' << v.z() << nl;
}


int main(int argc, char *argv[])
{
    argList::addOption("g", "vector", "Register g on Time with this value");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    autoPtr<uniformDimensionedVectorField> gPtr;
    if (args.found("g"))
    {
        gPtr.reset
        (
            new uniformDimensionedVectorField
            (
                IOobject
                (
                    "g",
                    runTime.constant(),
                    runTime,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                dimensionedVector("g", dimAcceleration, args.get<vector>("g"))
            )
        );
    }

    PtrList<volScalarField> scalarFields;
    PtrList<volVectorField> vectorFields;
    readFields(mesh, scalarFields);
    readFields(mesh, vectorFields);

    IOdictionary runnerDict
    (
        IOobject
        (
            "forcesSedRunnerDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    Sout.precision(17);

    typedef functionObjects::forcesSed fsType;

    for (const entry& e : runnerDict)
    {
        if (!e.isDict())
        {
            continue;
        }

        fsType fs(e.keyword(), mesh, e.dict(), false);
        fs.calcForcesMoment();

        for (label ci = 0; ci < fsType::nContributions; ++ci)
        {
            const fsType::contribution c = static_cast<fsType::contribution>(ci);
            const word& cName = fsType::contributionNames[c];
            printVector(e.keyword(), "force", cName, fs.force(c));
            printVector(e.keyword(), "moment", cName, fs.moment(c));
        }
        printVector(e.keyword(), "force", "total", fs.forceTotal());
        printVector(e.keyword(), "moment", "total", fs.momentTotal());

        Info<< "RESULT " << e.keyword() << " volume " << fs.bodyVolume() << nl;
        printVector(e.keyword(), "centroid", "body", fs.bodyCentroid());
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
