// The 6-DoF bodies and the PIMPLE control that may end on their convergence
// (also the control of the -postProcess mode, where the mesh is static)
#include "createBodies.H"

bodyCoupledPimpleControl pimple(mesh, bodyMotions);
