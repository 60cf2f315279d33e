"""VMTK centerlines -> vascular graph -> 1D mesh, in a plain VTK Python pipeline.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/vascular_graph.py \
        [CENTERLINES.vtp] [OUTPUT_DIR]

Writes graph.vtp, nodes.vtp, mesh.vtp and graph.png; prints the edges.
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import graphs, render

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("centerlines", nargs="?", default=graphs.DEFAULT_CENTERLINES, help="VMTK centerlines (.vtp)")
parser.add_argument("output", nargs="?", default="vascular-graph-example", help="output folder")
args = parser.parse_args()
path, output = args.centerlines, args.output
os.makedirs(output, exist_ok=True)

reader = vtkXMLPolyDataReader()
reader.SetFileName(path)
builder = pamtk.vtkCenterlineGraphBuilder()
builder.SetInputConnection(reader.GetOutputPort())
builder.SetMinimumBranchLengthFactor(3.0)
mesher = pamtk.vtkCenterlineGraphMesher()
mesher.SetInputConnection(builder.GetOutputPort(0))
mesher.SetMaximumSpacing(1.0)  # mm
mesher.Update()

for port, name in ((0, "graph"), (1, "nodes")):
    graphs.write_polydata(builder.GetOutput(port), os.path.join(output, name + ".vtp"))
graphs.write_polydata(mesher.GetOutput(), os.path.join(output, "mesh.vtp"))
render.plot_graph(builder.GetOutput(0), builder.GetOutput(1), os.path.join(output, "graph.png"))
for edge in graphs.edge_table(builder.GetOutput(0)):
    print("edge %(EdgeId)d: %(StartNodeId)d -> %(EndNodeId)d, L = %(Length).1f mm, R = %(MeanRadius).2f mm" % edge)
print("1D mesh: %d nodes; results in %s" % (mesher.GetOutput().GetNumberOfPoints(), output))
