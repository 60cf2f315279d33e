"""CT/MR image -> vessel surface (vtkVesselSegmentation, ITK level set) -> centerlines
(vtkVoronoiCenterlines) -> vascular graph -> 1D mesh -> 1D hemodynamics, without VMTK, in a plain
VTK Python pipeline (each filter at its defaults but the seeds).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/image_to_graph.py \\
        [IMAGE.mha] [--seed X Y Z ...] [--output DIR]

Default: VMTK's carotid image with seeds in the common (the inlet), internal and external carotid.
Writes surface.vtp, levelset.vti, centerlines.vtp, graph.vtp and hemodynamics.vtp.
"""
import argparse
import os

from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import pamtk
from pamtk import graphs
from pamtk.pipeline import PipelineError, update

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("image", nargs="?", default=graphs.CAROTID_IMAGE, help="the image (.mha/.mhd)")
parser.add_argument("--seed", type=float, nargs=3, action="append", help="a vessel seed (the first: the inlet)")
parser.add_argument("--output", default="image-to-graph", help="output folder")
args = parser.parse_args()
seeds = [tuple(s) for s in args.seed] if args.seed else graphs.CAROTID_SEEDS
os.makedirs(args.output, exist_ok=True)

reader = vtkMetaImageReader()
reader.SetFileName(args.image)
segmentation = pamtk.vtkVesselSegmentation()
segmentation.SetInputConnection(reader.GetOutputPort())
for seed in seeds:
    segmentation.AddSeed(*seed)
centerlines = pamtk.vtkVoronoiCenterlines()
centerlines.SetInputConnection(segmentation.GetOutputPort())
centerlines.SetSeedSelection(pamtk.vtkVoronoiCenterlines.SEED_POINTS)
centerlines.SetSourceSeedPoint(*seeds[0])
for seed in seeds[1:]:
    centerlines.AddTargetSeedPoint(*seed)
graph = pamtk.vtkCenterlineGraphBuilder()
graph.SetInputConnection(centerlines.GetOutputPort())
mesher = pamtk.vtkCenterlineGraphMesher()
mesher.SetInputConnection(graph.GetOutputPort(0))
flow = pamtk.vtkNetworkHemodynamics()
flow.SetInputConnection(mesher.GetOutputPort())
try:
    update(flow, "the image-to-flow chain")  # a failure carries the failing filter's message
except PipelineError as error:
    raise SystemExit(str(error))

levelset = vtkXMLImageDataWriter()
levelset.SetInputConnection(segmentation.GetOutputPort(1))
levelset.SetFileName(os.path.join(args.output, "levelset.vti"))
levelset.Write()
for data, name in ((segmentation.GetOutput(), "surface"), (centerlines.GetOutput(), "centerlines"),
                   (graph.GetOutput(0), "graph"), (flow.GetOutput(), "hemodynamics")):
    graphs.write_polydata(data, os.path.join(args.output, name + ".vtp"))
fd = segmentation.GetOutput().GetFieldData()
print("surface: %d triangles, window %.0f-%.0f, %d level-set iterations"
      % (segmentation.GetOutput().GetNumberOfPolys(), fd.GetArray("WindowLower").GetValue(0),
         fd.GetArray("WindowUpper").GetValue(0), fd.GetArray("LevelSetIterations").GetValue(0)))
peak = flow.GetOutput().GetFieldData().GetArray("PeakVelocity")
for edge in graphs.edge_table(graph.GetOutput(0)):
    print("edge %(EdgeId)d: %(StartNodeId)d -> %(EndNodeId)d, L = %(Length).1f mm, R = %(MeanRadius).2f mm" % edge
          + ", peak velocity %.3f m/s" % peak.GetValue(edge["EdgeId"]))
print("results in " + args.output)
