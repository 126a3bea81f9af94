FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      epsilon.b;
}

dimensions      [0 2 -3 0 0 0 0];
internalField   uniform 4e-4;
boundaryField
{
    inlet           { type cyclic; }
    outlet          { type cyclic; }
    bottom          { type epsilonWallFunction; value uniform 4e-4; }
    surface         { type zeroGradient; }
    frontAndBack    { type empty; }
}
