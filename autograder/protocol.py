"""The grader ↔ worker protocol: length-prefixed messages on two pipes, a JSON header and an npz payload.

Only data crosses: JSON (parsed, never evaluated) and npz loaded with allow_pickle=False, so a hostile worker
cannot run code in the grader through its answers. The grader checks every array's shape and dtype.
"""

from __future__ import annotations

import io
import json
import struct

import numpy as np

MAX_HEADER = 1 << 20  # 1 MiB of JSON
MAX_PAYLOAD = 256 << 20  # 256 MiB of arrays


class ProtocolError(Exception):
    pass


def encode(header: dict, arrays: dict[str, np.ndarray] | None = None) -> bytes:
    head = json.dumps(header).encode()
    body = b""
    if arrays:
        buf = io.BytesIO()
        np.savez(buf, **arrays)
        body = buf.getvalue()
    return struct.pack(">II", len(head), len(body)) + head + body


def decode_lengths(prefix: bytes) -> tuple[int, int]:
    n_head, n_body = struct.unpack(">II", prefix)
    if n_head > MAX_HEADER or n_body > MAX_PAYLOAD:
        raise ProtocolError(f"message too large ({n_head} + {n_body} bytes)")
    return n_head, n_body


def decode_body(head: bytes, body: bytes) -> tuple[dict, dict[str, np.ndarray]]:
    try:
        header = json.loads(head.decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ProtocolError(f"bad header: {error}") from None
    if not isinstance(header, dict):
        raise ProtocolError("bad header: not an object")
    arrays: dict[str, np.ndarray] = {}
    if body:
        try:
            with np.load(io.BytesIO(body), allow_pickle=False) as npz:
                arrays = {k: npz[k] for k in npz.files}
        except Exception as error:  # noqa: BLE001 - any malformed payload is a protocol error
            raise ProtocolError(f"bad payload: {error}") from None
    return header, arrays


def _read_exact(stream, n: int) -> bytes | None:
    chunks, got = [], 0
    while got < n:  # a pipe hands out at most its buffer's worth per read
        chunk = stream.read(n - got)
        if not chunk:
            return None
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def read_message(stream) -> tuple[dict, dict[str, np.ndarray]] | None:
    """Blocking read from a binary file object (the worker's side); None at end of stream."""
    prefix = _read_exact(stream, 8)
    if prefix is None:
        return None
    n_head, n_body = decode_lengths(prefix)
    head = _read_exact(stream, n_head)
    body = _read_exact(stream, n_body) if n_body else b""
    if head is None or body is None:
        return None
    return decode_body(head, body)
