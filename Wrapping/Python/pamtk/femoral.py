"""The paper's femoral occlusion case: the thigh network of its Table 9.1 before and after
stenting, calibrated on the presurgical Doppler peak velocities of Table 9.2, then predicting
the postsurgical ones.

The topology (Fig. 9.9 is not reproduced in the issue, so this plausible one is used):
1 -> {2, 3}, 3 -> {4, 10}, 4 -> 5, 5 -> {6, 7}, 7 -> {8, 9}, 10 -> {11, 12}, 12 -> {13, 14};
terminals 2, 6, 8, 9, 11, 13, 14. Vessel 5 is the occlusion: presurgical diameter -60%
(lumen -84%) and resistance x3; postsurgical as vessel 4.
"""
import math

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkTable

from .pamtkFilters import vtkCenterlineGraphMesher, vtkNetworkHemodynamics
from .pipeline import update

# Table 9.1: length [cm] and diameter [cm] of vessels 1..14.
LENGTH_CM = [4.63, 6.51, 14.09, 1.0, 0.79, 4.11, 2.08, 8.07, 38.75, 1.67, 4.5, 8.17, 3.55, 12.7]
DIAMETER_CM = [1.25, 0.72, 0.94, 0.93, 0.93, 0.45, 0.84, 0.41, 0.61, 0.83, 0.46, 0.63, 0.45, 0.44]
CHILDREN = {1: (2, 3), 3: (4, 10), 4: (5,), 5: (6, 7), 7: (8, 9), 10: (11, 12), 12: (13, 14)}
TERMINALS = (2, 6, 8, 9, 11, 13, 14)
OCCLUSION = 5
OCCLUSION_DIAMETER_FACTOR = 0.4  # diameter -60%
OCCLUSION_RESISTANCE_FACTOR = 3.0
NAMES = {3: "common femoral", 4: "proximal SFA", 12: "deep femoral", 5: "occlusion", 7: "distal SFA",
         9: "popliteal"}
# Table 9.2: peak velocity [cm/s], (patient, paper's model), pre then post; None: not given.
TABLE_9_2 = {3: ((148, 149), (150, 155)), 4: ((48, 54), (65, 70)), 12: ((103, 93), (69, 83)),
             5: ((300, 340), (None, 71)), 7: ((None, 67), (98, 86)), 9: ((52, 56), (72, 72))}
# A triphasic femoral inflow shape (peak 1 at 0.1 of the cycle), linear between the samples.
INFLOW_SHAPE = [(0.00, 0.0), (0.05, 0.45), (0.10, 1.0), (0.15, 0.75), (0.20, 0.25), (0.25, -0.10),
                (0.30, -0.25), (0.35, -0.15), (0.40, 0.0), (0.45, 0.08), (0.50, 0.05), (0.60, 0.0)]


COLLATERAL = 15  # the vessel number of the optional collateral


def femoral_graph(occluded, collateral=None):
    """The network as a vascular graph (mm): one polyline per vessel, shared node points, cell
    data MeanRadius, Length, StenosisDiameterFactor, StenosisResistanceFactor, VesselNumber;
    point data MaximumInscribedSphereRadius (for vtkCenterlineGraphMesher).

    collateral: None (Table 9.1's tree) or (diameter [cm], length [cm]) of a vessel 15 from the
    deep femoral's distal node (12 -> {13, 14}) to the popliteal node (7 -> {8, 9}), the
    genicular collateral path an SFA occlusion recruits; it makes the graph a loop."""
    points, lines = vtkPoints(), vtkCellArray()
    radius_pt = vtkDoubleArray()
    radius_pt.SetName("MaximumInscribedSphereRadius")
    cells = {n: vtkDoubleArray() for n in ("MeanRadius", "Length", "StenosisDiameterFactor",
                                               "StenosisResistanceFactor")}
    number = vtkIntArray()
    number.SetName("VesselNumber")
    for name, a in cells.items():
        a.SetName(name)

    def add(vessel, start_id, start, direction):
        length, r = 10.0 * LENGTH_CM[vessel - 1], 5.0 * DIAMETER_CM[vessel - 1]
        end = [start[i] + length * direction[i] for i in range(3)]
        end_id = points.InsertNextPoint(end)
        radius_pt.InsertNextValue(r)
        lines.InsertNextCell(2)
        lines.InsertCellPoint(start_id)
        lines.InsertCellPoint(end_id)
        stenosed = occluded and vessel == OCCLUSION
        cells["MeanRadius"].InsertNextValue(r)
        cells["Length"].InsertNextValue(length)
        cells["StenosisDiameterFactor"].InsertNextValue(OCCLUSION_DIAMETER_FACTOR if stenosed else 1.0)
        cells["StenosisResistanceFactor"].InsertNextValue(OCCLUSION_RESISTANCE_FACTOR if stenosed else 1.0)
        number.InsertNextValue(vessel)
        for k, child in enumerate(CHILDREN.get(vessel, ())):
            angle = 0.0 if len(CHILDREN[vessel]) == 1 else (-0.35 if k == 0 else 0.35)
            c, s = math.cos(angle), math.sin(angle)
            add(child, end_id, end, [c * direction[0] - s * direction[2], 0.0, s * direction[0] + c * direction[2]])

    root = points.InsertNextPoint(0.0, 0.0, 0.0)
    radius_pt.InsertNextValue(5.0 * DIAMETER_CM[0])
    add(1, root, [0.0, 0.0, 0.0], [0.0, 0.0, -1.0])
    if collateral is not None:
        ends = {}
        for cell in range(lines.GetNumberOfCells()):
            ids = vtkIdList()
            lines.GetCellAtId(cell, ids)
            ends[number.GetValue(cell)] = ids.GetId(1)
        lines.InsertNextCell(2)
        lines.InsertCellPoint(ends[12])
        lines.InsertCellPoint(ends[7])
        cells["MeanRadius"].InsertNextValue(5.0 * collateral[0])
        cells["Length"].InsertNextValue(10.0 * collateral[1])
        cells["StenosisDiameterFactor"].InsertNextValue(1.0)
        cells["StenosisResistanceFactor"].InsertNextValue(1.0)
        number.InsertNextValue(COLLATERAL)
    graph = vtkPolyData()
    graph.SetPoints(points)
    graph.SetLines(lines)
    graph.GetPointData().AddArray(radius_pt)
    for a in list(cells.values()) + [number]:
        graph.GetCellData().AddArray(a)
    return graph


def inflow_table(peak_flow, period=1.0):
    """The inlet flow over one cycle [m^3/s] as a vtkTable (Time, Flow)."""
    table, t, q = vtkTable(), vtkDoubleArray(), vtkDoubleArray()
    t.SetName("Time")
    q.SetName("Flow")
    for phase, value in INFLOW_SHAPE:
        t.InsertNextValue(phase * period)
        q.InsertNextValue(value * peak_flow)
    table.AddColumn(t)
    table.AddColumn(q)
    return table


DENSITY = vtkNetworkHemodynamics().GetDensity()  # [kg/m^3], the filter's default (pamtk::BloodDensity)
MEAN_PRESSURE = 12000.0  # [Pa] ~90 mmHg above venous: the mean arterial pressure the fit keeps


class Parameters:
    """What the calibration sets: peak inflow [m^3/s], wave speed c_k [m/s], the total
    resistance R_t of each terminal [Pa s/m^3] (a three-element Windkessel: R1 = rho c / S of
    the terminal vessel, impedance-matched, R2 = R_t - R1, C = tau / R_t); and, not
    calibrated, the optional collateral's (diameter, length) [cm] (see femoral_graph)."""

    def __init__(self, peak_flow=1.2e-4, wave_speed=10.0, resistance=None, tau=1.0, collateral=None):
        self.peak_flow = peak_flow
        self.collateral = collateral
        self.wave_speed = wave_speed
        self.tau = tau  # [s] the peripheral R C time
        # Start from Murray's law: resistance ~ 1 / d^3, 6e8 Pa s/m^3 for a 1 cm outlet.
        self.resistance = resistance or {v: 6e8 / DIAMETER_CM[v - 1] ** 3 for v in TERMINALS}

    def windkessel(self, vessel):
        """(R1, R2, C) of a terminal vessel's outlet."""
        area = math.pi * (0.005 * DIAMETER_CM[vessel - 1]) ** 2
        total = self.resistance[vessel]
        r1 = min(DENSITY * self.wave_speed / area, 0.9 * total)
        return r1, total - r1, self.tau / total


def simulate(params, occluded, cell_size=2.0, steps=50, cycles=40):
    """Runs graph -> 1D mesh -> vtkNetworkHemodynamics; returns (peak velocity [cm/s] per vessel
    number, the filter, the mesh). The occlusion (vessel 5) is narrowed, its friction x3 and it
    loses the Young-Tsai expansion loss at its distal end (vtkNetworkHemodynamics' stenosis)."""
    graph = femoral_graph(occluded, params.collateral)
    # Windkessel outlets on the terminals' end points.
    arrays = {}
    for name in ("WindkesselR1", "WindkesselR2", "WindkesselC"):
        a = vtkDoubleArray()
        a.SetName(name)
        a.SetNumberOfTuples(graph.GetNumberOfPoints())
        a.Fill(0.0)
        graph.GetPointData().AddArray(a)
        arrays[name] = a
    numbers = graph.GetCellData().GetArray("VesselNumber")
    for cell in range(graph.GetNumberOfCells()):
        vessel = numbers.GetValue(cell)
        if vessel in params.resistance:
            ids = graph.GetCell(cell).GetPointIds()
            end = ids.GetId(ids.GetNumberOfIds() - 1)
            for name, value in zip(("WindkesselR1", "WindkesselR2", "WindkesselC"), params.windkessel(vessel)):
                arrays[name].SetValue(end, value)
    mesher = vtkCenterlineGraphMesher()
    mesher.SetInputData(graph)
    mesher.SetMaximumSpacing(cell_size)
    flow = vtkNetworkHemodynamics()
    flow.SetInputConnection(0, mesher.GetOutputPort())
    flow.SetInputDataObject(1, inflow_table(params.peak_flow))
    flow.SetDensity(DENSITY)
    flow.SetDefaultWaveSpeed(params.wave_speed)
    flow.SetOutletModel(vtkNetworkHemodynamics.WINDKESSEL)
    flow.SetCellSize(cell_size)
    flow.SetNumberOfTimeSteps(steps)
    flow.SetMaximumCycles(cycles)
    update(flow, "the femoral simulation")
    fields = flow.GetOutput().GetFieldData()
    peak = fields.GetArray("PeakVelocity")
    mesh_numbers = mesher.GetOutput().GetCellData().GetArray("VesselNumber")
    velocities = {mesh_numbers.GetValue(k): 100.0 * peak.GetValue(k) for k in range(peak.GetNumberOfTuples())}
    return velocities, flow, mesher.GetOutput()


def mean_pressure(flow, mesh, vessel=1):
    """The mean pressure [Pa] over the last cycle at a vessel's mid-point."""
    numbers = mesh.GetCellData().GetArray("VesselNumber")
    k = [numbers.GetValue(c) for c in range(numbers.GetNumberOfTuples())].index(vessel)
    return flow.GetOutput().GetFieldData().GetArray("MeanPressure").GetValue(k)


def fit_resistances(wave_speed, iterations=25, tolerance=0.03, log=print, collateral=None):
    """Fits the peak inflow and the terminal resistances, at a given wave speed, to the
    presurgical peak velocities of Table 9.2 (vessels 3, 4, 12, 9; vessel 5 follows from 4) and
    to a mean pressure of MEAN_PRESSURE in vessel 1, by multiplicative fixed-point updates: the
    inflow scales vessel 3, the resistances of the SFA terminals {6, 8, 9} vessel 4, of the deep
    femoral terminals {13, 14} vessel 12, of terminal 9 alone vessel 9, all of them together the
    mean pressure (terminals 2 and 11 keep Murray's ratios). Returns (parameters, largest relative
    misfit)."""
    params = Parameters(wave_speed=wave_speed, collateral=collateral)
    targets = {v: TABLE_9_2[v][0][0] for v in (3, 4, 12, 9)}
    groups = {4: (6, 8, 9), 12: (13, 14), 9: (9,)}
    misfit = float("inf")
    for iteration in range(iterations):
        v, flow, mesh = simulate(params, occluded=True)
        p = mean_pressure(flow, mesh)
        errors = {k: v[k] / targets[k] - 1.0 for k in targets}
        errors["p"] = p / MEAN_PRESSURE - 1.0
        misfit = max(abs(e) for e in errors.values())
        log("  c = %g m/s, iteration %2d: mean p %.0f mmHg (%+.1f%%), " % (wave_speed, iteration, p / 133.322,
                                                                       100 * errors["p"]) +
            ", ".join("v%d %.0f cm/s (%+.1f%%)" % (k, v[k], 100 * errors[k]) for k in targets))
        if misfit < tolerance:
            break
        params.peak_flow *= targets[3] / v[3]
        for vessel, terminals in groups.items():
            ratio = min(4.0, max(0.25, (v[vessel] / targets[vessel]) ** 2))
            for t in terminals:
                params.resistance[t] *= ratio
        for t in params.resistance:
            params.resistance[t] *= MEAN_PRESSURE / p
    return params, misfit


def calibrate(wave_speeds=(10.0,), tolerance=0.03, log=print, collateral=None):
    """The paper's calibration on the presurgical measurements: for each wave speed c_k fit
    inflow and terminal resistances; keep the first c_k that fits every given presurgical peak
    velocity and the mean pressure within tolerance (else the best fit). The default c_k = 10 m/s
    is a leg pulse wave velocity of adults (femoral-ankle PWV, 9-11 m/s): peak velocities alone do
    not identify c_k, since every c_k from 8 to 16 m/s fits them within 3% here."""
    best = None
    for c in wave_speeds:
        params, misfit = fit_resistances(c, tolerance=tolerance, log=log, collateral=collateral)
        if best is None or misfit < best[1]:
            best = (params, misfit)
        if misfit < tolerance:
            break
    return best[0]


def compare(params, log=print):
    """Simulates before and after stenting with the calibrated parameters; returns rows
    (vessel, name, patient pre, paper pre, ours pre, patient post, paper post, ours post) and
    the two filters (for their probe tables)."""
    pre, pre_filter, pre_mesh = simulate(params, occluded=True)
    post, post_filter, post_mesh = simulate(params, occluded=False)
    rows = []
    for vessel, ((patient_pre, paper_pre), (patient_post, paper_post)) in TABLE_9_2.items():
        rows.append((vessel, NAMES[vessel], patient_pre, paper_pre, pre[vessel], patient_post, paper_post,
                     post[vessel]))
    return rows, (pre_filter, pre_mesh), (post_filter, post_mesh)


def format_table(rows):
    """Table 9.2 beside ours, as text."""
    def cell(x):
        return "-" if x is None else "%.0f" % x
    lines = ["peak velocity [cm/s]         presurgical: patient paper pamtk | postsurgical: patient paper pamtk"]
    for vessel, name, a, b, c, d, e, f in rows:
        lines.append("%2d %-26s %8s %5s %5s | %8s %5s %5s" % (vessel, name, cell(a), cell(b), cell(c), cell(d),
                                                             cell(e), cell(f)))
    return "\n".join(lines)


def plot_waveforms(pre, post, path):
    """PNG of the velocity waveforms at the measurement points, before and after stenting."""
    from .render import plt
    fig, axes = plt.subplots(2, 3, figsize=(11, 6), dpi=100, sharex=True)
    for ax, vessel in zip(axes.flat, (3, 4, 12, 5, 7, 9)):
        for (flow, mesh), label, style in ((pre, "presurgical", "-"), (post, "postsurgical", "--")):
            table = flow.GetOutputDataObject(1)
            numbers = mesh.GetCellData().GetArray("VesselNumber")
            k = [numbers.GetValue(c) for c in range(numbers.GetNumberOfTuples())].index(vessel)
            t = table.GetColumnByName("Time")
            u = table.GetColumnByName("Velocity_%d" % k)
            ax.plot([t.GetValue(i) for i in range(t.GetNumberOfTuples())],
                    [100 * u.GetValue(i) for i in range(u.GetNumberOfTuples())], style, label=label)
        ax.set_title("%d %s" % (vessel, NAMES[vessel]))
        ax.set_ylabel("velocity [cm/s]")
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[0][0].legend()
    fig.suptitle("Femoral occlusion: mid-vessel velocity over the last cycle")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
