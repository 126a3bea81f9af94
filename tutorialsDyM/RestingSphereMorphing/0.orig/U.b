FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    object      U.b;
}

dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    sphere          { type movingWallVelocity; value uniform (0 0 0); }
    walls           { type noSlip; }
}
