"""Speed of vtkVoronoiCenterlines (and vtkVesselSegmentation) on the VMTK test surfaces.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/voronoi_centerlines.py [RUNS]

Per surface: points, triangles, the best of RUNS (default 3) wall times of the whole filter
(cleaning, capping, the self-intersection check, CGAL's Delaunay, the inside test, Dijkstra,
smoothing), and VMTK 1.5's time for the same case as recorded with the reference outputs
(shared/data/vascular/vmtk-computed/summary.json, "seconds"; not measured here). Then the
segmentation of the carotid image (3 seeds).
"""
import os
import sys
import time

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import graphs

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "Testing", "Data", "surfaces")
# (name, surface, seeding, VMTK seconds from summary.json)
CASES = (("carotid closed (point ids)", "aorta-surface.vtp", "ids", 2.10),
         ("carotid open ends", "aorta-surface-open-ends.stl", "profiles", 1.79),
         ("Aneurisk C0015", "artery_C0015mod.vtp", "profiles", 0.84),
         ("SimVascular demo aorta", "data__vmtk__aorta.vtp", "profiles", 2.26))


def read(path):
    reader = vtkSTLReader() if path.endswith(".stl") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    surface = reader.GetOutput()
    faces = surface.GetCellData().GetArray("ModelFaceID")
    if faces:  # SimVascular: drop the cap faces (ids 3-5) so the profiles are open
        walls = vtkThreshold()
        walls.SetInputData(surface)
        walls.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "ModelFaceID")
        walls.SetLowerThreshold(1)
        walls.SetUpperThreshold(2)
        geometry = vtkGeometryFilter()
        geometry.SetInputConnection(walls.GetOutputPort())
        geometry.Update()
        surface = geometry.GetOutput()
    return surface


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    for name, file, seeding, vmtk in CASES:
        surface = read(os.path.join(DATA, file))
        times = []
        for _ in range(runs):
            centerlines = pamtk.vtkVoronoiCenterlines()
            centerlines.SetInputData(surface)
            if seeding == "ids":
                centerlines.SetSeedSelection(pamtk.vtkVoronoiCenterlines.POINT_IDS)
                centerlines.SetSourceSeedId(2334)
                centerlines.AddTargetSeedId(5561)
                centerlines.AddTargetSeedId(6131)
            start = time.perf_counter()
            if not centerlines.GetExecutive().Update():
                raise RuntimeError(name + " failed")
            times.append(time.perf_counter() - start)
        print("%-28s %6d points %6d triangles: %.3f s (runs %s), %d Voronoi vertices; VMTK %.2f s (%.0fx)"
              % (name, surface.GetNumberOfPoints(), surface.GetNumberOfCells(), min(times),
                 ", ".join("%.3f" % t for t in times), centerlines.GetOutputDataObject(1).GetNumberOfPoints(),
                 vmtk, vmtk / min(times)))
    reader = vtkMetaImageReader()
    reader.SetFileName(graphs.CAROTID_IMAGE)
    reader.Update()
    times = []
    for _ in range(runs):
        segmentation = pamtk.vtkVesselSegmentation()
        segmentation.SetInputData(reader.GetOutput())
        for seed in graphs.CAROTID_SEEDS:
            segmentation.AddSeed(*seed)
        start = time.perf_counter()
        segmentation.Update()
        times.append(time.perf_counter() - start)
    print("segmentation of the carotid image (157 x 393 x 34, 3 seeds): %.2f s (runs %s), %d triangles"
          % (min(times), ", ".join("%.2f" % t for t in times), segmentation.GetOutput().GetNumberOfPolys()))


if __name__ == "__main__":
    main()
