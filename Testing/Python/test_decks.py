"""svOneDSolver decks through the pamtk package: `pamtk hemodynamics DECK.in` and its files,
pamtk.decks, a graph written as a deck and run again, errors."""
import csv
import math
import os
import subprocess
import sys

import pytest
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import decks, pipeline
from vessels import straight_vessel

CASES = os.environ.get("PAMTK_SVONED_CASES", os.path.join(
    os.path.dirname(__file__), "..", "..", "..", "shared", "data", "hemodynamics", "svonedsolver", "cases"))
DYN = 0.1  # dyn/cm^2 -> Pa


def cli(*args):
    return subprocess.run([sys.executable, "-m", "pamtk", "hemodynamics"] + list(args),
                          capture_output=True, text=True)


def test_command_writes_segments_waveforms_and_network(tmp_path):
    run = cli(os.path.join(CASES, "bifurcation_R.in"), "--output", str(tmp_path))
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "segments.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0].keys()) == list(decks.SEGMENT_COLUMNS)
    assert [(r["Segment"], r["End"]) for r in rows] == [
        (s, e) for s in ("seg0", "seg1", "seg2") for e in ("inlet", "outlet")]
    # The deck's own expected values (dyn/cm^2, mL/s), within 0.1%.
    expected = {("seg0", "inlet"): 3997.46433118937, ("seg0", "outlet"): 3984.67700709878,
                ("seg1", "outlet"): 3958.0048}
    for r in rows:
        key = (r["Segment"], r["End"])
        if key in expected:
            assert float(r["PressureMean"]) == pytest.approx(expected[key] * DYN, rel=1e-3)
        assert float(r["PressureMin"]) == pytest.approx(float(r["PressureMax"]), rel=1e-9)  # steady
    assert float(rows[2]["FlowMean"]) == pytest.approx(3.9925e-6, rel=1e-3)
    with open(tmp_path / "waveforms.csv") as f:
        header = next(csv.reader(f))
        samples = sum(1 for _ in f)
    assert header[:3] == ["Time", "seg0_inlet_Pressure", "seg0_inlet_Flow"]
    assert len(header) == 1 + 3 * 4
    assert samples >= 11  # t = 0 and the deck's 10 saved samples (a steady deck: then on until steady)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(tmp_path / "network.vtp"))
    network = pipeline.update(reader)
    assert network.GetNumberOfLines() == 3
    assert network.GetNumberOfPoints() == 3 * 51 - 2  # the junction's point shared
    p = network.GetPointData().GetArray("Pressure")
    assert p.GetValue(0) == pytest.approx(3997.46433118937 * DYN, rel=1e-3)


def test_command_names_what_pamtk_lacks(tmp_path):
    # A branch minor loss (svOneDSolver's BRANCH_* cards) is not in pamtk's model.
    lossy = tmp_path / "branch_loss.in"
    text = open(os.path.join(CASES, "tube_r.in")).read()
    lossy.write_text(text.replace("MAT1 NONE", "MAT1 BRANCH_THROUGH_DIVIDING"))
    run = cli(str(lossy), "--output", str(tmp_path))
    assert run.returncode == 1
    assert "BRANCH_THROUGH_DIVIDING" in run.stderr and "line 6" in run.stderr, run.stderr
    bad = tmp_path / "bad.in"
    bad.write_text("MODEL m\nNODE 0 0 0 0\nSEGMENT s 0 ten\n")
    run = cli(str(bad), "--output", str(tmp_path))
    assert run.returncode == 1 and "line 3: SEGMENT has 3 fields" in run.stderr, run.stderr
    run = cli(str(tmp_path / "missing.in"), "--output", str(tmp_path))
    assert run.returncode == 1 and "cannot open the deck" in run.stderr, run.stderr


def test_package_runs_a_deck_with_its_time_steps():
    flow = decks.run(os.path.join(CASES, "bifurcation_RCR.in"))
    rows = decks.segment_statistics(flow.GetOutput())
    inlet = rows[0]
    assert inlet[:2] == ("seg0", "inlet")
    assert inlet[5] == pytest.approx(7.5571e-6, rel=1e-3)  # the inlet table's mean flow
    assert inlet[3] < inlet[2] < inlet[4]  # min < mean < max: pulsatile
    # The temporal pipeline: the last cycle's saved samples (10 steps of 1.087 ms each).
    flow.UpdateInformation()
    times = flow.GetOutputInformation(0).Get(flow.GetExecutive().TIME_STEPS())
    assert len(times) == 100 and times[-1] == pytest.approx(2.174)
    flow.UpdateTimeStep(times[40])
    out = flow.GetOutput()
    assert out.GetInformation().Get(out.DATA_TIME_STEP()) == pytest.approx(times[40])


def test_command_runs_a_pulsatile_deck_until_periodic(tmp_path):
    run = cli(os.path.join(CASES, "bifurcation_RCR.in"), "--output", str(tmp_path), "--periodic")
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "segments.csv") as f:
        inlet = next(csv.DictReader(f))
    assert float(inlet["FlowMean"]) == pytest.approx(7.5571e-6, rel=1e-3)
    mmhg = 133.322
    assert 40 < float(inlet["PressureMin"]) / mmhg < float(inlet["PressureMax"]) / mmhg < 180
    flow = decks.run(os.path.join(CASES, "bifurcation_RCR.in"), until_periodic=True)
    fd = flow.GetOutput().GetFieldData()
    assert fd.GetArray("ConvergenceNorm").GetValue(0) < 1e-4
    flow.UpdateInformation()
    times = flow.GetOutputInformation(0).Get(flow.GetExecutive().TIME_STEPS())
    assert len(times) == 100 and times[-1] == pytest.approx(1.087)  # the cycle's phases
    run = cli(os.path.join(CASES, "..", "..", "..", "vascular", "vmtk-test-data", "aorta-centerline.vtp"),
              "--output", str(tmp_path), "--periodic")
    assert run.returncode == 1 and "--periodic runs a deck" in run.stderr


def test_graph_written_as_a_deck_runs_the_same(tmp_path):
    deck = str(tmp_path / "graph.in")
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputData(straight_vessel(60.0, 3.0))
    flow.SetWallLaw(flow.OLUFSEN)
    flow.SetFrictionModel(flow.PROFILE_FRICTION)
    flow.SetMomentumFluxCoefficient(4.0 / 3.0)  # svOneDSolver's for its profile exponent 2
    flow.SetReferencePressure(5e3)  # about the outlet's pressure: S ~ S0
    flow.SetDefaultWaveSpeed(6.0)
    flow.SetInletFlow(5e-6)
    flow.SetOutletResistance(1e9)
    flow.SetCardiacPeriod(0.5)
    flow.SetMaximumCycles(20)
    flow.SetConvergenceTolerance(1e-7)
    flow.SetDeckOutputFileName(deck)
    pipeline.update(flow)
    graph_inlet = flow.GetOutput().GetPointData().GetArray("Pressure").GetValue(0)
    text = open(deck).read()
    assert "MATERIAL MAT0 OLUFSEN" in text and "RESISTANCE OUT0" in text
    again = decks.run(deck)
    deck_inlet = decks.segment_statistics(again.GetOutput())[0][2]
    # The same network (Olufsen wall, profile friction and momentum flux, the resistance): the
    # same steady state,
    # Poiseuille's plus the outlet's.
    expected = 5e-6 * (1e9 + 8 * math.pi * 0.004 * 0.06 / (math.pi * 3e-3 ** 2) ** 2)
    assert deck_inlet == pytest.approx(graph_inlet, rel=1e-6)
    assert deck_inlet == pytest.approx(expected, rel=1e-3)


def test_a_deck_and_a_deck_output_together_are_an_error(tmp_path):
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetDeckFileName(os.path.join(CASES, "tube_r.in"))
    flow.SetDeckOutputFileName(str(tmp_path / "x.in"))
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.update(flow)
    assert "DeckOutputFileName writes a graph's network" in str(caught.value)


def test_the_two_time_schemes_agree(tmp_path):
    # The pulsatile bifurcation deck by the implicit scheme (its default, at the deck's dt) and by
    # the explicit one (the CFL step): the inlet pressure's mean within 0.2%, min and max within 1%.
    implicit = decks.segment_statistics(decks.run(os.path.join(CASES, "bifurcation_RCR.in")).GetOutput())
    explicit = decks.segment_statistics(
        decks.run(os.path.join(CASES, "bifurcation_RCR.in"), scheme="explicit").GetOutput())
    assert implicit[0][2] == pytest.approx(explicit[0][2], rel=2e-3)
    assert implicit[0][3] == pytest.approx(explicit[0][3], rel=1e-2)
    assert implicit[0][4] == pytest.approx(explicit[0][4], rel=1e-2)
    # The command's flags: a halved implicit step gives the same to 1% of the pressure's range.
    run = cli(os.path.join(CASES, "bifurcation_RCR.in"), "--output", str(tmp_path), "--time-step", "5.435e-4")
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "segments.csv") as f:
        inlet = next(csv.DictReader(f))
    assert float(inlet["PressureMean"]) == pytest.approx(implicit[0][2], abs=1e-2 * (implicit[0][4] - implicit[0][3]))
    for bad, message in ((("--scheme", "fast"), "invalid choice"), (("--time-step", "-1"), "positive step"),
                         (("--scheme", "explicit", "--time-step", "1e-3"), "implicit scheme's")):
        run = cli(os.path.join(CASES, "tube_r.in"), "--output", str(tmp_path), *bad)
        assert run.returncode != 0 and message in run.stderr, run.stderr
    with pytest.raises(ValueError):
        decks.run(os.path.join(CASES, "tube_r.in"), scheme="fast")


def test_a_graph_runs_implicit_to_the_same_steady_state():
    results = {}
    for scheme in ("EXPLICIT", "IMPLICIT"):
        flow = pamtk.vtkNetworkHemodynamics()
        flow.SetInputData(straight_vessel(60.0, 3.0))
        flow.SetInletFlow(5e-6)
        flow.SetOutletResistance(1e9)
        flow.SetCardiacPeriod(0.5)
        flow.SetMaximumCycles(20)
        flow.SetConvergenceTolerance(1e-7)
        flow.SetTimeScheme(getattr(flow, scheme))
        pipeline.update(flow)
        results[scheme] = flow.GetOutput().GetPointData().GetArray("Pressure").GetValue(0)
    assert results["IMPLICIT"] == pytest.approx(results["EXPLICIT"], rel=1e-6)
    # A reflection outlet has no implicit form: an error naming it and the fix.
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputData(straight_vessel(60.0, 3.0))
    flow.SetOutletModel(flow.REFLECTION)
    flow.SetTimeScheme(flow.IMPLICIT)
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.update(flow)
    assert "reflection" in str(caught.value) and "explicit scheme" in str(caught.value)


def test_command_runs_the_coronary_deck(tmp_path):
    # The left coronary tree's CORONARY outlets (Ra, Ram, Ca, Cim, Rv, intramyocardial pressure).
    run = cli(os.path.join(CASES, "Left_coronary_inlet_pressure_wave_outlet_coronary.in"), "--output", str(tmp_path))
    assert run.returncode == 0, run.stderr
    assert "Pv" in run.stderr and "not used" in run.stderr  # the note on svOneDSolver's unused Pv
    with open(tmp_path / "segments.csv") as f:
        inlet = next(csv.DictReader(f))
    mmhg = 133.322
    assert 40 < float(inlet["PressureMin"]) / mmhg < float(inlet["PressureMax"]) / mmhg < 180
    assert 0.5e-6 < float(inlet["FlowMean"]) < 3e-6
