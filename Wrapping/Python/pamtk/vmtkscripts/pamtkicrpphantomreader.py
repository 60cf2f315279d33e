"""pamtkicrpphantomreader: vtkICRPPhantomReader, an ICRP 110 adult phantom (AM or AF) as a labeled
image, organs or tissues."""
from . import _script


class pamtkICRPPhantomReader(_script.FilterScript):
    ScriptName = "pamtkicrpphantomreader"
    ScriptDoc = ("read an ICRP 110 adult phantom (vtkICRPPhantomReader): a labeled image by organ id, or by "
                 "tissue (Gabriel et al. 1996 names), with field data TissueNames")
    Filter = "vtkICRPPhantomReader"
    Options = (
        _script.Option("InputFileName", "ifile", "str", "a slice file (its folder is read) or AM.dat / AF.dat",
                       prop="FileName", default="", required=True),
        _script.Option("Phantom", "phantom", "str", "AM or AF (empty: told by the files' names)",
                       range='["","AM","AF"]', default=""),
        _script.Option("OrganFileName", "organs", "str", "the organ table (empty: found beside the data)",
                       default=""),
        _script.Option("OrganTissueFileName", "organtissues", "str", "a tab-separated OrganId, Tissue table "
                       "(empty: pamtk's shipped table)", default=""),
        _script.Option("MergeTissues", "mergetissues", "bool", "label voxels by tissue instead of organ id"),
        _script.Option("RemoveSkin", "removeskin", "bool", "take the phantom's one-voxel skin out (for a "
                       "chain that puts a prism skin layer on the body)"),
    )
    Outputs = (
        _script.Data("Image", "o", "vtkImageData", "the labeled phantom", io="pamtkimagewriter"),
        _script.Data("Landmarks", "landmarks", "vtkPolyData", "the electrode landmarks (point data Name)",
                     port=1, io="vmtksurfacewriter"),
    )
