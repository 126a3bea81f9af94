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

\*---------------------------------------------------------------------------*/

#include "interfacialDrag.H"
#include "sedimentChecks.H"
#include "acceptedKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::sediment::interfacialDrag::dispersedPhase>
Foam::sediment::interfacialDrag::dispersedPhaseNames
({
    { dispersedPhase::a, "a" },
    { dispersedPhase::b, "b" },
    { dispersedPhase::blended, "blended" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// dragPhase (default a): an invalid name is reported with the keyword
Foam::sediment::interfacialDrag::dispersedPhase readDragPhase
(
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    using sediment::interfacialDrag;

    const word name(dict.lookupOrDefault<word>("dragPhase", "a"));

    if (!interfacialDrag::dispersedPhaseNames.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Invalid value '" << name << "' for keyword 'dragPhase' in "
            << dict.name() << nl
            << "    valid: one of "
            << flatOutput(interfacialDrag::dispersedPhaseNames.sortedToc())
            << nl << exit(FatalIOError);
    }

    return interfacialDrag::dispersedPhaseNames[name];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::interfacialDrag::interfacialDrag
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    dragPhase_(readDragPhase(dict))
{
    Info<< "Interfacial drag (" << dict.name() << ")" << nl
        << "    dragPhase: " << dispersedPhaseNames[dragPhase_] << endl;

    if (dragPhase_ != dispersedPhase::b)
    {
        dragModela_ = dragModel::New(dict, "dragModela", phasea, phaseb);
    }
    if (dragPhase_ != dispersedPhase::a)
    {
        dragModelb_ = dragModel::New(dict, "dragModelb", phaseb, phasea);
    }

    wordList used({"dragPhase"});
    if (dragModela_)
    {
        used.append("dragModela");
    }
    if (dragModelb_)
    {
        used.append("dragModelb");
    }
    checkKeywords(dict, used, acceptedKeywords::interfacialProperties);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::interfacialDrag::K
(
    const volScalarField& alpha,
    const volScalarField& magUr
) const
{
    switch (dragPhase_)
    {
        case dispersedPhase::a:
            return dragModela_->K(alpha, magUr);

        case dispersedPhase::b:
            return dragModelb_->K(scalar(1) - alpha, magUr);

        default:
            return
                (scalar(1) - alpha)*dragModela_->K(alpha, magUr)
              + alpha*dragModelb_->K(scalar(1) - alpha, magUr);
    }
}


// ************************************************************************* //
