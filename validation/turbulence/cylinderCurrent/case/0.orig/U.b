FoamFile { version 2.0; format ascii; class volVectorField; object U.b; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (2 0 0);
boundaryField
{
    cylinder { type noSlip; }
    bottom { type slip; }
    top { type slip; }
    left { type cyclic; }
    right { type cyclic; }
    frontAndBack { type empty; }
}
