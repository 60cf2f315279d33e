"""pamtkcgalimagereader: vtkCGALImageReader, CGAL's .inr / .inr.gz labeled images."""
from . import _script


class pamtkCGALImageReader(_script.FilterScript):
    ScriptName = "pamtkcgalimagereader"
    ScriptDoc = "read CGAL's .inr / .inr.gz images (vtkCGALImageReader)"
    Filter = "vtkCGALImageReader"
    Options = (_script.Option("InputFileName", "ifile", "str", "the .inr or .inr.gz file", prop="FileName",
                              default="", required=True),)
    Outputs = (_script.Data("Image", "o", "vtkImageData", "the image", io="pamtkimagewriter"),)
