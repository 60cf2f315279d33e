"""pamtk's readers and writers as pype scripts, for the data VMTK reads and writes only through
its compiled library (vmtkimagereader, vmtkmeshreader and their writers import vtkvmtk): images,
tetrahedral meshes, tables and control points. They follow VMTK's reader/writer protocol (the
-ifile / -ofile of a member whose reader or writer they are: InputFileName -> Output, Input ->
OutputFileName), so that `-ifile`, `-ofile`, `-impedancefile`, `-probesfile` and the like work in
any pype.

A script module imports this module (never a class from it): see _script.
"""
import os

from . import _script


class ReaderScript(_script.Script):
    """Reads InputFileName with `read` (path -> data) into Output and the member `Member`."""

    Member, Kind, Doc, Writer = "", "", "", ""

    def __init__(self):
        _script.Script.__init__(self)
        self.InputFileName = ""
        self.Output = None
        setattr(self, self.Member, None)
        self.SetInputMembers([["InputFileName", "ifile", "str", 1, "", "input file name"]])
        self.SetOutputMembers([[self.Member, "o", self.Kind, 1, "", self.Doc, self.Writer]])

    def read(self, path):
        raise NotImplementedError

    def Execute(self):
        if not self.InputFileName:
            self.PrintError("Error: %s: no InputFileName (give -ifile FILE)." % self.ScriptName)
        if not os.path.exists(self.InputFileName):
            self.PrintError("Error: %s: no such file: %s." % (self.ScriptName, self.InputFileName))
        self.PrintLog("Reading %s." % self.InputFileName)
        try:
            self.Output = self.read(self.InputFileName)
        except (OSError, ValueError, RuntimeError) as e:
            self.PrintError("Error: %s: %s." % (self.ScriptName, e))
        setattr(self, self.Member, self.Output)


class WriterScript(_script.Script):
    """Writes the member `Member` (or Input) to OutputFileName with `write` (data, path)."""

    Member, Kind, Doc, Reader = "", "", "", ""

    def __init__(self):
        _script.Script.__init__(self)
        self.OutputFileName = ""
        self.Input = None
        setattr(self, self.Member, None)
        self.SetInputMembers([[self.Member, "i", self.Kind, 1, "", self.Doc, self.Reader],
                              ["OutputFileName", "ofile", "str", 1, "", "output file name"]])
        self.SetOutputMembers([])

    def write(self, data, path):
        raise NotImplementedError

    def Execute(self):
        data = getattr(self, self.Member)
        if data is None:
            data = self.Input
        if data is None:
            self.PrintError("Error: %s: no input %s (pipe it from an earlier script, or give -ifile FILE)."
                            % (self.ScriptName, self.Member))
        if not self.OutputFileName:
            self.PrintError("Error: %s: no OutputFileName (give -ofile FILE)." % self.ScriptName)
        if not _script.main_rank():  # under mpirun rank 0 writes what every rank holds
            return
        self.PrintLog("Writing %s." % self.OutputFileName)
        try:
            self.write(data, self.OutputFileName)
        except (OSError, ValueError) as e:
            self.PrintError("Error: %s: %s." % (self.ScriptName, e))
