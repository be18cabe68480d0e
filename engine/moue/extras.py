"""The optional parts of an install (issue 34): what only some commands need is a pip extra, so that the
core (animate, validate, view, the exports, --speech espeak) stays light.

    pip install 'moue[video]'   # moue render (MP4, WebM, GIF) and moue preview: Pillow and imageio-ffmpeg
    pip install 'moue[plot]'    # moue plot: matplotlib
    pip install 'moue[all]'     # both

A command whose extra is missing stops with one line naming it (IN009, exit 1), never a traceback."""

from __future__ import annotations

import importlib

from moue.errors import NOWHERE, MoueError, Problem

#: module -> (the extra that installs it, the PyPI package)
EXTRA = {"PIL": ("video", "Pillow"), "imageio_ffmpeg": ("video", "imageio-ffmpeg"),
         "matplotlib": ("plot", "matplotlib")}


def need(module: str, command: str):
    """Import ``module`` for ``command`` (e.g. 'moue render'), or stop with the pip line that installs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        extra, package = EXTRA[module]
        raise MoueError(Problem(command, NOWHERE, 0, "IN009", f"needs {package}, which is not installed: "
                                f"pip install 'moue[{extra}]'")) from None
