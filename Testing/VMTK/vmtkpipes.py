"""Helpers of the VMTK pipe tests: run a pipe as a VMTK user does (VMTK's own launcher, or
pamtk's commands), read what it wrote, run the same filters from Python to compare."""
import os
import subprocess
import sys

from vtkmodules.util import numpy_support

VMTK_DIR = os.environ["PAMTK_VMTK_DIR"]           # VMTK's Python layer: site/vmtk, bin/vmtk
USERBASE = os.environ["PAMTK_VMTK_USERBASE"]       # holds pamtk-vmtk.pth, as a site directory
BIN_DIR = os.environ["PAMTK_BIN_DIR"]              # pamtk's commands (pamtk<name>)
DATA = os.environ["PAMTK_TEST_DATA_DIR"]
PYTHON = "/usr/bin/python3"


def vmtk_environment(with_vmtk=True):
    """The environment of a user who has VMTK and pamtk installed: VMTK's package on PYTHONPATH,
    pamtk only through its .pth file (read at start-up from a site directory)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(VMTK_DIR, "site") if with_vmtk else ""
    env["PYTHONUSERBASE"] = USERBASE
    return env


def run_vmtk(pipe, cwd, expect=0):
    """Runs `vmtk <pipe>` with VMTK's launcher (bin/vmtk); returns (exit status, output)."""
    return _run([PYTHON, os.path.join(VMTK_DIR, "bin", "vmtk")] + pipe.split(), cwd, expect, vmtk_environment())


def run_command(name, arguments, cwd, expect=0, with_vmtk=True, mpi=0):
    """Runs pamtk's command `name` (build tree's bin) with `arguments` (a string); with mpi=N
    under `mpirun -np N` (Open MPI as root, oversubscribed on 2 cores)."""
    command = [os.path.join(BIN_DIR, name)] + arguments.split()
    env = vmtk_environment(with_vmtk)
    if mpi:
        command = [os.environ["PAMTK_MPIEXEC"], "-np", str(mpi), "--oversubscribe"] + command
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return _run(command, cwd, expect, env)


def _run(command, cwd, expect, env):
    done = subprocess.run(command, cwd=str(cwd), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=900)
    sys.stdout.write(done.stdout[-4000:])
    if expect is not None:
        assert (done.returncode == 0) == (expect == 0), "exit status %d: %s" % (done.returncode, " ".join(command))
    return done.returncode, done.stdout


def arrays(data, where="point"):
    """{name: numpy array} of a data set's point or cell data."""
    attributes = data.GetPointData() if where == "point" else data.GetCellData()
    out = {}
    for i in range(attributes.GetNumberOfArrays()):
        array = attributes.GetArray(i)
        if array is not None:
            out[array.GetName()] = numpy_support.vtk_to_numpy(array)
    return out


def assert_same(a, b, where=("point", "cell")):
    """The same points, cells and arrays (VTK's XML files keep doubles exactly)."""
    import numpy
    assert a.GetNumberOfPoints() == b.GetNumberOfPoints() and a.GetNumberOfCells() == b.GetNumberOfCells()
    if a.IsA("vtkImageData"):
        assert (a.GetDimensions(), a.GetOrigin(), a.GetSpacing()) == (b.GetDimensions(), b.GetOrigin(), b.GetSpacing())
    elif a.GetNumberOfPoints():
        numpy.testing.assert_array_equal(numpy_support.vtk_to_numpy(a.GetPoints().GetData()),
                                         numpy_support.vtk_to_numpy(b.GetPoints().GetData()))
    for kind in where:
        ours, theirs = arrays(a, kind), arrays(b, kind)
        assert sorted(ours) == sorted(theirs), (kind, sorted(ours), sorted(theirs))
        for name in ours:
            numpy.testing.assert_array_equal(ours[name], theirs[name], err_msg="%s array %s" % (kind, name))
