"""Bioimpedance on a tetrahedral body mesh with electrodes (vtkBioimpedanceSolver): the
measured impedance of a current pair and voltage pairs over a list of frequencies, and the
fields of one of them."""
import os

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
from vtkmodules.vtkFiltersCore import vtkCellCenters

from .pamtkFilters import vtkBioimpedanceSolver
from .pipeline import update

# vtkBioimpedanceSolver's SolverMethod values (field data SolverMethod) by name.
METHOD_NAMES = {vtkBioimpedanceSolver.PRESB_GMRES: "GMRES-PRESB", vtkBioimpedanceSolver.COCG: "COCG"}


def material_table(values):
    """A vtkTable of user properties for input 1 of vtkBioimpedanceSolver from
    {material: (conductivity [S/m], relative permittivity)}."""
    table = vtkTable()
    columns = [vtkIntArray(), vtkDoubleArray(), vtkDoubleArray()]
    for array, name in zip(columns, ("Material", "Conductivity", "RelativePermittivity")):
        array.SetName(name)
        table.AddColumn(array)
    for material, (sigma, eps_r) in sorted(values.items()):
        columns[0].InsertNextValue(int(material))
        columns[1].InsertNextValue(float(sigma))
        columns[2].InsertNextValue(float(eps_r))
    return table


def mpi_rank_and_size():
    """This process's rank and the job's number of ranks under mpirun (Open MPI's or a PMI
    launcher's environment), else (0, 1); MPI itself is initialised by the solver when it runs."""
    for rank, size in (("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"), ("PMI_RANK", "PMI_SIZE"),
                       ("PMIX_RANK", "PMIX_SIZE")):
        if rank in os.environ and size in os.environ:
            return int(os.environ[rank]), int(os.environ[size])
    return 0, 1


def solve(mesh, frequencies=(50e3,), current_pair=(0, 1), measuring_pairs=(), current=1e-3,
          properties=None, field_frequency=0, tolerance=1e-10, length_unit=1e-3, contact_impedance=0.0,
          anisotropy=None, frequency_groups=1, distributed=True, partition="bisection"):
    """Runs vtkBioimpedanceSolver on `mesh` (a vtkUnstructuredGrid or an algorithm whose output
    is one) and returns the updated filter: output 0 the mesh with Potential and
    CurrentDensity, output 1 the impedance table. contact_impedance [ohm m^2] > 0 (one value,
    or {electrode: value} for all of them) switches on the complete electrode model;
    anisotropy {material: longitudinal / transverse} uses cell data FibreDirection;
    under mpirun (the whole mesh on every rank) each frequency is solved by all the ranks
    together, or, with frequency_groups > 1 (a divisor of the number of ranks), by groups of
    ranks each solving its block of the frequencies; the table and fields are then the same on
    every rank (vtkBioimpedanceSolver FrequencyGroups); distributed=False: each rank solves
    alone (vtkBioimpedanceSolver Distributed); partition "bisection" or "metis": how the
    points are split among the ranks (vtkBioimpedanceSolver PartitionMethod). Raises
    pamtk.pipeline.PipelineError (a RuntimeError carrying VTK's message) when the solver fails."""
    solver = vtkBioimpedanceSolver()
    if isinstance(mesh, vtkAlgorithm):
        solver.SetInputConnection(mesh.GetOutputPort())
    else:
        solver.SetInputData(mesh)
    if properties:
        solver.SetInputData(1, material_table(properties))
    solver.RemoveAllFrequencies()
    for f in frequencies:
        solver.AddFrequency(float(f))
    solver.SetSourceElectrode(int(current_pair[0]))
    solver.SetSinkElectrode(int(current_pair[1]))
    for plus, minus in measuring_pairs:
        solver.AddMeasuringPair(int(plus), int(minus))
    solver.SetCurrent(current)
    for material, ratio in (anisotropy or {}).items():
        solver.SetMaterialAnisotropy(int(material), float(ratio))
    if isinstance(contact_impedance, dict):
        for electrode, z in contact_impedance.items():
            solver.SetElectrodeContactImpedance(int(electrode), float(z))
    else:
        solver.SetContactImpedance(float(contact_impedance))
    solver.SetFieldFrequencyIndex(field_frequency)
    solver.SetFrequencyGroups(int(frequency_groups))
    solver.SetDistributed(bool(distributed))
    if partition not in ("bisection", "metis"):
        raise ValueError("partition must be 'bisection' or 'metis', not %r" % (partition,))
    solver.SetPartitionMethod(solver.METIS if partition == "metis" else solver.COORDINATE_BISECTION)
    solver.SetTolerance(tolerance)
    solver.SetLengthUnit(length_unit)
    update(solver, "the bioimpedance solve")
    return solver


def impedance_rows(solver):
    """The impedance table as a list of dicts: frequency [Hz], plus, minus, R, X [ohm],
    magnitude [ohm], phase [deg], and the solver's iterations and method (GMRES-PRESB or COCG)
    at that frequency."""
    table = solver.GetOutputDataObject(1)
    fd = solver.GetOutputDataObject(0).GetFieldData()
    iterations = fd.GetArray("SolverIterations")
    methods = fd.GetArray("SolverMethod")
    pairs = fd.GetArray("MeasuringPairs").GetNumberOfTuples()
    column = table.GetColumnByName
    rows = []
    for r in range(table.GetNumberOfRows()):
        rows.append({"frequency": column("Frequency").GetValue(r), "plus": int(column("Plus").GetValue(r)),
                     "minus": int(column("Minus").GetValue(r)), "R": column("R").GetValue(r),
                     "X": column("X").GetValue(r), "magnitude": column("ImpedanceMagnitude").GetValue(r),
                     "phase": column("Phase").GetValue(r), "iterations": iterations.GetValue(r // pairs),
                     "method": METHOD_NAMES[int(methods.GetValue(r // pairs))]})
    return rows


def format_table(rows):
    lines = ["frequency    pair    R [ohm]   X [ohm]  |Z| [ohm]  phase [deg]  iterations"]
    for r in rows:
        lines.append("%7.0f kHz  %d-%d  %9.1f %9.1f  %9.1f  %10.2f  %5d %s"
                     % (r["frequency"] / 1e3, r["plus"], r["minus"], r["R"], r["X"], r["magnitude"], r["phase"],
                        r["iterations"], r["method"]))
    return "\n".join(lines)


# Skeletal muscle in vivo, along and across its fibres: Kangasmaa, Laakso & Schmid (2025),
# "Estimating human fat and muscle conductivity from 100 Hz to 1 MHz using measurements and
# modelling", Bioelectromagnetics (ten volunteers' forearms: impedance measurements, subject
# models from imaging, a probabilistic inversion; posterior medians): below 10 kHz 0.56 S/m
# along and 0.13 S/m across; at 1 MHz 0.78 and 0.65 S/m. Rows: frequency [Hz], along, across.
IN_VIVO_MUSCLE = ((10e3, 0.56, 0.13), (1e6, 0.78, 0.65))


def in_vivo_muscle(frequency):
    """(along, across) [S/m]: the in vivo muscle of IN_VIVO_MUSCLE at `frequency` [Hz]. The
    publication gives the two frequencies only; between them each conductivity is interpolated
    linearly in log f (pamtk's assumption, not the authors'), beyond them the end value holds."""
    import math
    (f0, along0, across0), (f1, along1, across1) = IN_VIVO_MUSCLE
    t = min(1.0, max(0.0, math.log(frequency / f0) / math.log(f1 / f0)))
    return along0 + t * (along1 - along0), across0 + t * (across1 - across0)


def in_vivo_muscle_model(frequency, muscle_labels):
    """The properties and anisotropy arguments of solve() for the in vivo muscle at one
    frequency: the muscle labels across the fibres at in_vivo_muscle's value (input 1's user
    properties; relative permittivity Gabriel's muscle at that frequency), along them `ratio`
    times it (SetMaterialAnisotropy: the whole complex conductivity scales, the permittivity
    too). Returns (properties, anisotropy, (along, across)); the other tissues stay Gabriel's."""
    along, across = in_vivo_muscle(frequency)
    eps_r = vtkBioimpedanceSolver.GetTissueRelativePermittivity("Muscle", float(frequency))
    properties = {int(m): (across, eps_r) for m in muscle_labels}
    return properties, {int(m): along / across for m in muscle_labels}, (along, across)


def in_vivo_solves(mesh, frequencies, muscle_labels, **options):
    """Solves `mesh` (with cell data FibreDirection, e.g. from limb_fibres) once per frequency
    with the in vivo muscle of in_vivo_muscle_model (its anisotropy changes with f, so each
    frequency is its own solve); `options` as solve() takes them. Yields (frequency, the
    updated solver, (along, across) [S/m])."""
    for f in frequencies:
        properties, anisotropy, conductivities = in_vivo_muscle_model(f, muscle_labels)
        yield f, solve(mesh, frequencies=(f,), properties=properties, anisotropy=anisotropy, **options), conductivities


def limb_fibres(grid, landmarks, materials):
    """Adds cell data FibreDirection to a mesh of pamtk's reference body or an ICRP phantom (the
    landmarks of vtkReferenceBodySource or vtkICRPPhantomReader, their vtkPolyData or a
    {name: (x, y, z)}): for the cells of
    `materials` (e.g. the muscle label), the axis of the nearest limb segment (shoulder -> wrist,
    wrist -> hand, hip -> knee, knee -> ankle, ankle -> foot, both sides; from the body source's
    landmarks, a vtkPolyData with point data Name) or the body's long axis (z) in the trunk,
    neck and head; zero elsewhere. A schematic fibre field for SetMaterialAnisotropy."""
    import numpy as np
    from vtkmodules.util import numpy_support

    from .meshing import landmarks as named

    where = {name: np.array(x) for name, x in (landmarks if isinstance(landmarks, dict) else named(landmarks)).items()}
    segments = []
    for side in ("Right", "Left"):
        chain = [side + "Shoulder", side + "Wrist", side + "Hand"], ["HipJoint" + side, side + "Knee", side + "Ankle",
                                                                     side + "Foot"]
        for names_in_chain in chain:
            for a, b in zip(names_in_chain[:-1], names_in_chain[1:]):
                segments.append((where[a], where[b]))
    centres = vtkCellCenters()
    centres.SetInputData(grid)
    centres.Update()
    x = numpy_support.vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(float)
    best = np.full(len(x), np.inf)
    direction = np.tile(np.array([0.0, 0.0, 1.0]), (len(x), 1))
    # The midline between the shoulders (x = 0 on the reference body; ICRP's box starts at 0).
    middle = 0.5 * (where["RightShoulder"][0] + where["LeftShoulder"][0])
    trunk_half_width = abs(where["RightShoulder"][0] - middle) * 0.75
    for a, b in segments:
        axis = (b - a) / np.linalg.norm(b - a)
        s = np.clip((x - a) @ axis, 0.0, np.linalg.norm(b - a))
        distance = np.linalg.norm(x - (a + s[:, None] * axis), axis=1)
        closer = (distance < best) & (np.abs(x[:, 0] - middle) > trunk_half_width * (x[:, 2] > where["HipJointRight"][2]))
        best = np.where(closer, distance, best)
        direction[closer] = axis
    material = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("Material"))
    direction[~np.isin(material, list(materials))] = 0.0
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(direction), deep=True)
    array.SetName("FibreDirection")
    grid.GetCellData().AddArray(array)
    return grid
