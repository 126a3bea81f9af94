FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    object      U.b;
}

dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0.45 0 0);
boundaryField
{
    inlet           { type cyclic; }
    outlet          { type cyclic; }
    bottom          { type noSlip; }
    surface         { type slip; }
    frontAndBack    { type empty; }
}
