FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      nut.b;
}

dimensions      [0 2 -1 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    inlet           { type cyclic; }
    outlet          { type cyclic; }
    bottom          { type nutkWallFunction; value uniform 0; }
    surface         { type calculated; value uniform 0; }
    frontAndBack    { type empty; }
}
