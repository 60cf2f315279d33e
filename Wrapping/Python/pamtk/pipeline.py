"""Running pamtk's (and VTK's) algorithms from Python with errors as exceptions.

VTK reports a failed RequestData by an ErrorEvent on the algorithm that failed (printed to the
terminal when no one observes it) and a 0 from Update. `update` observes the algorithm and every
algorithm upstream of it, so that the exception carries VTK's own message, naming the problem and
its fix::

    from pamtk.pipeline import update, PipelineError
    try:
        update(solver, "the bioimpedance solve")
    except PipelineError as e:
        print(e)  # the bioimpedance solve failed: vtkBioimpedanceSolver: The mesh has 1 electrode(s) ...
"""
import re
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand


_progress = {"on": False, "stream": None}


def show_progress(on=True, stream=None):
    """Turns the progress bar of `update` on or off (the command line turns it on). The bar is
    drawn on `stream` (default: standard error, and only when it is a terminal)."""
    _progress["on"], _progress["stream"] = on, stream


class ProgressBar:
    """A one-line text bar fed by VTK's ProgressEvent of the algorithms of a pipeline."""

    def __init__(self, what, stream, width=30):
        self.what, self.stream, self.width = what, stream, width
        self.shown, self.length = None, 0

    def __call__(self, obj, event):
        if obj.IsA("vtkTrivialProducer"):  # data handed in: no work to show
            return
        fraction = min(max(obj.GetProgress(), 0.0), 1.0)
        percent = int(100 * fraction)
        if (percent, obj.GetClassName()) == self.shown:
            return
        self.shown = (percent, obj.GetClassName())
        filled = int(self.width * fraction)
        line = "%s [%s%s] %3d%% %s" % (self.what, "#" * filled, " " * (self.width - filled), percent, obj.GetClassName())
        self.stream.write("\r" + line + " " * max(0, self.length - len(line)))
        self.length = len(line)
        self.stream.flush()

    def close(self):
        if self.shown is not None:
            self.stream.write("\n")
            self.stream.flush()


def _bar_stream():
    """Where the bar goes: the given stream, else a terminal's standard error; None when off."""
    if not _progress["on"]:
        return None
    if _progress["stream"] is not None:
        return _progress["stream"]
    return sys.stderr if sys.stderr.isatty() else None


class PipelineError(RuntimeError):
    """A VTK algorithm failed; `messages` holds VTK's error texts in the order reported. The
    exception's text is the first algorithm's own message (the executive's "returned failure for
    request" that follows it says nothing more), else the executive's."""

    def __init__(self, what, messages, from_algorithms=()):
        self.messages = list(messages)
        own = [m for m, algorithm in zip(self.messages, from_algorithms) if algorithm]
        reason = (own[0] if own else self.messages[0]) if self.messages else "the filter failed without a message"
        super().__init__("%s failed: %s" % (what, reason))


def _upstream(algorithm):
    """The algorithm and every algorithm its inputs come from (each once)."""
    seen, stack = [], [algorithm]
    while stack:
        a = stack.pop()
        if any(a is s for s in seen):
            continue
        seen.append(a)
        for port in range(a.GetNumberOfInputPorts()):
            for i in range(a.GetNumberOfInputConnections(port)):
                source = a.GetInputAlgorithm(port, i)
                if source is not None:
                    stack.append(source)
    return seen


def _message(obj, text):
    """VTK's error text without its 'ERROR: In file, line N' header and the object's address:
    'vtkBioimpedanceSolver: The mesh has ...'."""
    text = text.strip()
    lines = text.splitlines()
    body = " ".join(line.strip() for line in lines[1:] if line.strip()) if len(lines) > 1 else text
    return re.sub(r"^(\w+) \(0x[0-9a-fA-F]+\): ", r"\1: ", body or text)


def update(algorithm, what=None, port=None):
    """Updates `algorithm` (its output `port`, or all); raises PipelineError carrying VTK's error
    message (from it or from an algorithm upstream) when the update fails. Returns the
    algorithm's output data object (of `port`, default 0)."""
    what = what or algorithm.GetClassName()
    messages, from_algorithms = [], []

    @calldata_type(VTK_STRING)
    def keep(obj, event, text):
        messages.append(_message(obj, text))
        from_algorithms.append(obj.IsA("vtkAlgorithm"))
    # The algorithms and their executives (which report missing inputs and failed requests).
    algorithms = _upstream(algorithm)
    observed = [o for a in algorithms for o in (a, a.GetExecutive())]
    tags = [(o, o.AddObserver(vtkCommand.ErrorEvent, keep)) for o in observed]
    stream = _bar_stream()
    bar = ProgressBar(what, stream) if stream is not None else None
    if bar is not None:
        tags += [(a, a.AddObserver(vtkCommand.ProgressEvent, bar)) for a in algorithms]
    try:
        ok = algorithm.GetExecutive().Update() if port is None else algorithm.GetExecutive().Update(port)
    finally:
        for o, tag in tags:
            o.RemoveObserver(tag)
        if bar is not None:
            bar.close()
    if not ok or messages:
        raise PipelineError(what, messages, from_algorithms)
    return algorithm.GetOutputDataObject(port or 0)
