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

#include "forcesSed.H"
#include "rigidBodyGeometry.H"
#include "volFields.H"
#include "fvcGrad.H"
#include "IOdictionary.H"
#include "processorPolyPatch.H"
#include "ListListOps.H"
#include "sedimentChecks.H"
#include "coordinateSystem.H"
#include "FlatOutput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(forcesSed, 0);
    addToRunTimeSelectionTable(functionObject, forcesSed, dictionary);
}
}


const Foam::Enum<Foam::functionObjects::forcesSed::contribution>
Foam::functionObjects::forcesSed::contributionNames
({
    { contribution::fluidPressure, "fluidPressure" },
    { contribution::particlePressure, "particlePressure" },
    { contribution::viscous, "viscous" },
    { contribution::frictional, "frictional" },
    { contribution::buoyancy, "buoyancy" },
    { contribution::gravity, "gravity" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::functionObjects::forcesSed::patchNames() const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    wordList names(patchIDs_.size());
    forAll(patchIDs_, i)
    {
        names[i] = pbm[patchIDs_[i]].name();
    }
    return names;
}


void Foam::functionObjects::forcesSed::readPatches(const dictionary& dict)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    sediment::requireEntry(dict, "patches", "the body's patches, e.g. (sphere)");
    const wordRes selection(dict.get<wordRes>("patches"));

    // Each entry must select something: a misspelt body patch would
    // otherwise silently give zero forces
    wordList unmatched;
    for (const wordRe& re : selection)
    {
        if (pbm.patchSet(wordRes(1, re), false, true).empty())
        {
            unmatched.append(re);
        }
    }

    if (unmatched.size() || selection.empty())
    {
        FatalIOErrorInFunction(dict)
            << type() << " " << name() << ": keyword 'patches' "
            << selection << " in dictionary " << dict.name() << nl
            << "    no patch matches " << unmatched << nl
            << "    valid patch names: " << pbm.names() << nl
            << "    valid patch groups: " << pbm.groupPatchIDs().sortedToc()
            << nl << exit(FatalIOError);
    }

    // Processor patches are inter-processor faces, never body faces
    labelHashSet ids(pbm.patchSet(selection, false, true));
    forAll(pbm, patchi)
    {
        if (isA<processorPolyPatch>(pbm[patchi]))
        {
            ids.erase(patchi);
        }
    }

    patchIDs_ = ids.sortedToc();
}


Foam::scalar Foam::functionObjects::forcesSed::readPhaseDensity
(
    const dictionary& dict,
    const word& key,
    const word& phase,
    const scalar deflt
) const
{
    if (dict.found(key))
    {
        return sediment::readPositive(dict, key, dimDensity);
    }

    const word tpName("transportProperties");
    IOobject io
    (
        tpName,
        time_.constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    autoPtr<IOdictionary> tpRead;
    const dictionary* tp = nullptr;
    if (mesh_.foundObject<IOdictionary>(tpName))
    {
        tp = &mesh_.lookupObject<IOdictionary>(tpName);
    }
    else if (io.typeHeaderOk<IOdictionary>(true))
    {
        tpRead.reset(new IOdictionary(io));
        tp = tpRead.get();
    }

    if (tp && tp->found(phase))
    {
        return sediment::readPositive(tp->subDict(phase), "rho", dimDensity);
    }

    if (deflt < 0)
    {
        FatalIOErrorInFunction(dict)
            << type() << " " << name() << ": no keyword '" << key << "' in "
            << dict.name() << " and no " << io.objectPath()
            << " to take " << phase << "/rho from" << nl
            << exit(FatalIOError);
    }

    return deflt;
}


void Foam::functionObjects::forcesSed::checkKeywords
(
    const dictionary& dict
) const
{
    // The keywords of the header table and of every function object's
    // controls; OpenFOAM's forces and sedFoam's keywords without a meaning
    // here are accepted and logged as ignored
    sediment::checkKeywords
    (
        dict,
        {
            "type", "libs", "patches", "CofR", "origin", "coordinateSystem",
            "coordinateRotation", "rotation", "e1", "e2", "e3", "rhoObject",
            "mass", "rhoFluid", "rhoSolid", "alpha", "p", "pS", "Ua", "Ub",
            "muEff", "muFra", "log", "writeToFile", "writePrecision",
            "writeSurfaceStress", "useUserTime", "region", "enabled",
            "timeStart", "timeEnd", "controlMode", "triggerStart",
            "triggerEnd", "executeControl", "executeInterval",
            "writeControl", "writeInterval", "outputControl",
            "outputInterval", "deltaTCoeff", "nStepsToStartTimeChange"
        },
        {
            "U", "rho", "rhoInf", "pRef", "porosity", "directForceDensity",
            "fD", "binData", "writeFields", "p_hyd", "p_rbgh", "alpha.a",
            "timeInterval"
        }
    );
}


void Foam::functionObjects::forcesSed::readRhoFluid(const dictionary& dict)
{
    rhoFluid_ = readPhaseDensity(dict, "rhoFluid", "phaseb", -1);
    rhoSolid_ = readPhaseDensity(dict, "rhoSolid", "phasea", rhoFluid_);
}


Foam::scalar Foam::functionObjects::forcesSed::mediumDensity() const
{
    if (!obr_.foundObject<volScalarField>(alphaName_))
    {
        return rhoFluid_;
    }

    const volScalarField& alpha = obr_.lookupObject<volScalarField>(alphaName_);

    scalar area = 0;
    scalar rhoArea = 0;
    for (const label patchi : patchIDs_)
    {
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        const scalarField& alphap = alpha.boundaryField()[patchi];
        area += sum(magSf);
        rhoArea +=
            sum(magSf*(alphap*rhoSolid_ + (1 - alphap)*rhoFluid_));
    }
    reduce(area, sumOp<scalar>());
    reduce(rhoArea, sumOp<scalar>());

    return area > VSMALL ? rhoArea/area : rhoFluid_;
}


void Foam::functionObjects::forcesSed::readCoordinateSystem
(
    const dictionary& dict
)
{
    const word csysName(coordinateSystem::typeName_());

    wordList given;
    for (const word& key : {word("CofR"), word("origin"), csysName})
    {
        if (dict.found(key))
        {
            given.append(key);
        }
    }

    if (given.size() != 1)
    {
        FatalIOErrorInFunction(dict)
            << type() << " " << name() << ": give one of 'CofR', 'origin'"
            << " (with coordinateRotation, rotation or e1/e2/e3) and '"
            << csysName << "' in " << dict.name() << nl
            << "    found: " << flatOutput(given) << nl
            << exit(FatalIOError);
    }

    coordSys_.clear();

    if (given[0] == "CofR")
    {
        coordSys_.origin() = dict.get<point>("CofR");
    }
    else if (given[0] == csysName)
    {
        // New() for an indirect (global) coordinate system, as forces does
        coordSys_ = coordinateSystem::New(obr_, dict, csysName);
    }
    else
    {
        coordSys_ = coordSystem::cartesian(dict);
    }

    localAxes_ = (coordSys_.R() != tensor::I);
}


Foam::FixedList<Foam::vector, Foam::functionObjects::forcesSed::nContributions>
Foam::functionObjects::forcesSed::outputValues
(
    const FixedList<vector, nContributions>& values
) const
{
    if (!localAxes_)
    {
        return values;
    }

    FixedList<vector, nContributions> local;
    forAll(values, i)
    {
        local[i] = coordSys_.localVector(values[i]);
    }
    return local;
}


template<class FieldType>
const FieldType& Foam::functionObjects::forcesSed::lookupField
(
    const word& fieldName,
    const word& keyword,
    const dimensionSet& dims
) const
{
    const FieldType* ptr = mesh_.findObject<FieldType>(fieldName);

    if (!ptr)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": cannot find the "
            << FieldType::typeName << " " << fieldName
            << " (keyword '" << keyword << "') in the registry "
            << mesh_.name() << nl
            << "    available " << FieldType::typeName << "s: "
            << mesh_.sortedNames<FieldType>() << nl
            << exit(FatalError);
    }

    if (ptr->dimensions() != dims)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": field " << fieldName
            << " (keyword '" << keyword << "') has dimensions "
            << ptr->dimensions() << ", expected " << dims << nl
            << exit(FatalError);
    }

    return *ptr;
}


const Foam::uniformDimensionedVectorField&
Foam::functionObjects::forcesSed::gravitationalAcceleration()
{
    // Registered on the mesh (e.g. by postProcess) or on Time (the solvers'
    // meshObjects::gravity); otherwise read once from constant/g
    const uniformDimensionedVectorField* gp =
        mesh_.findObject<uniformDimensionedVectorField>("g");

    if (!gp)
    {
        gp = time_.findObject<uniformDimensionedVectorField>("g");
    }

    if (gp)
    {
        gPtr_.clear();
    }
    else
    {
        if (!gPtr_.valid())
        {
            IOobject io
            (
                "g",
                time_.constant(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            );

            if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
            {
                FatalErrorInFunction
                    << type() << " " << name() << ": no registered "
                    << uniformDimensionedVectorField::typeName
                    << " g and no file " << io.objectPath() << nl
                    << exit(FatalError);
            }

            gPtr_.reset(new uniformDimensionedVectorField(io));
        }

        gp = gPtr_.get();
    }

    if (gp->dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": g has dimensions "
            << gp->dimensions() << ", expected " << dimAcceleration << nl
            << exit(FatalError);
    }

    return *gp;
}


void Foam::functionObjects::forcesSed::writeFileHeader
(
    const word& title,
    Ostream& os
) const
{
    writeHeader(os, title + " on the body (Eqs. 17-22), " + type());
    writeHeaderValue(os, "patches", patchNames());
    writeHeaderValue(os, "CofR", coordSys_.origin());
    if (localAxes_)
    {
        writeHeaderValue(os, "axes", word("local"));
        writeHeaderValue(os, "e1", coordSys_.e1());
        writeHeaderValue(os, "e2", coordSys_.e2());
        writeHeaderValue(os, "e3", coordSys_.e3());
    }
    writeHeaderValue(os, "rhoFluid", rhoFluid_);
    if (mass_ > 0)
    {
        writeHeaderValue(os, "mass", mass_);
    }
    else if (rhoObject_ > 0)
    {
        writeHeaderValue(os, "rhoObject", rhoObject_);
    }
    else
    {
        writeHeaderValue(os, "gravity", word("none (no mass/rhoObject)"));
    }

    writeCommented(os, "Time");

    const char* cmpts[] = {"_x", "_y", "_z"};

    for (const char* cmpt : cmpts)
    {
        writeTabbed(os, word("total") + cmpt);
    }

    for (label ci = 0; ci < nContributions; ++ci)
    {
        const word& cName =
            contributionNames[static_cast<contribution>(ci)];

        for (const char* cmpt : cmpts)
        {
            writeTabbed(os, cName + cmpt);
        }
    }

    os  << endl;
}


void Foam::functionObjects::forcesSed::createFiles()
{
    if (writeToFile() && Pstream::master() && !forceFilePtr_.valid())
    {
        forceFilePtr_ = createFile("force");
        writeFileHeader("Force", forceFilePtr_());

        momentFilePtr_ = createFile("moment");
        writeFileHeader("Moment", momentFilePtr_());
    }
}


void Foam::functionObjects::forcesSed::writeRow
(
    Ostream& os,
    const FixedList<vector, nContributions>& values
) const
{
    writeCurrentTime(os);

    vector total(Zero);
    for (const vector& v : values)
    {
        total += v;
    }

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        os  << tab << total[d];
    }

    for (const vector& v : values)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            os  << tab << v[d];
        }
    }

    os  << endl;
}


void Foam::functionObjects::forcesSed::logValues
(
    const word& title,
    const FixedList<vector, nContributions>& values
) const
{
    Log << "    Sum of " << title.c_str() << nl
        << "        total            : " << total(values) << nl;

    for (label ci = 0; ci < nContributions; ++ci)
    {
        const word& cName =
            contributionNames[static_cast<contribution>(ci)];

        Log << "        " << cName.c_str()
            << std::string(17 - cName.size(), ' ').c_str() << ": "
            << values[ci] << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::forcesSed::forcesSed
(
    const word& name,
    const Time& runTime,
    const dictionary& dict,
    bool log
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name),
    logDefault_(log)
{
    read(dict);
}


Foam::functionObjects::forcesSed::forcesSed
(
    const word& name,
    const objectRegistry& obr,
    const dictionary& dict,
    bool log
)
:
    fvMeshFunctionObject(name, obr, dict),
    writeFile(mesh_, name),
    logDefault_(log)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::forcesSed::addSurfaceContribution
(
    const contribution c,
    const vectorField& faceForces,
    const vectorField& arms,
    vectorField& sums
)
{
    const label ci = static_cast<label>(c);
    sums[ci] += sum(faceForces);
    sums[nSurfaceContributions + ci] += sum(arms ^ faceForces);
}


Foam::vector Foam::functionObjects::forcesSed::total
(
    const FixedList<vector, nContributions>& values
)
{
    vector sum(Zero);
    for (const vector& v : values)
    {
        sum += v;
    }
    return sum;
}


Foam::vector Foam::functionObjects::forcesSed::forceTotal() const
{
    return total(force_);
}


Foam::vector Foam::functionObjects::forcesSed::momentTotal() const
{
    return total(moment_);
}


bool Foam::functionObjects::forcesSed::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    log = dict.lookupOrDefault<bool>("log", logDefault_);
    writeSurfaceStress_ = dict.lookupOrDefault("writeSurfaceStress", false);

    checkKeywords(dict);

    // The function object's intervals (OpenFOAM's controls accept any)
    for (const word key : {"writeInterval", "executeInterval"})
    {
        if (dict.found(key))
        {
            sediment::readPositive(dict, key);
        }
    }

    readPatches(dict);

    readCoordinateSystem(dict);

    dict.readIfPresent("alpha", alphaName_);
    dict.readIfPresent("p", pName_);
    dict.readIfPresent("pS", pSName_);
    dict.readIfPresent("Ua", UaName_);
    dict.readIfPresent("Ub", UbName_);
    dict.readIfPresent("muEff", muEffName_);
    dict.readIfPresent("muFra", muFraName_);

    readRhoFluid(dict);

    // Body weight (Eq. 22): at most one of mass and rhoObject
    if (dict.found("mass") && dict.found("rhoObject"))
    {
        FatalIOErrorInFunction(dict)
            << type() << " " << name() << ": give either 'mass' or"
            << " 'rhoObject' in " << dict.name() << ", not both" << nl
            << exit(FatalIOError);
    }
    mass_ = sediment::readPositive(dict, "mass", dimMass, -1);
    rhoObject_ = sediment::readPositive(dict, "rhoObject", dimDensity, -1);

    Log << type() << " " << name() << ":" << nl
        << "    patches   : "
        << patchNames() << nl
        << "    CofR      : " << coordSys_.origin() << nl;

    if (localAxes_)
    {
        Log << "    axes      : e1 " << coordSys_.e1() << ", e2 "
            << coordSys_.e2() << ", e3 " << coordSys_.e3()
            << " (files and log in these local axes)" << nl;
    }

    Log << "    rhoFluid  : " << rhoFluid_ << ", rhoSolid : " << rhoSolid_ << nl;

    if (mass_ > 0)
    {
        Log << "    mass      : " << mass_ << nl;
    }
    else if (rhoObject_ > 0)
    {
        Log << "    rhoObject : " << rhoObject_ << nl;
    }
    else
    {
        Log << "    no mass or rhoObject: gravity contribution is zero" << nl;
    }

    Log << "    fields    : p " << pName_ << ", pS " << pSName_
        << ", Ua " << UaName_ << ", Ub " << UbName_
        << ", muEff " << muEffName_ << ", muFra " << muFraName_
        << nl << endl;

    return true;
}


void Foam::functionObjects::forcesSed::calcForcesMoment()
{
    const volScalarField& p =
        lookupField<volScalarField>(pName_, "p", dimPressure);
    const volScalarField& pS =
        lookupField<volScalarField>(pSName_, "pS", dimPressure);
    const volVectorField& Ua =
        lookupField<volVectorField>(UaName_, "Ua", dimVelocity);
    const volVectorField& Ub =
        lookupField<volVectorField>(UbName_, "Ub", dimVelocity);
    const volScalarField& muEff =
        lookupField<volScalarField>(muEffName_, "muEff", dimDynamicViscosity);
    const volScalarField& muFra =
        lookupField<volScalarField>(muFraName_, "muFra", dimDynamicViscosity);

    const vector g(gravitationalAcceleration().value());

    const surfaceVectorField::Boundary& Sfb = mesh_.Sf().boundaryField();
    const surfaceVectorField::Boundary& Cfb = mesh_.Cf().boundaryField();

    // Velocity gradients: the patch values of fvc::grad are used
    tmp<volTensorField> tgradUa(fvc::grad(Ua));
    tmp<volTensorField> tgradUb(fvc::grad(Ub));
    const volTensorField::Boundary& gradUab = tgradUa().boundaryField();
    const volTensorField::Boundary& gradUbb = tgradUb().boundaryField();

    // Surface integrals (Eqs. 17-20) of this processor: the force of
    // contribution c at index c, its moment at nSurfaceContributions + c,
    // so that one reduction sums both
    vectorField sums(2*nSurfaceContributions, Zero);

    for (const label patchi : patchIDs_)
    {
        const vectorField& Sf = Sfb[patchi];
        const vectorField& Cf = Cfb[patchi];

        const vectorField Md(Cf - coordSys_.origin());

        // Eq. 17: excess pore pressure
        const vectorField fF(Sf*p.boundaryField()[patchi]);

        // Eq. 18: particle pressure
        const vectorField fP(Sf*pS.boundaryField()[patchi]);

        // Eq. 19: fluid viscous stress tau_b = -muEff dev(twoSymm(grad(U.b)))
        const vectorField fV
        (
            Sf
          & (
              - muEff.boundaryField()[patchi]
               *dev(twoSymm(gradUbb[patchi]))
            )
        );

        // Eq. 20: frictional stress tau_a = -muFra dev(twoSymm(grad(U.a)))
        const vectorField fS
        (
            Sf
          & (
              - muFra.boundaryField()[patchi]
               *dev(twoSymm(gradUab[patchi]))
            )
        );

        addSurfaceContribution(contribution::fluidPressure, fF, Md, sums);
        addSurfaceContribution(contribution::particlePressure, fP, Md, sums);
        addSurfaceContribution(contribution::viscous, fV, Md, sums);
        addSurfaceContribution(contribution::frictional, fS, Md, sums);
    }

    reduce(sums, sumOp<vectorField>());

    for (label ci = 0; ci < nSurfaceContributions; ++ci)
    {
        force_[ci] = sums[ci];
        moment_[ci] = sums[nSurfaceContributions + ci];
    }

    // Volume and centroid of the body (divergence theorem)
    const rigidBodyGeometry body(mesh_, patchIDs_);
    V_ = body.volume();
    centroid_ = body.centroid();

    if (!closureWarned_ && !body.closed())
    {
        WarningInFunction
            << type() << " " << name() << ": the patches " << patchNames()
            << " do not enclose a body (|sum Sf|/sum|Sf| = "
            << body.openness() << ", V = " << V_ << "): volume, centroid,"
            << " buoyancy and gravity are not meaningful" << endl;

        closureWarned_ = true;
    }

    const vector Mc(centroid_ - coordSys_.origin());

    // Eq. 21: buoyancy
    const label ib = static_cast<label>(contribution::buoyancy);
    force_[ib] = -rhoFluid_*g*V_;
    moment_[ib] = Mc ^ force_[ib];

    // Eq. 22: weight
    const label ig = static_cast<label>(contribution::gravity);
    scalar mass = 0;
    if (mass_ > 0)
    {
        mass = mass_;
    }
    else if (rhoObject_ > 0)
    {
        mass = rhoObject_*V_;
    }
    force_[ig] = mass*g;
    moment_[ig] = Mc ^ force_[ig];
}


bool Foam::functionObjects::forcesSed::execute()
{
    calcForcesMoment();

    setResult("forceTotal", forceTotal());
    setResult("momentTotal", momentTotal());
    setResult("bodyVolume", V_);
    setResult("bodyCentroid", centroid_);

    return true;
}


bool Foam::functionObjects::forcesSed::write()
{
    Log << type() << " " << name() << " write:" << nl;
    logValues("forces", outputValues(force_));
    logValues("moments", outputValues(moment_));
    Log << "    body volume      : " << V_ << nl
        << "    body centroid    : " << centroid_ << nl << endl;

    if (Pstream::master() && writeToFile())
    {
        createFiles();
        writeRow(forceFilePtr_(), outputValues(force_));
        writeRow(momentFilePtr_(), outputValues(moment_));
    }

    // Collective (every processor sends its faces); writeToFile() is false
    // on the other processors
    if (writeSurfaceStress_ && time_.writeTime())
    {
        writeSurfaceStress();
    }

    return true;
}


void Foam::functionObjects::forcesSed::writeSurfaceStress()
{
    const volScalarField& p =
        lookupField<volScalarField>(pName_, "p", dimPressure);
    const volScalarField& pS =
        lookupField<volScalarField>(pSName_, "pS", dimPressure);
    const volVectorField& Ua =
        lookupField<volVectorField>(UaName_, "Ua", dimVelocity);
    const volScalarField& muFra =
        lookupField<volScalarField>(muFraName_, "muFra", dimDynamicViscosity);

    tmp<volTensorField> tgradUa(fvc::grad(Ua));

    // Rows of this processor, flattened: x y z nx ny nz pS sigmaN tauT p
    constexpr label nColumns = 10;
    DynamicList<scalar> rows;
    for (const label patchi : patchIDs_)
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        const vectorField n(-patch.nf());
        const symmTensorField tauS
        (
            muFra.boundaryField()[patchi]
           *dev(twoSymm(tgradUa().boundaryField()[patchi]))
        );

        forAll(n, facei)
        {
            const vector traction(tauS[facei] & n[facei]);
            const scalar tauNN = traction & n[facei];
            const point& c = patch.Cf()[facei];

            for
            (
                const scalar value
              : {
                    c.x(), c.y(), c.z(),
                    n[facei].x(), n[facei].y(), n[facei].z(),
                    pS.boundaryField()[patchi][facei],
                    pS.boundaryField()[patchi][facei] - tauNN,
                    mag(traction - tauNN*n[facei]),
                    p.boundaryField()[patchi][facei]
                }
            )
            {
                rows.append(value);
            }
        }
    }

    // All rows on the master, in the order of the processors
    List<scalarField> procRows(Pstream::nProcs());
    procRows[Pstream::myProcNo()].transfer(rows);
    Pstream::gatherList(procRows);
    const scalarField allRows
    (
        ListListOps::combine<scalarField>(procRows, accessOp<scalarField>())
    );

    if (Pstream::master() && writeToFile())
    {
        mkDir(baseTimeDir());
        OFstream os
        (
            baseTimeDir()/("surfaceStress_" + time_.timeName() + ".dat")
        );
        writeHeader(os, "Particle stress on the faces of " + name());
        os  << "# x y z nx ny nz pS sigmaN tauT p" << nl;
        os.precision(writePrecision_);
        forAll(allRows, i)
        {
            os  << allRows[i] << ((i + 1) % nColumns ? " " : "\n");
        }
    }
}


// ************************************************************************* //
