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

    twophaseMixingLengthCoeffs
    {
        kappaLM     0.41;   // von Karman's constant of clear water (sedFoam's
                            // default 0.225 is for sheet flows)
    }
}
