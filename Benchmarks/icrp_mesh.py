"""The body chain's meshing on the ICRP 110 adult phantoms at the paper's density (about 3.3M
tets): time, peak memory, tets, the smallest dihedral angle, inverted tets, and the volume of
every tissue against its voxels, with how thick each tissue is (the share of its voxels kept by a
one-voxel erosion: a tissue is thicker than two voxels when most of its voxels are at least one
voxel inside it), where the tets are that miss the mesh-quality figures (smallest dihedral under
10 deg, largest over 165 deg), then the paper's 1.5 mm prism skin layer with the four
hand-to-foot electrodes.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/icrp_mesh.py \\
        ICRP110_g4dat AM [facet_distance_mm] [--keep-skin] [--no-improve] [--write FILE.vtu]

ICRP110_g4dat: the unpacked shared copy's folder (ctest's fixture unpacks it into
build/Testing/Temporary/icrp110/ICRPdata/ICRP110_g4dat). The phantom's one-voxel skin is taken
out (vtkICRPPhantomReader RemoveSkin) unless --keep-skin. --no-improve: the mesher's sliver
removal off (Improve, on by default since issue 17)."""
import os
import resource
import sys
import time

import numpy
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.util import numpy_support

from pamtk import meshing
from pamtk.pamtkFilters import (vtkICRPPhantomReader, vtkLabelImageTetrahedralMesher, vtkSurfaceLayerExtrusion,
                                vtkTetrahedralMeshQuality)


def peak_gb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2


def erosion_kept(labels, label):
    """The share of `label`'s voxels whose 6 face neighbours all have `label`."""
    inside = labels == label
    kept = inside.copy()
    kept[0, :, :] = kept[-1, :, :] = kept[:, 0, :] = kept[:, -1, :] = kept[:, :, 0] = kept[:, :, -1] = False
    for axis in range(3):
        for shift in (1, -1):
            kept &= numpy.roll(inside, shift, axis=axis)
    return kept.sum() / max(1, inside.sum())


def worst_tets(grid, names, thin):
    """Where the tets are that miss issue 17's figures (smallest dihedral under 10 deg or largest
    over 165 deg): their tissues, how many of their faces lie on a surface (an interface or the
    boundary), and how many have a vertex on a feature curve (where three tissues meet, or two
    and the outside) or lie in a thin tissue (under 10% of its voxels kept by an erosion)."""
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputData(grid)
    quality.Update()
    data = quality.GetOutput().GetCellData()
    lo = numpy_support.vtk_to_numpy(data.GetArray("MinDihedralAngle"))
    hi = numpy_support.vtk_to_numpy(data.GetArray("MaxDihedralAngle"))
    material = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("Material"))
    tets = numpy_support.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    # Every face (sorted points) with its tet; equal faces are neighbours after a lexsort.
    faces = numpy.sort(numpy.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                                          tets[:, [0, 1, 2]]]), axis=1)
    owner = numpy.tile(numpy.arange(len(tets)), 4)
    order = numpy.lexsort(faces.T[::-1])
    faces, owner = faces[order], owner[order]
    same = numpy.all(faces[1:] == faces[:-1], axis=1)
    paired = numpy.zeros(len(faces), bool)
    paired[1:] |= same
    paired[:-1] |= same
    surface = ~paired  # on the boundary
    interface = numpy.zeros(len(faces), bool)
    between = same & (material[owner[1:]] != material[owner[:-1]])
    interface[1:] |= between
    interface[:-1] |= between
    surface |= interface
    surface_faces = numpy.bincount(owner[surface], minlength=len(tets))
    boundary_point = numpy.zeros(grid.GetNumberOfPoints(), bool)
    boundary_point[faces[~paired].ravel()] = True
    # Each point's tissues: distinct (point, tissue) pairs counted per point.
    pairs = numpy.unique(tets.ravel().astype(numpy.int64) * 1024 + numpy.repeat(material, 4))
    sides = numpy.bincount(pairs // 1024, minlength=grid.GetNumberOfPoints()) + boundary_point
    bad = numpy.nonzero((lo < 10.0) | (hi > 165.0))[0]
    feature = (sides[tets[bad]] >= 3).any(axis=1)
    in_thin = numpy.isin(material[bad], list(thin))
    per = {}
    for m in material[bad]:
        per[names[m]] = per.get(names[m], 0) + 1
    print("dihedral angles %.2f to %.2f deg, %.3f%% of the tets under 15 deg; tets under 10 deg or over 165 deg: %d "
          "of %d; under 10 deg %d, over 165 deg %d; with 0..4 faces on a "
          "surface: %s; with a vertex on a feature curve: %d; in a thin tissue: %d; per tissue: %s"
          % (lo.min(), hi.max(), 100.0 * (lo < 15).sum() / len(tets), len(bad), len(tets), (lo < 10).sum(),
             (hi > 165).sum(),
             numpy.bincount(surface_faces[bad], minlength=5).tolist(), feature.sum(), in_thin.sum(),
             ", ".join("%s %d" % kv for kv in sorted(per.items(), key=lambda kv: -kv[1]))))


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    folder, phantom = args[0], args[1]
    facet = float(args[2]) if len(args) > 2 else 1.2
    keep_skin = "--keep-skin" in sys.argv
    out = sys.argv[sys.argv.index("--write") + 1] if "--write" in sys.argv else None
    start = time.time()
    reader = vtkICRPPhantomReader()
    reader.SetDirectoryName(os.path.join(folder, phantom))
    reader.MergeTissuesOn()
    reader.SetRemoveSkin(not keep_skin)
    reader.Update()
    image = reader.GetOutput()
    read = time.time() - start
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetMinimumComponentSize(8)
    mesher.SetSeedingToComponents()
    mesher.SetDefaultCellSize(10.0)
    mesher.SetFacetSize(10.0)
    mesher.SetFacetDistance(facet)
    mesher.SetOptimizerTimeLimit(20.0)
    mesher.ParallelOn()
    mesher.SetImprove("--no-improve" not in sys.argv)
    start = time.time()
    mesher.Update()
    meshed_in = time.time() - start
    grid = mesher.GetOutput()
    field = grid.GetFieldData()
    quality = vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetTetQualityMeasureToVolume()
    quality.Update()
    volume = numpy_support.vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    quality.SetTetQualityMeasureToMinAngle()
    quality.Update()
    dihedral = numpy_support.vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    material = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("Material"))
    print("%s%s: read %.2f s, meshed in %.1f s (parallel, 2 cores), %d vertices, %d tets, %d components "
          "absorbed (%d voxels), smallest dihedral %.2f deg, %d inverted, peak %.2f GB"
          % (phantom, " with its skin" if keep_skin else ", skin out", read, meshed_in, grid.GetNumberOfPoints(),
             grid.GetNumberOfCells(), field.GetArray("AbsorbedComponents").GetValue(0),
             field.GetArray("AbsorbedVoxels").GetValue(0), dihedral.min(), int((volume <= 0).sum()), peak_gb()))
    dims = image.GetDimensions()
    labels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(dims[::-1])
    voxel = numpy.prod(image.GetSpacing())
    print("| tissue | voxels | eroded kept | voxel volume [cm^3] | mesh [cm^3] | error |")
    print("|---|---:|---:|---:|---:|---:|")
    for label in numpy.unique(labels):
        if label == 0:
            continue
        v0 = numpy.count_nonzero(labels == label) * voxel
        v1 = volume[material == label].sum()
        print("| %s | %d | %.0f%% | %.1f | %.1f | %+.1f%% |" % (names[label], v0 / voxel, 100 * erosion_kept(labels, label),
                                                            v0 / 1e3, v1 / 1e3, 100 * (v1 / v0 - 1)))
    body0 = numpy.count_nonzero(labels) * voxel
    print("| body | %d | | %.1f | %.1f | %+.1f%% |" % (body0 / voxel, body0 / 1e3, volume.sum() / 1e3,
                                                     100 * (volume.sum() / body0 - 1)))
    thin = [label for label in numpy.unique(labels) if label > 0 and erosion_kept(labels, label) < 0.1]
    worst_tets(grid, names, thin)
    where = meshing.landmarks(reader.GetOutputDataObject(1))
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    skin.SetLayerMaterial(names.index("Skin (Dry)"))
    for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
        skin.AddElectrode(*(tuple(where[name]) + (10.0,)))
    start = time.time()
    ok = skin.GetExecutive().Update()
    print("skin layer (1.5 mm, 4 electrodes): %s in %.1f s, %d cells, peak %.2f GB"
          % ("made" if ok else "FAILED", time.time() - start, skin.GetOutput().GetNumberOfCells(), peak_gb()))
    if ok and out:
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetInputConnection(skin.GetOutputPort())
        writer.SetFileName(out)
        writer.SetDataModeToAppended()
        writer.SetCompressorTypeToNone()
        writer.Write()


if __name__ == "__main__":
    main()
