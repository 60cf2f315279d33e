"""vtkNetworkHemodynamics through the pamtk package: known answers, the graph -> hemodynamics
chain, the femoral case, the CSV exporter, errors."""
import math
import os

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
import pamtk.io
from pamtk import femoral
from vessels import straight_vessel

DATA = os.environ.get("PAMTK_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))


def test_steady_flow_gives_poiseuille_plus_outlet_resistance():
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputData(straight_vessel(80.0, 2.5))
    flow.SetDefaultWaveSpeed(50.0)  # stiff: S ~ S0
    flow.SetInletFlow(3e-6)
    flow.SetOutletResistance(2e8)
    flow.SetCardiacPeriod(0.25)
    flow.SetConvergenceTolerance(1e-6)
    flow.SetMaximumCycles(40)
    assert flow.GetExecutive().Update() == 1
    s0, q = math.pi * 2.5e-3 ** 2, 3e-6
    expected = (2e8 + 8 * math.pi * 0.004 * 0.08 / s0 ** 2) * q
    p_in = flow.GetOutput().GetPointData().GetArray("Pressure").GetValue(0)
    assert abs(p_in - expected) < 0.005 * expected, (p_in, expected)


def test_graph_to_hemodynamics_chain_conserves_mass():
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "svdemo_aorta_profiles_centerlines.vtp"))
    builder = pamtk.vtkCenterlineGraphBuilder()
    builder.SetInputConnection(reader.GetOutputPort())
    mesher = pamtk.vtkCenterlineGraphMesher()
    mesher.SetInputConnection(builder.GetOutputPort(0))
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputConnection(mesher.GetOutputPort())
    flow.SetLengthUnit(1e-2)  # the SimVascular demo is in cm
    flow.SetInletTimeArrayName("t")
    flow.SetInletFlowArrayName("q")
    table, t, q = vtkTable(), vtkDoubleArray(), vtkDoubleArray()
    t.SetName("t")
    q.SetName("q")
    for i in range(20):  # a half-sine systole of 40 mL/s peak, then rest
        t.InsertNextValue(i / 20.0)
        q.InsertNextValue(40e-6 * max(0.0, math.sin(2 * math.pi * i / 20.0)))
    table.AddColumn(t)
    table.AddColumn(q)
    flow.SetInputDataObject(1, table)
    flow.SetOutletModel(pamtk.vtkNetworkHemodynamics.WINDKESSEL)
    flow.SetWindkesselR1(1e7)
    flow.SetWindkesselR2(1e9)
    flow.SetWindkesselC(1e-9)
    flow.Update()
    fd = flow.GetOutput().GetFieldData()
    mean = fd.GetArray("MeanFlow")
    assert mean.GetNumberOfTuples() == 3
    assert abs(mean.GetValue(1) + mean.GetValue(2) - mean.GetValue(0)) < 2e-3 * mean.GetValue(0)
    inflow, outflow = fd.GetArray("InflowVolume").GetValue(0), fd.GetArray("OutflowVolume").GetValue(0)
    assert abs(inflow - outflow) < 1e-3 * inflow
    assert abs(inflow - 40e-6 / math.pi) < 0.02 * inflow  # the half-sine's volume, linearly sampled
    probes = flow.GetOutputDataObject(1)
    assert probes.GetNumberOfRows() == 50 and probes.GetColumnByName("Velocity_2") is not None


def test_femoral_network_and_series_continuity():
    graph = femoral.femoral_graph(occluded=True)
    assert graph.GetNumberOfCells() == 14
    velocities, flow, mesh = femoral.simulate(femoral.Parameters(), occluded=True)
    assert set(velocities) == set(range(1, 15))
    # Vessels 4 and 5 are in series and short: the same peak flow, so velocities scale as 1/area.
    ratio = velocities[5] / velocities[4]
    expected = (0.93 / (0.93 * femoral.OCCLUSION_DIAMETER_FACTOR)) ** 2
    assert abs(ratio / expected - 1.0) < 0.1, (ratio, expected)


def test_femoral_calibration_fits_the_presurgical_doppler_data_and_stenting_matters():
    params, misfit = femoral.fit_resistances(10.0, log=lambda *a: None)
    rows, (pre, pre_mesh), _ = femoral.compare(params)
    assert abs(femoral.mean_pressure(pre, pre_mesh) / femoral.MEAN_PRESSURE - 1.0) < 0.05
    ours = {}
    for vessel, name, patient_pre, paper_pre, ours_pre, patient_post, paper_post, ours_post in rows:
        ours[vessel] = (ours_pre, ours_post)
        if patient_pre is not None:
            assert abs(ours_pre / patient_pre - 1.0) <= 0.15, (vessel, name, ours_pre, patient_pre)
    # Stenting predicts the measured direction: more flow down the SFA to the popliteal, less in
    # the deep femoral; the common femoral, proximal SFA and popliteal within the paper's 20%.
    # (Not yet met, issue 3: the deep femoral 12 and distal SFA 7 predictions, see its note.)
    assert ours[4][1] > 1.2 * ours[4][0] and ours[9][1] > 1.2 * ours[9][0]
    assert ours[12][1] < ours[12][0]
    for vessel, name, _, _, _, patient_post, _, ours_post in rows:
        if vessel in (3, 4, 9):
            assert abs(ours_post / patient_post - 1.0) <= 0.2, (vessel, name, ours_post, patient_post)


def test_femoral_collateral_carries_flow_around_the_occlusion_only_before_stenting():
    params = femoral.Parameters(collateral=(0.3, 30.0))
    graph = femoral.femoral_graph(occluded=True, collateral=params.collateral)
    assert graph.GetNumberOfCells() == 15  # a loop: 12 -> 15 -> popliteal node
    mean_flow = {}
    for occluded in (True, False):
        velocities, flow, mesh = femoral.simulate(params, occluded=occluded)
        numbers = mesh.GetCellData().GetArray("VesselNumber")
        k = [numbers.GetValue(c) for c in range(numbers.GetNumberOfTuples())].index(femoral.COLLATERAL)
        mean_flow[occluded] = flow.GetOutput().GetFieldData().GetArray("MeanFlow").GetValue(k)
    # From the deep femoral (high pressure) to the post-stenotic popliteal (low) while occluded;
    # once stented both ends sit at about the same pressure.
    assert mean_flow[True] > 5e-7, mean_flow
    assert abs(mean_flow[False]) < 0.1 * mean_flow[True], mean_flow


def test_csv_export_of_the_probe_table(tmp_path):
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputData(straight_vessel(50.0, 2.0))
    flow.SetNumberOfTimeSteps(10)
    flow.Update()
    path = pamtk.io.write_table_csv(flow.GetOutputDataObject(1), str(tmp_path / "probes.csv"))
    lines = open(path).read().splitlines()
    assert lines[0].replace('"', "").split(",")[:2] == ["Time", "Pressure_0"]
    assert len(lines) == 11


def test_bad_input_is_an_error_not_a_crash():
    errors = []
    data = straight_vessel(50.0, 2.0)
    data.GetCellData().GetArray("MeanRadius").SetValue(0, float("nan"))
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputData(data)
    flow.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    assert flow.GetExecutive().Update() == 0
    assert errors
