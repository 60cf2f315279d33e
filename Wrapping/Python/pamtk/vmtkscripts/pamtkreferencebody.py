"""pamtkreferencebody: vtkReferenceBodySource, pamtk's labeled reference body (18 tissues named
after Gabriel et al. 1996) and its landmarks."""
from . import _script


class pamtkReferenceBody(_script.FilterScript):
    ScriptName = "pamtkreferencebody"
    ScriptDoc = ("pamtk's labeled reference body (vtkReferenceBodySource): a labeled image with field "
                 "data TissueNames, and its named landmarks (point data Name)")
    Filter = "vtkReferenceBodySource"
    Options = (
        _script.Option("Height", "height", "float", "stature [mm]", range="(500.0,2500.0)"),
        _script.Option("GirthScale", "girthscale", "float", "factor of every transverse size", range="(0.5,2.0)"),
        _script.Option("Spacing", "spacing", "float", "voxel size [mm]", range="(0.5,20.0)"),
    )
    Outputs = (
        _script.Data("Image", "o", "vtkImageData", "the labeled body", io="pamtkimagewriter"),
        _script.Data("Landmarks", "landmarks", "vtkPolyData", "the landmarks (point data Name)", port=1,
                     io="vmtksurfacewriter"),
    )
