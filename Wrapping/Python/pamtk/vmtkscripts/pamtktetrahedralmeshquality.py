"""pamtktetrahedralmeshquality: vtkTetrahedralMeshQuality, per material the dihedral angles,
radius ratios, the tets under 5, 10, 15 deg and over 165 deg; the conformity check."""
from . import _script


class pamtkTetrahedralMeshQuality(_script.FilterScript):
    ScriptName = "pamtktetrahedralmeshquality"
    ScriptDoc = ("report a tetrahedral mesh's quality per material (vtkTetrahedralMeshQuality): dihedral "
                 "angles, radius ratios, slivers, conformity; the mesh with per-cell measures")
    Filter = "vtkTetrahedralMeshQuality"
    Inputs = (_script.Data("Mesh", "i", "vtkUnstructuredGrid", "the input tetrahedral mesh (cell data "
                           "Material optional)", io="pamtkmeshreader"),)
    Options = (_script.Option("HistogramBinWidth", "binwidth", "float", "histogram bin width [deg]",
                              range="(0.1,90.0)"),)
    Outputs = (
        _script.Data("Mesh", "o", "vtkUnstructuredGrid", "the mesh with per-cell quality arrays",
                     io="pamtkmeshwriter"),
        _script.Data("Summary", "summary", "vtkTable", "one row per material", port=1, io="pamtktablewriter"),
        _script.Data("Histogram", "histogram", "vtkTable", "the dihedral angles' histogram per material",
                     port=2, io="pamtktablewriter"),
    )
