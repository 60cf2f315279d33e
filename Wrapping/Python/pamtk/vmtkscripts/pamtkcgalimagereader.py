"""pamtkcgalimagereader: vtkCGALImageReader, CGAL's .inr / .inr.gz labeled images."""
from . import _script


class pamtkCGALImageReader(_script.FilterScript):
    ScriptName = "pamtkcgalimagereader"
    ScriptDoc = "read CGAL's .inr / .inr.gz images (vtkCGALImageReader)"
    Filter = "vtkCGALImageReader"
    Options = (_script.Option("InputFileName", "ifile", "str", "the .inr or .inr.gz file", prop="FileName",
                              default=""),)
    Outputs = (_script.Data("Image", "o", "vtkImageData", "the image", io="pamtkimagewriter"),)

    def Configure(self, f):
        if not self.InputFileName:
            self.PrintError("Error: %s: no InputFileName (give -ifile FILE)." % self.ScriptName)
