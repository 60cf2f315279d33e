"""The body chain on an ICRP 110 phantom in ParaView (pvbatch or pvpython), from your own copy of
the ICRP data (pamtk ships none):

    PYTHONPATH=.deps/paraview-prefix/lib/python3/dist-packages xvfb-run -a pvbatch --force-offscreen-rendering \\
        Examples/ParaView/icrp_body_chain.py build/paraview-plugin/lib/paraview-5.11/plugins/pamtk/pamtk.so \\
        ICRP110_g4dat/AM/AM_slice1.g4dat OUTPUT_DIR [CELL_SIZE FACET_SIZE FACET_DISTANCE]

ICRPPhantomReader (tissues merged, the phantom's one-voxel skin out) -> LabelImageTetrahedralMesher
(small components absorbed, one seed per component; default cells 16 mm, facets 12 mm, facet
distance 3 mm: a quick run; 10, 10, 1.2 is the paper's density) -> SurfaceLayerExtrusion (1.5 mm
of dry skin, four 10 mm electrodes at the reader's landmarks: right hand, right foot, right
wrist, right ankle) -> BioimpedanceSolver (50 kHz, current hand -> foot, voltage wrist - ankle).
Prints the impedance, saves the mesh and a screenshot of the potential on a coronal cut.
"""
import os
import sys

from paraview import servermanager, simple

plugin, slice_file, output = sys.argv[1:4]
cell, facet, distance = (float(v) for v in sys.argv[4:7]) if len(sys.argv) >= 7 else (16.0, 12.0, 3.0)
os.makedirs(output, exist_ok=True)
simple.LoadPlugin(plugin, remote=False, ns=globals())

phantom = ICRPPhantomReader(FileName=slice_file, MergeTissues=1, RemoveSkin=1)  # noqa: F821 (LoadPlugin)
phantom.UpdatePipeline()
image = servermanager.Fetch(phantom)
names = image.GetFieldData().GetAbstractArray("TissueNames")
names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
# The reader's output 1: the electrode and joint landmarks (point data Name).
marks = servermanager.Fetch(phantom, idx=1)
where = {marks.GetPointData().GetAbstractArray("Name").GetValue(k): marks.GetPoint(k)
         for k in range(marks.GetNumberOfPoints())}

mesher = LabelImageTetrahedralMesher(Input=phantom, MinimumComponentSize=8, Seeding=2,  # noqa: F821
                                     DefaultCellSize=cell, FacetSize=facet, FacetDistance=distance,
                                     OptimizerTimeLimit=10.0, Parallel=1)
electrodes = []
for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
    electrodes += list(where[name]) + [10.0]
skin = SurfaceLayerExtrusion(Input=mesher, Thickness=1.5, LayerMaterial=names.index("Skin (Dry)"),  # noqa: F821
                             Electrodes=electrodes)
solver = BioimpedanceSolver(Input=skin, Frequencies=[50e3], SourceElectrode=0, SinkElectrode=1,  # noqa: F821
                            MeasuringPairs=[2, 3])
solver.UpdatePipeline()
table = servermanager.Fetch(solver, idx=1)
r, x = table.GetValueByName(0, "R").ToDouble(), table.GetValueByName(0, "X").ToDouble()
mesh = servermanager.Fetch(skin)
print("ParaView ICRP body chain: %s -> %d cells with skin and electrodes; 50 kHz hand-to-foot Z = %.1f %+.1fj ohm"
      % (os.path.basename(slice_file), mesh.GetNumberOfCells(), r, x))
simple.SaveData(os.path.join(output, "icrp_body.vtu"), proxy=skin)

view = simple.CreateView("RenderView")
view.ViewSize = [600, 1000]
y = 0.5 * (where["RightWrist"][1] + where["RightAnkle"][1])
cut = simple.Slice(Input=solver)
cut.SliceType = "Plane"
cut.SliceType.Origin = [0.0, y, 0.0]
cut.SliceType.Normal = [0.0, 1.0, 0.0]
display = simple.Show(cut, view)
simple.ColorBy(display, ("POINTS", "Potential"))
lut = simple.GetColorTransferFunction("Potential")
lut.VectorMode = "Component"  # component 0: the in-phase potential Re U [V]
lut.VectorComponent = 0
display.RescaleTransferFunctionToDataRange(False, True)
display.SetScalarBarVisibility(view, True)
view.CameraPosition = [0.0, -3000.0, 0.0]  # from the front: the subject's right on the left
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
view.GetActiveCamera().Zoom(1.5)
simple.SaveScreenshot(os.path.join(output, "icrp_potential.png"), view)
print("wrote icrp_body.vtu and icrp_potential.png in " + output)
