"""Speed of vtkICRPPhantomReader (issue 15: reading AM <= 2 s).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/icrp_reader.py ICRP_DIR

ICRP_DIR: the unpacked ICRP data (ICRPdata/ICRP110_g4dat, e.g. the tests' copy in
build/Testing/Temporary/icrp110/ICRPdata/ICRP110_g4dat). For AM and AF: the whole reader update
from the per-slice files (organ ids; tissues merged) and from the single-file array written
from them into a temporary folder, best of 3, and the process's peak memory; the peer: the same
slices read in Python with str.split and numpy (one run, checked equal).
"""
import os
import resource
import sys
import tempfile
import time

import numpy
from vtkmodules.util import numpy_support

from pamtk.pamtkFilters import vtkICRPPhantomReader


def best_of(runs, make):
    times = []
    for _ in range(runs):
        reader = make()
        start = time.perf_counter()
        if not reader.GetExecutive().Update():
            raise RuntimeError("the reader failed")
        times.append(time.perf_counter() - start)
    return min(times), reader


def main():
    icrp = sys.argv[1]
    scratch = tempfile.mkdtemp()
    for name in ("AM", "AF"):
        def slices(merge=False):
            r = vtkICRPPhantomReader()
            r.SetDirectoryName(os.path.join(icrp, name))
            r.SetMergeTissues(merge)
            return r
        seconds, reader = best_of(3, slices)
        merged, _ = best_of(3, lambda: slices(True))
        ids = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
        array = os.path.join(scratch, name + ".dat")
        padded = numpy.concatenate([ids.astype(int), numpy.full((-len(ids)) % 16, -1)]).reshape(-1, 16)
        with open(array, "w") as f:
            for row in padded:
                f.write(" ".join(str(v) for v in row if v >= 0) + "\n")

        def single():
            r = vtkICRPPhantomReader()
            r.SetFileName(array)
            r.SetOrganFileName(os.path.join(icrp, "P110_data_V1.2", name, name + "_organs.dat"))
            return r
        from_array, _ = best_of(3, single)
        os.remove(array)
        # The peer: the slices as a user would read them in Python (str.split, numpy).
        start = time.perf_counter()
        parts = []
        k = 1
        while os.path.exists(os.path.join(icrp, name, "%s_slice%d.g4dat" % (name, k))):
            with open(os.path.join(icrp, name, "%s_slice%d.g4dat" % (name, k))) as f:
                parts.append(numpy.array(f.read().split()[3:], dtype=numpy.uint8))
            k += 1
        peer = numpy.concatenate(parts)
        python_seconds = time.perf_counter() - start
        assert numpy.array_equal(peer, ids)
        print("%s (%d voxels): slices %.3f s, slices merged %.3f s, %s.dat %.3f s; Python str.split + "
              "numpy on the slices %.3f s" % (name, len(ids), seconds, merged, name, from_array, python_seconds))
    print("peak RSS %.2f GB" % (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2))


if __name__ == "__main__":
    main()
