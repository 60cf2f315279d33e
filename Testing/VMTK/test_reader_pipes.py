"""pamtk's readers as pype scripts, and pamtk's readers and writers of images, meshes and tables
behind -ifile / -ofile: the ICRP 110 phantom (from ../shared, unpacked by the test fixture), a
CGAL .inr image to MetaImage, a .vtu mesh to its quality report; against the same filters
called from Python."""
import csv
import os

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkMetaImageReader

import pamtk
from pamtk import io
from pamtk.pipeline import update

from vmtkpipes import DATA, assert_same, run_command, run_vmtk

ICRP = os.environ["PAMTK_ICRP_DIR"]


def test_icrp_phantom(tmp_path):
    slice_file = os.path.join(ICRP, "AF", "AF_slice1.g4dat")
    run_vmtk("pamtkicrpphantomreader -ifile %s -mergetissues 1 -ofile af.vti -landmarksfile landmarks.vtp"
             % slice_file, tmp_path)
    reader = pamtk.vtkICRPPhantomReader()
    reader.SetFileName(slice_file)
    reader.SetMergeTissues(True)
    update(reader)
    piped = io.read(str(tmp_path / "af.vti"))
    assert_same(piped, reader.GetOutput(), where=("point",))
    names = piped.GetFieldData().GetAbstractArray("TissueNames")
    assert names is not None and names.GetNumberOfValues() > 10
    assert_same(io.read(str(tmp_path / "landmarks.vtp")), reader.GetOutputDataObject(1), where=())


def test_cgal_image_to_metaimage(tmp_path):
    liver = os.path.join(DATA, "images", "liver.inr.gz")
    run_command("pamtkcgalimagereader", "-ifile %s --pipe pamtkimagewriter -ofile liver.mha" % liver, tmp_path)
    reader = pamtk.vtkCGALImageReader()
    reader.SetFileName(liver)
    update(reader)
    back = vtkMetaImageReader()
    back.SetFileName(str(tmp_path / "liver.mha"))
    back.Update()
    assert back.GetOutput().GetDimensions() == reader.GetOutput().GetDimensions()
    numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(back.GetOutput().GetPointData().GetScalars()),
                                     numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()))


def test_mesh_file_to_its_quality(tmp_path):
    source = pamtk.vtkReferenceBodySource()
    source.SetSpacing(12.0)
    mesher = pamtk.vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(48.0)
    io.write(update(mesher), str(tmp_path / "body.vtu"))
    run_vmtk("pamtkmeshreader -ifile body.vtu --pipe pamtktetrahedralmeshquality -binwidth 10 "
             "-histogramfile histogram.csv --pipe pamtkmeshwriter -ofile quality.vtu", tmp_path)
    quality = pamtk.vtkTetrahedralMeshQuality()
    quality.SetInputData(io.read_mesh(str(tmp_path / "body.vtu")))
    quality.SetHistogramBinWidth(10.0)
    update(quality)
    assert_same(io.read_mesh(str(tmp_path / "quality.vtu")), quality.GetOutput())
    with open(str(tmp_path / "histogram.csv")) as f:
        rows = list(csv.reader(f))
    histogram = quality.GetOutputDataObject(2)
    assert len(rows) == histogram.GetNumberOfRows() + 1 and len(rows[0]) == histogram.GetNumberOfColumns()
    first = histogram.GetColumn(0)
    assert [float(r[0]) for r in rows[1:]] == [first.GetValue(k) for k in range(histogram.GetNumberOfRows())]
