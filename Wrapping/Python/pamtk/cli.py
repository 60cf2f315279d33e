"""The pamtk command line.

  pamtk demo [--output DIR]                     the main job on the embedded default data
  pamtk demo --icrp DIR [--phantom AM|AF]       the body chain and bioimpedance on an ICRP 110 phantom
  pamtk graph CENTERLINES.vtp [--output DIR]    VMTK centerlines -> graph, 1D mesh, picture
  pamtk image-to-graph [IMAGE --seed X Y Z ...] image -> vessel surface -> centerlines -> graph -> flow
  pamtk femoral [--output DIR]                  the femoral occlusion before and after stenting
  pamtk body [--output DIR] [--spacing MM] [--cell-size MM]
                                                reference body -> tetrahedral mesh + skin, pictures
  pamtk body --icrp DIR [--phantom AM|AF]       the same on an ICRP 110 phantom from your copy
  pamtk bioimpedance MESH.vtu [--frequencies F ...] [--in-vivo-muscle] [--frequency-groups N]
                                                hand-to-foot impedance of a body mesh with electrodes
  pamtk hemodynamics DECK.in [--output DIR] [--periodic] [--scheme implicit|explicit] [--time-step DT]
                                                an svOneDSolver deck run by pamtk: segments.csv,
                                                waveforms.csv, network.vtp
  pamtk hemodynamics GRAPH.vtp --deck-output F.in
                                                a pamtk graph or 1D mesh run, and written as a deck
"""
import argparse
import json
import math
import os
import sys

from vtkmodules.vtkIOXML import (vtkXMLImageDataWriter, vtkXMLPolyDataReader, vtkXMLPolyDataWriter,
                                 vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter)

from . import decks, graphs, render
from .anatomy import HAND_TO_FOOT_ELECTRODES
from .io import write_table_csv
from .pipeline import show_progress, update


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


def run_body(output, spacing=4.0, cell_size=16.0, quiet=False):
    """The body chain on the embedded reference body: labeled image -> CGAL tetrahedral mesh
    (vtkLabelImageTetrahedralMesher) -> 1.5 mm skin and four electrodes (right hand and foot;
    vtkSurfaceLayerExtrusion), written as .vti
    and .vtu with pictures of a slice and of a cut through the mesh, and each material's volume
    against its voxels."""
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
    radius = 2.5 * spacing
    for name in ELECTRODES:
        mesher.AddRefinementSphere(*(where[name] + (2.0 * radius, 0.5 * spacing)))
        skin.AddElectrode(*(where[name] + (radius,)))
    update(skin, "meshing the reference body")
    image, grid = source.GetOutput(), skin.GetOutput()
    log("reference body: %d x %d x %d voxels of %g mm -> %d points, %d tets (cell size %g mm) with 1.5 mm of skin"
        % (image.GetDimensions() + (spacing, grid.GetNumberOfPoints(), grid.GetNumberOfCells(), cell_size)))
    return _write_body(output, "reference_body", image, grid, source.GetOutputDataObject(1), radius,
                       "Reference body", log)


# The hand-to-foot tetrapolar electrodes, in the order of the meshes' ElectrodeId (the landmark
# names of vtkReferenceBodySource and vtkICRPPhantomReader alike).
ELECTRODES = HAND_TO_FOOT_ELECTRODES


def _write_body(output, stem, image, grid, landmarks, radius, title, log, through=None):
    """Writes a body chain's results: STEM.vti (the labels), body_mesh.vtu (the mesh with skin
    and electrodes), landmarks.vtp, STEM.png (slices), body_mesh_cut.png (a coronal cut at y =
    through[1]), mesh_quality.csv, dihedral_histogram.csv and .png and tissue_volumes.csv (each
    material's mesh volume against its voxels); logs the table. Returns the rows (label, name,
    voxel mL, mesh mL)."""
    from . import meshing
    from .pamtkFilters import vtkTetrahedralMeshQuality

    for data, name, writer in ((image, stem + ".vti", vtkXMLImageDataWriter()),
                               (grid, "body_mesh.vtu", vtkXMLUnstructuredGridWriter()),
                               (landmarks, "landmarks.vtp", vtkXMLPolyDataWriter())):
        writer.SetInputData(data)
        writer.SetFileName(os.path.join(output, name))
        if not writer.Write():
            raise OSError("cannot write " + os.path.join(output, name))
    names = grid.GetFieldData().GetAbstractArray("TissueNames")
    render.plot_label_slices(image, os.path.join(output, stem + ".png"), title=title, through=through)
    origin = (0.0, through[1], 0.0) if through else (0.0, 0.0, 0.0)
    render.plot_mesh_cut(grid, os.path.join(output, "body_mesh_cut.png"), names=names, origin=origin,
                         title=title + " mesh")
    voxels, meshed = meshing.voxel_volumes(image), meshing.material_volumes(grid)
    rows = []
    for label in sorted(voxels):
        rows.append((label, names.GetValue(label), voxels[label] / 1000.0, meshed.get(label, 0.0) / 1000.0))
        log("  %2d %-34s voxels %8.1f mL, mesh %8.1f mL (%+.1f%%)"
            % (rows[-1] + (100.0 * (rows[-1][3] / rows[-1][2] - 1.0),)))
    skin_label = max(m for m in meshed if names.GetValue(m).startswith("Skin"))
    log("  %2d %-34s layer    %8.1f mL (%d vertices clamped, %d pinched)"
        % (skin_label, names.GetValue(skin_label), meshed[skin_label] / 1000.0,
           grid.GetFieldData().GetArray("ClampedVertices").GetValue(0),
           grid.GetFieldData().GetArray("CollapsedVertices").GetValue(0)))
    with open(os.path.join(output, "tissue_volumes.csv"), "w") as f:
        f.write("Material,Tissue,VoxelVolume,MeshVolume\n")
        for label, name, v0, v1 in rows:
            f.write('%d,"%s",%.3f,%.3f\n' % (label, name, v0, v1))
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputData(grid)
    quality.Update()
    summary = quality.GetOutputDataObject(1)
    write_table_csv(summary, os.path.join(output, "mesh_quality.csv"))
    write_table_csv(quality.GetOutputDataObject(2), os.path.join(output, "dihedral_histogram.csv"))
    render.plot_dihedral_histogram(quality.GetOutputDataObject(2), summary,
                                   os.path.join(output, "dihedral_histogram.png"), title=title + " mesh quality")
    column = summary.GetColumnByName
    table_rows = range(summary.GetNumberOfRows())
    total = lambda name: sum(column(name).GetValue(r) for r in table_rows)  # noqa: E731
    log("  quality: %d inverted tets; dihedral angles %.1f to %.1f deg; %d tets under 5 deg, %d under 15 deg "
        "(%.2f%%), %d over 165 deg; %s (mesh_quality.csv, dihedral_histogram.png)"
        % (total("Inverted"), min(column("MinDihedralAngle").GetValue(r) for r in table_rows),
           max(column("MaxDihedralAngle").GetValue(r) for r in table_rows), total("TetsUnder5Deg"),
           total("TetsUnder15Deg"), 100.0 * total("TetsUnder15Deg") / total("Tets"), total("TetsOver165Deg"),
           "conformal" if summary.GetFieldData().GetArray("Conformal").GetValue(0) else "NOT conformal"))
    areas = grid.GetFieldData().GetArray("ElectrodeArea")
    for e, name in enumerate(ELECTRODES):
        log("  electrode %d at %s: contact area %.0f mm^2 (pi r^2 = %.0f)"
            % (e, name, areas.GetValue(e), math.pi * radius ** 2))
    log("  wrote %s.vti, body_mesh.vtu, landmarks.vtp, %s.png, body_mesh_cut.png, tissue_volumes.csv, "
        "mesh_quality.csv, dihedral_histogram.csv, dihedral_histogram.png in %s" % (stem, stem, output))
    return rows


def run_icrp_body(output, icrp, phantom="AM", cell_size=10.0, facet_size=10.0, facet_distance=1.2,
                  keep_skin=False, quiet=False):
    """The body chain on an ICRP 110 phantom from the user's copy (pamtk.anatomy.body_chain:
    the phantom's skin out and the 1.5 mm prism layer with the four hand-to-foot electrodes;
    the defaults are the paper's density), written as run_body's outputs (PHANTOM.vti, ...)."""
    import time

    from . import anatomy, meshing

    os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet else print
    start = time.time()
    chain = anatomy.body_chain(icrp, phantom, cell_size=cell_size, facet_size=facet_size,
                               facet_distance=facet_distance, keep_skin=keep_skin,
                               skin_thickness=0.1 if keep_skin else 1.5)
    image, grid, fd = chain["image"], chain["layered"], chain["mesh"].GetFieldData()
    log("ICRP 110 %s: %d x %d x %d voxels -> %d points, %d tets (cells %g mm, facets %g mm, facet distance %g mm; "
        "%d specks absorbed), %s in %.0f s"
        % ((phantom,) + image.GetDimensions() + (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), cell_size,
                                                  facet_size, facet_distance, fd.GetArray("AbsorbedComponents").GetValue(0),
                                                  "its own skin kept, 0.1 mm under the electrodes" if keep_skin
                                                  else "its skin replaced by 1.5 mm of prism skin", time.time() - start)))
    # The cut through the right wrist and ankle (the current's path).
    where = meshing.landmarks(chain["landmarks"])
    through = (0.5 * (where["RightWrist"][0] + where["RightAnkle"][0]),
               0.5 * (where["RightWrist"][1] + where["RightAnkle"][1]))
    return _write_body(output, phantom, image, grid, chain["landmarks"], 10.0, "ICRP 110 " + phantom, log,
                       through=through)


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
    update(skin, "meshing the %s body" % label)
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
    borders = [vtkAnthropometricScaling.GetDefaultPartBorder(k)  # the filter's default parts
               for k in range(vtkAnthropometricScaling.GetNumberOfDefaultParts() + 1)]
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
    update(warp, "the warp")
    patient = warp.GetOutput()
    fd = patient.GetFieldData()
    patient_landmarks = personalization.warp_points(personalization.scale_points(landmarks, scaled),
                                                    warp.GetOutputDataObject(1))
    writer = vtkXMLImageDataWriter()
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
    mesh_writer = vtkXMLUnstructuredGridWriter()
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


def _read_landmarks(mesh_path, landmarks):
    """The landmarks for the fibres and the cut: `landmarks` (a .vtp of named points, as the body
    chain writes), else landmarks.vtp beside the mesh, else the reference body's."""
    path = landmarks or os.path.join(os.path.dirname(os.path.abspath(mesh_path)), "landmarks.vtp")
    if os.path.exists(path):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        if not reader.GetOutput().GetPointData().GetAbstractArray("Name"):
            raise OSError("%s holds no named landmarks (point data Name)" % path)
        return reader.GetOutput()
    if landmarks:
        raise OSError("no landmarks file " + landmarks)
    from .pamtkFilters import vtkReferenceBodySource
    body = vtkReferenceBodySource()
    body.SetSpacing(8.0)  # the landmarks do not depend on the voxel size
    body.Update()
    return body.GetOutputDataObject(1)


def run_bioimpedance(mesh_path, output, frequencies=(5e3, 50e3, 500e3), current_pair=(0, 1),
                     measuring_pairs=((2, 3),), muscle_anisotropy=0.0, in_vivo_muscle=False, landmarks=None,
                     quiet=False, frequency_groups=1):
    """Bioimpedance on a body mesh with electrodes (the body chain's body_mesh.vtu: electrodes
    0 right hand, 1 right foot, 2 right wrist, 3 right ankle): the impedance of the tetrapolar
    scheme at each frequency with Gabriel's isotropic tissues (printed, impedance.csv), the
    fields at 50 kHz (or the nearest frequency) as bioimpedance.vtu and the paper's Fig. 9.1
    view as potential_cut.png (a coronal cut through the right wrist and ankle). Muscle along
    schematic limb fibres (bioimpedance.limb_fibres from the body's landmarks: `landmarks`, else
    landmarks.vtp beside the mesh, else the reference body's): with muscle_anisotropy > 0 also Z
    with muscle that many times more conductive along them than Gabriel's value, taken across
    (impedance_anisotropic_muscle.csv, at the field's frequency); with in_vivo_muscle, Z at every
    frequency with the in vivo muscle of Kangasmaa et al. 2025 (bioimpedance.in_vivo_muscle;
    impedance_in_vivo_muscle.csv). Returns the isotropic rows. Under `mpirun -np N`: every
    rank reads the mesh and takes part in every solve (distributed over all ranks, or
    frequency_groups groups of N / frequency_groups ranks, each solving its block of the
    frequencies); rank 0 alone prints and writes."""
    from . import bioimpedance, meshing

    main = bioimpedance.mpi_rank_and_size()[0] == 0
    if main:
        os.makedirs(output, exist_ok=True)
    log = (lambda *a: None) if quiet or not main else print
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_path)
    reader.Update()
    if reader.GetOutput().GetNumberOfCells() == 0:
        raise OSError("cannot read a tetrahedral mesh from " + mesh_path)
    grid = reader.GetOutput()
    field = min(range(len(frequencies)), key=lambda k: abs(frequencies[k] - 50e3))
    solver = bioimpedance.solve(grid, frequencies=frequencies, current_pair=current_pair,
                                measuring_pairs=measuring_pairs, field_frequency=field,
                                frequency_groups=frequency_groups)
    rows = bioimpedance.impedance_rows(solver)  # the same on every rank
    fd = solver.GetOutput().GetFieldData()
    log("bioimpedance: %d points, %d tets; current %d -> %d, voltage %s"
        % (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), current_pair[0],
           current_pair[1], ", ".join("%d-%d" % p for p in measuring_pairs)))
    for line in bioimpedance.format_table(rows).splitlines():
        log("  " + line)
    seconds = [fd.GetArray(n) for n in ("AssemblySeconds", "PreconditionerSeconds", "SolveSeconds")]
    log("  assembly %.1f s, multigrid %.1f s, Krylov solves %.1f s in all"
        % tuple(sum(a.GetValue(k) for k in range(a.GetNumberOfTuples())) for a in seconds))
    # The body's landmarks (for the fibres and for the cut through the right wrist and ankle).
    points = _read_landmarks(mesh_path, landmarks)
    if main:
        write_table_csv(solver.GetOutputDataObject(1), os.path.join(output, "impedance.csv"))
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetInputData(solver.GetOutput())
        writer.SetFileName(os.path.join(output, "bioimpedance.vtu"))
        writer.Write()
        where = meshing.landmarks(points)
        y = 0.5 * (where["RightWrist"][1] + where["RightAnkle"][1])
        render.plot_potential_cut(solver.GetOutput(), os.path.join(output, "potential_cut.png"),
                                  source=current_pair[0], origin=(0.0, y, 0.0),
                                  title="%g kHz" % (frequencies[field] / 1e3))
    del solver
    names = grid.GetFieldData().GetAbstractArray("TissueNames")
    muscle = [m for m in range(names.GetNumberOfValues()) if names.GetValue(m) == "Muscle"] if names else []
    if (muscle_anisotropy or in_vivo_muscle) and not muscle:
        raise ValueError("the mesh has no material named Muscle (field data TissueNames) for the fibres")
    if muscle_anisotropy or in_vivo_muscle:
        bioimpedance.limb_fibres(grid, points, muscle)
    if muscle_anisotropy:
        # Muscle conducting `muscle_anisotropy` times better along schematic fibres (the limb
        # axes, vertical in the trunk) than Gabriel's isotropic value, which is taken across them.
        anisotropic = bioimpedance.solve(grid, frequencies=(frequencies[field],), current_pair=current_pair,
                                         measuring_pairs=measuring_pairs,
                                         anisotropy={m: muscle_anisotropy for m in muscle})
        row = bioimpedance.impedance_rows(anisotropic)[0]
        log("  muscle %g x more conductive along the limbs (fibres): at %g kHz R %.1f ohm, X %.1f ohm, phase %.2f deg"
            % (muscle_anisotropy, row["frequency"] / 1e3, row["R"], row["X"], row["phase"]))
        if main:
            write_table_csv(anisotropic.GetOutputDataObject(1),
                            os.path.join(output, "impedance_anisotropic_muscle.csv"))
    if in_vivo_muscle:
        log("  in vivo muscle (Kangasmaa et al. 2025; along / across the limb fibres), the other tissues Gabriel's:")
        with open(os.path.join(output, "impedance_in_vivo_muscle.csv") if main else os.devnull, "w") as f:
            f.write("Frequency,Plus,Minus,R,X,ImpedanceMagnitude,Phase,MuscleAlong,MuscleAcross\n")
            for _, solved, (along, across) in bioimpedance.in_vivo_solves(grid, frequencies, muscle,
                                                                        current_pair=current_pair,
                                                                        measuring_pairs=measuring_pairs):
                for r in bioimpedance.impedance_rows(solved):
                    f.write("%g,%d,%d,%.6g,%.6g,%.6g,%.6g,%.4g,%.4g\n" % (r["frequency"], r["plus"], r["minus"], r["R"],
                                                                        r["X"], r["magnitude"], r["phase"], along, across))
                    log("  %7.0f kHz  %d-%d  muscle %.3f / %.3f S/m: R %.1f ohm, X %.1f ohm, phase %.2f deg"
                        % (r["frequency"] / 1e3, r["plus"], r["minus"], along, across, r["R"], r["X"], r["phase"]))
    log("  wrote impedance.csv, bioimpedance.vtu (fields at %g kHz), potential_cut.png%s in %s"
        % (frequencies[field] / 1e3, ", impedance_in_vivo_muscle.csv" if in_vivo_muscle else "", output))
    return rows


def run_hemodynamics(model, output, deck_output=None, periodic=False, quiet=False, scheme=None,
                     time_step=None):
    """`pamtk hemodynamics`: an svOneDSolver deck (.in) run by vtkNetworkHemodynamics, writing
    segments.csv (per segment and end, over the last cycle: pressure and flow mean, min, max, SI),
    waveforms.csv (every saved sample of each segment end's pressure [Pa] and flow [m^3/s]) and
    network.vtp (the last sample on the segments); or a pamtk graph / 1D mesh (.vtp) run at the
    filter's defaults, written as a deck with `deck_output`. `scheme` "implicit" (a deck's
    default: the box scheme at the deck's dt, or `time_step`) or "explicit" (a graph's default:
    the CFL step)."""
    log = (lambda *a: None) if quiet else print
    os.makedirs(output, exist_ok=True)
    if model.lower().endswith(".in"):
        if deck_output:
            raise ValueError("--deck-output writes a graph's network as a deck; %s is a deck already" % model)
    elif periodic:
        raise ValueError("--periodic runs a deck until periodic; a graph runs until periodic always")
    if scheme not in (None, "implicit", "explicit"):
        raise ValueError("--scheme %s: use implicit or explicit" % scheme)
    if time_step is not None and not time_step > 0:
        raise ValueError("--time-step %r: give a positive step [s]" % time_step)
    if time_step is not None and scheme == "explicit":
        raise ValueError("--time-step is the implicit scheme's; the explicit one takes the CFL step")
    if model.lower().endswith(".in"):
        flow = decks.run(model, until_periodic=periodic, scheme=scheme or "implicit", time_step=time_step)
        out = flow.GetOutput()
        decks.write_segments_csv(out, os.path.join(output, "segments.csv"))
        write_table_csv(flow.GetOutputDataObject(1), os.path.join(output, "waveforms.csv"))
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(out)
        writer.SetFileName(os.path.join(output, "network.vtp"))
        writer.Write()
        steps = out.GetFieldData().GetArray("TimeSteps").GetValue(0)
        log("  %s: %d segments, %d time steps; wrote segments.csv, waveforms.csv, network.vtp in %s"
            % (model, out.GetNumberOfLines(), steps, output))
        return flow
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(model)
    update(reader, "reading " + model)
    from .pamtkFilters import vtkNetworkHemodynamics
    flow = vtkNetworkHemodynamics()
    flow.SetInputConnection(reader.GetOutputPort())
    if deck_output:
        flow.SetDeckOutputFileName(deck_output)
    if scheme or time_step is not None:
        flow.SetTimeScheme(decks.SCHEMES[scheme or "implicit"])
    if time_step is not None:
        flow.SetImplicitTimeStep(float(time_step))
    update(flow, "network hemodynamics of " + model)
    write_table_csv(flow.GetOutputDataObject(1), os.path.join(output, "probes.csv"))
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(flow.GetOutput())
    writer.SetFileName(os.path.join(output, "network.vtp"))
    writer.Write()
    log("  %s: wrote probes.csv, network.vtp in %s%s" % (model, output,
        (" and the deck " + deck_output) if deck_output else ""))
    return flow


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


def _icrp_arguments(parser):
    parser.add_argument("--icrp", metavar="DIR",
                        help="an ICRP 110 phantom instead of pamtk's reference body: your copy of the ICRP data "
                        "(e.g. ICRPdata/ as unpacked, ICRP110_g4dat/, a phantom's folder or AM.dat)")
    parser.add_argument("--phantom", choices=("AM", "AF"), default="AM", help="with --icrp: the phantom (default AM)")
    parser.add_argument("--cell-size", type=float, default=None,
                        help="largest tet circumradius [mm] (default 16 for the reference body, 10 for ICRP)")
    parser.add_argument("--facet-size", type=float, default=None, help="with --icrp: largest facet [mm] (default 10)")
    parser.add_argument("--facet-distance", type=float, default=None,
                        help="with --icrp: facet distance to the labels' surfaces [mm] (default 1.2)")
    parser.add_argument("--keep-skin", action="store_true",
                        help="with --icrp: keep the phantom's own one-voxel skin (0.1 mm of layer under the "
                        "electrodes) instead of the 1.5 mm prism skin layer")


def _icrp_given(args):
    return (args.cell_size, args.facet_size, args.facet_distance)


def _icrp_sizes(args):
    """Cell size, facet size, facet distance for an ICRP phantom: the paper's density unless given."""
    return tuple(d if v is None else v for v, d in zip(_icrp_given(args), (10.0, 10.0, 1.2)))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="pamtk", description="Personalized Anatomical Modeling Toolkit")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="run the main job on the embedded default data (or on an ICRP 110 phantom)")
    demo.add_argument("--output", default="pamtk-demo", help="output folder (default: pamtk-demo)")
    _icrp_arguments(demo)
    demo.add_argument("--frequencies", type=float, nargs="+", default=None,
                      help="with --icrp: the frequencies [Hz] (default 5e3 50e3 1e6)")
    graph = sub.add_parser("graph", help="VMTK centerlines -> vascular graph and 1D mesh")
    graph.add_argument("centerlines", help="VMTK centerlines (.vtp)")
    graph.add_argument("--output", default="pamtk-graph")
    graph.add_argument("--radius-array", default="MaximumInscribedSphereRadius")
    graph.add_argument("--branch-length-factor", type=float, default=3.0)
    graph.add_argument("--spacing", type=float, default=1.0, help="1D mesh spacing [mm]")
    body = sub.add_parser("body", help="reference body or an ICRP 110 phantom -> tetrahedral mesh (CGAL), pictures")
    body.add_argument("--output", default="pamtk-body")
    body.add_argument("--spacing", type=float, default=4.0, help="voxel size of the reference body [mm]")
    _icrp_arguments(body)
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
                     help="also solve with muscle this many times more conductive along the limbs than Gabriel's value")
    bia.add_argument("--in-vivo-muscle", action="store_true",
                     help="also solve with the in vivo anisotropic muscle of Kangasmaa et al. 2025 along the limbs")
    bia.add_argument("--landmarks", help="the body's landmarks (.vtp; default: landmarks.vtp beside the mesh, "
                     "else the reference body's)")
    bia.add_argument("--frequency-groups", type=int, default=1, metavar="N",
                     help="under mpirun: the ranks split into N groups, each solving its block of the "
                          "frequencies (default 1: every rank on each frequency, distributed)")
    hemo = sub.add_parser("hemodynamics", help="an svOneDSolver deck (.in) or a pamtk graph (.vtp) -> 1D flow")
    hemo.add_argument("model", help="an svOneDSolver input deck (.in) or a vascular graph / 1D mesh (.vtp)")
    hemo.add_argument("--output", default="pamtk-hemodynamics")
    hemo.add_argument("--deck-output", help="with a graph: also write its network as an svOneDSolver deck")
    hemo.add_argument("--periodic", action="store_true",
                      help="with a deck: run in whole cycles until periodic, not to the deck's end time")
    hemo.add_argument("--scheme", choices=("implicit", "explicit"),
                      help="the time scheme: implicit (a deck's default: the box scheme at the deck's dt) "
                           "or explicit (a graph's default: the CFL step of the shortest cell)")
    hemo.add_argument("--time-step", type=float, metavar="DT",
                      help="the implicit scheme's step [s] (default: the deck's dt; a graph's 1 ms)")
    args = parser.parse_args(argv)
    show_progress(True)  # a bar on long steps when standard error is a terminal
    try:
        if args.command == "demo" and args.icrp:
            print("pamtk demo --icrp: body chain on ICRP 110 %s (phantom -> tetrahedral mesh + skin layer)" % args.phantom)
            body_dir, bia_dir = os.path.join(args.output, "body"), os.path.join(args.output, "bioimpedance")
            run_icrp_body(body_dir, args.icrp, args.phantom, *_icrp_sizes(args), keep_skin=args.keep_skin)
            print("pamtk demo --icrp: bioimpedance (right hand and foot current, wrist and ankle voltage)")
            run_bioimpedance(os.path.join(body_dir, "body_mesh.vtu"), bia_dir,
                             tuple(args.frequencies or (5e3, 50e3, 1e6)), in_vivo_muscle=True)
        elif args.command == "demo":
            if args.frequencies or args.keep_skin or args.phantom != "AM" or any(_icrp_given(args)):
                raise ValueError("--phantom, --keep-skin, --frequencies and the mesh sizes go with --icrp DIR")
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
        elif args.command == "hemodynamics":
            run_hemodynamics(args.model, args.output, args.deck_output, args.periodic,
                             scheme=args.scheme, time_step=args.time_step)
        elif args.command == "bioimpedance":
            run_bioimpedance(args.mesh, args.output, tuple(args.frequencies), tuple(args.current),
                             tuple(tuple(p) for p in (args.voltage or [(2, 3)])), args.muscle_anisotropy,
                             args.in_vivo_muscle, args.landmarks, frequency_groups=args.frequency_groups)
        elif args.command == "body" and args.icrp:
            run_icrp_body(args.output, args.icrp, args.phantom, *_icrp_sizes(args), keep_skin=args.keep_skin)
        elif args.command == "body":
            if args.keep_skin or args.phantom != "AM" or args.facet_size or args.facet_distance:
                raise ValueError("--phantom, --keep-skin, --facet-size and --facet-distance go with --icrp DIR")
            run_body(args.output, args.spacing, args.cell_size or 16.0)
        else:
            run_graph(args.centerlines, args.output, args.radius_array, args.branch_length_factor, args.spacing)
    except (OSError, ValueError, RuntimeError) as error:
        print("pamtk: error: %s" % error, file=sys.stderr)
        return 1
    return 0
