"""pamtkmeshwriter: a volume mesh as .vtu."""
from pamtk import io

from . import _io


class pamtkMeshWriter(_io.WriterScript):
    ScriptName = "pamtkmeshwriter"
    ScriptDoc = "write a volume mesh (.vtu: VTK XML unstructured grid)"
    Member, Kind, Doc, Reader = "Mesh", "vtkUnstructuredGrid", "the input mesh", "pamtkmeshreader"

    def write(self, data, path):
        io.write(data, path)
