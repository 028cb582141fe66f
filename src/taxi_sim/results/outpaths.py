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

No output is ever written through a link (a planted symbolic link or a hard
link to another file), and none replaces a file the command reads:

- :func:`create_new` is the one way a file is created: ``O_CREAT | O_EXCL |
  O_NOFOLLOW`` on a unique name (:func:`temporary_name`), so it never opens an
  existing file, a symbolic link or its target;
- :func:`replace_into_place` renames the finished temporary file onto the
  final name (a rename replaces a link itself, never its target), after
  checking that the final name is not one of the inputs;
- :func:`note_input` records the device and inode of every file a command
  reads (:mod:`taxi_sim.inputs.fileio` and the MCAP reader call it), so an input is
  recognised by any path that reaches it: a symbolic link, a hard link, a
  folder link, ``..`` (recorded while :func:`command_inputs` is open: a command).
"""

from __future__ import annotations

import contextlib
import errno
import os
from pathlib import Path

from ..errors import InputError

#: Flags of every file taxi-sim creates: a new file only, never through a symbolic link.
NEW_FILE_FLAGS = (os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
                  | getattr(os, "O_BINARY", 0))
#: (st_dev, st_ino) -> the path of every file read by the command so far (see :func:`note_input`);
#: the key None is True while a command records.
_INPUTS: dict = {}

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
        is_link = p.is_symlink()
        exists = p.exists() or is_link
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
    known = input_named(p)
    if known is not None:
        raise fail(f"is an input of this command ({known}); an output never replaces an input: give "
                   "another name")
    if is_link and not is_dir:
        raise fail(_link_reason(p, kind))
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
        raise InputError(_folder_reason(parent, exc), file=str(path), key=option) from None


def _folder_reason(parent: Path, exc: OSError) -> str:
    """Why a folder cannot be made, in words (a link loop, a dangling link, a file in the way)."""
    for up in (parent, *parent.parents):
        if up.is_symlink() and not up.exists():
            try:
                target = os.readlink(up)
            except OSError:
                target = "?"
            try:
                os.stat(up)
            except OSError as err:
                if err.errno == errno.ELOOP:
                    return (f"cannot create the folder {str(parent)!r}: {str(up)!r} is a symbolic link that "
                            "loops (it leads back to itself); expected a path in a folder that exists or can be made")
            return (f"cannot create the folder {str(parent)!r}: {str(up)!r} is a symbolic link to {target!r}, "
                    "which does not exist; expected a path in a folder that exists or can be made")
        if up.exists() and not up.is_dir():
            return f"cannot create the folder {str(parent)!r}: {str(up)!r} is a file, not a folder"
    return f"cannot create the folder {str(parent)!r}: {exc.strerror or exc}"


def _link_reason(p: Path, kind: str) -> str:
    try:
        target = os.readlink(p)
    except OSError:
        target = "?"
    state = "" if p.exists() else ", which does not exist"
    return (f"is a symbolic link (to {target!r}{state}); taxi-sim never writes through a link: remove the link or "
            f"give another {_WORDS[kind].split(' ', 1)[1]} name")


# ---------------------------------------------------------------------------- inputs
def note_input(path, st=None) -> None:
    """Record a file the command reads (its device and inode; ``st`` from ``os.fstat`` of the open file).

    Recorded only while a command runs (:func:`command_inputs`); the library
    used on its own records nothing (its callers name their inputs).
    """
    if _INPUTS.get(None) is not True:
        return
    try:
        st = os.stat(path) if st is None else st
    except OSError:
        return
    _INPUTS[(st.st_dev, st.st_ino)] = os.path.abspath(os.fspath(path))


@contextlib.contextmanager
def command_inputs():
    """While a command runs: every file read is recorded as an input no output may replace."""
    _INPUTS.clear()
    _INPUTS[None] = True
    try:
        yield
    finally:
        _INPUTS.clear()


def input_named(path):
    """The input (as recorded by :func:`note_input`) that ``path`` reaches by any way, or None.

    ``path`` is looked at both as a name (``lstat``: a hard link is the same
    inode) and through its links (``stat``).  An input recorded earlier counts
    only while its own path still leads to it (an inode freed and reused by a
    new file is not an input).
    """
    ids = set()
    for look in (os.lstat, os.stat):
        try:
            st = look(path)
        except (OSError, ValueError):
            continue
        ids.add((st.st_dev, st.st_ino))
    for key in ids:
        known = _INPUTS.get(key) if key is not None else None
        if known is None:
            continue
        try:
            st = os.stat(known)
        except OSError:
            continue
        if (st.st_dev, st.st_ino) == key:
            return known
    return None


def check_not_input(path, option=None) -> None:
    """InputError when ``path`` is (by any path) a file this command reads."""
    known = input_named(path)
    if known is not None:
        raise InputError(f"is an input of this command ({known}); an output never replaces an input: give "
                         "another name", file=os.fspath(path), key=option)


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
    import secrets  # here: a command that writes nothing (check) does not load it

    return path.with_name(f"{path.name}.{os.getpid()}.{secrets.token_hex(6)}{suffix}")


def create_new(path, mode: int = 0o666) -> int:
    """Create ``path`` as a new file (never an existing one, never through a link); its descriptor.

    Raises
    ------
    FileExistsError
        Something (a file, a link, a dangling link) has that name.
    OSError
        The folder does not take it.
    """
    return os.open(path, NEW_FILE_FLAGS, mode)


def open_new(path, binary: bool = True):
    """:func:`create_new` as a Python file object (``'wb'``, or text UTF-8 with ``binary=False``)."""
    fd = create_new(path)
    try:
        return os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", encoding="utf-8", newline="")
    except BaseException:
        os.close(fd)
        raise


def replace_into_place(tmp, path, option=None) -> None:
    """Rename the finished ``tmp`` onto ``path``, unless ``path`` is an input (InputError; ``tmp`` kept).

    A rename replaces the name ``path`` itself: a link there is replaced, its
    target never touched.
    """
    check_not_input(path, option)
    os.replace(tmp, path)


@contextlib.contextmanager
def write_atomically(path, mode: str = "w"):
    """Open a unique new temporary file beside ``path``; rename it onto ``path`` when the block ends.

    On an error (a full disk, an interrupt, ``path`` turned out to be an input)
    the temporary file is removed and ``path`` is left as it was.
    """
    from .. import interrupts

    path = Path(path)
    tmp = temporary_name(path, ".tmp")
    key = ("write_atomically", str(tmp))
    try:
        f = open_new(tmp, binary=mode != "w")
        interrupts.on_leave(key, lambda: os.unlink(tmp))  # a signal that leaves at once removes it too
        try:
            with f:
                yield f
            replace_into_place(tmp, path)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise
        finally:
            interrupts.on_leave(key, None)
    except OSError as exc:  # name the file the user asked for, and say nothing was left
        raise OSError(exc.errno, f"{exc.strerror or exc} (nothing was written; {path} is as it was)",
                      str(path)) from None


def save_figure(fig, path, **kwargs) -> None:
    """``fig.savefig`` through :func:`write_atomically` (the format from the file's ending)."""
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".") or "png"
    with write_atomically(path, "wb") as f:
        fig.savefig(f, format=fmt, **kwargs)


def write_text(path, text: str) -> None:
    """A small text output (JSON, Markdown, CSV) written through :func:`write_atomically`."""
    with write_atomically(path) as f:
        f.write(text)
