FoamFile { version 2.0; format ascii; class volScalarField; object omega.b; }
dimensions [0 0 -1 0 0 0 0];
internalField uniform 100;
boundaryField
{
    cylinder { type omegaWallFunction; value uniform 100; }
    bottom { type zeroGradient; }
    top { type zeroGradient; }
    left { type cyclic; }
    right { type cyclic; }
    frontAndBack { type empty; }
}
