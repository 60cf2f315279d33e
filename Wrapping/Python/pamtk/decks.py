"""svOneDSolver's input decks (SimVascular's 1D solver) in pamtk.

    from pamtk import decks
    flow = decks.run("12_AortoFem_Pulse_R.in")         # vtkNetworkHemodynamics, updated
    rows = decks.segment_statistics(flow.GetOutput())  # per segment and end, SI
    decks.write_segments_csv(flow.GetOutput(), "segments.csv")

The deck is read, turned into pamtk's network and run by vtkNetworkHemodynamics (its
DeckFileName; see its documentation for the cards and what pamtk's model lacks). The statistics
are over the deck's last cycle (its saved samples), a steady deck's final state.
"""
import csv

from . import pamtkFilters
from .pipeline import update

SEGMENT_COLUMNS = ("Segment", "End", "PressureMean", "PressureMin", "PressureMax",
                   "FlowMean", "FlowMin", "FlowMax")


SCHEMES = {"implicit": 2, "explicit": 1}  # vtkNetworkHemodynamics.IMPLICIT, .EXPLICIT


def run(deck_path, courant=None, until_periodic=False, scheme="implicit", time_step=None):
    """Runs the deck (to its end time, or with `until_periodic` a pulsatile deck in whole cycles
    until periodic); returns the updated vtkNetworkHemodynamics (raises pamtk.pipeline's
    PipelineError with VTK's message when the deck is bad or the run fails). `scheme`: "implicit"
    (the box scheme, at the deck's dt or `time_step` [s]) or "explicit" (the CFL step, `courant`
    its fraction)."""
    if scheme not in SCHEMES:
        raise ValueError("scheme %r: use implicit or explicit" % (scheme,))
    flow = pamtkFilters.vtkNetworkHemodynamics()
    flow.SetDeckFileName(str(deck_path))
    flow.SetDeckUntilPeriodic(bool(until_periodic))
    flow.SetTimeScheme(SCHEMES[scheme])
    if time_step is not None:
        if not time_step > 0:
            raise ValueError("time_step %r: give a positive step [s]" % (time_step,))
        flow.SetImplicitTimeStep(float(time_step))
    if courant is not None:
        flow.SetCourant(courant)
    update(flow, "svOneDSolver deck %s" % deck_path)
    return flow


def segment_statistics(output):
    """The rows of segments.csv from the filter's output 0: (segment, end, pressure mean, min,
    max [Pa], flow mean, min, max [m^3/s]), inlet then outlet per segment."""
    fd = output.GetFieldData()
    names, stats = fd.GetAbstractArray("SegmentName"), fd.GetArray("SegmentEndStatistics")
    if names is None or stats is None:
        raise ValueError("the output has no SegmentName / SegmentEndStatistics: not a deck's run")
    rows = []
    for k in range(names.GetNumberOfValues()):
        values = stats.GetTuple(k)
        rows.append((names.GetValue(k), "inlet") + tuple(values[0:6]))
        rows.append((names.GetValue(k), "outlet") + tuple(values[6:12]))
    return rows


def write_segments_csv(output, path):
    """Writes segments.csv: a header of SEGMENT_COLUMNS, one row per segment and end, numbers at
    full precision."""
    try:
        with open(path, "w", newline="") as f:
            writer = csv.writer(f, lineterminator="\n")
            writer.writerow(SEGMENT_COLUMNS)
            for row in segment_statistics(output):
                writer.writerow(row[:2] + tuple(repr(v) for v in row[2:]))
    except OSError as e:
        raise OSError("cannot write %s: %s" % (path, e.strerror or e))
    return path
