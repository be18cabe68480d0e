"""Outputs that lose nothing (docs/errors.md, "Outputs").

Every file moue writes goes through an :class:`Outputs` transaction:

1. ``add(path)`` checks a destination *before* any work is done: its folder exists and is writable, it
   is not a folder, not an input of the same run, not another output of the run. An existing path that
   is not a regular file is never replaced: a character device or a FIFO is written through (like
   stdout), any other kind is refused; a symlink is followed, so its target is written and the link kept.
2. ``put(path, data)`` stages the bytes in a hidden temporary file beside the destination
   (``.NAME.XXXX.moue<PID>.tmp``). A full disk or a file-size limit fails here, with nothing replaced.
3. ``commit()`` runs only once every output is staged: write-through destinations are written, then
   each temporary file is renamed over its destination. An exception before that removes every staged
   file, so a run with several outputs commits them all or none.

Temporary files of a killed run (SIGKILL) are swept by the next write into the same folder: a file of
moue's naming whose process no longer runs. SIGTERM and SIGHUP raise in the CLI, so the same clean-up
as for any error runs.
"""

from __future__ import annotations

import os
import re
import stat
import sys
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Optional, Union

from moue.errors import NOWHERE, MoueError, Problem

Data = Union[str, bytes, Iterable[Union[str, bytes]]]
STDOUT = "-"
_STALE = re.compile(r"^\..+\.[A-Za-z0-9_]+\.moue(\d+)\.tmp$")
_LIVE: set[str] = set()          # staged files of this process (removed on abort and at exit)


def _fail(path: str, message: str) -> MoueError:
    """A refused output: the file the user named, without a position (it is not read)."""
    from moue.errors import NOWHERE
    return MoueError(Problem(path, NOWHERE, 0, "IN001", message), exit_code=2)


def _blocks(data: Data):
    return [data] if isinstance(data, (str, bytes)) else data


def _write_blocks(fh, data: Data) -> None:
    for b in _blocks(data):
        fh.write(b.encode("utf-8") if isinstance(b, str) else b)


from moue.lifetime import alive as _alive  # noqa: E402  (one liveness test for staged files and temp folders)


def sweep(folder: Path) -> list[str]:
    """Remove the temporary files of moue runs that no longer exist, in ``folder``. Returns their names."""
    removed = []
    try:
        names = os.listdir(folder)
    except OSError:
        return removed
    for name in names:
        m = _STALE.match(name)
        if m is None or int(m.group(1)) == os.getpid() or _alive(int(m.group(1))):
            continue
        try:
            os.unlink(os.path.join(folder, name))
            removed.append(name)
        except OSError:
            pass
    return removed


def remove_staged() -> None:
    """Remove every staged file of this process (abort, SIGTERM, exit)."""
    for tmp in list(_LIVE):
        try:
            os.unlink(tmp)
        except OSError:
            pass
        _LIVE.discard(tmp)


def _same(a: os.stat_result, b: os.stat_result) -> bool:
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


# Every file this process read (the document, the timing file, the style, the KB's files, stdin when it
# is a file): each is an input of every output check, so no run overwrites what it read, whatever
# reader read it (issue 29, DL3). Keyed by (device, inode): another name of the same file is caught too.
_READ: dict[tuple[int, int], str] = {}


_WRITTEN: list[str] = []            # files committed by this run (for the message of a failed stdout)


def begin_run() -> None:
    """A new run (a command, an API call) of this process: it has read and written nothing yet."""
    _READ.clear()
    _WRITTEN.clear()


def take_reads() -> dict:
    """The files this run read, handed over (an API call keeps them for its own later writes); the
    registry is then empty, so they protect nothing of another run."""
    out = dict(_READ)
    _READ.clear()
    return out


def give_reads(reads: dict) -> None:
    """Make ``reads`` (from take_reads) the files of the run that writes now."""
    _READ.clear()
    _READ.update(reads)


def written() -> list[str]:
    """The files this run committed, as the user named them."""
    return list(_WRITTEN)


def note_read(source, name: str) -> None:
    """Record ``source`` (a path, or an open file descriptor such as 0 for stdin) as read by this run."""
    try:
        st = os.fstat(source) if isinstance(source, int) else os.stat(source)
    except (OSError, ValueError, TypeError):
        return
    if stat.S_ISREG(st.st_mode):
        _READ.setdefault((st.st_dev, st.st_ino), name)


@dataclass
class _Target:
    shown: str                    # the path as the user wrote it (messages)
    path: Optional[Path]          # the file to write (a symlink resolved); None for stdout
    through: bool                 # write into the existing file (stdout, a device, a FIFO)
    data: Optional[Data] = None
    tmp: Optional[str] = None
    made_dirs: list = field(default_factory=list)


_UPDATING = [False]


@contextmanager
def kb_update():
    """Within: a KB tool's run, whose outputs may be the KB files it read (moue kb ..., init, schemas)."""
    _UPDATING[0] = True
    try:
        yield
    finally:
        _UPDATING[0] = False


def _refuse_read(shown: str, st: os.stat_result) -> None:
    if _UPDATING[0]:
        return
    name = _READ.get((st.st_dev, st.st_ino))
    if name is not None:
        raise _fail(shown, f"is also a file this run read ({name}); write to another file")


class Outputs:
    """A set of outputs committed together. Use as a context manager: leaving it by an exception
    removes what was staged; leaving it normally commits."""

    def __init__(self, inputs: Iterable[Optional[Path]] = ()):
        self._inputs: list[tuple[str, os.stat_result]] = []
        for p in inputs:
            if p is None or str(p) == STDOUT:
                continue
            try:
                self._inputs.append((str(p), os.stat(p)))
            except OSError:
                pass
        self._targets: dict[str, _Target] = {}
        self._order: list[str] = []
        self._swept: set[Path] = set()

    # -- 1. check ---------------------------------------------------------------------------------
    def add(self, out: Optional[Path], mkdir: bool = False) -> str:
        """Check a destination now; returns its key for :meth:`put`. ``mkdir``: create missing folders
        (at staging time; removed again if the transaction aborts)."""
        shown = STDOUT if out is None or str(out) == STDOUT else str(out)
        if shown == STDOUT:
            self._targets.setdefault(STDOUT, _Target(STDOUT, None, True))
            if STDOUT not in self._order:
                self._order.append(STDOUT)
            return STDOUT
        p = Path(out)
        real = Path(os.path.realpath(p))           # a symlink is followed, never replaced
        from moue.kb.load.workspace import inside_installed
        if inside_installed(real):
            raise _fail(shown, "is inside the knowledge base installed with moue, which is read-only: make an "
                        "editable copy with `moue init DIR` and run the command there")
        try:
            st = os.stat(real)
        except FileNotFoundError:
            st = None
        except OSError as exc:
            raise _fail(shown, f"cannot write: {exc.strerror}") from None
        through = False
        if st is not None:
            if stat.S_ISDIR(st.st_mode):
                raise _fail(shown, "cannot write: is a folder; give a file name")
            if stat.S_ISCHR(st.st_mode) or stat.S_ISFIFO(st.st_mode):
                through = True
            elif not stat.S_ISREG(st.st_mode):
                raise _fail(shown, "cannot write: exists and is not a regular file (left as it is)")
            for name, ist in self._inputs:
                if _same(st, ist) and not through:
                    raise _fail(shown, f"is also an input of this run ({name}); write to another file")
            if not through:
                _refuse_read(shown, st)
        for key in self._order:                    # the same path, or the same file under another name
            t = self._targets[key]
            if t.path is not None and (t.path == real or (st is not None and t.path.exists()
                                                          and _same(st, os.stat(t.path)))):
                raise _fail(shown, f"is also the output {t.shown}; give each output its own file")
        folder = real.parent
        if not through:
            if not folder.exists() and not mkdir:
                raise _fail(shown, f"cannot write: the folder '{_rel(folder, p)}' does not exist")
            if folder.exists() and not folder.is_dir():
                raise _fail(shown, f"cannot write: '{_rel(folder, p)}' is not a folder")
            if folder.exists() and not os.access(folder, os.W_OK | os.X_OK):
                raise _fail(shown, f"cannot write: the folder '{_rel(folder, p)}' is not writable")
            if st is not None and not os.access(real, os.W_OK):
                raise _fail(shown, "cannot write: the file is read-only (left as it is)")
        key = str(real)
        self._targets[key] = _Target(shown, real, through)
        self._order.append(key)
        return key

    # -- 2. stage ---------------------------------------------------------------------------------
    def put(self, key: str, data: Data) -> None:
        t = self._targets[key]
        if t.through:
            t.data = data
            return
        assert t.path is not None
        folder = t.path.parent
        if not folder.exists():
            t.made_dirs = _makedirs(folder, t.shown)
        if folder not in self._swept:
            sweep(folder)
            self._swept.add(folder)
        try:
            fd, tmp = tempfile.mkstemp(prefix=f".{t.path.name}.", suffix=f".moue{os.getpid()}.tmp", dir=folder)
        except OSError as exc:
            raise _fail(t.shown, f"cannot write: {exc.strerror}") from None
        _LIVE.add(tmp)
        t.tmp = tmp
        try:
            with os.fdopen(fd, "wb") as fh:
                _write_blocks(fh, data)
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)      # mkstemp makes 0600; outputs get the usual permissions
        except OSError as exc:
            raise _fail(t.shown, f"cannot write: {exc.strerror or exc}") from None

    def put_file(self, key: str, write) -> None:
        """Stage an output that a tool writes itself: ``write(path)`` fills the staged file."""
        t = self._targets[key]
        if t.through:
            from moue.lifetime import temp_dir
            with temp_dir("output") as d:
                tmp = Path(d) / "out"
                write(tmp)
                t.data = tmp.read_bytes()
            return
        self.put(key, b"")
        write(Path(t.tmp))

    # -- 3. commit --------------------------------------------------------------------------------
    def commit(self) -> None:
        for key in self._order:            # the run has read everything now: nothing it read is replaced
            t = self._targets[key]
            if not t.through and t.path is not None:
                try:
                    st = os.stat(t.path)
                except OSError:
                    continue
                _refuse_read(t.shown, st)
        for key in self._order:
            t = self._targets[key]
            if t.through and t.data is not None:
                _write_through(t)
        for key in self._order:
            t = self._targets[key]
            if t.tmp is not None:
                try:
                    os.replace(t.tmp, t.path)
                except OSError as exc:
                    raise _fail(t.shown, f"cannot write: {exc.strerror}") from None
                _WRITTEN.append(t.shown)
                _LIVE.discard(t.tmp)
                t.tmp = None

    def abort(self) -> None:
        """Remove every staged file, then the folders staging created (latest first)."""
        made = []
        for key in self._order:
            t = self._targets[key]
            if t.tmp is not None:
                try:
                    os.unlink(t.tmp)
                except OSError:
                    pass
                _LIVE.discard(t.tmp)
                t.tmp = None
            made += t.made_dirs
        for d in reversed(made):
            try:
                os.rmdir(d)
            except OSError:
                pass

    def __enter__(self) -> "Outputs":
        return self

    def __exit__(self, kind, exc, tb) -> bool:
        if kind is None:
            try:
                self.commit()
            except BaseException:
                self.abort()
                raise
        else:
            self.abort()
        return False


def _rel(folder: Path, given: Path) -> str:
    """The missing folder as the user wrote it, when the path was not a symlink."""
    return str(given.parent) if os.path.realpath(given.parent) == str(folder) else str(folder)


def _makedirs(folder: Path, shown: str) -> list[str]:
    made = []
    todo = []
    d = folder
    while not d.exists():
        todo.append(d)
        d = d.parent
    for d in reversed(todo):
        try:
            os.mkdir(d)
        except FileExistsError:
            continue
        except OSError as exc:
            for m in reversed(made):
                try:
                    os.rmdir(m)
                except OSError:
                    pass
            raise _fail(shown, f"cannot create the folder '{d}': {exc.strerror}") from None
        made.append(str(d))
    return made


def _write_through(t: _Target) -> None:
    try:
        if t.path is None:
            out = sys.stdout.buffer
            _write_blocks(out, t.data)
            out.flush()
        else:
            with open(t.path, "wb", buffering=0) as fh:
                _write_blocks(fh, t.data)
    except BrokenPipeError:
        raise
    except OSError as exc:
        raise _fail("<stdout>" if t.path is None else t.shown, f"cannot write: {exc.strerror or exc}") from None


def write_output(out: Optional[Path], data: Data, inputs: Iterable[Optional[Path]] = ()) -> None:
    """Write one output (or stdout when out is None or '-') through a transaction of its own.
    ``data`` may be an iterable of blocks (a long .fap never sits in memory whole)."""
    with Outputs(inputs) as o:
        o.put(o.add(out), data)


def write_all(plan: dict[Path, Data]) -> list[Path]:
    """Write several files (missing folders created) together: all of them or, on any failure, none."""
    with Outputs() as o:
        for path, data in plan.items():
            o.put(o.add(path, mkdir=True), data)
    return list(plan)


def refuse_existing(root: Path, paths: Iterable[Path], what: str, advice: str) -> None:
    """The one message of the multi-file writers (kb new, init) when some of their files exist already."""
    existing = [p for p in paths if p.exists() or p.is_symlink()]
    if existing:
        shown = ", ".join(str(p.relative_to(root)) for p in existing[:3])
        more = f" and {len(existing) - 3} more" if len(existing) > 3 else ""
        raise MoueError(Problem(str(root), NOWHERE, 0, "IN001", f"{len(existing)} file(s) {what}exist already "
                                f"({shown}{more}); nothing written: {advice}, or --force to replace them"),
                        exit_code=2)
