"""pamtkpiecewiseaffinewarp: vtkPiecewiseAffineImageWarp, an image warped by control planes
(Delaunay triangles with one affine map each, blended between planes, folds untangled)."""
import pamtk

from . import _script

_F = pamtk.vtkPiecewiseAffineImageWarp


class pamtkPiecewiseAffineWarp(_script.FilterScript):
    ScriptName = "pamtkpiecewiseaffinewarp"
    ScriptDoc = ("warp an image by control planes (vtkPiecewiseAffineImageWarp): one affine map per "
                 "Delaunay triangle of each plane, blended between planes, folds untangled so that "
                 "every voxel's Jacobian is positive")
    Filter = "vtkPiecewiseAffineImageWarp"
    Inputs = (
        _script.Data("Image", "i", "vtkImageData", "the input reference image (labels or intensities)",
                     io="pamtkimagereader"),
        _script.Data("ControlPoints", "controlpoints", "vtkPolyData", "the control points: the patient's "
                     "positions, point data ReferencePosition and PlaneId", port=1,
                     io="pamtkcontrolpointsreader"),
        _script.Data("ReferenceImage", "geometry", "vtkImageData", "optional image whose grid the output "
                     "takes (e.g. the patient's)", port=2, io="pamtkimagereader", required=False),
    )
    Options = (
        _script.Option("ArrayName", "array", "str", "the point array to warp (none: the scalars)"),
        _script.Choice("Interpolation", "interpolation", "nearest (labels) or linear (intensities)",
                       {"nearest": _F.NEAREST, "linear": _F.LINEAR}),
        _script.Option("OutsideValue", "outsidevalue", "float", "the value where the reference position "
                       "leaves the input"),
        _script.Option("AuxiliaryGridSpacing", "auxiliaryspacing", "float", "spacing of the auxiliary points "
                       "for untangling (0: a twentieth of the image box)", range="(0.0,)"),
        _script.Option("RepairBlend", "repairblend", "bool", "repair folds of the blend between two planes"),
        _script.Option("ProduceDisplacementField", "displacement", "bool", "fill -displacementfile's image "
                       "with the displacement field (reference - output position)"),
    )
    Outputs = (
        _script.Data("Image", "o", "vtkImageData", "the warped image", io="pamtkimagewriter"),
        _script.Data("DisplacementField", "displacementfield", "vtkImageData", "the displacement field "
                     "(with -displacement 1)", port=1, io="pamtkimagewriter"),
        _script.Data("Triangulations", "triangulations", "vtkPolyData", "the planes' triangulations, "
                     "before and after", port=2, io="vmtksurfacewriter"),
    )
