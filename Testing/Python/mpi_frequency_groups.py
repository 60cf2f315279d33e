"""vtkBioimpedanceSolver under MPI through the pamtk package, run by ctest under `mpirun -np 2`
(python.mpi_frequency_groups): on the bar of test_bioimpedance (muscle between metal plates),
every rank's table and fields equal the serial sweep's (Distributed off: each rank alone) within
1e-8, with the frequencies solved by both ranks together (FrequencyGroups 1, the distributed
solve) and by one rank each (FrequencyGroups 2). Exits non-zero on any mismatch."""
import sys

from vtkmodules.util import numpy_support

from pamtk import bioimpedance
from test_bioimpedance import bar

FREQUENCIES = (1e3, 1e4, 5e4, 1e5, 1e6)
rank, size = bioimpedance.mpi_rank_and_size()
serial = bioimpedance.solve(bar(), frequencies=FREQUENCIES, field_frequency=2, distributed=False)
a = bioimpedance.impedance_rows(serial)
u = numpy_support.vtk_to_numpy(serial.GetOutput().GetPointData().GetArray("Potential"))
j = numpy_support.vtk_to_numpy(serial.GetOutput().GetCellData().GetArray("CurrentDensity"))
for groups in (1, size):
    split = bioimpedance.solve(bar(), frequencies=FREQUENCIES, field_frequency=2, frequency_groups=groups)
    b = bioimpedance.impedance_rows(split)
    assert len(a) == len(b) == len(FREQUENCIES), (len(a), len(b))
    worst = 0.0
    for x, y in zip(a, b):
        assert x["frequency"] == y["frequency"], (x, y)
        worst = max(worst, abs(complex(x["R"], x["X"]) - complex(y["R"], y["X"])) / abs(complex(x["R"], x["X"])))
    assert worst < 1e-8, (groups, worst)
    v = numpy_support.vtk_to_numpy(split.GetOutput().GetPointData().GetArray("Potential"))
    field = float(abs(u - v).max() / abs(u).max())
    assert field < 1e-8, (groups, field)
    k = numpy_support.vtk_to_numpy(split.GetOutput().GetCellData().GetArray("CurrentDensity"))
    current = float(abs(j - k).max() / abs(j).max())
    assert current < 1e-8, (groups, current)
    if rank == 0:
        print("measured: %d ranks, %d groups, largest |Z - Z serial| / |Z serial| %.3g, potential %.3g, "
              "current density %.3g of their largest" % (size, groups, worst, field, current))
        sys.stdout.flush()
