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
    Foam::schemeTerms

Description
    The terms that overSedDyMFoam takes from system/fvSchemes for the
    options of the case, and the start-up check of the sections that have
    no default scheme.

    This is the one list of the solver's terms: each term with its section,
    its name, the scheme suggested for it (that of the tutorials, e.g.
    tutorialsDyM/2DCylinderUniformGranularFlow) and what uses it.  The
    equations take from here the names that they give explicitly (the
    convection of alpha, U.a, U.b and pa, the implicit contact-pressure
    flux, the face value of its diffusivity, the implicit sediment stress);
    the other names are those
    that OpenFOAM composes from the field names, e.g.
    laplacian(interpolate(nuEff.b),U.b).  tests/test_sedFoamInput.py
    compares the list with the terms that OpenFOAM looks up in the runs of
    the test templates.

    The gradients that a scheme itself needs are listed for the schemes of
    the tutorials: the non-orthogonal correction of 'corrected' (snGrad
    and laplacian) and the limiters of limitedLinear01 and limitedLinearV,
    e.g. grad(alpha.b) of div(phir,alpha), also when the case's scheme
    needs none (upwind).

    The check: in a section of ddtSchemes, gradSchemes, divSchemes,
    laplacianSchemes, interpolationSchemes, snGradSchemes without a usable
    default ('default none', or no default at all, which OpenFOAM treats
    alike) every term of the list must be given (a regular-expression key
    matches as in OpenFOAM).  Otherwise one FatalIOError names
    system/fvSchemes, and for each section the missing terms with the line
    to add and the entries that are not terms of this solver (sedFoam's
    own names such as div(phia,Ua)), instead of OpenFOAM stopping at the
    first missing term during the run.  A section with a default scheme
    is not checked.

    The options and their terms are listed in README.md, Troubleshooting
    ("fvSchemes without a default scheme").

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef schemeTerms_H
#define schemeTerms_H

#include "fvMesh.H"
#include "DynamicList.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class schemeTerms Declaration
\*---------------------------------------------------------------------------*/

class schemeTerms
{
public:

    //- The options of the case that decide which terms are used
    struct caseOptions
    {
        bool sediment = false;
        bool sedimentStress = false;
        bool contactPressure = false;
        bool particlePressure = false;
        bool dilatancy = false;
        bool alphaDiffusion = false;
        bool bodyForces = false;
        bool movingMesh = false;
        bool correctPhi = false;
        bool ddtCorr = false;
        //- RAS model of the fluid, empty for laminar flow
        word turbulenceModel;
    };

    //- One term of system/fvSchemes
    struct term
    {
        word section;
        word name;
        string scheme;
        string usedBy;
    };


    // Names given explicitly by the equations

        static word alphaConvection()
        {
            return "div(phi,alpha)";
        }

        static word alphaRelativeConvection()
        {
            return "div(phir,alpha)";
        }

        static word UaConvection()
        {
            return "div(phi.a,U.a)";
        }

        static word UbConvection()
        {
            return "div(phi.b,U.b)";
        }

        static word paConvection()
        {
            return "div(phi.a,pa)";
        }

        static word alphaContactFlux()
        {
            return "laplacian(alphaPpDiffusivity,alpha)";
        }

        static word alphaPpDiffusivityFace()
        {
            return "interpolate(alphaPpDiffusivity)";
        }

        //- The implicit sediment stress, also the scheme of its
        //- stabilisation (PIMPLE deviatoricStressStabilisation)
        static word UaStressLaplacian()
        {
            return "laplacian(interpolate(((alpha.a*nu)+nuFra)),U.a)";
        }


private:

    // Private Data

        //- The options, for the message
        const caseOptions options_;

        //- The terms used with these options
        DynamicList<term> terms_;


    // Private Member Functions

        void add
        (
            const word& section,
            const word& name,
            const string& scheme,
            const string& usedBy
        )
        {
            terms_.append(term{section, name, scheme, usedBy});
        }

        //- The active options, for the message
        string activeOptions() const
        {
            OStringStream os;
            os  << "always";
            const auto option = [&os](const bool on, const char* name)
            {
                if (on)
                {
                    os  << ", " << name;
                }
            };
            option(options_.sediment, "sediment");
            option(options_.sedimentStress, "sedimentStress");
            option(options_.contactPressure, "contactPressure");
            option(options_.particlePressure, "particlePressure");
            option(options_.dilatancy, "dilatancy");
            option(options_.alphaDiffusion, "alphaDiffusion");
            option(options_.bodyForces, "bodyForces");
            option(options_.movingMesh, "movingMesh");
            option(options_.correctPhi, "correctPhi");
            option(options_.ddtCorr, "ddtCorr");
            option(!options_.turbulenceModel.empty(), "turbulence");
            return os.str();
        }

        //- Does the section of the schemes have a usable default?  As
        //- fvSchemes::read: a missing ddtSchemes has none, missing
        //- interpolationSchemes and snGradSchemes have linear and corrected
        //- (the other sections are required by fvSchemes itself)
        static bool hasDefault
        (
            const dictionary& schemes,
            const word& section
        )
        {
            if (!schemes.found(section))
            {
                return section != "ddtSchemes";
            }

            const dictionary& dict = schemes.subDict(section);

            return
                dict.found("default")
             && word(dict.lookup("default")) != "none";
        }


public:

    // Constructors

        //- The terms for the options of the case
        explicit schemeTerms(const caseOptions& options)
        :
            options_(options)
        {
            const caseOptions& o = options;
            const word ddt("ddtSchemes");
            const word grad("gradSchemes");
            const word div("divSchemes");
            const word lap("laplacianSchemes");
            const word interp("interpolationSchemes");
            const word snGrad("snGradSchemes");

            const string euler("Euler");
            const string gaussLinear("Gauss linear");
            const string upwind("Gauss upwind");
            const string corrected("Gauss linear corrected");
            const string linear("linear");

            // Fluid momentum and pressure (UEqns.H, pEqn.H)
            add(ddt, "ddt(U.b)", euler, "fluid momentum");
            add(div, UbConvection(), upwind, "fluid momentum convection");
            add
            (
                div, "div((nuEff.b*dev2(T(grad(U.b)))))", gaussLinear,
                "fluid stress, explicit part"
            );
            add
            (
                lap, "laplacian(interpolate(nuEff.b),U.b)", corrected,
                "fluid stress, implicit part"
            );
            add(lap, "laplacian(Dp,p_rbgh)", corrected, "pressure equation");
            add(grad, "grad(U.b)", gaussLinear, "fluid stress");
            add(grad, "grad(p_rbgh)", gaussLinear, "pressure gradient");
            add(interp, "flux(U.a)", linear, "initial flux phi.a");
            add(interp, "flux(U.b)", linear, "initial flux phi.b");
            add(interp, "flux(HbyA.b)", linear, "pressure equation");
            add(interp, "interpolate(rAU.b)", linear, "pressure equation");
            add(interp, "interpolate(nuEff.b)", linear, "fluid stress");
            add(interp, "interpolate(alpha.a)", linear, "mixture flux");

            // The fluid's turbulence model, k and epsilon or omega (the
            // stratification term takes grad(alpha.a) also without
            // sediment), and the turbulent suspension force
            const bool turbulence = !o.turbulenceModel.empty();
            const bool transportedTurbulence =
                turbulence && o.turbulenceModel != "twophaseMixingLength";
            if (transportedTurbulence)
            {
                const word second
                (
                    o.turbulenceModel == "twophasekOmega" ? "omega" : "epsilon"
                );
                const word diffusivity
                (
                    second == "omega" ? "DomegaEff" : "DepsilonEff"
                );
                for (const word& field : {word("k"), second})
                {
                    const word name(field + ".b");
                    const word D(field == "k" ? word("DkEff") : diffusivity);
                    add(ddt, "ddt(" + name + ")", euler, "turbulence model");
                    add
                    (
                        div, "div(phi.b," + name + ")", upwind,
                        "turbulence model"
                    );
                    add
                    (
                        lap, "laplacian(" + D + "," + name + ")", corrected,
                        "turbulence model"
                    );
                    add
                    (
                        grad, "grad(" + name + ")", gaussLinear,
                        "non-orthogonal correction of laplacian("
                      + D + "," + name + ")"
                    );
                }
                add
                (
                    grad, "grad(alpha.a)", gaussLinear,
                    "density stratification of the turbulence model"
                );
            }
            if (turbulence && o.sediment)
            {
                add
                (
                    interp, "interpolate(suspensionDiffusivity.a)", linear,
                    "turbulent suspension of the sediment"
                );
                add
                (
                    interp, "interpolate(suspensionDiffusivity.b)", linear,
                    "turbulent suspension of the fluid"
                );
                add
                (
                    snGrad, "snGrad(alpha.a)", "corrected",
                    "turbulent suspension"
                );
                add
                (
                    interp, "interpolate(nut.b)", linear,
                    "suspension number of the time step"
                );
            }

            if (o.ddtCorr)
            {
                add
                (
                    interp, "dotInterpolate(S,U.b_0)", linear,
                    "PIMPLE ddtCorr"
                );
            }

            if (o.movingMesh)
            {
                add(ddt, "ddt(U)", euler, "flux relative to the moving mesh");
                add(interp, "interpolate(U.a)", linear, "face velocity Uf.a");
                add(interp, "interpolate(U.b)", linear, "face velocity Uf.b");
            }

            if (o.movingMesh && o.correctPhi)
            {
                add
                (
                    lap, "laplacian(rAUf,pcorr)", corrected,
                    "PIMPLE correctPhi"
                );
                add
                (
                    grad, "grad(pcorr)", gaussLinear,
                    "non-orthogonal correction of laplacian(rAUf,pcorr)"
                );
            }

            if (o.sediment || o.bodyForces)
            {
                add
                (
                    grad, "grad(U.a)", gaussLinear,
                    "sediment stress and shear rate, forcesSed, limiter of"
                    " div(phi.a,U.a)"
                );
            }

            if (!o.sediment)
            {
                return;
            }

            // Sediment (alphaEqn.H, UEqns.H, pEqn.H)
            add(ddt, "ddt(alpha.a)", euler, "alpha equation");
            add(ddt, "ddt(U.a)", euler, "sediment momentum");
            add(div, alphaConvection(), upwind, "alpha equation");
            add(div, alphaRelativeConvection(), upwind, "alpha equation");
            add(div, UaConvection(), upwind, "sediment momentum convection");
            add
            (
                grad, "grad(alpha.a)", gaussLinear,
                "limiter of div(phi,alpha), non-orthogonal correction of the"
                " alpha laplacians"
            );
            add
            (
                grad, "grad(alpha.b)", gaussLinear,
                "limiter of div(phir,alpha)"
            );
            add(interp, "flux(HbyA.a)", linear, "pressure equation");
            add(interp, "interpolate(rAU.a)", linear, "pressure equation");
            add(interp, "interpolate(couple.a)", linear, "drag coupling");
            add(interp, "interpolate(couple.b)", linear, "drag coupling");

            if (o.ddtCorr)
            {
                add
                (
                    interp, "dotInterpolate(S,U.a_0)", linear,
                    "PIMPLE ddtCorr"
                );
            }

            if (o.sedimentStress)
            {
                add
                (
                    div, "div((((alpha.a*nu)+nuFra)*dev2(T(grad(U.a)))))",
                    gaussLinear, "sediment stress, explicit part"
                );
                add
                (
                    lap, UaStressLaplacian(), corrected,
                    "sediment stress, implicit part (and its stabilisation)"
                );
                add
                (
                    interp, "interpolate(((alpha.a*nu)+nuFra))", linear,
                    "sediment stress"
                );
            }

            if (o.contactPressure)
            {
                add
                (
                    lap, alphaContactFlux(), corrected,
                    "implicit contact-pressure flux of the alpha equation"
                );
                add
                (
                    interp, alphaPpDiffusivityFace(), linear,
                    "diffusivity of the contact-pressure flux"
                );
            }

            if (o.particlePressure)
            {
                add(snGrad, "snGrad(pS)", "corrected", "particle pressure");
                add
                (
                    grad, "grad(pS)", gaussLinear,
                    "non-orthogonal correction of snGrad(pS)"
                );
            }

            if (o.dilatancy)
            {
                add(ddt, "ddt(pa)", euler, "shear-induced pressure");
                add(div, paConvection(), upwind, "shear-induced pressure");
                add(grad, "grad(pa)", gaussLinear, "limiter of div(phi.a,pa)");
            }

            if (o.alphaDiffusion)
            {
                add
                (
                    lap, "laplacian(alphaDiffusion,alpha.a)", corrected,
                    "alphaDiffusion of transportProperties"
                );
            }
        }


    // Member Functions

        //- The terms used with the options of the case
        const UList<term>& terms() const
        {
            return terms_;
        }

        //- FatalIOError listing, for every section of the schemes without
        //- a default, the terms that it does not give
        void check(const fvMesh& mesh) const
        {
            const dictionary& schemes = mesh.schemesDict();

            OStringStream missing;
            label nMissing = 0;

            for
            (
                const word section
              : {
                    "ddtSchemes", "gradSchemes", "divSchemes",
                    "laplacianSchemes", "interpolationSchemes",
                    "snGradSchemes"
                }
            )
            {
                if (hasDefault(schemes, section))
                {
                    continue;
                }

                const dictionary& dict = schemes.subOrEmptyDict(section);

                DynamicList<const term*> absent;
                wordHashSet known;
                for (const term& t : terms_)
                {
                    if (t.section == section)
                    {
                        known.insert(t.name);
                        if (!dict.found(t.name))
                        {
                            absent.append(&t);
                        }
                    }
                }

                if (absent.empty())
                {
                    continue;
                }
                nMissing += absent.size();

                missing
                    << "    " << section << " (no default scheme): "
                    << absent.size() << " of " << known.size()
                    << " terms missing, add" << nl;
                for (const term* t : absent)
                {
                    missing
                        << "        " << t->name.c_str() << ' '
                        << t->scheme.c_str() << ";    // "
                        << t->usedBy.c_str() << nl;
                }

                wordList unused;
                for (const word& key : dict.toc())
                {
                    if (key != "default" && !known.found(key))
                    {
                        unused.append(key);
                    }
                }
                if (unused.size())
                {
                    missing
                        << "    " << section << " entries not used with the"
                        << " options of this case (e.g. sedFoam's names): "
                        << flatOutput(unused) << nl;
                }
            }

            if (nMissing)
            {
                FatalIOErrorInFunction(schemes)
                    << nMissing << " terms of overSedDyMFoam missing from "
                    << schemes.name() << " in the sections without a default"
                    << " scheme (OpenFOAM would stop at the first of them"
                    << " during the run):" << nl
                    << missing.str().c_str()
                    << "    valid: every term of overSedDyMFoam for the"
                    << " options of this case (" << activeOptions().c_str()
                    << "), or a 'default' scheme in the section (README.md,"
                    << " Troubleshooting)" << nl
                    << exit(FatalIOError);
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
