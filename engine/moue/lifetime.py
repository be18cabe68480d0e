"""What a moue process leaves behind when it is killed: nothing that lives on (issue 29, RES9).

- Child processes (batch workers, the espeak-ng worker) ask the kernel for SIGTERM when their parent
  dies (``die_with_parent``), so `kill -9` of moue leaves no orphan running on.
- Temporary folders are named after their process (``moue-<pid>-...`` in the temp folder); each new one
  first removes those of processes that no longer run (``temp_dir``), as staged outputs are swept
  (moue.io.atomic.sweep): a killed `render --wav` leaves its audio until the next run, not forever.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

_NAME = re.compile(r"moue-(\d+)-")


def die_with_parent(parent: int) -> None:
    """SIGTERM to this process when its parent dies (Linux prctl PR_SET_PDEATHSIG); exit at once when the
    parent ``parent`` already died before the call."""
    import ctypes
    import signal
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM, 0, 0, 0)             # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        return                                            # not Linux: nothing more to do here
    if os.getppid() != parent:
        os._exit(143)


def isolate_network() -> None:
    """Move this (single-threaded) process into new user and network namespaces, its own uid and gid
    mapped to themselves, with the loopback up and no other interface: whatever it and its children
    listen on is reachable from this machine's other processes not at all, and from no other host.
    OSError when the kernel refuses (user namespaces disabled, a seccomp filter)."""
    import ctypes
    import fcntl
    import socket
    import struct
    libc = ctypes.CDLL(None, use_errno=True)
    uid, gid = os.geteuid(), os.getegid()
    if libc.unshare(0x10000000 | 0x40000000) != 0:             # CLONE_NEWUSER | CLONE_NEWNET
        err = ctypes.get_errno()
        raise OSError(err, os.strerror(err))
    for name, text in (("setgroups", "deny"), ("uid_map", f"{uid} {uid} 1"), ("gid_map", f"{gid} {gid} 1")):
        with open(f"/proc/self/{name}", "w") as fh:
            fh.write(text)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:  # the loopback starts down in a new namespace
        ifr = struct.pack("16sH14x", b"lo", 0)
        flags = struct.unpack("16sH14x", fcntl.ioctl(s, 0x8913, ifr))[1]          # SIOCGIFFLAGS
        fcntl.ioctl(s, 0x8914, struct.pack("16sH14x", b"lo", flags | 0x1))      # SIOCSIFFLAGS, IFF_UP


def alive(pid: int) -> bool:
    """Whether a process runs (one of another user counts as running)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True          # exists, owned by someone else
    return True


def sweep_temp() -> None:
    """Remove the temporary folders of moue processes that no longer run (only this user's)."""
    base = Path(tempfile.gettempdir())
    try:
        entries = list(os.scandir(base))
    except OSError:
        return
    me = os.geteuid()
    for e in entries:
        m = _NAME.match(e.name)
        if not m or int(m.group(1)) == os.getpid():
            continue
        try:
            st = e.stat(follow_symlinks=False)
        except OSError:
            continue
        if e.is_dir(follow_symlinks=False) and st.st_uid == me and not alive(int(m.group(1))):
            shutil.rmtree(e.path, ignore_errors=True)


@contextmanager
def temp_dir(what: str = "tmp"):
    """A temporary folder ``moue-<pid>-<what>-...``, removed on exit; the leftovers of dead runs first."""
    sweep_temp()
    with tempfile.TemporaryDirectory(prefix=f"moue-{os.getpid()}-{what}-") as d:
        yield d
