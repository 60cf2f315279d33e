"""pamtksurfacelayer: vtkSurfaceLayerExtrusion, a prism layer (the skin) on a tetrahedral body
mesh and electrodes (gel and metal) on it, split conformally into tetrahedra."""
from . import _script


class pamtkSurfaceLayer(_script.FilterScript):
    ScriptName = "pamtksurfacelayer"
    ScriptDoc = ("extrude a layer (the skin) and electrodes on a tetrahedral mesh's surface "
                 "(vtkSurfaceLayerExtrusion): prisms split conformally into tets, then a quality step; "
                 "cell data Material and ElectrodeId")
    Filter = "vtkSurfaceLayerExtrusion"
    Inputs = (
        _script.Data("Mesh", "i", "vtkUnstructuredGrid", "the input tetrahedral mesh (cell data Material)",
                     io="pamtkmeshreader"),
        _script.Data("ElectrodePolygons", "electrodepolygons", "vtkPolyData", "optional electrode "
                     "outlines: each polygon or polyline an electrode on the skin", port=1,
                     io="vmtksurfacereader", required=False),
    )
    Options = (
        _script.Option("Thickness", "thickness", "float", "layer thickness (mesh units)", range="(0.0,)"),
        _script.Option("NumberOfSubLayers", "sublayers", "int", "prism layers the thickness is split into",
                       range="(1,100)"),
        _script.Option("LayerMaterial", "layermaterial", "int", "material of the layer (-1: one above the "
                       "input's largest)"),
        _script.Option("SkinTissueName", "skinname", "str", "the layer's name in TissueNames"),
        _script.Option("Electrodes", "electrodes", "float", "electrodes: centre x y z and radius each",
                       length=-1, default=[], multiple=4,
                       apply=_script.adder("RemoveAllElectrodes", "AddElectrode", 4)),
        _script.Option("ElectrodeGelThickness", "gelthickness", "float", "gel layer thickness (mesh units)",
                       range="(0.0,)"),
        _script.Option("ElectrodeMetalThickness", "metalthickness", "float", "metal layer thickness "
                       "(mesh units)", range="(0.0,)"),
        _script.Option("ElectrodeGelMaterial", "gelmaterial", "int", "material of the gel (-1: the first "
                       "label past the input's and the layer's)"),
        _script.Option("ElectrodeMetalMaterial", "metalmaterial", "int", "material of the metal (-1: the "
                       "label after the gel's)"),
        _script.Option("QualitySweeps", "qualitysweeps", "int", "sweeps of the layer quality improvement "
                       "(0: off)", range="(0,100)"),
        _script.Option("QualityTarget", "qualitytarget", "float", "layer tets scoring under this [deg] are "
                       "improved", range="(0.0,70.0)"),
        _script.Option("ChooseSplits", "choosesplits", "bool", "choose each prism's split for quality (off: "
                       "Dompierre's rule by vertex ids)"),
    )
    Outputs = (_script.Data("Mesh", "o", "vtkUnstructuredGrid", "the mesh with its layer and electrodes",
                            io="pamtkmeshwriter"),)
