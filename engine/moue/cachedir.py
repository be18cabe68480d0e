"""Where moue keeps its caches (MOUE_CACHE_DIR, default ~/.cache/moue; "" turns caching off), and the
content hash of a KB file (shared by the YAML parse cache and the KB snapshot)."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

CACHE_VERSION = b"moue-yaml-2"   # bump when the YAML loader changes what it returns


def cache_root() -> Path | None:
    env = os.environ.get("MOUE_CACHE_DIR")
    if env == "":
        return None
    return Path(env) if env else Path.home() / ".cache" / "moue"


def digest(raw: bytes) -> str:
    """Content hash of a KB file's bytes."""
    return hashlib.sha256(CACHE_VERSION + raw).hexdigest()
