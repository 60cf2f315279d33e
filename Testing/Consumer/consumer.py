"""A Python consumer of the installed package (PYTHONPATH: the prefix's site directory only):
pamtk imports from there, its version is the project's, a filter runs and a failure carries VTK's
message."""
import os
import sys

import pamtk
from pamtk.pipeline import PipelineError, update

prefix = sys.argv[1]
assert os.path.realpath(pamtk.__file__).startswith(os.path.realpath(prefix)), pamtk.__file__
assert pamtk.__version__ == sys.argv[2], (pamtk.__version__, sys.argv[2])
body = pamtk.vtkReferenceBodySource()
body.SetSpacing(8.0)
image = update(body)
assert image.GetNumberOfPoints() > 1000
solver = pamtk.vtkBioimpedanceSolver()
try:
    update(solver, "a solve without a mesh")
    raise SystemExit("no error for a missing input")
except PipelineError as e:
    assert "vtkBioimpedanceSolver" in str(e) or "input" in str(e), e
    print("error carried:", e)
print("pamtk %s from %s: %d voxels" % (pamtk.__version__, os.path.dirname(pamtk.__file__), image.GetNumberOfPoints()))
