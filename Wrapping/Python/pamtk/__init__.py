"""pamtk: the Personalized Anatomical Modeling Toolkit.

VTK pipeline filters that turn medical images and reference anatomy into simulation-ready
models. Every class is a vtkAlgorithm and connects to VTK's own classes::

    import vtk, pamtk
    reader = vtk.vtkXMLPolyDataReader(FileName="centerlines.vtp")
    graph = pamtk.vtkCenterlineGraphBuilder()
    graph.SetInputConnection(reader.GetOutputPort())
"""
# VTK's core first, so the wrapped pamtk classes find their base classes (as vtk-dicom does).
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .pamtkFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
