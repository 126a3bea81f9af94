FoamFile { version 2.0; format ascii; class volScalarField; object nut.b; }
dimensions [0 2 -1 0 0 0 0];
internalField uniform 0;
boundaryField
{
    cylinder { type nutkWallFunction; value uniform 0; }
    bottom { type calculated; value uniform 0; }
    top { type calculated; value uniform 0; }
    left { type cyclic; }
    right { type cyclic; }
    frontAndBack { type empty; }
}
