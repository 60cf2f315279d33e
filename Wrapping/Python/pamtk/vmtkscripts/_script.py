"""The machinery behind pamtk's pype scripts: one pypeScript class per pamtk filter, declared as
tables of members (VMTK's input and output members: name, option, type, length, range, doc).

A script module imports this module (never a class from it), so that PypeS, which runs the
alphabetically first pypeScript subclass it sees in a module, sees only the script's own class.
"""
import contextlib
import sys

from vmtk import pypes

import pamtk
from pamtk.pipeline import PipelineError, update
from vtkmodules.vtkCommonCore import vtkCommand


class Data:
    """A data member: an input port of the filter (as an input member), or an output port (as an
    output member). `io` is the pype script reading or writing it for -<option>file (VMTK's
    vmtksurfacereader / vmtksurfacewriter for polydata, pamtk's own for images, meshes, tables)."""

    def __init__(self, member, option, kind, doc, port=0, io="", required=True):
        self.member, self.option, self.kind, self.doc = member, option, kind, doc
        self.port, self.io, self.required = port, io, required

    def entry(self):
        return [self.member, self.option, self.kind, 1, "", self.doc, self.io]


class Option:
    """An option member that sets one property of the filter: Set<Property>(value), or `apply`
    (filter, value) for lists and the like. Its default is the filter's own (Get<Property>()),
    unless `default` is given. kind: 'int', 'float', 'str' or 'bool' (VMTK's types); length 1,
    a fixed count, or -1 (any count, with `multiple` giving the group size, e.g. 3 for points);
    range: VMTK's, '(low,high)' or '[a,b,...]'; required: an empty value is an error (a reader's
    file name)."""

    def __init__(self, member, option, kind, doc, prop=None, length=1, range="", default=None,
                 apply=None, multiple=1, required=False):
        self.member, self.option, self.kind, self.doc = member, option, kind, doc
        self.required = required
        self.prop = prop if prop is not None else member
        self.length, self.range, self.default = length, range, default
        self.apply, self.multiple = apply, multiple

    def entry(self):
        return [self.member, self.option, self.kind, self.length, self.range, self.doc]

    def initial(self, algorithm):
        if self.default is not None:
            return list(self.default) if isinstance(self.default, (list, tuple)) else self.default
        value = getattr(algorithm, "Get" + self.prop)()
        if self.kind == "bool":
            return int(bool(value))
        if isinstance(value, tuple):
            return list(value)
        return value

    def set(self, algorithm, value):
        if self.length == -1 and len(value) % self.multiple:
            raise ValueError("%d values given, a multiple of %d expected" % (len(value), self.multiple))
        if self.apply is not None:
            self.apply(algorithm, value)
        elif isinstance(value, list):
            getattr(algorithm, "Set" + self.prop)(*value)
        else:
            getattr(algorithm, "Set" + self.prop)(value)


class Choice(Option):
    """A string option naming one of an enumerated property's values (VMTK's '["a","b"]' ranges)."""

    def __init__(self, member, option, doc, choices, prop=None, default=None):
        self.choices = dict(choices)
        text = "[" + ",".join('"%s"' % name for name in self.choices) + "]"
        super().__init__(member, option, "str", doc, prop=prop, range=text, default=default)

    def initial(self, algorithm):
        if self.default is not None:
            return self.default
        value = getattr(algorithm, "Get" + self.prop)()
        return next(name for name, v in self.choices.items() if v == value)

    def set(self, algorithm, value):
        getattr(algorithm, "Set" + self.prop)(self.choices[value])


def groups(values, size):
    """[a, b, c, d, e, f], 3 -> [(a, b, c), (d, e, f)]"""
    return [tuple(values[i:i + size]) for i in range(0, len(values), size)]


def adder(remove, add, size=1):
    """apply for a list option: RemoveAll..., then Add... per group of `size` values."""
    def apply(algorithm, values):
        getattr(algorithm, remove)()
        for group in groups(values, size):
            getattr(algorithm, add)(*group)
    return apply


def main_rank():
    """Whether this process writes the pipe's files: under mpirun every rank runs the whole pipe
    and holds the same results (the bioimpedance solve gathers its fields and table to every
    rank), so rank 0 alone writes them; without MPI, always."""
    from pamtk.bioimpedance import mpi_rank_and_size
    return mpi_rank_and_size()[0] == 0


@contextlib.contextmanager
def readers_failing_loudly(script):
    """IORead / IOWrite make their readers and writers with ExitOnError on, so that a VMTK reader's
    PrintError exits with status 0 in the middle of the pipe: turned into this script's error."""
    try:
        yield
    except SystemExit as e:
        if e.code in (None, 0):
            script.PrintError("Error: %s: reading or writing a file of it failed (the message is above)."
                              % script.ScriptName)
        raise


def in_configure(algorithm, values):
    """apply of an option the script's Configure sets (it depends on other members)."""


def detached(data):
    """A shallow copy of a filter's output, so that the member outlives the filter."""
    copy = data.NewInstance()
    copy.ShallowCopy(data)
    return copy


class _Progress:
    """The filter's progress on the script's output stream in steps of 10%, as VMTK's
    'Progress: N%' lines (pypeScript.OutputProgress writes each step twice)."""

    def __init__(self, script):
        self.script, self.shown = script, -1

    def __call__(self, algorithm, event):
        step = int(10 * min(max(algorithm.GetProgress(), 0.0), 1.0))
        if step != self.shown and self.script.LogOn:
            self.shown = step
            self.script.OutputStream.write("\rProgress: %d%%" % (10 * step))
            self.script.OutputStream.flush()

    def close(self):
        if self.shown >= 0:
            self.script.OutputStream.write("\n")
            self.shown = -1


class Script(pypes.pypeScript):
    """What every pamtk script shares: ScriptName and ScriptDoc as class attributes (the base's
    __init__ blanks the instance's, so they are set again from the class), and a failure's exit
    status. pypeScript.Exit, which PrintError calls when ExitOnError is on (VMTK's vmtk<name>
    commands, and the readers and writers IORead and IOWrite make), is sys.exit(): status 0 for
    a failed pipe. pamtk's scripts exit with 1."""

    ScriptName = ""
    ScriptDoc = ""

    def __init__(self):
        pypes.pypeScript.__init__(self)
        self.SetScriptName(type(self).ScriptName)
        self.SetScriptDoc(type(self).ScriptDoc)

    def Exit(self):
        sys.exit(1)


class FilterScript(Script):
    """A pype script running one pamtk filter. Subclasses set ScriptName, ScriptDoc, Filter (the
    class name in pamtk), Inputs and Outputs (Data), Options (Option), and may override Configure
    (filter) for what a table cannot say. Errors (VTK's own message, naming the problem and its
    fix) go through PrintError: an exception in `vmtk` pipes, a non-zero exit of the commands."""

    Filter = ""
    Inputs = ()
    Options = ()
    Outputs = ()
    Passed = ()  # option members also given as output members (e.g. RadiusArrayName)

    def __init__(self):
        Script.__init__(self)
        probe = getattr(pamtk, self.Filter)()
        for data in self.Inputs + self.Outputs:
            setattr(self, data.member, None)
        for option in self.Options:
            setattr(self, option.member, option.initial(probe))
        self.SetInputMembers([d.entry() for d in self.Inputs] + [o.entry() for o in self.Options])
        passed = [o.entry() for o in self.Options if o.member in self.Passed]
        self.SetOutputMembers([d.entry() for d in self.Outputs] + passed)

    def IORead(self):
        with readers_failing_loudly(self):
            pypes.pypeScript.IORead(self)

    def IOWrite(self):
        if not main_rank():
            return
        with readers_failing_loudly(self):
            pypes.pypeScript.IOWrite(self)

    def Configure(self, algorithm):
        """Settings that depend on several members (e.g. the seed selector's ids or points)."""

    def Execute(self):
        for data in self.Inputs:
            if data.required and getattr(self, data.member) is None:
                self.PrintError("Error: %s: no input %s (give -%sfile FILE, or pipe it from an earlier script)."
                                % (self.ScriptName, data.member, data.option))
        for option in self.Options:
            if option.required and not getattr(self, option.member):
                self.PrintError("Error: %s: no %s (give -%s)." % (self.ScriptName, option.member, option.option))
        algorithm = getattr(pamtk, self.Filter)()
        for data in self.Inputs:
            value = getattr(self, data.member)
            if value is not None:
                algorithm.SetInputDataObject(data.port, value)
        for option in self.Options:
            value = getattr(self, option.member)
            if option.length == -1 and not isinstance(value, list):
                value = [value]
            try:
                option.set(algorithm, value)
            except (TypeError, ValueError, KeyError) as e:
                self.PrintError("Error: %s: option -%s: %s." % (self.ScriptName, option.option, e))
        self.Configure(algorithm)
        progress = _Progress(self)
        tag = algorithm.AddObserver(vtkCommand.ProgressEvent, progress)
        try:
            update(algorithm, self.ScriptName)
        except PipelineError as e:
            progress.close()
            self.PrintError("Error: %s." % e)
        finally:
            algorithm.RemoveObserver(tag)
            progress.close()
        for data in self.Outputs:
            setattr(self, data.member, detached(algorithm.GetOutputDataObject(data.port)))
        self.Finish(algorithm)

    def Finish(self, algorithm):
        """What a script adds after the update (e.g. a log line of results)."""
