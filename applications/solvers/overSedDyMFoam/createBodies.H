// The 6-DoF bodies of sixDoFRigidBodyMotionSedFoam: the motion solvers of
// that type registered on the mesh (none on a static mesh), in name order
UPtrList<sixDoFRigidBodyMotionSedSolver> bodyMotions;
{
    HashTable<sixDoFRigidBodyMotionSedSolver*> found
    (
        mesh.lookupClass<sixDoFRigidBodyMotionSedSolver>()
    );
    bodyMotions.setSize(found.size());
    label bodyi = 0;
    for (const word& name : found.sortedToc())
    {
        bodyMotions.set(bodyi++, found[name]);
    }
}
