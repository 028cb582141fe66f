"""Error types shared by loaders, the core and the command line."""

from __future__ import annotations

import reprlib

_SHORT = reprlib.Repr()
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxlevel = 60, 60, 3
_SHORT.maxlist = _SHORT.maxdict = _SHORT.maxtuple = _SHORT.maxset = 6


def short(value) -> str:
    """A repr for a message: at most about 60 characters per item, looking at a bounded part of ``value``.

    Never walks a whole structure (an alias graph, a 9 KB CSV read as text).
    """
    text = _SHORT.repr(value)
    return text if len(text) <= 120 else text[:116] + " ..."


def one_line(text: str) -> str:
    """``text`` with line breaks and other control characters written as escapes: always one line."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)


class TaxiSimError(Exception):
    """Base class of every error taxi-sim raises on purpose."""


class InputError(TaxiSimError):
    """Bad user input: a file, a key or a command-line option.

    The message names where (file, key, YAML line) and why, and the
    accepted form where there is one, in a single line.

    Parameters
    ----------
    reason : str
        What is wrong, and what is accepted.
    file : str, optional
        Path of the input file.
    key : str, optional
        Dotted key path inside the file (``struts.nose.stroke``) or a
        command-line option (``--axle-height``).
    line : int, optional
        1-based line in the file.
    """

    def __init__(self, reason: str, file: str | None = None, key: str | None = None,
                 line: int | None = None):
        self.reason = reason
        self.file = None if file is None else str(file)
        self.key = key
        self.line = line
        super().__init__(self.format())

    def format(self) -> str:
        where = []
        if self.file:
            where.append(self.file if self.line is None else f"{self.file}:{self.line}")
        if self.key:
            key = str(self.key)
            where.append(key if len(key) <= 100 else key[:96] + " ...")
        head = ": ".join(where)
        return one_line(f"{head}: {self.reason}" if head else self.reason)


class SimulationError(TaxiSimError):
    """A run that started but could not go on (non-finite state, a fault).

    Parameters
    ----------
    reason : str
        What happened.
    time : float, optional
        Simulated time [s] at which it happened.
    component : str, optional
        The strut, wheel or part concerned.
    """

    def __init__(self, reason: str, time: float | None = None, component: str | None = None):
        self.reason = reason
        self.time = time
        self.component = component
        parts = []
        if time is not None:
            parts.append(f"t = {time:.6f} s")
        if component:
            parts.append(component)
        head = ", ".join(parts)
        super().__init__(f"{head}: {reason}" if head else reason)
