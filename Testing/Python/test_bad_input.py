"""Every pamtk filter against the classes of bad input a user meets (bad_input_cases.py): a clear
error (RequestData returns 0 with an error), or, where listed in DOCUMENTED with the reason, a
documented result with finite outputs; never a crash, a hang (each case under CASE_TIMEOUT
seconds), a silent failure or NaN in an output. Writes the filter x class matrix to
$PAMTK_TEST_OUTPUT_DIR/bad_input_matrix.md (Testing/README.md holds a copy)."""
import collections
import concurrent.futures
import json
import os
import select
import subprocess
import sys
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bad_input_cases  # noqa: E402

CASE_TIMEOUT = 60.0  # s: the slowest valid case (meshing, a 3-cycle flow) takes a few seconds
OUT = os.environ.get("PAMTK_TEST_OUTPUT_DIR", "/tmp")

# Cases whose outcome is a documented result rather than an error: (filter, label prefix) ->
# the reason (each in the filter's header or its ParaView help).
SETTINGS = "a valid setting (the header's range)"
UNUSED = "a setting these inputs do not use"
SCALARS = "without ArrayName the active scalars are read, whatever their name"
PASSED_ON = "values are resampled as they are (nearest neighbour): NaN stays NaN"
DOCUMENTED = {
    ("CenterlineGraphBuilder", "MinimumBranchLengthFactor = 0"): "0 merges no branch",
    ("CenterlineGraphBuilder", "RootCenterlineId = "): "-1: automatic; 0 is a centerline id",
    ("CenterlineGraphBuilder", "a line of repeated points"):
        "a centerline with < 2 distinct points is ignored, with a warning naming it",
    ("CenterlineGraphMesher", "MaximumSpacing = 1e+30"): "each edge keeps MinimumNodesPerEdge",
    ("CenterlineGraphMesher", "an edge of repeated points"):
        "a zero-length edge keeps MinimumNodesPerEdge coincident nodes",
    ("VoronoiCenterlines", "SmoothingIterations = 0"): "0: the raw Voronoi path",
    ("VoronoiCenterlines", "ResamplingStepLength = 0"): "0: no resampling",
    ("VoronoiCenterlines", "ResamplingStepLength = 1e+30"): "a line resampled to its two ends",
    ("VoronoiCenterlines", "SourceProfile = "): "-1: the largest profile; 0 is a profile",
    ("VoronoiCenterlines", "a triangle of repeated points"):
        "coincident points are merged and degenerate triangles dropped (vtkCleanPolyData)",
    ("NetworkHemodynamics", "Viscosity = 0"): "inviscid flow (range 0 .. 1e3)",
    ("NetworkHemodynamics", "CellSize = 1e+30"): "every vessel keeps at least 2 cells",
    ("NetworkHemodynamics", "OutletResistance = 0"): "R = 0: the venous pressure at the outlet",
    ("NetworkHemodynamics", "Windkessel"): UNUSED + " (resistance outlets)",
    ("NetworkHemodynamics", "InletFlow = "): UNUSED + " (the inlet table is given)",
    ("NetworkHemodynamics", "ReferencePressure = "): SETTINGS,
    ("LabelImageTetrahedralMesher", "point labels renamed"): SCALARS,
    ("LabelImageTetrahedralMesher", "FacetSize = "): "<= 0: the default; 1e30 bounds nothing",
    ("LabelImageTetrahedralMesher", "FacetDistance = "): "<= 0: the default; 1e30 bounds nothing",
    ("LabelImageTetrahedralMesher", "DefaultCellSize = "): "<= 0: the default; 1e30 bounds nothing",
    ("LabelImageTetrahedralMesher", "SliverBound = 0"): "0: CGAL's own sliver bound",
    ("LabelImageTetrahedralMesher", "LabelWeightSigma = 0"): "0: no label weights",
    ("LabelImageTetrahedralMesher", "OptimizerTimeLimit = "): "0 or 1e30: no time limit",
    ("SurfaceLayerExtrusion", "port 1 empty"): "no electrode polygons",
    ("SurfaceLayerExtrusion", "QualitySweeps = 0"): "0: no quality step",
    ("SurfaceLayerExtrusion", "QualityTarget = 0"): "0: no tet is under the target",
    ("SurfaceLayerExtrusion", "Electrode"): UNUSED + " (no electrode)",
    ("SurfaceLayerExtrusion", "LayerMaterial = "): "-1: the default; any other label > 0",
    ("SurfaceLayerExtrusion", "a flat tet"):
        "input tets are passed on as they are (vtkTetrahedralMeshQuality reports them)",
    ("TetrahedralMeshQuality", "cell Material"): "Material is optional: one group without it",
    ("TetrahedralMeshQuality", "a flat tet"): "reported: dihedral angles 0 and 180 deg",
    ("AssignTissueNames", "point labels renamed"): SCALARS,
    ("AssignTissueNames", "row Label renamed"): "no column Label: the first column",
    ("AssignTissueNames", "row Tissue renamed"): "no column Tissue: the first string column",
    ("AssignTissueNames", "port 0: "): "the image's geometry is passed on, not read",
    ("BioimpedanceSolver", "Current = "): "a negative current reverses the pair; Z is linear",
    ("BioimpedanceSolver", "ContactImpedance = "): UNUSED + " (no per-electrode contact model)",
    ("BioimpedanceSolver", "GroundPointId = "): "-1: automatic; 0 is a point id",
    ("VesselSegmentation", "point ImageScalars renamed"): SCALARS,
    ("VesselSegmentation", "Lower = "): "Lower >= Upper: the window from the seeds",
    ("VesselSegmentation", "Upper = "): "Lower >= Upper: the window from the seeds",
    ("VesselSegmentation", "WindowSigmas = "): SETTINGS,
    ("VesselSegmentation", "EndMargin = "): SETTINGS,
    ("VesselSegmentation", "PropagationScaling = "): "ITK's level-set weights: any finite value",
    ("VesselSegmentation", "CurvatureScaling = "): "ITK's level-set weights: any finite value",
    ("VesselSegmentation", "MaximumIterations = 0"): "0: the connected region's own surface",
    ("VesselSegmentation", "MaximumRMSError = "): SETTINGS,
    ("VesselSegmentation", "SmoothingIterations = 0"): "0: no smoothing",
    ("PiecewiseAffineImageWarp", "point labels renamed"): SCALARS,
    ("PiecewiseAffineImageWarp", "point labels has"): PASSED_ON,
    ("PiecewiseAffineImageWarp", "AuxiliaryGridSpacing = "): "0: automatic; any spacing > 0",
    ("PiecewiseAffineImageWarp", "OutsideValue = 0"): "a value of the image's type",
    ("AnthropometricScaling", "point labels renamed"): SCALARS,
    ("AnthropometricScaling", "point labels has"): PASSED_ON,
    ("AnthropometricScaling", "BlendLength = "): "0: no blending; at most half the shorter part",
    ("LabelImageTetrahedralMesher", "MaximumSurfaceBend = 0"): "0: no surface edge flips (interfaces kept exactly)",
}


def documented(name, label):
    return next((reason for (f, prefix), reason in DOCUMENTED.items()
                 if f == name and label.startswith(prefix)), None)

FAILURES = {"silent-failure", "error-but-ok", "non-finite-output", "exception", "crash", "timeout"}


def run_filter(name):
    """Runs the filter's cases in child processes; a child that hangs or dies is replaced,
    starting after the case it was in. Returns the list of case records."""
    results = {}
    start = 0
    total = None  # the first child says how many cases there are
    while total is None or start < total:
        child = subprocess.Popen([sys.executable, os.path.join(HERE, "bad_input_cases.py"), name,
                                  str(start)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                 text=True, bufsize=1)
        current = None
        deadline = time.monotonic() + CASE_TIMEOUT
        while True:
            ready, _, _ = select.select([child.stdout], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:  # the case in progress outlived its timeout
                child.kill()
                child.wait()
                if current is None:
                    current = {"index": start, "class": "?", "label": "?"}
                results[current["index"]] = dict(current, outcome="timeout", message="")
                start = current["index"] + 1
                break
            line = child.stdout.readline()
            if not line:  # the child ended
                code = child.wait()
                if current is not None:
                    results[current["index"]] = dict(current, outcome="crash",
                                                     message="exit code %d" % code)
                    start = current["index"] + 1
                else:
                    assert total is not None, "%s: the cases could not be built (exit %d)" % (name, code)
                    start = total
                break
            record = json.loads(line)
            if "total" in record:
                total = record["total"]
            elif record.get("started"):
                current = record
                deadline = time.monotonic() + CASE_TIMEOUT
            else:
                results[record["index"]] = record
                current = None
                start = record["index"] + 1
                deadline = time.monotonic() + CASE_TIMEOUT
    return [results[k] for k in sorted(results)]


def matrix(all_results):
    classes = ["empty", "wrong-type", "missing-array", "renamed-array", "wrong-array-type",
               "nan-points", "inf-points", "nan-array", "inf-array", "degenerate-cells",
               "out-of-range-ids", "absurd-parameters", "broken-file"]
    lines = ["| filter | " + " | ".join(classes) + " |",
             "|---|" + "---|" * len(classes)]
    for name, results in all_results.items():
        cells = []
        for cls in classes:
            outcomes = collections.Counter(
                "documented" if r["outcome"] in ("ok", "non-finite-output") and documented(name, r["label"])
                else r["outcome"] for r in results if r["class"] == cls and r["outcome"] != "n/a")
            if not outcomes:
                cells.append("")
            else:
                cells.append(" ".join("%s %d" % (o, n) for o, n in sorted(outcomes.items())))
        lines.append("| %s | %s |" % (name, " | ".join(cells)))
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def all_results():
    names = list(bad_input_cases.FILTERS)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(names, pool.map(run_filter, names)))
    with open(os.path.join(OUT, "bad_input_matrix.md"), "w") as f:
        f.write(matrix(results))
        f.write("\n")
        for name, records in results.items():
            for r in records:
                f.write("- %s / %s / %s: %s %s\n" % (name, r["class"], r["label"], r["outcome"],
                                                     r.get("message", "")[:300]))
    return results


@pytest.mark.parametrize("name", list(bad_input_cases.FILTERS))
def test_bad_input_is_a_clear_error_or_documented(all_results, name):
    bad = []
    for r in all_results[name]:
        if r["outcome"] in ("ok", "non-finite-output") and documented(name, r["label"]):
            continue
        if r["outcome"] in FAILURES or r["outcome"] == "ok":
            bad.append(r)
    assert not bad, "\n".join("%s / %s: %s %s" % (r["class"], r["label"], r["outcome"],
                                                   r.get("message", "")[:200]) for r in bad)


def test_every_filter_meets_every_class_that_applies(all_results):
    """The suite covers every filter of the package, and each filter meets the data classes."""
    import pamtk
    wrapped = {n[3:] for n in dir(pamtk) if n.startswith("vtk") and hasattr(getattr(pamtk, n), "GetExecutive")}
    assert wrapped <= set(bad_input_cases.FILTERS), wrapped - set(bad_input_cases.FILTERS)
    for name, results in all_results.items():
        classes = {r["class"] for r in results if r["outcome"] != "n/a"}
        spec = bad_input_cases.FILTERS[name]
        expected = ({"empty", "wrong-type"} if spec["inputs"]() else
                    {"absurd-parameters"} if spec["parameters"] else {"empty", "broken-file"})
        assert expected <= classes, (name, expected - classes)
