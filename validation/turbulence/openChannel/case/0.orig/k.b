FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      k.b;
}

dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 1.3e-3;
boundaryField
{
    inlet           { type cyclic; }
    outlet          { type cyclic; }
    bottom          { type kqRWallFunction; value uniform 1.3e-3; }
    surface         { type zeroGradient; }
    frontAndBack    { type empty; }
}
