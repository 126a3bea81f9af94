FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    location    "0";
    object      U.b;
}

dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0.01 0 0);
boundaryField
{
    cylinder        { type noSlip; }
    bottom          { type fixedValue; value uniform (0.01 0 0); }
    top
    {
        // slip wall that also fixes the normal flux of the phase (n n
        // valueFraction): see tutorialsDyM/README.md, 2DCylinderUniformGranularFlow
        type            directionMixed;
        refValue        uniform (0 0 0);
        refGradient     uniform (0 0 0);
        valueFraction   uniform (0 0 0 1 0 0);
        value           uniform (0.01 0 0);
    }
    left            { type cyclic; }
    right           { type cyclic; }
    frontAndBack    { type empty; }
}
