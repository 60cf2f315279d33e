"""An svOneDSolver (SimVascular 1D) input deck run by pamtk: the per-segment table of the last
cycle (segments.csv), every saved sample (waveforms.csv), and a plot of the pressure and flow at
the inlet and at each outlet (waveforms.png).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/svonedsolver_deck.py \
        ../shared/data/hemodynamics/svonedsolver/cases/bifurcation_RCR.in [--output DIR]
        [--scheme implicit|explicit]

The implicit scheme (the default) steps at the deck's own dt, as svOneDSolver does; the explicit
one at the CFL step of the shortest cell.
"""
import argparse
import os

from vtkmodules.vtkCommonCore import vtkIdList

from pamtk import decks
from pamtk.io import write_table_csv
from pamtk.render import plt

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("deck", help="an svOneDSolver input deck (.in)")
parser.add_argument("--output", default="svonedsolver-deck", help="output folder")
parser.add_argument("--scheme", choices=("implicit", "explicit"), default="implicit", help="the time scheme")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

flow = decks.run(args.deck, scheme=args.scheme)
out, samples = flow.GetOutput(), flow.GetOutputDataObject(1)
decks.write_segments_csv(out, os.path.join(args.output, "segments.csv"))
write_table_csv(samples, os.path.join(args.output, "waveforms.csv"))
rows = decks.segment_statistics(out)
print("%-24s %-7s %22s %26s" % ("segment", "end", "pressure mean (min-max)", "flow mean (min-max)"))
MMHG, ML = 133.322, 1e-6
for name, end, p, pmin, pmax, q, qmin, qmax in rows:
    print("%-24s %-7s %7.1f (%5.1f-%5.1f) mmHg %7.2f (%6.2f-%6.2f) mL/s"
          % (name, end, p / MMHG, pmin / MMHG, pmax / MMHG, q / ML, qmin / ML, qmax / ML))

# The inlet (the first segment's start) and the outlets: segment ends whose point no other
# segment shares (junctions share one point).
fd = out.GetFieldData()
names = fd.GetAbstractArray("SegmentName")
segments, uses, points = [], {}, vtkIdList()
lines = out.GetLines()
lines.InitTraversal()
while lines.GetNextCell(points):
    segments.append((points.GetId(0), points.GetId(points.GetNumberOfIds() - 1)))
    for p in segments[-1]:
        uses[p] = uses.get(p, 0) + 1
ends = [(names.GetValue(0), "inlet")] + [(names.GetValue(k), "outlet")
                                         for k, (_, last) in enumerate(segments) if uses[last] == 1]
time = [samples.GetColumnByName("Time").GetValue(i) for i in range(samples.GetNumberOfRows())]
fig, (ax_p, ax_q) = plt.subplots(2, 1, figsize=(9, 6), dpi=100, sharex=True)
for name, end in ends:
    p = samples.GetColumnByName("%s_%s_Pressure" % (name, end))
    q = samples.GetColumnByName("%s_%s_Flow" % (name, end))
    label = "%s %s" % (name, end)
    ax_p.plot(time, [p.GetValue(i) / MMHG for i in range(len(time))], label=label)
    ax_q.plot(time, [q.GetValue(i) / ML for i in range(len(time))], label=label)
ax_p.set_ylabel("pressure [mmHg]")
ax_q.set_ylabel("flow [mL/s]")
ax_q.set_xlabel("time [s]")
ax_p.legend(fontsize=8)
ax_p.set_title("%s (pamtk)" % os.path.basename(args.deck))
fig.tight_layout()
fig.savefig(os.path.join(args.output, "waveforms.png"))
print("%d segments, %d outlets; wrote segments.csv, waveforms.csv, waveforms.png in %s"
      % (len(segments), len(ends) - 1, args.output))
