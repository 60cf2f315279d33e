"""pamtkanthropometricscaling: vtkAnthropometricScaling, a labeled reference body scaled part by
part (Drillis-Contini's seven parts, or the user's) to a patient's heights and widths."""
from . import _script


class pamtkAnthropometricScaling(_script.FilterScript):
    ScriptName = "pamtkanthropometricscaling"
    ScriptDoc = ("scale a labeled reference body part by part to a patient (vtkAnthropometricScaling): "
                 "each part's height, its widths about the body axis, blended across the borders")
    Filter = "vtkAnthropometricScaling"
    Inputs = (_script.Data("Image", "i", "vtkImageData", "the input labeled reference body (z the body "
                           "axis, feet low)", io="pamtkimagereader"),)
    Options = (
        _script.Option("ArrayName", "array", "str", "the point array of labels (none: the scalars)"),
        _script.Option("PatientParts", "patientparts", "float", "the seven default parts, feet first "
                       "(feet, shanks, thighs, pelvis, trunk, neck, head): the patient's height [mm] and "
                       "width factors x y of each", length=-1, default=[], multiple=3,
                       apply=_script.adder("RemoveAllPatientParts", "AddPatientPart", 3)),
        _script.Option("Parts", "parts", "float", "user parts instead: reference bottom z, top z, patient "
                       "height, width factors x y of each", length=-1, default=[], multiple=5,
                       apply=_script.adder("RemoveAllParts", "AddPart", 5)),
        _script.Option("UseBodyCentroid", "usebodycentroid", "bool", "scale widths about the body's "
                       "centroid (x, y); off: about -bodyaxis"),
        _script.Option("BodyAxis", "bodyaxis", "float", "the axis (x y) widths scale about without the "
                       "centroid", length=2),
        _script.Option("BlendLength", "blendlength", "float", "length over which the width factors change "
                       "at a part border (image units)", range="(0.0,)"),
    )
    Outputs = (_script.Data("Image", "o", "vtkImageData", "the scaled body", io="pamtkimagewriter"),)
