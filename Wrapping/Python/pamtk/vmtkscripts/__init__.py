"""pamtk in VMTK pipes: one pype script (VMTK's pypeScript) per pamtk filter and reader, plus
readers and writers for the data VMTK reads only with its compiled library.

A pipe, as VMTK's users write them::

    vmtk vmtksurfacereader -ifile carotid.stl --pipe pamtkvoronoicenterlines \\
         --pipe pamtkcenterlinegraph --pipe vmtknetworkwriter -f arch -ofile net.xml

PypeS finds a script by importing `vmtk.<name>`. `cmake --install` puts `pamtk-vmtk.pth` in
Python's site directory of the prefix (e.g. /usr/local/lib/python3.11/dist-packages), which
adds pamtk's package folder to sys.path and installs the import hook (`pamtk_vmtk_hook`) mapping
`vmtk.pamtk<name>` to `pamtk.vmtkscripts.pamtk<name>`; in a running process, `register()` does
the same. Each script is also a command (`pamtkvoronoicenterlines -ifile ... --pipe ...`, as
VMTK's `vmtk<name>` commands) and `python3 -m pamtk.vmtkscripts <name> ...`.

The scripts need VMTK's Python layer (the package `vmtk` with PypeS; its pure-Python scripts
such as vmtksurfacereader work with Debian's python3-vtk9), not its compiled vtkvmtk: they run
pamtk's filters and read images and meshes with pamtk's own readers. Importing this package does
not import vmtk; the script modules do. The rest of pamtk never imports vmtk.
"""
import importlib.util

# The pype scripts, by the name PypeS and the commands know them: the filters and pamtk's
# readers, then the readers and writers of data VMTK reads only with vtkvmtk.
FILTERS = ("pamtkvoronoicenterlines", "pamtkvesselsegmentation", "pamtkcenterlinegraph",
           "pamtkcenterlinegraphmesher", "pamtknetworkhemodynamics", "pamtkreferencebody",
           "pamtklabelimagemesher", "pamtksurfacelayer", "pamtkbioimpedance",
           "pamtkanthropometricscaling", "pamtkpiecewiseaffinewarp", "pamtkassigntissuenames",
           "pamtktetrahedralmeshquality", "pamtkicrpphantomreader", "pamtkcgalimagereader")
IO = ("pamtkimagereader", "pamtkimagewriter", "pamtkmeshreader", "pamtkmeshwriter",
      "pamtktablereader", "pamtktablewriter", "pamtkcontrolpointsreader")
SCRIPTS = FILTERS + IO

NO_VMTK = ("%s needs VMTK's Python layer (the package vmtk, with PypeS), which this Python (%s) "
           "cannot import: install VMTK, or put the folder holding VMTK's package on PYTHONPATH "
           "(e.g. PYTHONPATH=/path/to/vmtk/site). pamtk's filters work without VMTK: the pamtk "
           "package in Python, `python3 -m pamtk`, or ParaView's pamtk plugin.")


def vmtk_available():
    """Whether VMTK's PypeS (vmtk.pypes) can be imported."""
    try:
        return importlib.util.find_spec("vmtk") is not None and importlib.util.find_spec("vmtk.pypes") is not None
    except ImportError:
        return False


def register():
    """Makes the scripts importable as vmtk.<name> in this process (what pamtk-vmtk.pth does at
    start-up), so that pypes.PypeRun("vmtksurfacereader ... --pipe pamtkcenterlinegraph") finds
    them. Returns the import hook's finder."""
    import pamtk_vmtk_hook
    return pamtk_vmtk_hook.install()
