"""Atomic output: write to a temporary file beside the target, then rename. A failure leaves no file."""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path
from typing import Iterable, Optional, Union

from moue.errors import MoueError, Problem


def write_output(out: Optional[Path], data: Union[str, bytes, Iterable[bytes]]) -> None:
    """Write to ``out`` atomically, or to stdout when out is None or '-'. ``data`` may be an iterable
    of byte blocks (written one by one: a long .fap never sits in memory whole)."""
    blocks = [data] if isinstance(data, (str, bytes)) else data
    if out is None or str(out) == "-":
        for b in blocks:
            if isinstance(b, bytes):
                sys.stdout.buffer.write(b)
            else:
                sys.stdout.write(b)
        return
    out = Path(out)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent or ".")
    except OSError as exc:
        raise MoueError(Problem(str(out), 1, 1, "IN001", f"cannot write: {exc.strerror}"), exit_code=2) from None
    try:
        with os.fdopen(fd, "wb") as fh:
            for b in blocks:
                fh.write(b.encode("utf-8") if isinstance(b, str) else b)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)      # mkstemp makes 0600; outputs get the usual permissions
        os.replace(tmp, out)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
