FoamFile { version 2.0; format ascii; class volScalarField; object k.b; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0.006;
boundaryField
{
    cylinder { type kqRWallFunction; value uniform 0.006; }
    bottom { type zeroGradient; }
    top { type zeroGradient; }
    left { type cyclic; }
    right { type cyclic; }
    frontAndBack { type empty; }
}
