"""The vascular graph in ParaView (pvbatch or pvpython):

    PYTHONPATH=.deps/paraview-prefix/lib/python3/dist-packages pvbatch \
        Examples/ParaView/centerline_graph.py build/paraview-plugin/lib/paraview-5.11/plugins/pamtk/pamtk.so \
        CENTERLINES.vtp OUTPUT_DIR

Loads the pamtk plugin, builds the graph and its 1D mesh, saves them and a screenshot.
"""
import os
import sys

from paraview import simple

plugin, centerlines, output = sys.argv[1:4]
os.makedirs(output, exist_ok=True)
simple.LoadPlugin(plugin, remote=False, ns=globals())
reader = simple.XMLPolyDataReader(FileName=[centerlines])
graph = CenterlineGraphBuilder(Input=reader)  # noqa: F821 (defined by LoadPlugin)
mesher = CenterlineGraphMesher(Input=graph, MaximumSpacing=1.0)  # noqa: F821
simple.SaveData(os.path.join(output, "graph.vtp"), proxy=graph, ChooseArraysToWrite=0)
simple.SaveData(os.path.join(output, "mesh.vtp"), proxy=mesher)

view = simple.CreateView("RenderView")
view.ViewSize = [800, 800]
tube = simple.Tube(Input=mesher, Radius=0.6)
display = simple.Show(tube, view)
simple.ColorBy(display, ("POINTS", "MaximumInscribedSphereRadius"))
display.SetScalarBarVisibility(view, True)
view.ResetCamera()
simple.SaveScreenshot(os.path.join(output, "graph.png"), view)
print("ParaView example: graph, mesh and graph.png in " + output)
