"""Body meshing helpers: read a labeled image by its file extension, per-material statistics
of a tetrahedral mesh."""
import os

import vtk


def read_label_image(path):
    """Reads a labeled image (.nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vti) with VTK's readers;
    returns the vtkImageData. Raises ValueError for another extension or a failed read."""
    name = path.lower()
    if name.endswith((".nii", ".nii.gz")):
        reader = vtk.vtkNIFTIImageReader()
    elif name.endswith((".nrrd", ".nhdr")):
        reader = vtk.vtkNrrdReader()
    elif name.endswith((".mha", ".mhd")):
        reader = vtk.vtkMetaImageReader()
    elif name.endswith(".vti"):
        reader = vtk.vtkXMLImageDataReader()
    else:
        raise ValueError("%s: read .nii/.nii.gz, .nrrd, .mha/.mhd or .vti labeled images" % path)
    if not os.path.exists(path):
        raise ValueError("%s does not exist" % path)
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise ValueError("%s: no voxels read" % path)
    return image


def material_volumes(grid):
    """Volume per Material of a tetrahedral vtkUnstructuredGrid: {material: volume}."""
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetTetQualityMeasureToVolume()
    quality.Update()
    volume = quality.GetOutput().GetCellData().GetArray("Quality")
    material = grid.GetCellData().GetArray("Material")
    totals = {}
    for c in range(grid.GetNumberOfCells()):
        m = int(material.GetValue(c))
        totals[m] = totals.get(m, 0.0) + volume.GetValue(c)
    return totals


def voxel_volumes(image, array=None):
    """Volume per label > 0 of a labeled vtkImageData: {label: count x voxel volume}."""
    labels = image.GetPointData().GetArray(array) if array else image.GetPointData().GetScalars()
    sx, sy, sz = image.GetSpacing()
    counts = {}
    for p in range(labels.GetNumberOfTuples()):
        label = int(labels.GetTuple1(p))
        if label:
            counts[label] = counts.get(label, 0) + 1
    return {label: n * abs(sx * sy * sz) for label, n in counts.items()}
