"""pamtkassigntissuenames: vtkAssignTissueNames, a real segmentation's label -> tissue table as
the image's field data TissueNames (the body chain's contract)."""
from . import _script


class pamtkAssignTissueNames(_script.FilterScript):
    ScriptName = "pamtkassigntissuenames"
    ScriptDoc = ("name a labeled image's tissues (vtkAssignTissueNames): field data TissueNames from a "
                 "label -> tissue table (names as in Gabriel et al. 1996)")
    Filter = "vtkAssignTissueNames"
    Inputs = (
        _script.Data("Image", "i", "vtkImageData", "the input labeled image", io="pamtkimagereader"),
        _script.Data("TissueTable", "tissuetable", "vtkTable", "the label -> tissue table: columns Label "
                     "and Tissue", port=1, io="pamtktablereader"),
    )
    Options = (_script.Option("LabelArrayName", "labelarray", "str", "the point array of labels (none: "
                              "the scalars)"),)
    Outputs = (_script.Data("Image", "o", "vtkImageData", "the image with TissueNames", io="pamtkimagewriter"),)
