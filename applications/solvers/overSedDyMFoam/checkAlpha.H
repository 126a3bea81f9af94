// The initial volume fraction must lie in [0, alphaMax] (ppProperties)
{
    const scalar alphaLow = gMin(alpha.primitiveField());
    const scalar alphaHigh = gMax(alpha.primitiveField());

    if (alphaLow < 0 || alphaHigh > alphaMax)
    {
        label badCell = -1;
        forAll(alpha, celli)
        {
            if (alpha[celli] < 0 || alpha[celli] > alphaMax)
            {
                badCell = celli;
                break;
            }
        }

        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, alpha.objectPath(), -1, -1)
            << "Initial " << alpha.name() << " outside [0, alphaMax = "
            << alphaMax << "] (alphaMax from " << ppProperties.name() << ")"
            << nl << "    min " << alphaLow << ", max " << alphaHigh;
        if (badCell >= 0)
        {
            FatalIOError
                << nl << "    e.g. cell " << badCell << " at "
                << mesh.C()[badCell] << ": " << alpha[badCell];
        }
        FatalIOError << nl << exit(FatalIOError);
    }
}
