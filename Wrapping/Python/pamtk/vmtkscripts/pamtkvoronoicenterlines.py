"""pamtkvoronoicenterlines: vtkVoronoiCenterlines (Antiga's Voronoi centerlines, as VMTK's
vmtkcenterlines computes them) with seeds from the open profiles, point ids or positions: no
picking, so the pipe runs unattended."""
import pamtk

from . import _script

_F = pamtk.vtkVoronoiCenterlines


class pamtkVoronoiCenterlines(_script.FilterScript):
    ScriptName = "pamtkvoronoicenterlines"
    ScriptDoc = ("centerlines of a vessel surface from its Voronoi diagram (vtkVoronoiCenterlines); "
                 "seeds: the open profiles' centres (default: the largest the source, all others "
                 "targets), surface point ids, or positions")
    Filter = "vtkVoronoiCenterlines"
    Inputs = (_script.Data("Surface", "i", "vtkPolyData", "the input vessel surface (closed, or with open profiles)",
                           io="vmtksurfacereader"),)
    Options = (
        _script.Choice("SeedSelectorName", "seedselector",
                       "seed selector: openprofiles (the profiles' centres; -sourceids / -targetids are "
                       "profile ids), idlist (surface point ids), pointlist (positions, each seed the "
                       "nearest surface point)",
                       {"openprofiles": _F.PROFILES, "idlist": _F.POINT_IDS, "pointlist": _F.SEED_POINTS},
                       prop="SeedSelection"),
        _script.Option("SourceIds", "sourceids", "int", "openprofiles: the source profile (none: the "
                       "largest); idlist: the source point id (one)", length=-1, default=[],
                       apply=_script.in_configure),
        _script.Option("TargetIds", "targetids", "int", "openprofiles: the target profiles (none: all "
                       "others); idlist: the target point ids", length=-1, default=[], apply=_script.in_configure),
        _script.Option("SourcePoints", "sourcepoints", "float", "pointlist: the source position (x y z)",
                       length=-1, default=[], multiple=3, apply=_script.in_configure),
        _script.Option("TargetPoints", "targetpoints", "float", "pointlist: the target positions (x y z each)",
                       length=-1, default=[], multiple=3, apply=_script.in_configure),
        _script.Option("RadiusArrayName", "radiusarray", "str",
                       "name of the array where radius values of maximal inscribed spheres are stored"),
        _script.Option("SmoothingIterations", "smoothingiterations", "int",
                       "Laplacian smoothing passes of each line", range="(0,)"),
        _script.Option("ResamplingStepLength", "resamplingstep", "float",
                       "uniform resampling step along the lines (input units); 0: none", range="(0.0,)"),
    )
    Outputs = (
        _script.Data("Centerlines", "o", "vtkPolyData", "the output centerlines (one polyline per "
                     "source-target path, point data RadiusArrayName)", io="vmtksurfacewriter"),
        _script.Data("VoronoiDiagram", "voronoidiagram", "vtkPolyData",
                     "the Voronoi diagram (the centres of the maximal inscribed spheres)", port=1,
                     io="vmtksurfacewriter"),
    )
    Passed = ("RadiusArrayName",)

    def Configure(self, f):
        sources, targets = list(self.SourceIds), list(self.TargetIds)
        if self.SeedSelectorName == "pointlist":
            if len(self.SourcePoints) != 3 or not self.TargetPoints:
                self.PrintError("Error: %s: pointlist needs -sourcepoints x y z (one) and -targetpoints "
                                "x y z ... (one or more)." % self.ScriptName)
            f.SetSourceSeedPoint(*self.SourcePoints)
            f.RemoveAllTargetSeedPoints()
            for p in _script.groups(self.TargetPoints, 3):
                f.AddTargetSeedPoint(*p)
        elif self.SeedSelectorName == "idlist":
            if len(sources) != 1 or not targets:
                self.PrintError("Error: %s: idlist needs -sourceids ID (one) and -targetids ID ... (one "
                                "or more)." % self.ScriptName)
            f.SetSourceSeedId(sources[0])
            f.RemoveAllTargetSeedIds()
            for t in targets:
                f.AddTargetSeedId(t)
        else:
            if len(sources) > 1:
                self.PrintError("Error: %s: openprofiles takes one source profile (-sourceids ID), not %d."
                                % (self.ScriptName, len(sources)))
            f.SetSourceProfile(sources[0] if sources else -1)
            f.RemoveAllTargetProfiles()
            for t in targets:
                f.AddTargetProfile(t)
