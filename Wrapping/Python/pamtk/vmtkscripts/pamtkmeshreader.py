"""pamtkmeshreader: a volume mesh (.vtu), for pipes without VMTK's compiled vmtkmeshreader."""
from pamtk import io

from . import _io


class pamtkMeshReader(_io.ReaderScript):
    ScriptName = "pamtkmeshreader"
    ScriptDoc = "read a volume mesh (.vtu: VTK XML unstructured grid)"
    Member, Kind, Doc, Writer = "Mesh", "vtkUnstructuredGrid", "the output mesh", "pamtkmeshwriter"

    def read(self, path):
        return io.read_mesh(path)
