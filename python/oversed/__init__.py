"""Post-processing helpers of overSedDyMFoam: OpenFOAM file reading
(oversed.foam), the ten Cate et al. (2002) falling-sphere reference
(oversed.tencate) and plots."""
