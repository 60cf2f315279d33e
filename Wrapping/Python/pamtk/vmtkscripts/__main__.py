"""`python3 -m pamtk.vmtkscripts NAME [OPTIONS] [--pipe SCRIPT ...]`: a pipe that starts with
pamtk's script NAME, as VMTK's `vmtk<name>` commands run theirs (what the installed `pamtk<name>`
commands run). Exit status 0 on success, 1 when a script of the pipe fails or an option is
unknown (the message printed), 2 when VMTK's Python layer is missing."""
import sys

from . import SCRIPTS, NO_VMTK, register, vmtk_available


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in SCRIPTS:
        sys.stderr.write("usage: python3 -m pamtk.vmtkscripts NAME [OPTIONS] [--pipe SCRIPT ...], NAME one of\n  %s\n"
                         % "\n  ".join(SCRIPTS))
        return 2
    if not vmtk_available():
        sys.stderr.write(NO_VMTK % (argv[0], sys.executable) + "\n")
        return 2
    register()
    from vmtk import pypes
    pipe = pypes.Pype()
    pipe.ExitOnError = 0  # errors raise, so that the exit status tells
    pipe.Arguments = argv
    try:
        pipe.ParseArguments()
        pipe.Execute()
    except RuntimeError:  # PypeS printed the message (PrintError) before raising
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
