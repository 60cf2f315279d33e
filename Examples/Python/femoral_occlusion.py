"""The femoral occlusion before and after stenting (the paper's Tables 9.1, 9.2):
thigh graph -> 1D mesh -> vtkNetworkHemodynamics, calibrated on the presurgical Doppler peak
velocities, predicting the postsurgical ones.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/femoral_occlusion.py \
        [OUTPUT_DIR] [WAVE_SPEED ...]

Writes peak_velocities.txt (beside Table 9.2), waveforms.png, the probe tables as CSV and the
results as .vtp; with wave speeds given, only those are tried in the calibration.
"""
import argparse
import os

from pamtk import femoral
from pamtk.io import write_table_csv

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("output", nargs="?", default="femoral-example", help="output folder")
parser.add_argument("wave_speeds", nargs="*", type=float, default=[10.0], metavar="WAVE_SPEED",
                    help="wave speeds c_k [m/s] tried in the calibration (default 10)")
args = parser.parse_args()
output, speeds = args.output, tuple(args.wave_speeds)
os.makedirs(output, exist_ok=True)
params = femoral.calibrate(wave_speeds=speeds, log=lambda *a: None)
rows, pre, post = femoral.compare(params)
print(femoral.format_table(rows))
with open(os.path.join(output, "peak_velocities.txt"), "w") as f:
    f.write(femoral.format_table(rows) + "\n")
for (flow, _), name in ((pre, "presurgical"), (post, "postsurgical")):
    write_table_csv(flow.GetOutputDataObject(1), os.path.join(output, name + "_waveforms.csv"))
femoral.plot_waveforms(pre, post, os.path.join(output, "waveforms.png"))
print("c_k = %g m/s; results in %s" % (params.wave_speed, output))
