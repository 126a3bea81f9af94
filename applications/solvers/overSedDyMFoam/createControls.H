// Time-step and algorithm controls (read again every step by readControls.H)

bool adjustTimeStep = false;
scalar maxCo = 1;
scalar maxAlphaCo = 1;
scalar maxSuspensionNumber = 0.5;
bool suspensionStepReported = false;
scalar maxDeltaT = GREAT;

bool correctPhi = false;
bool ddtCorr = true;
bool moveMeshOuterCorrectors = false;
bool massFluxInterpolation = false;
bool checkMeshCourantNo = false;
bool adjustFringe = false;
label nAlphaCorr = 1;
bool contactFluxFromStepStart = false;
bool frictionOnFinalIterOnly = false;
scalar deviatoricStressStabilisation = 0;

#include "readControls.H"
