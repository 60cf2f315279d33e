"""Makes pamtk's pype scripts importable as vmtk.<name> (pamtk.vmtkscripts.<name>), which is how
VMTK's PypeS finds a script (pype.py imports `vmtk.<name>`), without a file in VMTK's package.

Installed with pamtk and loaded at Python's start by `pamtk-vmtk.pth` in a site directory (see
pamtk.vmtkscripts), or in a running process by pamtk.vmtkscripts.register(). It imports nothing
of pamtk or VMTK until a `vmtk.pamtk*` module is asked for, so it costs nothing otherwise.
"""
import sys

PREFIX = "vmtk.pamtk"
TARGET = "pamtk.vmtkscripts."


# The finder and loader follow importlib's protocols without deriving from importlib.abc, whose
# import costs about 30 ms (measured: 38 -> 66 ms per Python start with it, on Debian's 3.11).
class _Alias:
    """Loads vmtk.<name> as the module pamtk.vmtkscripts.<name> itself (one module, two names)."""

    def __init__(self, target):
        self.target = target

    def create_module(self, spec):
        import importlib
        return importlib.import_module(self.target)

    def exec_module(self, module):
        pass


class PamtkScriptFinder:
    """Finds vmtk.pamtk<name> for every pamtk.vmtkscripts.pamtk<name> (a sys.meta_path finder)."""

    def find_spec(self, fullname, path=None, target=None):
        if not fullname.startswith(PREFIX) or fullname.count(".") != 1:
            return None
        import importlib.machinery
        import importlib.util
        name = TARGET + fullname.split(".", 1)[1]
        try:
            if importlib.util.find_spec(name) is None:
                return None
        except ImportError:  # pamtk itself is not importable
            return None
        return importlib.machinery.ModuleSpec(fullname, _Alias(name))


def install():
    """Adds the finder to sys.meta_path once (after the standard finders: a real file
    vmtk/pamtk<name>.py would still win). Returns the finder."""
    for finder in sys.meta_path:  # by name: the module may have been loaded twice
        if type(finder).__name__ == "PamtkScriptFinder":
            return finder
    finder = PamtkScriptFinder()
    sys.meta_path.append(finder)
    return finder
