"""Output paths: the one check every command makes before it writes a file.

:func:`check_output` is called by every command (``run -o``, ``excursion
--csv/--plot``, ``load-deflection``, ``plot -o``, ``plot-sweep -o``, the
scenario's ``output.path``) before any work, so that a bad name fails at once
and no output ever replaces

- an input of the same command (never, not even with ``--force``), or
- an existing file that is not of the output's kind (a YAML file, an MCAP
  file under a ``--csv``, a CSV under ``-o run.mcap``) unless ``force``.

:func:`write_atomically` writes a small output (a CSV, a JSON report) to a
unique temporary name beside it and renames it, so a full disk or an
interrupt never leaves half a file under the final name.
"""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path

from .errors import InputError

#: Output kinds: the file-name endings accepted for a new file and taken as "of this kind" for an existing one.
KINDS = {
    "mcap": (".mcap",),
    "csv": (".csv", ".txt"),
    "figure": (".png", ".pdf", ".svg"),
    "json": (".json",),
    "markdown": (".md",),
}
#: Endings of input files: never written over by an output of another kind without ``force``.
INPUT_ENDINGS = (".yaml", ".yml")
#: The first bytes of an MCAP file.
MCAP_MAGIC = b"\x89MCAP0\r\n"
#: Room left in a file name for the temporary suffix a writer adds (``.<pid>.<random>.partial``).
TEMP_SUFFIX_ROOM = len(".4194304.0123456789ab.partial")
_WORDS = {"mcap": "an MCAP file", "csv": "a CSV file", "figure": "a figure", "json": "a JSON file",
          "markdown": "a Markdown file"}


def check_output(path, *, kind: str, inputs=(), force: bool = False, option: str | None = None,
                 stdout_ok: bool = False, strict_suffix: bool | None = None, create_parent: bool = False):
    """Check an output path before any work; return it as a Path (or ``'-'``).

    Parameters
    ----------
    path : str or Path
        The output as given.
    kind : str
        A key of :data:`KINDS`.
    inputs : iterable of paths
        The command's input files: the output may never be one of them.
    force : bool
        Allow replacing an existing file that is not of the output's kind.
    option : str, optional
        The option that named the path, for messages (``--csv``).
    stdout_ok : bool
        Accept ``'-'`` (standard output); returned as the string ``'-'``.
    strict_suffix : bool, optional
        The name must end in one of the kind's endings (default: for every
        kind but CSV, whose name may end in anything but an input's or
        another kind's ending).
    create_parent : bool
        The folder may be missing (the caller creates it: ``run`` makes
        ``out/``); otherwise it must exist.

    Raises
    ------
    InputError
        ``-`` where standard output is not allowed; a wrong ending; a folder;
        a missing or unwritable folder; a name too long for the file system
        once a temporary suffix is added; one of ``inputs``; an existing file
        of another kind without ``force``.
    """
    if kind not in KINDS:
        raise ValueError(f"unknown output kind {kind!r}")
    text = os.fspath(path) if not isinstance(path, str) else path
    if text == "-":
        if stdout_ok:
            return "-"
        raise InputError(f"standard output ('-') cannot take {_WORDS[kind]}; give a file name", key=option)
    if not text:
        raise InputError(f"empty file name; expected {_WORDS[kind]} name", key=option)
    p = Path(text)

    def fail(reason):
        return InputError(reason, file=text, key=option)

    if not p.is_absolute():
        check_working_folder(fail)

    try:
        exists = p.exists() or p.is_symlink()
        is_dir = p.is_dir()
    except OSError as exc:
        raise fail(f"cannot look at this path: {exc.strerror or exc}") from None
    if is_dir:
        raise fail(f"is a folder; expected {_WORDS[kind]} name such as {Path(text) / ('out' + KINDS[kind][0])}")
    ending = p.suffix.lower()
    strict = kind != "csv" if strict_suffix is None else strict_suffix
    accepted = ", ".join(KINDS[kind])
    if strict and ending not in KINDS[kind]:
        got = f"has the extension {p.suffix!r}" if p.suffix else "has no extension"
        raise fail(f"{got}; expected {_WORDS[kind]} name ending in {accepted}")
    if not strict and (ending in INPUT_ENDINGS or any(ending in e for k, e in KINDS.items() if k != kind)):
        raise fail(f"has the extension {p.suffix!r}, that of another kind of file; expected {_WORDS[kind]} name "
                   f"ending in {accepted}")
    if "\0" in text:
        raise fail("holds a NUL character; expected a file name")
    for given in inputs:
        if given is not None and _same_file(p, Path(given)):
            raise fail(f"is an input of this command ({given}); an output never replaces an input: give "
                       "another name")
    parent = p.parent
    if not create_parent and not parent.exists():
        raise fail(f"the folder {str(parent)!r} does not exist; expected a path in an existing folder")
    for up in (parent, *parent.parents):
        if up.exists():
            if not up.is_dir():
                raise fail(f"{str(up)!r} is a file, not a folder; expected a path in a folder")
            if not os.access(up, os.W_OK | os.X_OK):
                raise fail(f"the folder {str(up)!r} is not writable (read-only or not yours); give a path in a "
                           "folder you can write")
            break
    _check_name_length(p, fail)
    if exists and not force and not is_of_kind(p, kind):
        raise fail(f"exists and is not {_WORDS[kind]} ({_looks_like(p)}); give another name, or --force to "
                   "replace it")
    return p


CWD_GONE = ("the current folder no longer exists (it was deleted or moved); cd to a folder that exists and run "
            "again")


def check_working_folder(fail=None) -> None:
    """InputError when the working folder has been deleted (relative paths cannot resolve)."""
    try:
        os.getcwd()
    except FileNotFoundError:
        raise (fail(CWD_GONE) if fail else InputError(CWD_GONE)) from None


def ensure_parent(path, option=None) -> None:
    """Create the folder of an output path (``out/`` by default for runs); an OSError becomes an InputError."""
    parent = Path(path).parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the folder {str(parent)!r}: {exc.strerror or exc}", file=str(path),
                         key=option) from None


def is_of_kind(path: Path, kind: str) -> bool:
    """True when an existing file is of the output kind (its ending, and for MCAP its first bytes)."""
    if path.suffix.lower() not in KINDS[kind]:
        return False
    if kind == "mcap":
        try:
            with open(path, "rb") as f:
                head = f.read(len(MCAP_MAGIC))
        except OSError:
            return False
        return head in (b"", MCAP_MAGIC) or MCAP_MAGIC.startswith(head)
    return True


def _looks_like(path: Path) -> str:
    ending = path.suffix.lower()
    if ending in INPUT_ENDINGS:
        return "a YAML input file"
    for kind, endings in KINDS.items():
        if ending in endings:
            return f"its ending says {_WORDS[kind]}" if kind != "mcap" else "it does not start as an MCAP file does"
    return f"a file ending in {path.suffix!r}" if path.suffix else "a file with no ending"


def _same_file(a: Path, b: Path) -> bool:
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
        return os.path.abspath(a) == os.path.abspath(b)
    except OSError:
        return False


def _check_name_length(p: Path, fail) -> None:
    folder = p.parent if str(p.parent) else Path(".")
    try:
        limit = os.pathconf(folder if folder.exists() else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        limit = 255
    size = len(os.fsencode(p.name))
    if size + TEMP_SUFFIX_ROOM > limit:
        raise fail(f"the file name is {size} bytes; with the temporary suffix taxi-sim writes first "
                   f"({TEMP_SUFFIX_ROOM} bytes) it would pass the file system's {limit}; expected a name of at most "
                   f"{limit - TEMP_SUFFIX_ROOM} bytes")


def temporary_name(path: Path, suffix: str = ".partial") -> Path:
    """A unique name beside ``path``: ``<name>.<pid>.<random>.partial``."""
    return path.with_name(f"{path.name}.{os.getpid()}.{secrets.token_hex(6)}{suffix}")


@contextlib.contextmanager
def write_atomically(path, mode: str = "w"):
    """Open a unique temporary file beside ``path``; rename it to ``path`` when the block ends without error.

    On an error (a full disk, an interrupt) the temporary file is removed and
    ``path`` is left as it was.
    """
    path = Path(path)
    tmp = temporary_name(path, ".tmp")
    try:
        f = open(tmp, "w", encoding="utf-8", newline="") if mode == "w" else open(tmp, "wb")
        try:
            with f:
                yield f
            os.replace(tmp, path)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise
    except OSError as exc:  # name the file the user asked for, and say nothing was left
        raise OSError(exc.errno, f"{exc.strerror or exc} (nothing was written; {path} is as it was)",
                      str(path)) from None
