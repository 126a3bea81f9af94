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
    RASModel        twophasekOmega;
    turbulence      on;
    printCoeffs     on;

    twophasekOmegaCoeffs
    {
        nutMax          1;      // no cap in clear water
        popeCorrection  false;  // none in a 2-D flow
    }
}
