"""The replay page's data container: one JSON header and named arrays, gzipped, base64.

Layout before compression (all little-endian)::

    b"GUTR" | uint32 version (1) | uint32 header length H | H bytes of UTF-8 JSON |
    padding to a multiple of 8 | array 0 | padding | array 1 | ...

The JSON header holds the page's data plus ``"arrays"``: ``{name: [dtype, shape, offset,
nbytes]}``, offsets from the first array (the first multiple of 8 after the header),
each a multiple of 8, so that the page
reads every array as a typed-array view of the buffer without a copy. The page decodes
the gzip with the browser's ``DecompressionStream`` (no library).

Quantised channels (:func:`delta_u16`): a value ``v`` in ``[0, top]`` is stored as ``q =
round(v * 65535 / top)`` (uint16), and along the frames as the difference from the frame
before (int16, wrapping), which compresses to a byte or less for a slowly moving value;
the page adds them up again (uint16 arithmetic) and multiplies by ``top / 65535``.
"""

from __future__ import annotations

import base64
import gzip
import json
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

MAGIC = b"GUTR"
VERSION = 1
#: Quantisation levels of :func:`delta_u16`.
Q_LEVELS = 65535
#: The dtypes the page can read (names as in the header).
DTYPES = ("uint8", "int8", "uint16", "int16", "int32", "uint32", "float32", "float64")


def delta_u16(values: NDArray[np.floating], top: float) -> NDArray[np.int16]:
    """``values (F, ...)`` in ``[0, top]`` quantised to uint16 and differenced along the
    first axis (the first frame from 0), as int16 (module docstring)."""
    if not top > 0:
        raise ValueError(f"top: must be > 0, got {top}")
    q = np.rint(np.clip(np.asarray(values, dtype=np.float64), 0.0, top) * (Q_LEVELS / top))
    q = q.astype(np.int64)
    d = np.diff(q, axis=0, prepend=np.zeros_like(q[:1]))
    out: NDArray[np.int16] = (d & 0xFFFF).astype(np.uint16).view(np.int16)
    return out


def undelta_u16(deltas: NDArray[np.int16], top: float) -> NDArray[np.float64]:
    """Inverse of :func:`delta_u16` (what the page computes), for tests."""
    q = np.cumsum(deltas.view(np.uint16).astype(np.int64), axis=0) & 0xFFFF
    out: NDArray[np.float64] = q * (top / Q_LEVELS)
    return out


def _pad(n: int) -> int:
    return (-n) % 8


def pack(header: Mapping[str, Any], arrays: Mapping[str, np.ndarray]) -> bytes:
    """The container's bytes before compression (module docstring)."""
    layout: dict[str, list[Any]] = {}
    blobs: list[bytes] = []
    for name, array in arrays.items():
        a = np.ascontiguousarray(array)
        dtype = a.dtype.newbyteorder("<") if a.dtype.byteorder == ">" else a.dtype
        if dtype.name not in DTYPES:
            raise ValueError(f"array {name!r}: dtype {dtype.name} is not one of {DTYPES}")
        blobs.append(a.astype(dtype, copy=False).tobytes())
        layout[name] = [dtype.name, list(a.shape), 0, len(blobs[-1])]
    pos = 0
    for name, blob in zip(layout, blobs, strict=True):
        layout[name][2] = pos
        pos += len(blob) + _pad(len(blob))
    text = json.dumps({**header, "arrays": layout}, separators=(",", ":"),
                      allow_nan=False).encode("utf-8")  # fmt: skip
    head = MAGIC + np.array([VERSION, len(text)], dtype="<u4").tobytes() + text
    parts = [head, b"\0" * _pad(len(head))]
    for blob in blobs:
        parts += [blob, b"\0" * _pad(len(blob))]
    return b"".join(parts)


def unpack(data: bytes) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """Inverse of :func:`pack` (what the page does), for tests."""
    if data[:4] != MAGIC:
        raise ValueError("not a gutree replay container")
    _, length = np.frombuffer(data[4:12], dtype="<u4").tolist()
    header = json.loads(data[12 : 12 + length])
    base = 12 + length + _pad(12 + length)
    arrays = {}
    for name, (dtype, shape, offset, nbytes) in header.pop("arrays").items():
        lo = base + offset
        flat = np.frombuffer(data[lo : lo + nbytes], dtype=np.dtype(dtype).newbyteorder("<"))
        arrays[name] = flat.reshape(shape)
    return header, arrays


#: gzip's level: 3. The 18 replay pages of a ``reproduce --trials 10`` run (110 MB of
#: containers, 14.6 MB for a 25v25 GUT (NC) trial): 0.59 s and 10.2 MB at level 3, against
#: 1.61 s and 8.5 MB at 6 (zlib's default), 0.45 s and 11.3 MB at 1; one process, 2026-12-23.
#: (Before, at 6: a 20v30 GUT (FC) trial's 4.0 MB container, 0.06 s and 317 kB against
#: 0.26 s and 309 kB at 9; 2026-12-21.) The page's ``DecompressionStream`` reads any level.
LEVEL = 3


def encode(data: bytes) -> str:
    """gzip (:data:`LEVEL`, no time stamp: the same data gives the same page) then base64."""
    return base64.b64encode(gzip.compress(data, compresslevel=LEVEL, mtime=0)).decode("ascii")


def decode(text: str) -> bytes:
    """Inverse of :func:`encode`, for tests."""
    return gzip.decompress(base64.b64decode(text))
