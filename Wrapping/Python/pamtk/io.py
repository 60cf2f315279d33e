"""Reading and writing pamtk's data: images, meshes, polydata and tables, by extension.

- `read_image`: .nii/.nii.gz, .nrrd/.nhdr, .mha/.mhd, .vti, .inr/.inr.gz (CGAL's, by pamtk's
  vtkCGALImageReader) or a folder of DICOM slices;
- `read_polydata` (.vtp), `read_mesh` (.vtu), `read` (any of VTK's XML files by extension);
- `write` (vtkImageData -> .vti, vtkUnstructuredGrid -> .vtu, vtkPolyData -> .vtp, vtkTable ->
  .csv), `write_polydata`, `write_table_csv`.

Readers raise FileNotFoundError for a missing file and ValueError for a file that reads as
nothing; writers raise OSError when VTK cannot write.
"""
import csv
import os

from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkDICOMImageReader, vtkMetaImageReader, vtkNIFTIImageReader, vtkNrrdReader
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLImageDataWriter, vtkXMLPolyDataReader,
                                 vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader,
                                 vtkXMLUnstructuredGridWriter)

_XML_READERS = {".vti": vtkXMLImageDataReader, ".vtp": vtkXMLPolyDataReader, ".vtu": vtkXMLUnstructuredGridReader}
_XML_WRITERS = {"vtkImageData": (".vti", vtkXMLImageDataWriter), "vtkPolyData": (".vtp", vtkXMLPolyDataWriter),
                "vtkUnstructuredGrid": (".vtu", vtkXMLUnstructuredGridWriter)}


def _write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        raise OSError("cannot write %s" % path)
    return path


def _exists(path):
    if not os.path.exists(path):
        raise FileNotFoundError("no such file: %s" % path)


def read(path):
    """A VTK XML file (.vti, .vtp, .vtu) by its extension."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in _XML_READERS:
        raise ValueError("%s: read .vti, .vtp or .vtu (read_image reads other image formats)" % path)
    _exists(path)
    reader = _XML_READERS[ext]()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfPoints() == 0:
        raise ValueError("%s holds no points (is it a VTK XML %s file?)" % (path, ext))
    return data


def read_polydata(path):
    """Reads a .vtp file."""
    if not path.lower().endswith(".vtp"):
        raise ValueError("%s: not a .vtp file" % path)
    return read(path)


def read_mesh(path):
    """Reads a .vtu file (a tetrahedral mesh)."""
    if not path.lower().endswith(".vtu"):
        raise ValueError("%s: not a .vtu file" % path)
    return read(path)


def read_image(path):
    """Reads an image by its extension with VTK's readers: .nii/.nii.gz, .nrrd/.nhdr, .mha/.mhd,
    .vti, a folder of DICOM slices (vtkDICOMImageReader), and .inr/.inr.gz (CGAL's, with pamtk's
    vtkCGALImageReader). Orientation: VTK 9.1's readers keep origin and spacing, not the
    direction matrix. Returns the vtkImageData; raises ValueError for another extension or a
    failed read."""
    name = path.lower()
    if os.path.isdir(path):
        reader = vtkDICOMImageReader()
        reader.SetDirectoryName(path)
    elif name.endswith((".inr", ".inr.gz")):
        from .pamtkFilters import vtkCGALImageReader
        reader = vtkCGALImageReader()
    elif name.endswith((".nii", ".nii.gz")):
        reader = vtkNIFTIImageReader()
    elif name.endswith((".nrrd", ".nhdr")):
        reader = vtkNrrdReader()
    elif name.endswith((".mha", ".mhd")):
        reader = vtkMetaImageReader()
    elif name.endswith(".vti"):
        reader = vtkXMLImageDataReader()
    else:
        raise ValueError("%s: read .nii/.nii.gz, .nrrd, .mha/.mhd, .vti, .inr/.inr.gz or a DICOM folder" % path)
    if not os.path.exists(path):
        raise ValueError("%s does not exist" % path)
    if not os.path.isdir(path):
        reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise ValueError("%s: no voxels read" % path)
    return image


def write(data, path):
    """Writes vtkImageData (.vti), vtkPolyData (.vtp), vtkUnstructuredGrid (.vtu) or vtkTable
    (.csv); the extension must match the data. Returns the path."""
    if data.IsA("vtkTable"):
        return write_table_csv(data, path)
    for kind, (ext, writer_class) in _XML_WRITERS.items():
        if data.IsA(kind):
            if not path.lower().endswith(ext):
                raise ValueError("%s: a %s is written as %s" % (path, kind, ext))
            return _write(writer_class(), data, path)
    raise ValueError("%s: pamtk.io writes vtkImageData, vtkPolyData, vtkUnstructuredGrid or vtkTable, not %s"
                     % (path, data.GetClassName()))


def write_polydata(data, path):
    """Writes a .vtp file."""
    return write(data, path)


def _column_values(array, rows):
    """A table column as rows of Python values: ints, floats (full precision) or strings; a column
    of k components as k values per row."""
    if array.IsA("vtkDataArray"):
        values = numpy_support.vtk_to_numpy(array).tolist()
        return [v if isinstance(v, list) else [v] for v in values]
    if array.IsA("vtkStringArray"):
        return [[array.GetValue(r)] for r in range(rows)]
    return [[array.GetValue(r).ToString()] for r in range(rows)]  # vtkVariantArray


def write_table_csv(table, path):
    """Writes a vtkTable as CSV (impedance tables, waveforms, quality reports): a header row of the
    column names (quoted; a column of k components as name:0 ... name:k-1, as VTK's
    vtkDelimitedTextWriter names them), then one row per table row, strings quoted and numbers at
    full precision (the shortest text that reads back as the same double; VTK's writer keeps six
    digits)."""
    rows = table.GetNumberOfRows()
    header, columns = [], []
    for c in range(table.GetNumberOfColumns()):
        array = table.GetColumn(c)
        n = array.GetNumberOfComponents()
        name = array.GetName() or "Column%d" % c
        header += [name] if n == 1 else ["%s:%d" % (name, k) for k in range(n)]
        columns.append(_column_values(array, rows))
    try:
        with open(path, "w", newline="") as f:
            writer = csv.writer(f, quoting=csv.QUOTE_NONNUMERIC, lineterminator="\n")
            writer.writerow(header)
            for r in range(rows):
                writer.writerow([v for column in columns for v in column[r]])
    except OSError as e:
        raise OSError("cannot write %s: %s" % (path, e.strerror or e))
    return path
