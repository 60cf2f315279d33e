"""vtkVesselSegmentation through the pamtk package: VMTK's carotid image segmented from three
seeds within a voxel of VMTK's surface, the window and level-set reports, the level-set image;
errors."""
import os

import numpy
import pytest
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator, vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNIFTIImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataReader
from vtkmodules.util import numpy_support

import pamtk
from pamtk import graphs

DATA = os.path.join(os.path.dirname(__file__), "..", "Data")
SEEDS_RAS = ((222.1, 175.9, 21.7), (234.4, 101.3, 29.0), (210.2, 103.0, 31.7))


def carotid_image():
    """The carotid MetaImage in VMTK's RAS frame (direction diag(-1, -1, 1): origin x, y negated)."""
    reader = vtkMetaImageReader()
    reader.SetFileName(graphs.CAROTID_IMAGE)
    reader.Update()
    image = vtkImageData()
    image.ShallowCopy(reader.GetOutput())
    ox, oy, oz = reader.GetOutput().GetOrigin()
    image.SetOrigin(-ox, -oy, oz)
    return image


def mean_distance(a, b):
    locator = vtkCellLocator()
    locator.SetDataSet(b)
    locator.BuildLocator()
    total = 0.0
    for i in range(a.GetNumberOfPoints()):
        closest, cell, sub, d2 = [0.0] * 3, reference(0), reference(0), reference(0.0)
        locator.FindClosestPoint(a.GetPoint(i), closest, cell, sub, d2)
        total += float(d2) ** 0.5
    return total / a.GetNumberOfPoints()


def test_carotid_within_a_voxel_of_vmtk():
    image = carotid_image()
    segmentation = pamtk.vtkVesselSegmentation()
    segmentation.SetInputData(image)
    for seed in SEEDS_RAS:
        segmentation.AddSeed(*seed)
    segmentation.Update()
    ours = segmentation.GetOutput()
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "surfaces", "aorta-surface.vtp"))
    reader.Update()
    symmetric = 0.5 * (mean_distance(ours, reader.GetOutput()) + mean_distance(reader.GetOutput(), ours))
    print("measured: mean symmetric distance to VMTK's surface %.3f mm (voxel %.3f mm)" % (symmetric, image.GetSpacing()[0]))
    assert symmetric <= image.GetSpacing()[0]
    fd = ours.GetFieldData()
    assert fd.GetArray("WindowLower").GetValue(0) < fd.GetArray("WindowUpper").GetValue(0)
    level_set = segmentation.GetOutputDataObject(1)
    phi = numpy_support.vtk_to_numpy(level_set.GetPointData().GetArray("LevelSet"))
    assert phi.size == image.GetNumberOfPoints() and (phi < 0).sum() > 1000
    # Without clipping between the seeds the vessels run on towards the image's ends.
    clipped = ours.GetBounds()
    segmentation.ClipBetweenSeedsOff()
    segmentation.Update()
    unclipped = segmentation.GetOutput().GetBounds()
    print("measured: y extent clipped %.1f mm, unclipped %.1f mm" % (clipped[3] - clipped[2], unclipped[3] - unclipped[2]))
    assert unclipped[3] - unclipped[2] > clipped[3] - clipped[2] + 20.0


def test_automatic_seeding_takes_the_largest_region_of_the_window():
    """No seed, the window given: the largest connected region of it, which on this image is the
    carotid tree (VMTK's surface lies on it: its points within a voxel of ours on average)."""
    image = carotid_image()
    segmentation = pamtk.vtkVesselSegmentation()
    segmentation.SetInputData(image)
    segmentation.SetLower(1166.0)
    segmentation.SetUpper(2504.0)
    segmentation.Update()
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "surfaces", "aorta-surface.vtp"))
    reader.Update()
    d = mean_distance(reader.GetOutput(), segmentation.GetOutput())
    print("measured: automatic seeding: VMTK's surface %.3f mm from ours on average" % d)
    assert d <= image.GetSpacing()[0]


def test_errors():
    segmentation = pamtk.vtkVesselSegmentation()
    segmentation.SetInputData(carotid_image())
    assert not segmentation.GetExecutive().Update()  # no seed and no window
    segmentation.AddSeed(0.0, 0.0, 0.0)  # outside the image
    assert not segmentation.GetExecutive().Update()
    # A seed in the dark corner of the image, outside the lumen's window.
    segmentation.RemoveAllSeeds()
    segmentation.AddSeed(*SEEDS_RAS[0])
    segmentation.AddSeed(157.4, 25.5, 1.5)
    segmentation.SetLower(1000.0)
    segmentation.SetUpper(3000.0)
    assert not segmentation.GetExecutive().Update()
    nan = carotid_image()
    values = numpy_support.vtk_to_numpy(nan.GetPointData().GetScalars())
    values[100] = numpy.nan
    nan.GetPointData().GetScalars().Modified()
    segmentation.SetInputData(nan)
    segmentation.RemoveAllSeeds()
    segmentation.AddSeed(*SEEDS_RAS[0])
    assert not segmentation.GetExecutive().Update()


def test_read_image_formats(tmp_path):
    """The readers the segmentation takes its images from: .mha, and .nii / .vti written back."""
    from pamtk import meshing

    image = meshing.read_image(graphs.CAROTID_IMAGE)
    assert image.GetDimensions() == (157, 393, 34)
    for writer, name in ((vtkNIFTIImageWriter(), "carotid.nii.gz"), (vtkXMLImageDataWriter(), "carotid.vti")):
        writer.SetInputData(image)
        writer.SetFileName(str(tmp_path / name))
        writer.Write()
        back = meshing.read_image(str(tmp_path / name))
        assert back.GetDimensions() == image.GetDimensions(), name
        assert back.GetPointData().GetScalars().GetRange() == pytest.approx(image.GetPointData().GetScalars().GetRange())
