"""VMTK's registration of an installed pamtk: run with PYTHONPATH holding VMTK's package only and
with the prefix's site directory for pamtk-vmtk.pth read as Python reads one at start-up
(site.addsitedir, as for /usr/local/lib/python3.X/dist-packages): pamtk comes from the prefix,
its scripts import as vmtk.<name>, and the installed commands run, or say that VMTK is missing."""
import importlib
import os
import site
import subprocess
import sys

prefix, pth_dir, site_dir = sys.argv[1:4]
assert os.path.exists(os.path.join(prefix, pth_dir, "pamtk-vmtk.pth")), "no pamtk-vmtk.pth in " + pth_dir
site.addsitedir(os.path.join(prefix, pth_dir))
module = importlib.import_module("vmtk.pamtkcenterlinegraph")
assert os.path.realpath(module.__file__).startswith(os.path.realpath(os.path.join(prefix, site_dir))), module.__file__
assert [n for n in dir(module) if n.startswith("pamtk")] == ["pamtkCenterlineGraph"]
command = os.path.join(prefix, "bin", "pamtkcenterlinegraph")
done = subprocess.run([command, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
assert done.returncode == 0 and "-branchlengthfactor MinimumBranchLengthFactor" in done.stdout, done.stdout
env = dict(os.environ, PYTHONPATH="")
done = subprocess.run([command, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
assert done.returncode == 2 and "needs VMTK's Python layer" in done.stdout, done.stdout
print("vmtk.pamtkcenterlinegraph from %s; %s runs, and without VMTK says so" % (module.__file__, command))
