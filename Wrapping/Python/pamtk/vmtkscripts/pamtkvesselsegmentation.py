"""pamtkvesselsegmentation: vtkVesselSegmentation (ITK), a CT or MR volume and seeds in the vessels
-> the lumen's surface: intensity window, the connected region between the seeds, a threshold
level set, marching cubes, smoothing."""
from . import _script


class pamtkVesselSegmentation(_script.FilterScript):
    ScriptName = "pamtkvesselsegmentation"
    ScriptDoc = ("segment vessels from seed points (vtkVesselSegmentation, ITK): intensity window, "
                 "connected region between the seeds, threshold level set, marching cubes, smoothing")
    Filter = "vtkVesselSegmentation"
    Inputs = (_script.Data("Image", "i", "vtkImageData", "the input CT or MR volume (scalars)",
                           io="pamtkimagereader"),)
    Options = (
        _script.Option("Seeds", "seeds", "float", "seed points inside the vessels (x y z each; the first "
                       "is the inlet)", length=-1, default=[], multiple=3,
                       apply=_script.adder("RemoveAllSeeds", "AddSeed", 3)),
        _script.Option("Lower", "lower", "float", "the lumen's lowest intensity (lower >= upper: the "
                       "window from the seeds)"),
        _script.Option("Upper", "upper", "float", "the lumen's highest intensity"),
        _script.Option("WindowSigmas", "windowsigmas", "float", "automatic window: the seeds' mean -/+ this "
                       "many standard deviations", range="(0.0,)"),
        _script.Option("ClipBetweenSeeds", "clipbetweenseeds", "bool", "keep only the vessel between the "
                       "first seed and the others"),
        _script.Option("EndMargin", "endmargin", "float", "geodesic detour allowed between seeds",
                       range="(0.0,)"),
        _script.Option("PropagationScaling", "propagation", "float", "level set: propagation weight"),
        _script.Option("CurvatureScaling", "curvature", "float", "level set: curvature (smoothing) weight"),
        _script.Option("MaximumIterations", "iterations", "int", "level set: iteration limit",
                       range="(0,100000)"),
        _script.Option("MaximumRMSError", "rmserror", "float", "level set: RMS change to stop at",
                       range="(0.0,)"),
        _script.Option("SmoothingIterations", "smoothingiterations", "int", "windowed-sinc smoothing "
                       "passes of the surface", range="(0,1000)"),
    )
    Outputs = (
        _script.Data("Surface", "o", "vtkPolyData", "the lumen surface", io="vmtksurfacewriter"),
        _script.Data("LevelSets", "levelsets", "vtkImageData", "the final level set (negative inside)",
                     port=1, io="pamtkimagewriter"),
    )
