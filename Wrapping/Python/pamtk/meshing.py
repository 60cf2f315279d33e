"""Body meshing helpers: read a labeled image by its file extension, per-material statistics
of a tetrahedral mesh."""
from vtkmodules.vtkCommonCore import vtkIntArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

from .io import read_image  # noqa: F401 - pamtk.meshing's reader, as before


def landmarks(points):
    """The named landmarks of vtkReferenceBodySource's output 1 (a vtkPolyData with point data
    Name) as {name: (x, y, z)} [mm]."""
    names = points.GetPointData().GetAbstractArray("Name")
    return {names.GetValue(i): points.GetPoint(i) for i in range(points.GetNumberOfPoints())}


def read_tissue_table(path):
    """Reads a label -> tissue table: one `label<TAB>name` (or `label,name`) per line, `#`
    comments; names as in Gabriel et al. 1996 (Filters/Bioimpedance/Data). Returns {label: name}."""
    table = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split("\t") if "\t" in line else line.split(",", 1)
            try:
                table[int(parts[0])] = parts[1].strip()
            except (ValueError, IndexError):
                raise ValueError("%s:%d: expected `label<TAB>name`, got %r" % (path, number, line))
    return table


def tissue_table(table):
    """A {label: name} dict as the vtkTable (columns Label, Tissue) vtkAssignTissueNames takes."""
    result, labels, names = vtkTable(), vtkIntArray(), vtkStringArray()
    labels.SetName("Label")
    names.SetName("Tissue")
    for label in sorted(table):
        labels.InsertNextValue(label)
        names.InsertNextValue(table[label])
    result.AddColumn(labels)
    result.AddColumn(names)
    return result


def set_tissue_names(image, table):
    """Puts field data TissueNames (indexed by label, "Background" for 0, "" where unnamed) on a
    labeled image through vtkAssignTissueNames; raises ValueError with the filter's message where
    it fails (a label of the image without a row)."""
    from .pamtkFilters import vtkAssignTissueNames
    from .pipeline import PipelineError, update
    names = vtkAssignTissueNames()
    names.SetInputData(image)
    names.SetInputData(1, tissue_table(table))
    try:
        update(names, "naming the tissues")
    except PipelineError as error:
        raise ValueError("the tissue table does not fit the image: %s" % error) from None
    image.GetFieldData().RemoveArray("TissueNames")
    image.GetFieldData().AddArray(names.GetOutput().GetFieldData().GetAbstractArray("TissueNames"))
    return image


def read_label_image(path, tissue_table=None):
    """Reads a labeled image (read_image's formats); with tissue_table (a path, see
    read_tissue_table, or a {label: name} dict) sets TissueNames. Returns the vtkImageData.
    Raises ValueError for another extension, a failed read or a bad table."""
    image = read_image(path)
    if tissue_table is not None:
        table = tissue_table if isinstance(tissue_table, dict) else read_tissue_table(tissue_table)
        present = set(voxel_volumes(image))
        missing = sorted(present - set(table))
        if missing:
            raise ValueError("labels %s of %s have no row in the tissue table" % (missing, path))
        set_tissue_names(image, table)
    return image


def tet_quality(grid, measure="MinAngle"):
    """A vtkMeshQuality tet measure of every cell of a tetrahedral grid ("MinAngle": the
    smallest dihedral angle [deg], "Volume", or any SetTetQualityMeasureTo... name): the
    vtkDataArray, one value per cell."""
    quality = vtkMeshQuality()
    quality.SetInputData(grid)
    getattr(quality, "SetTetQualityMeasureTo" + measure)()
    quality.Update()
    return quality.GetOutput().GetCellData().GetArray("Quality")


def material_volumes(grid):
    """Volume per Material of a tetrahedral vtkUnstructuredGrid: {material: volume}."""
    volume = tet_quality(grid, "Volume")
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
