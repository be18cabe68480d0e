"""Where moue keeps its caches (MOUE_CACHE_DIR, default ~/.cache/moue; "" turns caching off), their size
bound (MOUE_CACHE_MB, default 256: the least recently used entries go first), and the content hash of a
KB file (shared by the YAML parse cache and the KB snapshot). `moue cache` shows them, `moue cache clear`
empties them."""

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


FOLDERS = ("yaml", "kb", "lips")        # moue's own entries under the cache root: nothing else is touched
DEFAULT_MB = 256


def budget() -> int:
    """The cache's bound in bytes (MOUE_CACHE_MB; a bad value is the default, never an error: a cache)."""
    try:
        mb = float(os.environ.get("MOUE_CACHE_MB", DEFAULT_MB))
    except ValueError:
        mb = DEFAULT_MB
    return int(max(mb, 0) * 1e6)


def entries(root: Path) -> list[tuple[float, int, Path]]:
    """(last use, size, path) of every entry of moue's caches, most recently used first."""
    out = []
    for sub in FOLDERS:
        try:
            with os.scandir(root / sub) as it:
                for e in it:
                    if e.name.startswith(".") or not e.is_file(follow_symlinks=False):
                        continue
                    st = e.stat(follow_symlinks=False)
                    out.append((st.st_mtime, st.st_size, Path(e.path)))
        except OSError:
            continue
    out.sort(key=lambda x: -x[0])
    return out


_PRUNED: set = set()


def prune(root: Path | None = None, limit: int | None = None, force: bool = False) -> tuple[int, int]:
    """Remove the least recently used entries beyond ``limit`` bytes (default: budget()); once per
    process unless ``force`` (it runs when an entry is written). Returns (entries removed, bytes freed)."""
    root = root if root is not None else cache_root()
    if root is None or (root in _PRUNED and not force):
        return 0, 0
    _PRUNED.add(root)
    limit = budget() if limit is None else limit
    kept = removed = freed = 0
    for _, size, path in entries(root):
        if kept + size <= limit:
            kept += size
            continue
        try:
            path.unlink()
            removed, freed = removed + 1, freed + size
        except OSError:
            pass
    return removed, freed


def read_entry(folder: str, name: str) -> bytes | None:
    """The bytes of cache entry ``folder/name`` (marked used), or None: no cache, no entry, or a damaged
    one (the caller rebuilds it)."""
    root = cache_root()
    if root is None:
        return None
    path = root / folder / name
    try:
        blob = unseal(path.read_bytes())
    except OSError:
        return None
    if blob is not None:
        touch(path)                        # recently used: the cache's bound evicts the others first
    return blob


def write_entry(folder: str, name: str, blob: bytes) -> None:
    """Store ``blob`` sealed as cache entry ``folder/name``, atomically, then keep the cache within its
    bound; a read-only home leaves no entry and no error."""
    import tempfile
    root = cache_root()
    if root is None:
        return
    d = root / folder
    try:
        d.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-")
        with os.fdopen(fd, "wb") as fh:
            fh.write(seal(blob))
        os.replace(tmp, d / name)
        prune()
    except OSError:
        pass


def read_value(folder: str, name: str, compressed: bool = False):
    """The plain value (marshal: never code) kept as entry ``folder/name``, or None: no cache, no entry,
    or one that does not decode (the caller computes it again). ``compressed``: stored by write_value
    with compression."""
    import marshal
    import zlib
    blob = read_entry(folder, name)
    if blob is None:
        return None
    try:
        return marshal.loads(zlib.decompress(blob) if compressed else blob)
    except (ValueError, EOFError, TypeError, zlib.error):
        return None


def write_value(folder: str, name: str, value, compressed: bool = False) -> None:
    """Keep a plain value (marshal) as entry ``folder/name`` (write_entry); ``compressed``: zlib, level 1."""
    import marshal
    import zlib
    blob = marshal.dumps(value)
    write_entry(folder, name, zlib.compress(blob, 1) if compressed else blob)


def touch(path: Path) -> None:
    """Mark an entry as used now (least-recently-used eviction reads the modification time)."""
    try:
        os.utime(path)
    except OSError:
        pass


_CODE_DIGESTS: dict[tuple, str] = {}


def code_digest(files) -> str:
    """The digest of moue source files (each one's name in the package and its bytes), made once per
    process: part of the key of every cache entry that depends on what that code does (a development
    install keeps its version number)."""
    key = tuple(Path(f) for f in files)
    if key not in _CODE_DIGESTS:
        pkg = Path(__file__).resolve().parent
        h = hashlib.sha256()
        for path in key:
            h.update(path.resolve().relative_to(pkg).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
        _CODE_DIGESTS[key] = h.hexdigest()
    return _CODE_DIGESTS[key]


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
