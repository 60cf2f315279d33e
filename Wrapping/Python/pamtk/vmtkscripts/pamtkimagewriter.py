"""pamtkimagewriter: an image as VTK XML (.vti) or MetaImage (.mha/.mhd)."""
from vtkmodules.vtkIOImage import vtkMetaImageWriter

from pamtk import io

from . import _io


class pamtkImageWriter(_io.WriterScript):
    ScriptName = "pamtkimagewriter"
    ScriptDoc = "write an image: .vti (VTK XML, with its field data) or .mha/.mhd (MetaImage)"
    Member, Kind, Doc, Reader = "Image", "vtkImageData", "the input image", "pamtkimagereader"

    def write(self, data, path):
        if path.lower().endswith((".mha", ".mhd")):
            writer = vtkMetaImageWriter()
            writer.SetFileName(path)
            writer.SetInputData(data)
            writer.Write()
            if writer.GetErrorCode():
                raise OSError("cannot write %s" % path)
            return
        io.write(data, path)
