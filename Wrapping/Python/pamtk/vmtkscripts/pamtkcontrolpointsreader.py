"""pamtkcontrolpointsreader: control points of vtkPiecewiseAffineImageWarp from CSV (columns
PlaneId, PatientX/Y/Z, ReferenceX/Y/Z, one row per point), by pamtk.personalization."""
from pamtk import personalization

from . import _io


class pamtkControlPointsReader(_io.ReaderScript):
    ScriptName = "pamtkcontrolpointsreader"
    ScriptDoc = ("read control planes from CSV: columns PlaneId, PatientX, PatientY, PatientZ, "
                 "ReferenceX, ReferenceY, ReferenceZ, one row per point")
    Member, Kind, Doc, Writer = "ControlPoints", "vtkPolyData", "the control points", "vmtksurfacewriter"

    def read(self, path):
        if path.endswith(".mrk.json"):
            raise ValueError("a 3D Slicer markups file holds one point set: pair the patient's and the "
                             "reference's with pamtk.personalization.read_control_points and "
                             "write_control_points_csv, then read the CSV")
        return personalization.control_points(personalization.read_control_points(path))
