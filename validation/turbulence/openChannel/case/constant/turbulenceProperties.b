FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      turbulenceProperties.b;
}

simulationType  RAS;

RAS
{
    RASModel        twophasekEpsilon;
    turbulence      on;
    printCoeffs     on;

    twophasekEpsilonCoeffs
    {
        nutMax      1;      // no cap in clear water
    }

    twophasekOmegaCoeffs
    {
        nutMax          1;
        popeCorrection  false;  // none in a 2-D flow anyway
    }
}
