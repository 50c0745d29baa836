"""Per-file feature cache for training: features are computed once per (file, front-end)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ...atomic import atomic_path
from ..audio import iter_audio_blocks
from .base import Frontend, features_chunked


def cache_key(audio_path: str | Path, frontend: Frontend) -> str:
    """Hex digest of the file's identity (path, size, mtime) and the front-end's config."""
    path = Path(audio_path).resolve()
    stat = path.stat()
    identity = json.dumps(
        [str(path), stat.st_size, stat.st_mtime_ns, frontend.config()], sort_keys=True
    )
    return hashlib.sha1(identity.encode()).hexdigest()


def cached_features(
    audio_path: str | Path, frontend: Frontend, cache_dir: str | Path | None
) -> NDArray[np.float32]:
    """(T, D) features of a file, read from ``cache_dir`` when computed before.

    Args:
        audio_path: any audio file :func:`iter_audio_blocks` reads.
        frontend: the front-end.
        cache_dir: folder of ``<key>.npy`` files; ``None`` disables caching.
    """
    if cache_dir is None:
        return np.concatenate(list(features_chunked(frontend, iter_audio_blocks(audio_path))))
    folder = Path(cache_dir)
    file = folder / f"{frontend.name}-{cache_key(audio_path, frontend)}.npy"
    if file.is_file():
        try:
            return np.load(file)
        except (OSError, ValueError):
            file.unlink(missing_ok=True)  # a half-written cache entry: recompute it
    feats = np.concatenate(list(features_chunked(frontend, iter_audio_blocks(audio_path))))
    # A unique temporary file per writer: DDP ranks may compute the same entry at once.
    with atomic_path(file) as partial:
        np.save(partial, feats)
    return feats
