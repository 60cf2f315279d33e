"""pamtk: the Personalized Anatomical Modeling Toolkit.

VTK pipeline filters that turn medical images and reference anatomy into simulation-ready
models. Every class is a vtkAlgorithm and connects to VTK's own classes::

    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    import pamtk
    from pamtk.pipeline import update
    reader = vtkXMLPolyDataReader(FileName="centerlines.vtp")
    graph = pamtk.vtkCenterlineGraphBuilder()
    graph.SetInputConnection(reader.GetOutputPort())
    update(graph)  # raises pamtk.pipeline.PipelineError with VTK's message if a filter fails

pamtk.io reads and writes images, meshes and tables; pamtk.meshing, pamtk.bioimpedance,
pamtk.personalization, pamtk.anatomy, pamtk.graphs and pamtk.femoral hold the chains of the
paper; `python3 -m pamtk` is the command line; pamtk.vmtkscripts the filters as VMTK pype scripts
(vmtk vmtksurfacereader -ifile s.stl --pipe pamtkvoronoicenterlines --pipe pamtkcenterlinegraph).
"""
# VTK's core first, so the wrapped pamtk classes find their base classes (as vtk-dicom does).
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .pamtkFilters import *  # noqa: F401,F403

from ._version import __version__  # noqa: F401 - the project's version (CMakeLists.txt)
