FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      omega.b;
}

dimensions      [0 0 -1 0 0 0 0];
internalField   uniform 3.4;
boundaryField
{
    inlet           { type cyclic; }
    outlet          { type cyclic; }
    bottom          { type omegaWallFunction; value uniform 3.4; }
    surface         { type zeroGradient; }
    frontAndBack    { type empty; }
}
