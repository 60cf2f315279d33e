"""Reference anatomy: the ICRP Publication 110 adult phantoms (AM, AF) from a user's own copy,
through vtkICRPPhantomReader. pamtk ships no phantom data."""
import os

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

from .pamtkFilters import vtkICRPPhantomReader


def read_icrp_phantom(path, phantom=None, merge_tissues=False, organ_table=None, tissue_table=None, remove_skin=False):
    """Reads an ICRP 110 phantom: `path` is the folder of the AM_slice*.g4dat / AF_slice*.g4dat
    files, one of them, or the single-file array AM.dat / AF.dat. phantom: "AM" or "AF" (default:
    told by the file names); merge_tissues: label by tissue instead of organ id; organ_table:
    the AM_organs.dat / AF_organs.dat (default: found beside the data or in ICRP's layout);
    tissue_table: an OrganId<TAB>Tissue table (default: pamtk's shipped one); remove_skin: the
    phantom's one-voxel skin taken out, for a prism skin layer instead. Returns the
    vtkImageData (LPS, mm; field data TissueNames, OrganNames without merging, Phantom).
    Raises RuntimeError with the reader's message on failure."""
    reader = vtkICRPPhantomReader()
    if os.path.isdir(path):
        reader.SetDirectoryName(path)
    else:
        reader.SetFileName(path)
    if phantom:
        reader.SetPhantom(phantom)
    if organ_table:
        reader.SetOrganFileName(organ_table)
    if tissue_table:
        reader.SetOrganTissueFileName(tissue_table)
    reader.SetMergeTissues(bool(merge_tissues))
    reader.SetRemoveSkin(bool(remove_skin))
    messages = []

    @calldata_type(VTK_STRING)
    def keep(obj, event, text):
        messages.append(text.strip())
    reader.AddObserver(vtkCommand.ErrorEvent, keep)
    if not reader.GetExecutive().Update():
        raise RuntimeError("ICRP phantom %s: %s" % (path, messages[-1] if messages else "the reader failed"))
    return reader.GetOutput()


def tissue_volumes(image):
    """Volume [cm^3] per tissue name of a phantom read by read_icrp_phantom (either labelling)."""
    labels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    sx, sy, sz = image.GetSpacing()
    counts = numpy.bincount(labels, minlength=names.GetNumberOfValues())
    volumes = {}
    for label, n in enumerate(counts):
        if n:
            name = names.GetValue(label)
            volumes[name] = volumes.get(name, 0.0) + n * sx * sy * sz / 1000.0
    return volumes
