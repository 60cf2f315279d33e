"""The pamtk command line.

  pamtk demo [--output DIR]                     the main job on the embedded default data
  pamtk graph CENTERLINES.vtp [--output DIR]    VMTK centerlines -> graph, 1D mesh, picture
  pamtk femoral [--output DIR]                  the femoral occlusion before and after stenting
  pamtk body [--output DIR] [--spacing MM] [--cell-size MM]
                                                reference body -> tetrahedral mesh + skin, pictures
"""
import argparse
import json
import math
import os
import sys

from . import graphs, render


def run_graph(centerlines_path, output, radius_array, factor, spacing, quiet=False):
    centerlines = graphs.read_polydata(centerlines_path)
    result = graphs.build_graph(centerlines, radius_array=radius_array, branch_length_factor=factor,
                                maximum_spacing=spacing)
    os.makedirs(output, exist_ok=True)
    files = {name: graphs.write_polydata(data, os.path.join(output, name + ".vtp"))
             for name, data in result.items()}
    files["picture"] = render.plot_graph(result["graph"], result["nodes"], os.path.join(output, "graph.png"),
                                         radius_array=radius_array,
                                         title="Vascular graph of %s" % os.path.basename(centerlines_path))
    summary = {"input": os.path.abspath(centerlines_path), "edges": graphs.edge_table(result["graph"]),
               "nodes": graphs.node_table(result["nodes"]),
               "mesh_points": result["mesh"].GetNumberOfPoints(), "files": files}
    with open(os.path.join(output, "graph.json"), "w") as f:
        json.dump(summary, f, indent=1)
    if not quiet:
        print("vascular graph of %s: %d nodes, %d edges" % (centerlines_path, len(summary["nodes"]),
                                                            len(summary["edges"])))
        for e in summary["edges"]:
            print("  edge %d: node %d -> %d, length %.2f mm, mean radius %.2f mm" % (
                e["EdgeId"], e["StartNodeId"], e["EndNodeId"], e["Length"], e["MeanRadius"]))
        print("  1D mesh: %d points (spacing <= %g mm)" % (summary["mesh_points"], spacing))
        print("  wrote " + ", ".join(sorted(os.path.basename(p) for p in files.values())) + " in " + output)
    return summary


def run_image_to_graph(output, image_path=None, seeds=None, quiet=False):
    """The vascular chain from an image (default: VMTK's carotid image and seeds): segmentation,
    Voronoi centerlines, graph, 1D mesh, hemodynamics at the filters' defaults. Writes
    surface.vtp, centerlines.vtp, graph.vtp, nodes.vtp, hemodynamics.vtp and graph.png; prints
    the graph and the peak velocities."""
    from . import meshing

    log = (lambda *a: None) if quiet else print
    os.makedirs(output, exist_ok=True)
    image_path = image_path or graphs.CAROTID_IMAGE
    image = meshing.read_image(image_path)
    chain = graphs.image_to_hemodynamics(image, seeds or graphs.CAROTID_SEEDS)
    for name, algorithm, port in (("surface", "segmentation", 0), ("centerlines", "centerlines", 0),
                                  ("graph", "graph", 0), ("nodes", "graph", 1), ("hemodynamics", "flow", 0)):
        graphs.write_polydata(chain[algorithm].GetOutputDataObject(port), os.path.join(output, name + ".vtp"))
    render.plot_graph(chain["graph"].GetOutput(0), chain["graph"].GetOutput(1), os.path.join(output, "graph.png"),
                      title="Graph of the segmented %s" % os.path.basename(image_path))
    surface, fd = chain["segmentation"].GetOutput(), chain["flow"].GetOutput().GetFieldData()
    log("image to graph: %s -> surface %d triangles (window %.0f-%.0f) -> %d centerlines -> %d edges"
        % (os.path.basename(image_path), surface.GetNumberOfPolys(), surface.GetFieldData().GetArray("WindowLower").GetValue(0),
           surface.GetFieldData().GetArray("WindowUpper").GetValue(0), chain["centerlines"].GetOutput().GetNumberOfLines(),
           chain["graph"].GetOutput(0).GetNumberOfCells()))
    for e in graphs.edge_table(chain["graph"].GetOutput(0)):
        log("  edge %d: node %d -> %d, length %.1f mm, mean radius %.2f mm, peak velocity %.3f m/s (default inflow)"
            % (e["EdgeId"], e["StartNodeId"], e["EndNodeId"], e["Length"], e["MeanRadius"],
               fd.GetArray("PeakVelocity").GetValue(e["EdgeId"])))
    log("  wrote surface.vtp, centerlines.vtp, graph.vtp, nodes.vtp, hemodynamics.vtp, graph.png in " + output)
    return chain


def write_table_csv(table, path):
    """Writes a vtkTable as CSV (the exporter of hemodynamics results)."""
    from vtkmodules.vtkIOCore import vtkDelimitedTextWriter
    writer = vtkDelimitedTextWriter()
    writer.SetFileName(path)
    writer.SetInputData(table)
    writer.Write()
    return path


def run_body(output, spacing=4.0, cell_size=16.0, quiet=False):
    """The body chain on the embedded reference body: labeled image -> CGAL tetrahedral mesh
    (vtkLabelImageTetrahedralMesher) -> 1.5 mm skin and four electrodes (right hand and foot;
    vtkSurfaceLayerExtrusion), written as .vti
    and .vtu with pictures of a slice and of a cut through the mesh, and each material's volume
    against its voxels."""
    import vtk

    from . import meshing
    from .pamtkFilters import vtkLabelImageTetrahedralMesher, vtkReferenceBodySource, vtkSurfaceLayerExtrusion

    os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet else print
    source = vtkReferenceBodySource()
    source.SetSpacing(spacing)
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(cell_size)
    skin = vtkSurfaceLayerExtrusion()  # 1.5 mm of dry skin on the outer boundary
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    # Four electrodes, right hand and right foot: current on the hand and foot, voltage at the
    # wrist and ankle (the tetrapolar whole-body scheme), radius 2.5 voxels, on facets refined to
    # half a voxel around them (whole faces then match the disc: 16 mm facets gave 78-115%).
    source.Update()
    where = meshing.landmarks(source.GetOutputDataObject(1))
    electrodes = ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront")
    radius = 2.5 * spacing
    for name in electrodes:
        mesher.AddRefinementSphere(*(where[name] + (2.0 * radius, 0.5 * spacing)))
        skin.AddElectrode(*(where[name] + (radius,)))
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(skin.GetOutputPort())
    writer.SetFileName(os.path.join(output, "body_mesh.vtu"))
    if not writer.Write():
        raise RuntimeError("meshing the reference body failed (see the VTK error above)")
    image, grid = source.GetOutput(), skin.GetOutput()
    image_writer = vtk.vtkXMLImageDataWriter()
    image_writer.SetInputData(image)
    image_writer.SetFileName(os.path.join(output, "reference_body.vti"))
    image_writer.Write()
    names = grid.GetFieldData().GetAbstractArray("TissueNames")
    render.plot_label_slices(image, os.path.join(output, "reference_body.png"))
    render.plot_mesh_cut(grid, os.path.join(output, "body_mesh_cut.png"), names=names,
                         title="Reference body mesh")
    voxels, meshed = meshing.voxel_volumes(image), meshing.material_volumes(grid)
    log("reference body: %d x %d x %d voxels of %g mm -> %d points, %d tets (cell size %g mm) with 1.5 mm of skin"
        % (image.GetDimensions() + (spacing, grid.GetNumberOfPoints(), grid.GetNumberOfCells(), cell_size)))
    rows = []
    for label in sorted(voxels):
        rows.append((label, names.GetValue(label), voxels[label] / 1000.0, meshed.get(label, 0.0) / 1000.0))
        log("  %2d %-30s voxels %8.1f mL, mesh %8.1f mL (%+.1f%%)"
            % (rows[-1] + (100.0 * (rows[-1][3] / rows[-1][2] - 1.0),)))
    skin_label = max(m for m in meshed if names.GetValue(m).startswith("Skin"))
    log("  %2d %-30s layer    %8.1f mL (%d vertices clamped, %d pinched)"
        % (skin_label, names.GetValue(skin_label), meshed[skin_label] / 1000.0,
           grid.GetFieldData().GetArray("ClampedVertices").GetValue(0),
           grid.GetFieldData().GetArray("CollapsedVertices").GetValue(0)))
    from .pamtkFilters import vtkTetrahedralMeshQuality
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputData(grid)
    quality.Update()
    summary = quality.GetOutputDataObject(1)
    write_table_csv(summary, os.path.join(output, "mesh_quality.csv"))
    write_table_csv(quality.GetOutputDataObject(2), os.path.join(output, "dihedral_histogram.csv"))
    column = summary.GetColumnByName
    rows = range(summary.GetNumberOfRows())
    log("  quality: %d inverted tets; smallest dihedral angle %.1f deg, largest %.1f deg (mesh_quality.csv)"
        % (sum(column("Inverted").GetValue(r) for r in rows), min(column("MinDihedralAngle").GetValue(r) for r in rows),
           max(column("MaxDihedralAngle").GetValue(r) for r in rows)))
    areas = grid.GetFieldData().GetArray("ElectrodeArea")
    for e, name in enumerate(electrodes):
        log("  electrode %d at %s: contact area %.0f mm^2 (pi r^2 = %.0f)"
            % (e, name, areas.GetValue(e), 3.14159265 * radius ** 2))
    log("  wrote reference_body.vti, body_mesh.vtu, reference_body.png, body_mesh_cut.png, mesh_quality.csv, "
        "dihedral_histogram.csv in " + output)
    return rows


# The demo patient: 4% longer legs, a 10% wider pelvis and trunk (Drillis-Contini parts, feet
# first: height factor, width factor), then the shipped control planes (a fuller waist).
DEMO_PATIENT_PARTS = ((1.0, 1.0), (1.04, 1.0), (1.04, 1.0), (1.0, 1.1), (1.0, 1.1), (1.0, 1.0), (1.0, 1.0))


def _body_impedance(image, landmarks, spacing, label):
    """Meshes a labeled body, adds skin and the four electrodes at the landmarks (right hand,
    foot, wrist, ankle), solves at 50 kHz; returns (mesh, Z = R + jX)."""
    from . import bioimpedance
    from .pamtkFilters import vtkLabelImageTetrahedralMesher, vtkSurfaceLayerExtrusion

    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(image)
    mesher.SetDefaultCellSize(4.0 * spacing)
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
        skin.AddElectrode(*(tuple(landmarks[name]) + (2.5 * spacing,)))
    if not skin.GetExecutive().Update():
        raise RuntimeError("meshing the %s body failed (see the VTK error above)" % label)
    solver = bioimpedance.solve(skin.GetOutput(), frequencies=(50e3,), measuring_pairs=((2, 3),))
    r, x = solver.GetOutput().GetFieldData().GetArray("Impedance").GetTuple2(0)
    return skin.GetOutput(), complex(r, x)


def run_personalization(output, spacing=8.0, quiet=False):
    """The personalization chain on the reference body (Sect. 9.3.2): anthropometric scaling to
    the demo patient's part heights and widths (vtkAnthropometricScaling), then the piecewise
    affine warp on the three shipped control planes (vtkPiecewiseAffineImageWarp), then the
    body chain and the tetrapolar impedance at 50 kHz for the reference and the patient (the
    electrode landmarks mapped forward through both steps). Writes patient_labels.vti,
    patient_mesh.vtu, control_planes.png (the planes' triangulations, reference and patient) and
    impedance_change.csv; returns (Z_reference, Z_patient)."""
    import vtk

    from . import meshing, personalization
    from .pamtkFilters import vtkAnthropometricScaling, vtkPiecewiseAffineImageWarp, vtkReferenceBodySource

    os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet else print
    source = vtkReferenceBodySource()
    source.SetSpacing(spacing)
    source.Update()
    reference = source.GetOutput()
    landmarks = meshing.landmarks(source.GetOutputDataObject(1))
    scaling = vtkAnthropometricScaling()
    scaling.SetInputConnection(source.GetOutputPort())
    borders = [0.0, 0.039, 0.285, 0.530, 0.620, 0.815, 0.885, 1.0]  # the filter's default parts
    bounds = reference.GetBounds()
    height = bounds[5] - bounds[4]
    for k, (h, w) in enumerate(DEMO_PATIENT_PARTS):
        scaling.AddPatientPart(h * (borders[k + 1] - borders[k]) * height, w, w)
    scaling.Update()
    scaled = scaling.GetOutput()
    planes = personalization.example_patient_planes(scaled)
    warp = vtkPiecewiseAffineImageWarp()
    warp.SetInputConnection(scaling.GetOutputPort())
    warp.SetInputData(1, personalization.control_points(planes))
    warp.ProduceDisplacementFieldOn()
    if not warp.GetExecutive().Update():
        raise RuntimeError("the warp failed (see the VTK error above)")
    patient = warp.GetOutput()
    fd = patient.GetFieldData()
    patient_landmarks = personalization.warp_points(personalization.scale_points(landmarks, scaled),
                                                    warp.GetOutputDataObject(1))
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetInputData(patient)
    writer.SetFileName(os.path.join(output, "patient_labels.vti"))
    writer.Write()
    render.plot_control_planes(warp.GetOutputDataObject(2), os.path.join(output, "control_planes.png"))
    pb = scaled.GetFieldData().GetArray("PatientBorders")
    log("personalization: reference body %.0f mm -> patient %.0f mm (parts %s); %d control planes, "
        "min det J %.2f, 3D Jacobian >= %.2f, %d folded voxels"
        % (height, pb.GetValue(7) - pb.GetValue(0), ", ".join("%.0f" % (pb.GetValue(k + 1) - pb.GetValue(k)) for k in range(7)),
           len(planes), min(fd.GetArray("MinimumDetJ").GetValue(k) for k in range(len(planes))),
           fd.GetArray("MinimumJacobian3D").GetValue(0), fd.GetArray("FoldedVoxels").GetValue(0)))
    voxels_ref, voxels_pat = meshing.voxel_volumes(reference), meshing.voxel_volumes(patient)
    log("  body volume %.1f L -> %.1f L" % (sum(voxels_ref.values()) / 1e6, sum(voxels_pat.values()) / 1e6))
    _, z_ref = _body_impedance(reference, landmarks, spacing, "reference")
    mesh, z_pat = _body_impedance(patient, patient_landmarks, spacing, "patient")
    mesh_writer = vtk.vtkXMLUnstructuredGridWriter()
    mesh_writer.SetInputData(mesh)
    mesh_writer.SetFileName(os.path.join(output, "patient_mesh.vtu"))
    mesh_writer.Write()
    with open(os.path.join(output, "impedance_change.csv"), "w") as f:
        f.write("Body,R,X,Magnitude,PhaseDeg\n")
        for name, z in (("reference", z_ref), ("patient", z_pat)):
            f.write("%s,%.3f,%.3f,%.3f,%.3f\n" % (name, z.real, z.imag, abs(z), math.degrees(math.atan2(z.imag, z.real))))
    log("  50 kHz hand-foot impedance: reference %.1f %+.1fj ohm, patient %.1f %+.1fj ohm (|Z| %+.1f%%)"
        % (z_ref.real, z_ref.imag, z_pat.real, z_pat.imag, 100.0 * (abs(z_pat) / abs(z_ref) - 1.0)))
    log("  wrote patient_labels.vti, patient_mesh.vtu, control_planes.png, impedance_change.csv in " + output)
    return z_ref, z_pat


def run_bioimpedance(mesh_path, output, frequencies=(5e3, 50e3, 500e3), current_pair=(0, 1),
                     measuring_pairs=((2, 3),), muscle_anisotropy=0.0, quiet=False):
    """Bioimpedance on a body mesh with electrodes (the body chain's body_mesh.vtu: electrodes
    0 right hand, 1 right foot, 2 right wrist, 3 right ankle): the impedance of the tetrapolar
    scheme at each frequency (printed, impedance.csv), the fields at 50 kHz (or the first
    frequency) as bioimpedance.vtu and the paper's Fig. 9.1 view as potential_cut.png. With
    muscle_anisotropy > 0 (a mesh of pamtk's reference body), also Z with muscle that many times
    more conductive along schematic limb-axis fibres (impedance_anisotropic_muscle.csv)."""
    import vtk

    from . import bioimpedance

    os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet else print
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_path)
    reader.Update()
    if reader.GetOutput().GetNumberOfCells() == 0:
        raise OSError("cannot read a tetrahedral mesh from " + mesh_path)
    field = min(range(len(frequencies)), key=lambda k: abs(frequencies[k] - 50e3))
    solver = bioimpedance.solve(reader.GetOutput(), frequencies=frequencies, current_pair=current_pair,
                                measuring_pairs=measuring_pairs, field_frequency=field)
    rows = bioimpedance.impedance_rows(solver)
    fd = solver.GetOutput().GetFieldData()
    log("bioimpedance: %d points, %d tets; current %d -> %d, voltage %s"
        % (reader.GetOutput().GetNumberOfPoints(), reader.GetOutput().GetNumberOfCells(), current_pair[0],
           current_pair[1], ", ".join("%d-%d" % p for p in measuring_pairs)))
    for line in bioimpedance.format_table(rows).splitlines():
        log("  " + line)
    seconds = [fd.GetArray(n) for n in ("AssemblySeconds", "PreconditionerSeconds", "SolveSeconds")]
    log("  assembly %.1f s, multigrid %.1f s, Krylov solves %.1f s in all"
        % tuple(sum(a.GetValue(k) for k in range(a.GetNumberOfTuples())) for a in seconds))
    write_table_csv(solver.GetOutputDataObject(1), os.path.join(output, "impedance.csv"))
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetInputData(solver.GetOutput())
    writer.SetFileName(os.path.join(output, "bioimpedance.vtu"))
    writer.Write()
    render.plot_potential_cut(solver.GetOutput(), os.path.join(output, "potential_cut.png"), source=current_pair[0],
                              title="%g kHz" % (frequencies[field] / 1e3))
    if muscle_anisotropy:
        # Muscle conducting `muscle_anisotropy` times better along schematic fibres (the limb
        # axes, vertical in the trunk) than Gabriel's isotropic value, which is taken across them.
        from .pamtkFilters import vtkReferenceBodySource
        body = vtkReferenceBodySource()
        body.SetSpacing(8.0)  # the landmarks do not depend on the voxel size
        body.Update()
        grid = reader.GetOutput()
        names = grid.GetFieldData().GetAbstractArray("TissueNames")
        muscle = [m for m in range(names.GetNumberOfValues()) if names.GetValue(m) == "Muscle"]
        bioimpedance.limb_fibres(grid, body.GetOutputDataObject(1), muscle)
        anisotropic = bioimpedance.solve(grid, frequencies=(frequencies[field],), current_pair=current_pair,
                                         measuring_pairs=measuring_pairs,
                                         anisotropy={m: muscle_anisotropy for m in muscle})
        row = bioimpedance.impedance_rows(anisotropic)[0]
        log("  muscle %g x more conductive along the limbs (fibres): at %g kHz R %.1f ohm, X %.1f ohm, phase %.2f deg"
            % (muscle_anisotropy, row["frequency"] / 1e3, row["R"], row["X"], row["phase"]))
        write_table_csv(anisotropic.GetOutputDataObject(1), os.path.join(output, "impedance_anisotropic_muscle.csv"))
    log("  wrote impedance.csv, bioimpedance.vtu (fields at %g kHz), potential_cut.png in %s"
        % (frequencies[field] / 1e3, output))
    return rows


def run_femoral(output, quiet=False):
    """Calibrates the thigh network on the presurgical Doppler data, predicts the postsurgical
    peak velocities, writes the table beside Table 9.2, CSV waveforms, .vtp results, a PNG."""
    from . import femoral
    os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet else print
    log("femoral occlusion: calibrating c_k, inflow and terminal resistances on the presurgical data")
    params = femoral.calibrate(log=log)
    rows, pre, post = femoral.compare(params)
    text = femoral.format_table(rows)
    text += "\ncalibrated: c_k = %g m/s, peak inflow %.3g mL/s, terminal resistances %s Pa s/m^3" % (
        params.wave_speed, 1e6 * params.peak_flow,
        ", ".join("%d: %.3g" % (v, r) for v, r in sorted(params.resistance.items())))
    with open(os.path.join(output, "peak_velocities.txt"), "w") as f:
        f.write(text + "\n")
    for (flow, _), name in ((pre, "presurgical"), (post, "postsurgical")):
        write_table_csv(flow.GetOutputDataObject(1), os.path.join(output, name + "_waveforms.csv"))
        graphs.write_polydata(flow.GetOutput(), os.path.join(output, name + ".vtp"))
    femoral.plot_waveforms(pre, post, os.path.join(output, "waveforms.png"))
    log(text)
    log("  wrote peak_velocities.txt, waveforms.png, *_waveforms.csv, presurgical.vtp, postsurgical.vtp in "
        + output)
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(prog="pamtk", description="Personalized Anatomical Modeling Toolkit")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="run the main job on the embedded default data")
    demo.add_argument("--output", default="pamtk-demo", help="output folder (default: pamtk-demo)")
    graph = sub.add_parser("graph", help="VMTK centerlines -> vascular graph and 1D mesh")
    graph.add_argument("centerlines", help="VMTK centerlines (.vtp)")
    graph.add_argument("--output", default="pamtk-graph")
    graph.add_argument("--radius-array", default="MaximumInscribedSphereRadius")
    graph.add_argument("--branch-length-factor", type=float, default=3.0)
    graph.add_argument("--spacing", type=float, default=1.0, help="1D mesh spacing [mm]")
    body = sub.add_parser("body", help="reference body -> tetrahedral mesh (CGAL), pictures")
    body.add_argument("--output", default="pamtk-body")
    body.add_argument("--spacing", type=float, default=4.0, help="voxel size [mm]")
    body.add_argument("--cell-size", type=float, default=16.0, help="largest tet circumradius [mm]")
    i2g = sub.add_parser("image-to-graph", help="CT/MR image -> vessel surface -> centerlines -> graph -> flow")
    i2g.add_argument("image", nargs="?",
                     help="the image (.mha/.mhd, .nii, .nrrd, .vti, a DICOM folder; default: VMTK's carotid)")
    i2g.add_argument("--seed", type=float, nargs=3, action="append", metavar=("X", "Y", "Z"),
                     help="a seed in a vessel (repeatable; the first is the inlet)")
    i2g.add_argument("--output", default="pamtk-image-to-graph")
    fem = sub.add_parser("femoral", help="femoral occlusion before and after stenting (Tables 9.1, 9.2)")
    fem.add_argument("--output", default="pamtk-femoral")
    bia = sub.add_parser("bioimpedance", help="body mesh with electrodes -> impedance at several frequencies")
    bia.add_argument("mesh", help="tetrahedral mesh with Material and ElectrodeId (.vtu), e.g. pamtk body's")
    bia.add_argument("--output", default="pamtk-bioimpedance")
    bia.add_argument("--frequencies", type=float, nargs="+", default=[5e3, 50e3, 500e3], help="[Hz]")
    bia.add_argument("--current", type=int, nargs=2, default=[0, 1], metavar=("SOURCE", "SINK"))
    bia.add_argument("--voltage", type=int, nargs=2, action="append", metavar=("PLUS", "MINUS"),
                     help="a measuring pair (repeatable; default 2 3)")
    bia.add_argument("--muscle-anisotropy", type=float, default=0.0,
                     help="also solve with muscle this many times more conductive along the limbs (reference body)")
    args = parser.parse_args(argv)
    try:
        if args.command == "demo":
            print("pamtk demo: body chain (reference body -> tetrahedral mesh)")
            run_body(os.path.join(args.output, "body"))
            print("pamtk demo: bioimpedance (right hand and foot current, wrist and ankle voltage)")
            run_bioimpedance(os.path.join(args.output, "body", "body_mesh.vtu"),
                             os.path.join(args.output, "bioimpedance"), muscle_anisotropy=2.0)
            print("pamtk demo: personalization (scaling by parts, piecewise affine warp, mesh, impedance)")
            run_personalization(os.path.join(args.output, "personalization"))
            print("pamtk demo: vascular chain (VMTK centerlines -> graph -> 1D mesh)")
            run_graph(graphs.DEFAULT_CENTERLINES, os.path.join(args.output, "vascular"),
                      "MaximumInscribedSphereRadius", 3.0, 1.0)
            print("pamtk demo: image to graph without VMTK (segmentation, Voronoi centerlines, graph, flow)")
            run_image_to_graph(os.path.join(args.output, "image-to-graph"))
            print("pamtk demo: network hemodynamics (femoral occlusion before and after stenting)")
            run_femoral(os.path.join(args.output, "femoral"))
        elif args.command == "image-to-graph":
            if args.image and not args.seed:
                raise ValueError("give the seeds (--seed X Y Z, at least two) for your image")
            run_image_to_graph(args.output, args.image, [tuple(s) for s in args.seed] if args.seed else None)
        elif args.command == "femoral":
            run_femoral(args.output)
        elif args.command == "bioimpedance":
            run_bioimpedance(args.mesh, args.output, tuple(args.frequencies), tuple(args.current),
                             tuple(tuple(p) for p in (args.voltage or [(2, 3)])), args.muscle_anisotropy)
        elif args.command == "body":
            run_body(args.output, args.spacing, args.cell_size)
        else:
            run_graph(args.centerlines, args.output, args.radius_array, args.branch_length_factor, args.spacing)
    except (OSError, ValueError, RuntimeError) as error:
        print("pamtk: error: %s" % error, file=sys.stderr)
        return 1
    return 0
