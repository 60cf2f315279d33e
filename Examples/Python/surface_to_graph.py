"""Vessel surface -> pamtk's Voronoi centerlines (vtkVoronoiCenterlines, no VMTK needed) ->
vascular graph -> 1D mesh, in a plain VTK Python pipeline.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/surface_to_graph.py \\
        SURFACE.(vtp|stl) [--output DIR] [--source-profile K]

The surface's open ends are its seeds (the largest the source, as --source-profile -1). Writes
centerlines.vtp (with MaximumInscribedSphereRadius), voronoi.vtp, graph.vtp, nodes.vtp,
mesh.vtp and graph.png; prints the edges.
"""
import argparse
import os

from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import graphs, render
from pamtk.pipeline import PipelineError, update

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("surface", help="vessel surface with open ends (.vtp or .stl)")
parser.add_argument("--output", default="surface-to-graph", help="output folder")
parser.add_argument("--source-profile", type=int, default=-1, help="the inlet profile (-1: the largest)")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

reader = vtkSTLReader() if args.surface.endswith(".stl") else vtkXMLPolyDataReader()
reader.SetFileName(args.surface)
centerlines = pamtk.vtkVoronoiCenterlines()
centerlines.SetInputConnection(reader.GetOutputPort())
centerlines.SetSourceProfile(args.source_profile)
centerlines.SetResamplingStepLength(0.5)
builder = pamtk.vtkCenterlineGraphBuilder()
builder.SetInputConnection(centerlines.GetOutputPort(0))
mesher = pamtk.vtkCenterlineGraphMesher()
mesher.SetInputConnection(builder.GetOutputPort(0))
mesher.SetMaximumSpacing(1.0)
try:
    update(mesher, "the surface-to-graph chain")  # a failure carries the failing filter's message
except PipelineError as error:
    raise SystemExit(str(error))

for algorithm, port, name in ((centerlines, 0, "centerlines"), (centerlines, 1, "voronoi"), (builder, 0, "graph"),
                              (builder, 1, "nodes"), (mesher, 0, "mesh")):
    graphs.write_polydata(algorithm.GetOutputDataObject(port), os.path.join(args.output, name + ".vtp"))
render.plot_graph(builder.GetOutput(0), builder.GetOutput(1), os.path.join(args.output, "graph.png"))
print("centerlines: %d lines, %d points; Voronoi diagram %d vertices"
      % (centerlines.GetOutput().GetNumberOfLines(), centerlines.GetOutput().GetNumberOfPoints(),
         centerlines.GetOutputDataObject(1).GetNumberOfPoints()))
for edge in graphs.edge_table(builder.GetOutput(0)):
    print("edge %(EdgeId)d: %(StartNodeId)d -> %(EndNodeId)d, L = %(Length).1f mm, R = %(MeanRadius).2f mm" % edge)
print("1D mesh: %d nodes; results in %s" % (mesher.GetOutput().GetNumberOfPoints(), args.output))
