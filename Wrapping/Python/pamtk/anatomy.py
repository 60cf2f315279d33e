"""Reference anatomy: the ICRP Publication 110 adult phantoms (AM, AF) from a user's own copy,
through vtkICRPPhantomReader. pamtk ships no phantom data."""
import os

import numpy
from vtkmodules.util import numpy_support

from .pamtkFilters import vtkICRPPhantomReader
from .pipeline import update


def find_phantom(path, phantom="AM"):
    """The data of `phantom` (AM or AF) under `path`, as a user has it: the phantom's folder of
    slices, its single-file array (AM.dat), or a folder holding either, e.g. ICRP110_g4dat/ or
    the ICRPdata/ that `tar xzf ICRPdata.tar.gz` unpacks (ICRPdata/ICRP110_g4dat/AM), or
    ICRP's own download (AM/AM.dat). Returns the folder or file for read_icrp_phantom; raises
    OSError naming the places looked at."""
    if os.path.isfile(path):
        return path
    looked = []
    for folder in (path, os.path.join(path, phantom), os.path.join(path, "ICRP110_g4dat", phantom)):
        looked.append(folder)
        if os.path.isfile(os.path.join(folder, phantom + "_slice1.g4dat")):
            return folder
        if os.path.isfile(os.path.join(folder, phantom + ".dat")):
            return os.path.join(folder, phantom + ".dat")
    raise OSError("no ICRP 110 phantom %s under %s: looked for %s_slice1.g4dat or %s.dat in %s"
                  % (phantom, path, phantom, phantom, ", ".join(looked)))


# The electrodes of the hand-to-foot tetrapolar scheme, in vtkSurfaceLayerExtrusion's order:
# 0 current on the right hand, 1 current on the right foot, 2 voltage at the right wrist,
# 3 voltage at the right ankle (the reader's landmarks, as vtkReferenceBodySource's).
HAND_TO_FOOT_ELECTRODES = ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront")


def read_body(path, phantom="AM", keep_skin=False):
    """A phantom as the body chain reads it (`path` as find_phantom takes it): tissues merged,
    its one-voxel skin out unless keep_skin. Returns (the vtkImageData, a copy the reader no
    longer holds; {landmark name: (x, y, z)}, the reader's output 1)."""
    from . import meshing

    reader = _chain_reader(path, phantom, keep_skin)
    image = reader.GetOutput().NewInstance()
    image.DeepCopy(reader.GetOutput())
    return image, meshing.landmarks(reader.GetOutputDataObject(1))


def _chain_reader(path, phantom, keep_skin):
    """The updated vtkICRPPhantomReader of read_body and body_chain."""
    reader = vtkICRPPhantomReader()
    found = find_phantom(path, phantom)
    if os.path.isdir(found):
        reader.SetDirectoryName(found)
    else:
        reader.SetFileName(found)
    reader.SetPhantom(phantom)
    reader.MergeTissuesOn()
    reader.SetRemoveSkin(not keep_skin)
    update(reader, "ICRP phantom %s" % found)
    return reader


def body_chain(path, phantom="AM", cell_size=10.0, facet_size=10.0, facet_distance=1.2, time_limit=20.0,
               minimum_component_size=8, skin_thickness=1.5, electrode_radius=10.0, keep_skin=False,
               parallel=True):
    """pamtk's body chain on an ICRP 110 phantom (`path` as find_phantom takes it):
    vtkICRPPhantomReader (tissues merged; the phantom's one-voxel skin out unless keep_skin),
    vtkLabelImageTetrahedralMesher (components under `minimum_component_size` voxels absorbed,
    one seed per component, cells, facets and facet distance in mm, perturb and exude limited to
    `time_limit` s each, CGAL's parallel mode), vtkSurfaceLayerExtrusion (`skin_thickness` mm
    of dry skin with the four HAND_TO_FOOT_ELECTRODES of `electrode_radius` mm). The defaults
    are the paper's density (about 3.4M tets for AM; Benchmarks/README.md). Returns a dict:
    reader, image, landmarks (the reader's vtkPolyData), mesher, mesh (the volume mesh), skin,
    layered (the mesh with skin and electrodes), names (the tissue names by label). Raises
    OSError / RuntimeError with the filters' messages."""
    from . import meshing

    reader = _chain_reader(path, phantom, keep_skin)
    image = reader.GetOutput()
    where = meshing.landmarks(reader.GetOutputDataObject(1))
    result = mesh_body(image, where, cell_size, facet_size, facet_distance, time_limit, minimum_component_size,
                       skin_thickness, electrode_radius, parallel, label=phantom)
    result.update(reader=reader, image=image, landmarks=reader.GetOutputDataObject(1))
    return result


def mesh_body(image, where, cell_size=10.0, facet_size=10.0, facet_distance=1.2, time_limit=20.0,
              minimum_component_size=8, skin_thickness=1.5, electrode_radius=10.0, parallel=True, label="the body"):
    """The meshing half of body_chain on any labeled body with tissue names (e.g. a phantom
    personalized to another): `where` {name: (x, y, z)} holds HAND_TO_FOOT_ELECTRODES. Returns
    a dict: mesher, mesh, skin, layered, names."""
    from .pamtkFilters import vtkLabelImageTetrahedralMesher, vtkSurfaceLayerExtrusion

    names = image.GetFieldData().GetAbstractArray("TissueNames")
    if names is None:
        raise ValueError("%s has no field data TissueNames (the skin layer needs the name Skin (Dry))" % label)
    names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(image)
    mesher.SetMinimumComponentSize(int(minimum_component_size))
    mesher.SetSeedingToComponents()
    mesher.SetDefaultCellSize(float(cell_size))
    mesher.SetFacetSize(float(facet_size))
    mesher.SetFacetDistance(float(facet_distance))
    mesher.SetOptimizerTimeLimit(float(time_limit))
    mesher.SetParallel(bool(parallel))
    update(mesher, "meshing %s" % label)
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(float(skin_thickness))
    skin.SetLayerMaterial(names.index("Skin (Dry)") if "Skin (Dry)" in names else -1)
    for name in HAND_TO_FOOT_ELECTRODES:
        skin.AddElectrode(*(tuple(where[name]) + (float(electrode_radius),)))
    update(skin, "the skin layer of %s" % label)
    return {"mesher": mesher, "mesh": mesher.GetOutput(), "skin": skin, "layered": skin.GetOutput(), "names": names}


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
    update(reader, "ICRP phantom %s" % path)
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
