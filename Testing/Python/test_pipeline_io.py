"""pamtk.pipeline (errors as exceptions with VTK's text, progress bars) and pamtk.io (readers and
writers by extension), and the package's version."""
import io as stdio
import os

import pytest
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkTable
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkFiltersCore import vtkCleanPolyData

import pamtk
from pamtk import io, pipeline
from pamtk.pamtkFilters import vtkBioimpedanceSolver, vtkCenterlineGraphBuilder, vtkReferenceBodySource


def test_version_is_the_projects():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "..", "CMakeLists.txt")) as f:
        line = next(line for line in f if line.startswith("project(pamtk VERSION"))
    assert pamtk.__version__ == line.split()[2]


def test_error_carries_the_filters_message():
    solver = vtkBioimpedanceSolver()
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.update(solver, "a solve without a mesh")  # the executive: no input connection
    assert str(caught.value).startswith("a solve without a mesh failed: ")
    assert "Input port 0" in str(caught.value) or "input" in str(caught.value).lower()
    # The algorithm's own message comes first, not the executive's "returned failure".
    graph = vtkCenterlineGraphBuilder()
    graph.SetInputData(vtkPolyData())
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.update(graph)
    assert "returned failure" not in str(caught.value)
    assert caught.value.messages


def test_error_from_upstream_is_carried():
    # A bad graph upstream of a cleaning filter: the exception names the graph builder's problem.
    graph = vtkCenterlineGraphBuilder()
    graph.SetInputData(vtkPolyData())
    clean = vtkCleanPolyData()
    clean.SetInputConnection(graph.GetOutputPort(0))
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.update(clean, "cleaning the graph")
    assert "cleaning the graph failed: " in str(caught.value)
    assert any("centerline" in m.lower() or "input" in m.lower() for m in caught.value.messages)


def test_progress_bar_reports_the_filter():
    body = vtkReferenceBodySource()
    body.SetSpacing(16.0)
    stream = stdio.StringIO()
    pipeline.show_progress(True, stream)
    try:
        image = pipeline.update(body, "the reference body")
    finally:
        pipeline.show_progress(False)
    assert image.GetNumberOfPoints() > 100
    text = stream.getvalue()
    assert "the reference body [" in text and "100%" in text and "vtkReferenceBodySource" in text
    assert text.endswith("\n")
    quiet = stdio.StringIO()
    pipeline.show_progress(False, quiet)
    body.Modified()
    pipeline.update(body)  # off: nothing drawn, even with a stream given
    pipeline.show_progress(False)
    assert quiet.getvalue() == ""


def test_io_round_trips(tmp_path):
    body = vtkReferenceBodySource()
    body.SetSpacing(16.0)
    image = pipeline.update(body)
    path = io.write(image, str(tmp_path / "body.vti"))
    back = io.read_image(path)
    assert back.GetDimensions() == image.GetDimensions()
    assert io.read(path).GetNumberOfPoints() == image.GetNumberOfPoints()
    table = vtkTable()
    column = vtkDoubleArray()
    column.SetName("R")
    column.InsertNextValue(1.5)
    table.AddColumn(column)
    csv = io.write(table, str(tmp_path / "t.csv"))
    assert open(csv).read().splitlines()[0].strip('"') == "R"
    with pytest.raises(ValueError, match="written as .vti"):
        io.write(image, str(tmp_path / "body.vtp"))
    with pytest.raises(FileNotFoundError):
        io.read_mesh(str(tmp_path / "none.vtu"))
    with pytest.raises(ValueError, match="not a .vtp"):
        io.read_polydata(path)
