"""Bad input: each case introduces ONE mistake into a small valid case and
checks that overSedDyMFoam refuses it before the first time step:

- the exit status is non-zero and the run ends with a FOAM FATAL (IO) ERROR,
  not with a crash (no stack trace of a signal or an abort);
- the message names the file, the keyword and what is valid (the list of
  models, the valid range, the valid patch names, ...);
- no time directory besides 0/ was written.

Templates (each built once, every case copies one):
- column: the 1-D settling column of tests/cases/settlingColumn (100 cells),
  a few steps of 1e-3 s, written every step;
- rheology: the same column with the mu(I) rheology switched on;
- sphere: the M0 mesh (768 cells) of tutorialsDyM/FallingSphereMorphing with
  its 6-DoF body, a few steps of 1e-4 s, written every step.
The unmodified templates run to their end and write every step
(test_template_runs), so that the 'no new time directory' check can fail.
"""

import shlex
import shutil

import pytest

from conftest import run
from smallCases import (OVERSET_TUTORIAL, SPHERE_TUTORIAL, build_templates,
                        copy, time_dirs, write_turbulence_field)


@pytest.fixture(scope="module")
def templates(tmp_path_factory):
    return build_templates(tmp_path_factory.mktemp("badInputTemplates"))


# Mistakes ------------------------------------------------------------------

def replace(rel, old, new):
    """Edit: replace the first occurrence of old in the file rel (which must
    contain it: the mistake must really be made)."""
    def edit(case):
        path = case / rel
        text = path.read_text()
        assert old in text, f"{old!r} not in {rel}"
        path.write_text(text.replace(old, new, 1))
    return edit


def edits(*steps):
    """Edit: several edits in turn (one mistake that needs more than one
    file to be made)."""
    def edit(case):
        for step in steps:
            step(case)
    return edit


def write(rel, text):
    """Edit: add the file rel with the given text."""
    def edit(case):
        (case / rel).write_text(text)
    return edit


TURBULENCE_RAS = """FoamFile { version 2.0; format ascii; class dictionary;
           location "constant"; object turbulenceProperties; }
simulationType RAS;
RAS { RASModel twophasekEpsilon; turbulence on; printCoeffs on; }
"""

TURBULENCE_B = "constant/turbulenceProperties.b"

TWOPHASE_RAS = """FoamFile { version 2.0; format ascii; class dictionary;
           location "constant"; object twophaseRASProperties; }
SUS     SUS [0 0 0 0 0 0 0] 1;
"""


def turbulence_field(name, dims, value, patch_type):
    """Edit: add the turbulence field 0/<name> (smallCases)."""
    def edit(case):
        write_turbulence_field(case, name, dims, value, patch_type)
    return edit


# The model's convection terms for the column's divSchemes (default none)
TURBULENCE_SCHEMES = replace(
    "system/fvSchemes", "default none;",
    "default none;\n    div(phi.b,k.b) Gauss upwind;\n"
    "    div(phi.b,epsilon.b) Gauss upwind;")

# k.b, epsilon.b, nut.b for a template without walls of wall functions
TURBULENCE_FIELDS = (
    turbulence_field("k.b", "[0 2 -2 0 0 0 0]", 1e-6, "zeroGradient"),
    turbulence_field("epsilon.b", "[0 2 -3 0 0 0 0]", 1e-8, "zeroGradient"),
    turbulence_field("nut.b", "[0 2 -1 0 0 0 0]", 0, "calculated"),
    TURBULENCE_SCHEMES,
)

SPHERE_WALL = "sphere          { type movingWallVelocity; value uniform (0 0 0); }"

# The sphere template with sediment (alpha 0.1) and the schemes it needs
SPHERE_WITH_SEDIMENT = [
    replace("0/alpha.a", "internalField   uniform 0;",
            "internalField   uniform 0.1;"),
    replace("system/fvSchemes", "    div(phi.b,U.b)  Gauss linear;",
            "    div(phi.b,U.b)  Gauss linear;\n"
            "    div(phi,alpha)  Gauss upwind;\n"
            "    div(phir,alpha) Gauss upwind;\n"
            "    div(phi.a,U.a)  Gauss upwind;"),
]


def remove(rel):
    def edit(case):
        (case / rel).unlink()
    return edit


TRANSPORT = "constant/transportProperties"
INTERFACIAL = "constant/interfacialProperties"
PP = "constant/ppProperties"
RHEOLOGY = "constant/granularRheologyProperties"
DYNAMIC = "constant/dynamicMeshDict"
CONTROL = "system/controlDict"

# Every optional key of the 6-DoF coefficients (sixDoFRigidBodyMotionSedSolver.H
# and OpenFOAM's rigid body) misspelt in the way users do (a letter dropped,
# a wrong case): written with a valid value, it must be refused by name with
# the key meant, not silently ignored
MISSPELT_BODY_KEYS = [
    ("accelerationRelaxtion", "0.5", "accelerationRelaxation"),
    ("accelerationdamping", "0.5", "accelerationDamping"),
    ("maxTravelFracton", "0.5", "maxTravelFraction"),
    ("addedMassCoeficient", "0.5", "addedMassCoefficient"),
    ("massconvention", "real", "massConvention"),
    ("writestate", "no", "writeState"),
    ("reprt", "on", "report"),
    ("CofGVelocity", "none", "CofGvelocity"),
    ("implicitCoupled", "{}", "implicitCoupling"),
    ("restraint", "{}", "restraints"),
]


def misspelt_body_key(wrong, value):
    text = f"{wrong} {value}" + ("" if value.endswith("}") else ";")
    return replace(DYNAMIC, "rhoObject       1120;", f"rhoObject 1120; {text}")


# (id, template, edit, strings the message must contain: the file, the
#  keyword, what is valid)
MISTAKES = [
    # transportProperties
    ("missing phasea rho", "column",
     replace(TRANSPORT, "phasea { rho 2650; ", "phasea { "),
     ["transportProperties", "phasea", "'rho'", "rho > 0"]),
    ("misspelt rhoo", "column",
     replace(TRANSPORT, "phasea { rho 2650;", "phasea { rhoo 2650;"),
     ["transportProperties", "phasea", "'rho'", "rho > 0", "rhoo"]),
    ("missing phaseb nu", "column",
     replace(TRANSPORT, "phaseb { rho 1000; nu 1e-6;", "phaseb { rho 1000;"),
     ["transportProperties", "phaseb", "'nu'", "nu > 0"]),
    ("zero density phasea", "column",
     replace(TRANSPORT, "rho 2650", "rho 0"),
     ["transportProperties", "'rho'", "rho > 0"]),
    ("negative density phaseb", "column",
     replace(TRANSPORT, "rho 1000", "rho -1000"),
     ["transportProperties", "'rho'", "-1000", "rho > 0"]),
    ("zero fluid viscosity", "column",
     replace(TRANSPORT, "nu 1e-6", "nu 0"),
     ["transportProperties", "phaseb", "'nu'", "nu > 0"]),
    ("negative sediment viscosity", "column",
     replace(TRANSPORT, "nu 0;", "nu -1e-6;"),
     ["transportProperties", "phasea", "'nu'", "nu >= 0"]),
    ("zero grain diameter", "column",
     replace(TRANSPORT, "d 1e-4; hExp", "d 0; hExp"),
     ["transportProperties", "phasea", "'d'", "d > 0"]),
    ("negative diameter phaseb", "column",
     replace(TRANSPORT, "nu 1e-6; d 1e-4;", "nu 1e-6; d -1e-4;"),
     ["transportProperties", "phaseb", "'d'", "d > 0"]),
    ("non-numeric density", "column",
     replace(TRANSPORT, "rho 2650", "rho heavy"),
     ["transportProperties", "'rho'", "heavy", "rho > 0 (a number)"]),
    ("zero nuMax", "column",
     replace(TRANSPORT, "nuMax 1", "nuMax 0"),
     ["transportProperties", "'nuMax'", "nuMax > 0"]),
    # interfacialProperties
    ("unknown drag model", "column",
     replace(INTERFACIAL, "dragModela GidaspowSchillerNaumann",
             "dragModela Stokes"),
     ["interfacialProperties", "dragModela", "Stokes", "Ergun",
      "GidaspowSchillerNaumann"]),
    ("missing drag model", "column",
     replace(INTERFACIAL, "dragModela GidaspowSchillerNaumann;", ""),
     ["interfacialProperties", "Missing keyword 'dragModela'", "Ergun",
      "GidaspowSchillerNaumann"]),
    ("invalid dragPhase", "column",
     replace(INTERFACIAL, "dragPhase a", "dragPhase c"),
     ["interfacialProperties", "dragPhase", "'c'", "blended"]),
    # ppProperties
    ("unknown ppModel", "column",
     replace(PP, "ppModel JohnsonJackson", "ppModel Johnson"),
     ["ppProperties", "ppModel", "Johnson", "JohnsonJackson", "none"]),
    ("alphaMinFriction >= alphaMax", "column",
     replace(PP, "alphaMinFriction 0.56", "alphaMinFriction 0.625"),
     ["ppProperties", "'alphaMinFriction'", "0 < alphaMinFriction < 0.625"]),
    ("alphaMax above 1", "column",
     replace(PP, "alphaMax 0.625", "alphaMax 1.2"),
     ["ppProperties", "'alphaMax'", "0 < alphaMax < 1"]),
    ("negative Fr", "column",
     replace(PP, "Fr 0.1", "Fr -0.1"),
     ["ppProperties", "'Fr'", "Fr >= 0"]),
    ("zero eta0", "column",
     replace(PP, "eta0 3", "eta0 0"),
     ["ppProperties", "'eta0'", "eta0 > 0"]),
    # granularRheologyProperties
    ("unknown FrictionModel", "rheology",
     replace(RHEOLOGY, "FrictionModel       MuI;", "FrictionModel Coulom;"),
     ["granularRheologyProperties", "FrictionModel", "Coulom", "Coulomb",
      "MuIv", "none"]),
    ("unknown PPressureModel", "rheology",
     replace(RHEOLOGY, "PPressureModel      MuIPPressure;",
             "PPressureModel MuIPressure;"),
     ["granularRheologyProperties", "PPressureModel", "MuIPressure",
      "MuIPPressure", "MuIvPPressure"]),
    ("unknown FluidViscosityModel", "rheology",
     replace(RHEOLOGY, "FluidViscosityModel Einstein;",
             "FluidViscosityModel Krieger;"),
     ["granularRheologyProperties", "FluidViscosityModel", "Krieger",
      "BoyerEtAl", "Einstein"]),
    ("misspelt granularRheology switch", "rheology",
     replace(RHEOLOGY, "granularRheology    on;", "granularRheolgy on;"),
     ["granularRheologyProperties", "'granularRheology'", "on/off",
      "granularRheolgy"]),
    ("mu2 < mus", "rheology",
     replace(RHEOLOGY, "mu2                 0.7;", "mu2 0.3;"),
     ["granularRheologyProperties", "'mu2'", "mu2 >= mus = 0.4"]),
    ("zero I0", "rheology",
     replace(RHEOLOGY, "I0                  0.3;", "I0 0;"),
     ["granularRheologyProperties", "'I0'", "I0 > 0"]),
    ("alphaMaxG outside (0,1)", "rheology",
     replace(RHEOLOGY, "alphaMaxG           0.625;", "alphaMaxG 62.5;"),
     ["granularRheologyProperties", "'alphaMaxG'", "0 < alphaMaxG < 1"]),
    # initial fields
    ("alpha.a above alphaMax", "column",
     replace("0/alpha.a", "uniform 0.1", "uniform 0.7"),
     ["0/alpha.a", "Initial alpha.a", "max 0.7", "[0, alphaMax = 0.625]"]),
    ("negative alpha.a", "column",
     replace("0/alpha.a", "uniform 0.1", "uniform -0.01"),
     ["0/alpha.a", "Initial alpha.a", "min -0.01", "[0, alphaMax = 0.625]"]),
    ("alpha.a boundary value above alphaMax", "column",
     replace("0/alpha.a", "top { type zeroGradient; }",
             "top { type fixedValue; value uniform 0.7; }"),
     ["0/alpha.a", "boundaryField top", "max 0.7", "[0, alphaMax = 0.625]"]),
    # controlDict
    ("non-positive maxVelocity", "column",
     replace(CONTROL, "functions", "solutionChecks { maxVelocity 0; }\n"
             "functions"),
     ["controlDict", "solutionChecks", "'maxVelocity'", "maxVelocity > 0"]),
    ("misspelt solutionChecks keyword", "column",
     replace(CONTROL, "functions", "solutionChecks { maxVelocty 10; }\n"
             "functions"),
     ["controlDict", "solutionChecks", "'maxVelocty'",
      "did you mean 'maxVelocity'", "maxNonConvergedSteps", "writeLastGood"]),
    ("fractional maxNonConvergedSteps", "column",
     replace(CONTROL, "functions", "solutionChecks { maxNonConvergedSteps 2.5; }"
             "\nfunctions"),
     ["controlDict", "solutionChecks", "'maxNonConvergedSteps'",
      "an integer >= 0"]),
    ("logPrecision above 17", "column",
     replace(CONTROL, "writeInterval 1;", "writeInterval 1; logPrecision 18;"),
     ["controlDict", "'logPrecision'", "18", "an integer from 1 to 17"]),
    ("fractional logPrecision", "column",
     replace(CONTROL, "writeInterval 1;", "writeInterval 1; logPrecision 9.5;"),
     ["controlDict", "'logPrecision'", "9.5", "an integer >= 1"]),
    ("zero writeInterval", "column",
     replace(CONTROL, "writeInterval 1;", "writeInterval 0;"),
     ["controlDict", "writeInterval < 1 for writeControl timeStep"]),
    ("fractional writeInterval of steps", "column",
     replace(CONTROL, "writeInterval 1;", "writeInterval 1.5;"),
     ["controlDict", "'writeInterval'", "1.5", "an integer >= 1"]),
    ("negative writeInterval of run time", "column",
     edits(replace(CONTROL, "writeControl timeStep;",
                   "writeControl adjustableRunTime;"),
           replace(CONTROL, "writeInterval 1;", "writeInterval -0.001;")),
     ["controlDict", "'writeInterval'", "writeInterval > 0"]),
    ("endTime before the start", "column",
     replace(CONTROL, "endTime 0.003;", "endTime -0.003;"),
     ["controlDict", "'endTime'", "endTime >= the start time 0"]),
    ("unknown contactFluxCorrection", "column",
     replace("system/fvSolution", "nOuterCorrectors 1;",
             "nOuterCorrectors 1; contactFluxCorrection lastIterate;"),
     ["fvSolution", "PIMPLE", "'contactFluxCorrection'", "lastIterate",
      "lastCorrector or stepStart"]),
    ("frictionOnFinalIterOnly not a switch", "column",
     replace("system/fvSolution", "nOuterCorrectors 1;",
             "nOuterCorrectors 1; frictionOnFinalIterOnly sometimes;"),
     ["fvSolution", "PIMPLE", "'frictionOnFinalIterOnly'", "sometimes",
      "on/off (yes/no, true/false)"]),
    ("negative deviatoricStressStabilisation", "column",
     replace("system/fvSolution", "nOuterCorrectors 1;",
             "nOuterCorrectors 1; deviatoricStressStabilisation -1;"),
     ["fvSolution", "PIMPLE", "'deviatoricStressStabilisation'", "-1",
      "deviatoricStressStabilisation >= 0"]),
    ("no outer corrector", "column",
     replace("system/fvSolution", "nOuterCorrectors 1;", "nOuterCorrectors 0;"),
     ["fvSolution", "PIMPLE", "'nOuterCorrectors'", "an integer >= 1"]),
    ("no pressure corrector", "column",
     replace("system/fvSolution", "nCorrectors     2;", "nCorrectors 0;"),
     ["fvSolution", "PIMPLE", "'nCorrectors'", "an integer >= 1"]),
    ("negative non-orthogonal correctors", "column",
     replace("system/fvSolution", "nNonOrthogonalCorrectors 0;",
             "nNonOrthogonalCorrectors -1;"),
     ["fvSolution", "PIMPLE", "'nNonOrthogonalCorrectors'", "an integer >= 0"]),
    ("asymmetric preconditioner for the pressure", "column",
     replace("system/fvSolution", "preconditioner  DIC;",
             "preconditioner  DILU;"),
     ["fvSolution.solvers.p_rbgh", "Unknown preconditioner 'DILU' for the "
      "symmetric matrix", "did you mean 'DIC'?", "FDIC"]),
    ("symmetric solver for the velocities", "column",
     replace("system/fvSolution", "\"U.*\"\n    {\n        solver          PBiCGStab;",
             "\"U.*\"\n    {\n        solver          PCG;"),
     ["fvSolution.solvers.U", "Unknown solver 'PCG' for the asymmetric matrix",
      "PBiCGStab"]),
    ("misspelt smoother of alpha", "column",
     replace("system/fvSolution",
             "solver          PBiCGStab;\n        preconditioner  DILU;\n"
             "        tolerance       1e-14;",
             "solver          smoothSolver;\n        smoother  symGaussSeidl;\n"
             "        tolerance       1e-14;"),
     ["fvSolution.solvers.alpha.a", "Unknown smoother 'symGaussSeidl'",
      "did you mean 'symGaussSeidel'?"]),
    ("field of the wrong dimensions", "column",
     replace("0/U.b", "dimensions [0 1 -1 0 0 0 0]", "dimensions [0 1 0 0 0 0 0]"),
     ["0/U.b", "Wrong dimensions [0 1 0 0 0 0 0] of the field U.b",
      "expected: [0 1 -1 0 0 0 0]"]),
    ("value beyond the range of a double", "column",
     replace("0/U.b", "internalField uniform (0 0 0)",
             "internalField uniform (0 0 1e400)"),
     ["0/U.b", "Number '1e400'", "line 2", "outside the range of a double"]),
    ("zero deltaT", "column",
     replace(CONTROL, "deltaT 1e-3;", "deltaT 0;"),
     ["controlDict", "'deltaT'", "deltaT > 0"]),
    ("zero maxCo", "column",
     replace(CONTROL, "maxCo           0.2;",
             "maxCo 0; adjustTimeStep yes;"),
     ["controlDict", "'maxCo'", "maxCo > 0"]),
    # moving body: the function object forcesSed and the motion solver
    ("forcesSed patch does not exist", "sphere",
     replace(CONTROL, "patches         (sphere);", "patches (sphre);"),
     ["controlDict", "patches", "sphre", "walls"]),
    ("motion-solver patch does not exist", "sphere",
     replace(DYNAMIC, "patches         (sphere);", "patches (sphre);"),
     ["dynamicMeshDict", "patches", "sphre", "walls"]),
    ("zero mass", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "mass 0; centreOfMass (0 0 0); momentOfInertia (2e-8 2e-8 2e-8);"),
     ["dynamicMeshDict", "'mass'", "mass > 0"]),
    ("negative mass", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "mass -0.002; centreOfMass (0 0 0);"
             " momentOfInertia (2e-8 2e-8 2e-8);"),
     ["dynamicMeshDict", "'mass'", "mass > 0"]),
    ("zero momentOfInertia component", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "mass 0.002; centreOfMass (0 0 0);"
             " momentOfInertia (2e-8 0 2e-8);"),
     ["dynamicMeshDict", "'momentOfInertia'", "principal moments > 0"]),
    ("both mass and rhoObject", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; mass 0.002;"),
     ["dynamicMeshDict", "'mass'", "'rhoObject'", "one of them"]),
    ("negative rhoObject", "sphere",
     replace(DYNAMIC, "rhoObject       1120;", "rhoObject -1120;"),
     ["dynamicMeshDict", "'rhoObject'", "rhoObject > 0"]),
    # a body lighter than 1 % of the medium: 1.12 typed for 1120 in the
    # fluid (970 kg/m3), and 15 kg/m3 in a suspension of alpha 0.55 of
    # 2500 kg/m3 grains (1.5 % of the fluid's density, 0.83 % of the
    # medium's 1811 kg/m3: refused only if the grains are counted; with
    # the schemes of the sediment terms, which divSchemes' default none
    # needs)
    ("body density 0.1 % of the fluid", "sphere",
     replace(DYNAMIC, "rhoObject       1120;", "rhoObject 1.12;"),
     ["dynamicMeshDict", "'rhoObject'", "rhoObject 1.12", "0.115", "970",
      "at least 1 %"]),
    ("body density 0.8 % of the suspension", "sphere",
     edits(replace(DYNAMIC, "rhoObject       1120;", "rhoObject 15;"),
           replace("0/alpha.a", "internalField   uniform 0;",
                   "internalField   uniform 0.55;"),
           replace("constant/transportProperties", "rho     970;",
                   "rho     2500;"),
           replace("system/fvSchemes", "    div(phi.b,U.b)  Gauss linear;",
                   "    div(phi.b,U.b)  Gauss linear;\n"
                   "    div(phi,alpha)  Gauss upwind;\n"
                   "    div(phir,alpha) Gauss upwind;\n"
                   "    div(phi.a,U.a)  Gauss upwind;")),
     ["dynamicMeshDict", "'rhoObject'", "rhoObject 15", "0.828", "1811",
      "at least 1 %"]),
    ("fixed wall velocity on the moving body", "sphere",
     replace("0/U.b", SPHERE_WALL, "sphere { type noSlip; }"),
     ["0/U.b", "Velocity condition 'noSlip' of U.b", "patch 'sphere'",
      "movingWallVelocity (no slip) or movingSlipWallVelocity (slip)"]),
    ("stock slip of the sediment on the moving body", "sphere",
     edits(replace("0/U.a", SPHERE_WALL, "sphere { type slip; }"),
           *SPHERE_WITH_SEDIMENT),
     ["0/U.a", "Velocity condition 'slip' of U.a", "patch 'sphere'",
      "movingWallVelocity (no slip) or movingSlipWallVelocity (slip)"]),
    ("turbulence model in turbulenceProperties only", "column",
     write("constant/turbulenceProperties", TURBULENCE_RAS),
     ["constant/turbulenceProperties", "simulationType RAS",
      "constant/turbulenceProperties.b (sedFoam's name)"]),
    ("LES for the fluid", "column",
     write(TURBULENCE_B, TURBULENCE_RAS.replace("simulationType RAS;",
                                                "simulationType LES;")),
     ["turbulenceProperties.b", "simulationType LES", "valid: laminar, RAS"]),
    ("unknown RAS model", "column",
     edits(TURBULENCE_SCHEMES,
           write(TURBULENCE_B,
                 TURBULENCE_RAS.replace("twophasekEpsilon", "kOmegaSST"))),
     ["Unknown RASModel type kOmegaSST", "twophasekEpsilon"]),
    ("RAS without its fields", "column",
     edits(TURBULENCE_SCHEMES, write(TURBULENCE_B, TURBULENCE_RAS)),
     ["nut.b"]),
    ("RAS model's terms missing from fvSchemes", "column",
     write(TURBULENCE_B, TURBULENCE_RAS),
     ["system/fvSchemes", "div(phi.b,k.b) Gauss upwind;",
      "div(phi.b,epsilon.b) Gauss upwind;", "turbulence model"]),
    ("RAS coefficient out of range", "column",
     edits(*TURBULENCE_FIELDS,
           write(TURBULENCE_B, TURBULENCE_RAS.replace(
               "printCoeffs on;",
               "printCoeffs on; twophasekEpsilonCoeffs { C1 -1; }"))),
     ["twophasekEpsilonCoeffs", "C1 -1", "valid C1 > 0"]),
    ("twophasekOmega without nutMax", "column",
     edits(*TURBULENCE_FIELDS,
           turbulence_field("omega.b", "[0 0 -1 0 0 0 0]", 1, "zeroGradient"),
           replace("system/fvSchemes", "default none;",
                   "default none;\n    div(phi.b,omega.b) Gauss upwind;"),
           write(TURBULENCE_B, TURBULENCE_RAS.replace("twophasekEpsilon",
                                                      "twophasekOmega"))),
     ["Keyword nutMax 0", "twophasekOmegaCoeffs", "nutMax > 0"]),
    ("turbulence fields without a linear solver", "column",
     edits(*TURBULENCE_FIELDS, write(TURBULENCE_B, TURBULENCE_RAS)),
     ["system/fvSolution", "No linear solver for 4(k.b k.bFinal epsilon.b "
      "epsilon.bFinal)", "of the fluid's turbulence model"]),
    ("sedFoam's local Schmidt number", "column",
     edits(*TURBULENCE_FIELDS, write(TURBULENCE_B, TURBULENCE_RAS),
           write("constant/twophaseRASProperties",
                 TWOPHASE_RAS + "SUSlocal true;\n")),
     ["twophaseRASProperties", "SUSlocal", "not implemented"]),
    ("misspelt two-phase turbulence key", "column",
     edits(*TURBULENCE_FIELDS, write(TURBULENCE_B, TURBULENCE_RAS),
           write("constant/twophaseRASProperties",
                 TWOPHASE_RAS.replace("SUS ", "SUSS "))),
     ["twophaseRASProperties", "SUSS", "did you mean 'SUS'"]),
    ("zero-length constraint direction", "sphere",
     replace(DYNAMIC, "direction       (0 0 1);", "direction (0 0 0);"),
     ["dynamicMeshDict.sixDoFRigidBodyMotionCoeffs.constraints.fallLine",
      "'direction'", "a non-zero vector"]),
    ("wallClearance not a sub-dictionary", "sphere",
     misspelt_body_key("wallClearance", "0.001"),
     ["dynamicMeshDict", "'wallClearance'", "not a sub-dictionary",
      "minGap gap; }"]),
    ("zero wallClearance normal", "sphere",
     misspelt_body_key("wallClearance",
                       "{ origin (0 0 -0.02); normal (0 0 0); minGap 1e-3; }"),
     ["dynamicMeshDict.sixDoFRigidBodyMotionCoeffs.wallClearance", "'normal'",
      "a non-zero vector"]),
    ("negative wallClearance minGap", "sphere",
     misspelt_body_key("wallClearance",
                       "{ origin (0 0 -0.02); normal (0 0 1); minGap -1e-3; }"),
     ["dynamicMeshDict.sixDoFRigidBodyMotionCoeffs.wallClearance", "'minGap'",
      "minGap >= 0"]),
    ("body starts within the wallClearance minGap", "sphere",
     misspelt_body_key("wallClearance",
                       "{ origin (0 0 -0.008); normal (0 0 1); minGap 1e-3; }"),
     ["dynamicMeshDict.sixDoFRigidBodyMotionCoeffs.wallClearance",
      "Body sphere starts 0.0005", "not more than minGap 0.001",
      "minGap below its initial gap"]),
    ("misspelt wallClearance key", "sphere",
     misspelt_body_key("wallClearance",
                       "{ origin (0 0 -0.02); normal (0 0 1); minGapp 1e-3; }"),
     ["dynamicMeshDict.sixDoFRigidBodyMotionCoeffs.wallClearance", "minGapp",
      "minGap"]),
    ("innerDistance >= outerDistance", "sphere",
     replace(DYNAMIC, "innerDistance   0.005;", "innerDistance 0.05;"),
     ["dynamicMeshDict", "'innerDistance'", "'outerDistance'",
      "0 <= innerDistance < outerDistance"]),
    ("zero accelerationRelaxation", "sphere",
     replace(DYNAMIC, "accelerationRelaxation 0.4;", "accelerationRelaxation 0;"),
     ["dynamicMeshDict", "'accelerationRelaxation'",
      "0 < accelerationRelaxation <= 1"]),
    ("accelerationDamping above 1", "sphere",
     replace(DYNAMIC, "accelerationDamping    1;", "accelerationDamping 1.5;"),
     ["dynamicMeshDict", "'accelerationDamping'", "1.5",
      "0 < accelerationDamping <= 1"]),
    ("maxTravelFraction above 1", "sphere",
     replace(DYNAMIC, "outerDistance   0.049;",
             "outerDistance   0.049; maxTravelFraction 1.5;"),
     ["dynamicMeshDict", "'maxTravelFraction'", "1.5",
      "0 < maxTravelFraction <= 1"]),
    ("missing outerDistance", "sphere",
     replace(DYNAMIC, "outerDistance   0.049;", ""),
     ["dynamicMeshDict", "Missing keyword 'outerDistance'",
      "outerDistance > 0", "innerDistance"]),
    ("unknown motion solver", "sphere",
     replace(DYNAMIC, "motionSolver        sixDoFRigidBodyMotion;",
             "motionSolver sixDoFRigidBody;"),
     ["dynamicMeshDict", "motionSolver", "sixDoFRigidBody",
      "sixDoFRigidBodyMotion"]),
    # implicit coupling of the body with the medium
    ("negative coupling stiffness", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; implicitCoupling { stiffness -150; }"),
     ["dynamicMeshDict", "implicitCoupling", "'stiffness'", "-150",
      "stiffness >= 0"]),
    ("coupling damping of the wrong dimensions", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; implicitCoupling { damping [1 0 -2 0 0] 2; }"),
     ["dynamicMeshDict", "implicitCoupling", "'damping'", "[1 0 -1 0 0 0 0]"]),
    ("unknown coupling keyword", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; implicitCoupling { stifness 150; }"),
     ["dynamicMeshDict", "implicitCoupling", "'stifness'",
      "did you mean 'stiffness'", "damping", "tolerance"]),
    ("zero coupling relaxationTime", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; implicitCoupling { relaxationTime 0; }"),
     ["dynamicMeshDict", "implicitCoupling", "'relaxationTime'",
      "relaxationTime > 0"]),
    ("coupling tolerance out of range", "sphere",
     replace(DYNAMIC, "rhoObject       1120;",
             "rhoObject 1120; implicitCoupling { tolerance 0; }"),
     ["dynamicMeshDict", "implicitCoupling", "'tolerance'", "0 < tolerance < 1"]),
    ("coupling with the symplectic body solver", "sphere",
     replace(DYNAMIC, "        type        Newmark;\n    }\n",
             "        type symplectic;\n    }\n"
             "    implicitCoupling { stiffness 1; }\n"),
     ["dynamicMeshDict", "implicit coupling", "symplectic", "Newmark",
      "CrankNicolson"]),
    # the outer correctors ended by the bodies' convergence
    ("bodyCouplingControl not a switch", "sphere",
     replace("system/fvSolution", "nOuterCorrectors 2;",
             "nOuterCorrectors 2; bodyCouplingControl maybe;"),
     ["fvSolution", "PIMPLE", "'bodyCouplingControl'", "maybe",
      "on/off (yes/no, true/false)"]),
    ("bodyCouplingControl without moving the body in the correctors", "sphere",
     edits(replace("system/fvSolution", "nOuterCorrectors 2;",
                   "nOuterCorrectors 2; bodyCouplingControl yes;"),
           replace(DYNAMIC, "rhoObject       1120;",
                   "rhoObject 1120; addedMassCoefficient 0.5;")),
     ["fvSolution", "PIMPLE", "bodyCouplingControl yes",
      "needs moveMeshOuterCorrectors yes"]),
    ("bodyCouplingControl without a coupled body", "sphere",
     replace("system/fvSolution", "nOuterCorrectors 2;",
             "nOuterCorrectors 2; moveMeshOuterCorrectors yes;"
             " bodyCouplingControl yes;"),
     ["fvSolution", "PIMPLE", "bodyCouplingControl yes",
      "implicitCoupling or addedMassCoefficient", "none of the 1 bodies"]),
    ("missing pointDisplacement", "sphere",
     remove("0/pointDisplacement"),
     ["0/pointDisplacement", "dynamicMeshDict", "motionSolver",
      "sixDoFRigidBodyMotion", "pointVectorField", "every patch"]),
] + [
    (f"misspelt body key {wrong}", "sphere", misspelt_body_key(wrong, value),
     ["dynamicMeshDict", "sixDoFRigidBodyMotionCoeffs", f"Unknown keyword '{wrong}'",
      f"did you mean '{meant}'", "innerDistance"])
    for wrong, value, meant in MISSPELT_BODY_KEYS
]


def check_refused(case, name, expected):
    """Run the solver on a case with a mistake: it must stop before the first
    time step with a message that has every string of expected."""
    proc = run("overSedDyMFoam", case, log="log.overSedDyMFoam",
               check=False, timeout=60)
    out = proc.stdout
    fatal = out[out.find("FOAM FATAL"):] if "FOAM FATAL" in out else out[-3000:]
    print(fatal)
    assert proc.returncode != 0, f"{name}: the solver accepted it"
    assert "FOAM FATAL" in out, fatal
    # a clean stop, not a crash (signal, abort)
    assert "printStack" not in out and "sigFpe" not in out, fatal
    missing = [s for s in expected if s not in fatal]
    assert not missing, f"{name}: {missing} not in the message:\n{fatal}"
    assert time_dirs(case) == [], f"{name}: wrote {time_dirs(case)}"
    return fatal


@pytest.mark.parametrize("template", ["column", "rheology", "sphere"])
def test_template_runs(templates, tmp_path, template):
    """The unmodified templates run and write every time step."""
    case = copy(templates[template], tmp_path / template)
    run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=120)
    assert len(time_dirs(case)) == 3, time_dirs(case)


def test_laminar_turbulence_properties_run(templates, tmp_path):
    """sedFoam's turbulenceProperties of a laminar case (simulationType
    laminar, with its RAS sub-dictionary) is accepted: the column runs to its
    end."""
    case = copy(templates["column"], tmp_path / "laminar")
    write("constant/turbulenceProperties",
          TURBULENCE_RAS.replace("simulationType RAS;",
                                 "simulationType laminar;"))(case)
    run("overSedDyMFoam", case, log="log.overSedDyMFoam", timeout=120)
    assert len(time_dirs(case)) == 3, time_dirs(case)


@pytest.mark.parametrize("name,template,edit,expected", MISTAKES,
                         ids=[m[0] for m in MISTAKES])
def test_bad_input(templates, tmp_path, name, template, edit, expected):
    case = copy(templates[template], tmp_path / "case")
    edit(case)
    check_refused(case, name, expected)


# Every keyword of every dictionary misspelt --------------------------------

# (template, file, sub-dictionary or None): the material dictionaries, the
# 6-DoF coefficients and the forcesSed function object
KEYED_DICTIONARIES = [
    ("rheology", TRANSPORT, None),
    ("rheology", TRANSPORT, "phasea"),
    ("rheology", TRANSPORT, "phaseb"),
    ("rheology", INTERFACIAL, None),
    ("rheology", PP, None),
    ("rheology", RHEOLOGY, None),
    ("sphere", DYNAMIC, "sixDoFRigidBodyMotionCoeffs"),
    ("sphere", CONTROL, "functions/forces"),
]


def misspelt(key):
    """A typing mistake one edit away: the case lost (hexp for hExp), else a
    letter dropped (Fricton), else a short key's letter doubled (dd)."""
    if key.lower() != key:
        return key.lower()
    if len(key) >= 3:
        return key[:-2] + key[-1]
    return key + key[-1]


def keywords(case, rel, sub):
    out = run(f"foamDictionary {rel}" + (f" -entry {sub}" if sub else "")
              + " -keywords", case).stdout
    return [k for k in out.split() if k != "FoamFile"]


def rename(case, rel, sub, key, new):
    """Rename the entry key (a value or a sub-dictionary) of sub in rel."""
    path = f"{sub}/{key}" if sub else key
    newpath = f"{sub}/{new}" if sub else new
    value = run(f"foamDictionary {rel} -entry {path} -value", case).stdout
    run(f"foamDictionary {rel} -entry {path} -remove", case)
    run(f"foamDictionary {rel} -entry {newpath} -add "
        f"{shlex.quote(value.strip())}", case)


@pytest.mark.parametrize("template,rel,sub", KEYED_DICTIONARIES,
                         ids=[f"{t}:{r.split('/')[-1]}" + (f":{s}" if s else "")
                              for t, r, s in KEYED_DICTIONARIES])
def test_every_keyword_misspelt(templates, tmp_path, template, rel, sub):
    """Each keyword of the dictionary, misspelt in turn with its value kept,
    is refused before the first step: the message names the file, the
    misspelt keyword and the one meant ("did you mean" for an optional one,
    "Missing keyword" for a mandatory one)."""
    keys = keywords(templates[template], rel, sub)
    assert len(keys) >= 2, keys
    failed = {}
    for key in keys:
        wrong = misspelt(key)
        case = copy(templates[template], tmp_path / wrong)
        rename(case, rel, sub, key, wrong)
        try:
            fatal = check_refused(case, wrong,
                                  [rel.split("/")[-1], f"'{wrong}'"])
            assert (f"did you mean '{key}'" in fatal
                    or f"Missing keyword '{key}'" in fatal), fatal
        except AssertionError as err:
            failed[key] = str(err)[-600:]
        shutil.rmtree(case)
    assert not failed, "\n\n".join(f"{k}: {m}" for k, m in failed.items())


def numeric_value(case, rel, path):
    """The value of the entry path of rel when it is one number, else None."""
    out = run(f"foamDictionary {rel} -entry {path} -value", case,
              check=False).stdout.split()
    if len(out) != 1:
        return None
    try:
        return float(out[0])
    except ValueError:
        return None


@pytest.mark.parametrize("template,rel,sub", KEYED_DICTIONARIES,
                         ids=[f"{t}:{r.split('/')[-1]}" + (f":{s}" if s else "")
                              for t, r, s in KEYED_DICTIONARIES])
def test_every_number_out_of_range(templates, tmp_path, template, rel, sub):
    """Each numeric keyword of the dictionary set, in turn, to -1 (outside
    the range of every one of them: densities, viscosities, diameters,
    fractions, coefficients, distances, factors) is refused before the
    first step with a message that names the keyword and its valid range."""
    keys = keywords(templates[template], rel, sub)
    numeric = [k for k in keys
               if numeric_value(templates[template], rel,
                                f"{sub}/{k}" if sub else k) is not None]
    failed = {}
    for key in numeric:
        case = copy(templates[template], tmp_path / key)
        path = f"{sub}/{key}" if sub else key
        run(f"foamDictionary {rel} -entry {path} -set -1", case)
        try:
            fatal = check_refused(case, key, [rel.split("/")[-1], f"'{key}'"])
            assert "valid" in fatal, fatal
        except AssertionError as err:
            failed[key] = str(err)[-600:]
        shutil.rmtree(case)
    print(f"{len(numeric)} numeric keywords: {numeric}")
    assert not failed, "\n\n".join(f"{k}: {m}" for k, m in failed.items())


# Overset mesh without zoneID -----------------------------------------------

# The 6-DoF body of the falling sphere on the overset mesh of
# tutorialsDyM/FallingSphereOverset (only as far as the start-up checks)
OVERSET_DYNAMIC = """FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh       dynamicOversetFvMesh;
motionSolverLibs    (sixDoFRigidBodyMotionSedFoam);
motionSolver        sixDoFRigidBodyMotion;
sixDoFRigidBodyMotionCoeffs
{
    patches (sphere); innerDistance 100; outerDistance 101; rhoObject 1120;
    solver { type Newmark; }
}
"""


@pytest.fixture(scope="module")
def overset(tmp_path_factory):
    """The M0/M0 overset mesh built by the tutorial's Allrun.pre (which
    must work: it is the tutorial's own mesh step) with the sphere's
    material properties."""
    case = tmp_path_factory.mktemp("overset") / "overset"
    (case / "system").mkdir(parents=True)
    for name in ("controlDict", "fvSchemes", "fvSolution"):
        shutil.copy(OVERSET_TUTORIAL / "system" / name, case / "system")
    proc = run(f"./Allrun.pre -case '{case}' M0 M0", OVERSET_TUTORIAL,
               check=False, timeout=300)
    assert proc.returncode == 0 and (case / "0" / "zoneID").is_file(), \
        ("the overset mesh (tutorialsDyM/FallingSphereOverset/Allrun.pre) "
         f"does not build:\n{proc.stdout[-1000:]}")
    for name in ("g", "transportProperties", "ppProperties",
                 "interfacialProperties", "granularRheologyProperties"):
        shutil.copy(SPHERE_TUTORIAL / "constant" / name, case / "constant")
    (case / "constant" / "dynamicMeshDict").write_text(OVERSET_DYNAMIC)
    return case


def test_overset_without_zoneID(overset, tmp_path):
    case = copy(overset, tmp_path / "case")
    (case / "0" / "zoneID").unlink()
    check_refused(case, "overset without zoneID",
                  ["Missing field file zoneID", "dynamicMeshDict",
                   "dynamicOversetFvMesh",
                   "volScalarField", "setFields"])


def test_overset_with_zoneID_passes_that_check(overset, tmp_path):
    """Control: with zoneID the same case gets past the check (and stops at
    the next missing file, pointDisplacement, removed here)."""
    case = copy(overset, tmp_path / "case")
    (case / "0" / "pointDisplacement").unlink(missing_ok=True)
    fatal = check_refused(case, "overset without pointDisplacement",
                          ["0/pointDisplacement"])
    assert "file zoneID" not in fatal
