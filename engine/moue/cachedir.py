"""Where moue keeps its caches (MOUE_CACHE_DIR, default ~/.cache/moue; "" turns caching off), and the
content hash of a KB file (shared by the YAML parse cache and the KB snapshot)."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

CACHE_VERSION = b"moue-yaml-5"   # bump when the YAML loader changes what it returns


def cache_root() -> Path | None:
    env = os.environ.get("MOUE_CACHE_DIR")
    if env == "":
        return None
    return Path(env) if env else Path.home() / ".cache" / "moue"


def digest(raw: bytes) -> str:
    """Content hash of a KB file's bytes."""
    return hashlib.sha256(CACHE_VERSION + raw).hexdigest()


_SEAL = 16       # bytes of BLAKE2b in front of every cache entry


def seal(blob: bytes) -> bytes:
    """A cache entry: its checksum, then its bytes. A flipped bit is then a miss, never a wrong value."""
    return hashlib.blake2b(blob, digest_size=_SEAL).digest() + blob


def unseal(raw: bytes) -> bytes | None:
    """The bytes of a sealed cache entry, or None when the entry is damaged (the caller rebuilds it)."""
    blob = raw[_SEAL:]
    if len(raw) < _SEAL or hashlib.blake2b(blob, digest_size=_SEAL).digest() != raw[:_SEAL]:
        return None
    return blob
