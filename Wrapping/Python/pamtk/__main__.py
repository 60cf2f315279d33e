"""`python3 -m pamtk`: the pamtk command line."""
import sys

from .cli import main

sys.exit(main())
