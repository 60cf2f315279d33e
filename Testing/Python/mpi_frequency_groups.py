"""vtkBioimpedanceSolver's FrequencyGroups through the pamtk package, run by ctest under
`mpirun -np 2` (python.mpi_frequency_groups): each rank solves its block of the frequencies on
the bar of test_bioimpedance (muscle between metal plates), and every rank's table and fields
equal the serial sweep's within 1e-8. Exits non-zero on any mismatch."""
import sys

from vtkmodules.util import numpy_support

from pamtk import bioimpedance
from test_bioimpedance import bar

FREQUENCIES = (1e3, 1e4, 5e4, 1e5, 1e6)
rank, size = bioimpedance.mpi_rank_and_size()
serial = bioimpedance.solve(bar(), frequencies=FREQUENCIES, field_frequency=2)
split = bioimpedance.solve(bar(), frequencies=FREQUENCIES, field_frequency=2, frequency_groups=size)
a, b = bioimpedance.impedance_rows(serial), bioimpedance.impedance_rows(split)
assert len(a) == len(b) == len(FREQUENCIES), (len(a), len(b))
worst = 0.0
for x, y in zip(a, b):
    assert x["frequency"] == y["frequency"], (x, y)
    worst = max(worst, abs(complex(x["R"], x["X"]) - complex(y["R"], y["X"])) / abs(complex(x["R"], x["X"])))
assert worst < 1e-8, worst
u = numpy_support.vtk_to_numpy(serial.GetOutput().GetPointData().GetArray("Potential"))
v = numpy_support.vtk_to_numpy(split.GetOutput().GetPointData().GetArray("Potential"))
field = float(abs(u - v).max() / abs(u).max())
assert field < 1e-8, field
if rank == 0:
    print("measured: %d ranks, largest |Z - Z serial| / |Z serial| %.3g, potential %.3g of its largest"
          % (size, worst, field))
    sys.stdout.flush()
