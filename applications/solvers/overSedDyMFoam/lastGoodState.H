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
    Foam::lastGoodState

Description
    Copy of every written field of the mesh (volume and surface fields with
    AUTO_WRITE) at the start of a time step, so that a step that fails can
    be written as the last good time exactly as it was: the copies keep
    their patch data (the gradient of fixedFluxPressure, for example), which
    the old-time fields of OpenFOAM do not.

    Taken before each time increment; written by stopOnFault.H over the
    fields of the failed step.  No dictionary.

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef lastGoodState_H
#define lastGoodState_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class lastGoodState
{
    // Private Data

        const fvMesh& mesh_;

        PtrList<volScalarField> volScalars_;
        PtrList<volVectorField> volVectors_;
        PtrList<volSymmTensorField> volSymmTensors_;
        PtrList<surfaceScalarField> surfaceScalars_;
        PtrList<surfaceVectorField> surfaceVectors_;


    // Private Member Functions

        //- Unregistered copies of the written fields of one type, named and
        //  placed as the originals at the current time
        template<class FieldType>
        void copyAll(PtrList<FieldType>& copies) const
        {
            const wordList names(mesh_.sortedNames<FieldType>());

            copies.clear();
            copies.setSize(names.size());

            label n = 0;
            for (const word& name : names)
            {
                const FieldType& field = mesh_.lookupObject<FieldType>(name);
                if (field.writeOpt() != IOobject::AUTO_WRITE)
                {
                    continue;
                }
                copies.set
                (
                    n++,
                    new FieldType
                    (
                        IOobject
                        (
                            name,
                            mesh_.time().timeName(),
                            mesh_,
                            IOobject::NO_READ,
                            IOobject::NO_WRITE,
                            false
                        ),
                        field
                    )
                );
            }
            copies.setSize(n);
        }

        template<class FieldType>
        static void writeAll(const PtrList<FieldType>& copies)
        {
            for (const FieldType& field : copies)
            {
                field.regIOobject::write();
            }
        }


public:

    // Constructors

        explicit lastGoodState(const fvMesh& mesh)
        :
            mesh_(mesh)
        {}


    // Member Functions

        //- Take the copies (the state at the current time)
        void store()
        {
            copyAll(volScalars_);
            copyAll(volVectors_);
            copyAll(volSymmTensors_);
            copyAll(surfaceScalars_);
            copyAll(surfaceVectors_);
        }

        //- Write the copies into the time directory they were taken at
        void write() const
        {
            writeAll(volScalars_);
            writeAll(volVectors_);
            writeAll(volSymmTensors_);
            writeAll(surfaceScalars_);
            writeAll(surfaceVectors_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
