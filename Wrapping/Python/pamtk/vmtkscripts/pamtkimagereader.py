"""pamtkimagereader: an image (.vti, .mha/.mhd, .nii/.nii.gz, .nrrd/.nhdr, .inr/.inr.gz, a DICOM
folder) by pamtk.io.read_image, for pipes without VMTK's compiled vmtkimagereader."""
from pamtk import io

from . import _io


class pamtkImageReader(_io.ReaderScript):
    ScriptName = "pamtkimagereader"
    ScriptDoc = ("read an image: .vti, .mha/.mhd, .nii/.nii.gz, .nrrd/.nhdr, .inr/.inr.gz or a "
                 "DICOM folder (origin and spacing kept, not the direction matrix)")
    Member, Kind, Doc, Writer = "Image", "vtkImageData", "the output image", "pamtkimagewriter"

    def read(self, path):
        return io.read_image(path)
