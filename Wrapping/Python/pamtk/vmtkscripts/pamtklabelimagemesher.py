"""pamtklabelimagemesher: vtkLabelImageTetrahedralMesher, a labeled image -> a multi-material
tetrahedral mesh (CGAL Mesh_3, then pamtk's sliver removal)."""
import pamtk

from . import _script

_F = pamtk.vtkLabelImageTetrahedralMesher


def _spheres(f, values):
    f.RemoveAllRefinementSpheres()
    for sphere in _script.groups(values, 5):
        f.AddRefinementSphere(*sphere)


class pamtkLabelImageMesher(_script.FilterScript):
    ScriptName = "pamtklabelimagemesher"
    ScriptDoc = ("mesh a labeled image into tetrahedra (vtkLabelImageTetrahedralMesher: CGAL Mesh_3, "
                 "then pamtk's sliver removal); cell data Material")
    Filter = "vtkLabelImageTetrahedralMesher"
    Inputs = (
        _script.Data("Image", "i", "vtkImageData", "the input labeled image", io="pamtkimagereader"),
        _script.Data("SizeTable", "sizetable", "vtkTable", "optional cell size per label: columns Label "
                     "and CellSize", port=1, io="pamtktablereader", required=False),
    )
    Options = (
        _script.Option("LabelArrayName", "labelarray", "str", "the point array of labels (none: the scalars)"),
        _script.Option("FacetAngle", "facetangle", "float", "lower bound of the surface facets' angles [deg]",
                       range="(1.0,30.0)"),
        _script.Option("FacetSize", "facetsize", "float", "upper bound of the surface facets' radii "
                       "(0: 4 voxels)", range="(0.0,)"),
        _script.Option("FacetDistance", "facetdistance", "float", "largest distance of the surface from the "
                       "label interfaces (0: 1 voxel)", range="(0.0,)"),
        _script.Option("CellRadiusEdgeRatio", "radiusedgeratio", "float", "upper bound of a tetrahedron's "
                       "circumradius over its shortest edge", range="(2.0,100.0)"),
        _script.Option("DefaultCellSize", "cellsize", "float", "upper bound of the tetrahedra's circumradii "
                       "for labels without a row in the size table (0: 8 voxels)", range="(0.0,)"),
        _script.Choice("Seeding", "seeding", "the refinement's initial points: domain (random rays), "
                       "facecomponents (every face-connected component of every label) or components "
                       "(faces, edges, corners)", {"domain": _F.SEED_FROM_DOMAIN,
                                                   "facecomponents": _F.SEED_FACE_COMPONENTS,
                                                   "components": _F.SEED_COMPONENTS}),
        _script.Option("MinimumComponentSize", "minimumcomponent", "int", "components of fewer voxels take "
                       "their neighbours' label before meshing (0: off)", range="(0,)"),
        _script.Option("LabelWeightSigma", "labelweightsigma", "float", "label weights for smooth surfaces: "
                       "the Gaussian's standard deviation (image units; 0: off)", range="(0.0,)"),
        _script.Option("ProtectBoxEdges", "protectboxedges", "bool", "protect the lines where labels meet "
                       "the image box"),
        _script.Option("FeatureEdgeSize", "featureedgesize", "float", "sampling of the protected lines "
                       "(0: the facet size)", range="(0.0,)"),
        _script.Option("RefinementSpheres", "refinementspheres", "float", "local refinement: x y z radius "
                       "facetsize per sphere", length=-1, default=[], multiple=5, apply=_spheres),
        _script.Option("Odt", "odt", "bool", "optimal Delaunay triangulation smoothing"),
        _script.Option("Lloyd", "lloyd", "bool", "Lloyd smoothing"),
        _script.Option("Perturb", "perturb", "bool", "sliver perturbation"),
        _script.Option("Exude", "exude", "bool", "sliver exudation (sequential meshing only)"),
        _script.Option("OptimizerTimeLimit", "optimizertime", "float", "seconds per optimizer (0: no limit, "
                       "the same mesh on any machine)", range="(0.0,)"),
        _script.Option("SliverBound", "sliverbound", "float", "the dihedral angle perturb and exude aim at "
                       "[deg]", range="(0.0,60.0)"),
        _script.Option("Improve", "improve", "bool", "pamtk's sliver removal after Mesh_3"),
        _script.Option("ImprovementAngle", "improvementangle", "float", "the improvement works on tets "
                       "with a dihedral angle under this (or over 180 minus it) [deg]", range="(1.0,60.0)"),
        _script.Option("MaximumSurfaceBend", "maximumsurfacebend", "float", "vertices slide along surfaces "
                       "bending by at most this [deg]", range="(0.0,90.0)"),
        _script.Option("Seed", "seed", "int", "seed of CGAL's random generator (the same seed, the same mesh)",
                       range="(0,)"),
        _script.Option("Parallel", "parallel", "bool", "CGAL's parallel (TBB) meshing: faster, not "
                       "reproducible, without the exuder"),
    )
    Outputs = (_script.Data("Mesh", "o", "vtkUnstructuredGrid", "the tetrahedral mesh (cell data Material, "
                            "field data TissueNames)", io="pamtkmeshwriter"),)

    def Finish(self, algorithm):
        self.PrintLog("Mesh: %d points, %d tetrahedra." % (self.Mesh.GetNumberOfPoints(),
                                                           self.Mesh.GetNumberOfCells()))
