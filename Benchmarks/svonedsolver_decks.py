"""pamtk against svOneDSolver on its aorto-femoral deck (12_AortoFem_Pulse_R: 124 segments of 50
elements, 6 cycles of 0.8 s): wall time and cell updates per second (the C++ harness
pamtkBenchmarkSvOneDDecks, pamtk's core alone), then the pressure and flow at the inlet and at
three outlets against svOneDSolver's own results (../shared/data/hemodynamics/svonedsolver/
reference), over the last cycle, and the per-segment statistics of segments.csv.

    /usr/bin/python3 Benchmarks/svonedsolver_decks.py [--build build] [--output DIR]
        [--scheme implicit|explicit]           (pamtk's time scheme; implicit: at the deck's dt)
        [--waveforms W.csv --segments S.csv]   (reuse a harness run instead of running it)

Writes DIR/12_AortoFem_Pulse_R_vs_svOneDSolver.png and prints the figures of
Benchmarks/README.md.
"""
import argparse
import csv
import os
import subprocess
import time

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "data", "hemodynamics", "svonedsolver")
DECK = "12_AortoFem_Pulse_R"
PROBES = (("aorta_0", "inlet"), ("aorta_36", "outlet"), ("celiac_trunk_8", "outlet"),
          ("celiac_branch_3", "outlet"))


def read_columns(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = [h.strip('"') for h in next(reader)]
        rows = numpy.array([[float(x) for x in row] for row in reader])
    return {name: rows[:, i] for i, name in enumerate(header)}


def read_segments(path):
    with open(path) as f:
        return {(r["Segment"], r["End"]): {k: float(v) for k, v in r.items() if k not in ("Segment", "End")}
                for r in csv.DictReader(f)}


parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--build", default=os.path.join(HERE, "..", "build"))
parser.add_argument("--output", default=os.path.join(HERE))
parser.add_argument("--scheme", choices=("implicit", "explicit"), default="implicit")
parser.add_argument("--waveforms")
parser.add_argument("--segments")
args = parser.parse_args()
deck = os.path.join(SHARED, "cases", DECK + ".in")
waveforms, segments = args.waveforms, args.segments
if not waveforms:
    os.makedirs("/tmp/pamtk-svonedsolver", exist_ok=True)
    waveforms = "/tmp/pamtk-svonedsolver/%s_waveforms.csv" % DECK
    segments = "/tmp/pamtk-svonedsolver/%s_segments.csv" % DECK
    start = time.time()
    out = subprocess.run([os.path.join(args.build, "bin", "pamtkBenchmarkSvOneDDecks"), deck, segments, waveforms],
                         check=True, capture_output=True, text=True,
                         env=dict(os.environ, PAMTK_SCHEME=args.scheme)).stdout
    print(out.strip())
    print("  (process wall %.1f s)" % (time.time() - start))

pamtk = read_columns(waveforms)
ref = read_columns(os.path.join(SHARED, "reference", DECK + "_waveforms.csv"))
last = (ref["Time"] > 4.0 + 1e-9)
mine = numpy.array([numpy.isclose(pamtk["Time"], t, atol=1e-9).any() for t in ref["Time"]])
assert mine.all(), "pamtk's samples are not at svOneDSolver's times"
index = [int(numpy.argmin(abs(pamtk["Time"] - t))) for t in ref["Time"]]
print("Last cycle (t 4.01-4.80 s), pamtk against svOneDSolver, relative RMS difference "
      "(pressure: of the pulse pressure; flow: of the peak flow):")
from pamtk.render import plt  # noqa: E402  (pamtk's headless matplotlib)
fig, axes = plt.subplots(2, len(PROBES), figsize=(15, 6), dpi=100, sharex=True)
for col, (segment, end) in enumerate(PROBES):
    for row, (quantity, unit, scale) in enumerate((("Pressure", "mmHg", 1 / 133.322), ("Flow", "mL/s", 1e6))):
        name = "%s_%s_%s" % (segment, end, quantity)
        a, b = ref[name][last], pamtk[name][index][last]
        span = (a.max() - a.min()) if quantity == "Pressure" else abs(a).max()
        rms = numpy.sqrt(numpy.mean((a - b) ** 2)) / span
        print("  %-28s %s: %.2f %%  (means: svOneDSolver %.5g, pamtk %.5g)" % (segment + " " + end, quantity,
              100 * rms, a.mean(), b.mean()))
        ax = axes[row][col]
        ax.plot(ref["Time"], ref[name] * scale, label="svOneDSolver", color="black")
        ax.plot(pamtk["Time"], pamtk[name] * scale, label="pamtk (%s)" % args.scheme, color="tab:red", linestyle="--")
        ax.set_title("%s %s" % (segment, end), fontsize=9)
        ax.set_ylabel("%s [%s]" % (quantity.lower(), unit))
        if row == 1:
            ax.set_xlabel("time [s]")
axes[0][0].legend(fontsize=8)
fig.suptitle("%s: pamtk (%s) against svOneDSolver (implicit, dt 0.01 s)" % (DECK, "implicit box scheme, dt 0.01 s" if args.scheme == "implicit" else "explicit, CFL"))
fig.tight_layout()
png = os.path.join(args.output, DECK + "_vs_svOneDSolver.png")
fig.savefig(png)
print("wrote", png)

if segments:
    mine, theirs = read_segments(segments), read_segments(os.path.join(SHARED, "reference", DECK + "_segments.csv"))
    inflow = theirs[("aorta_0", "inlet")]["FlowMean"]
    worst = {}
    for key, r in theirs.items():
        for c in ("PressureMean", "PressureMin", "PressureMax"):
            worst[c] = max(worst.get(c, 0.0), abs(mine[key][c] - r[c]) / abs(r[c]))
        for c in ("FlowMean", "FlowMin", "FlowMax"):
            worst[c] = max(worst.get(c, 0.0), abs(mine[key][c] - r[c]) / inflow)
    print("segments.csv, 248 segment ends: largest difference to svOneDSolver's (pressures relative, "
          "flows relative to the mean inflow): " + ", ".join("%s %.2f %%" % (c, 100 * v) for c, v in worst.items()))
