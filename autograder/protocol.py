"""The grader ↔ worker protocol: length-prefixed messages on two pipes, a JSON header and an npz payload.

Only data crosses: JSON (parsed, never evaluated) and arrays. A hostile worker controls every byte it sends,
so the grader checks each array's dtype, shape and size from its npy header *before* it decodes anything: the
payload is a zip whose members must be stored (never deflated: a 1 MB deflated member can claim 3 GB), whose
sizes add up to at most MAX_PAYLOAD, and whose headers promise exactly the bytes they carry. No pickles
(allow_pickle=False), no object or structured dtypes.
"""

from __future__ import annotations

import io
import json
import os
import resource
import struct
import zipfile

import numpy as np
from numpy.lib import format as npy

MAX_HEADER = 1 << 20  # 1 MiB of JSON
MAX_PAYLOAD = 256 << 20  # 256 MiB of arrays, decompressed or not
MAX_ARRAYS = 4096
ALLOWED_KINDS = "biuf"  # bool, int, uint, float: what hooks and renders return


class ProtocolError(Exception):
    pass


def encode(header: dict, arrays: dict[str, np.ndarray] | None = None) -> bytes:
    head = json.dumps(header).encode()
    body = b""
    if arrays:
        buf = io.BytesIO()
        np.savez(buf, **arrays)  # stored members: what decode_body accepts
        body = buf.getvalue()
    return struct.pack(">II", len(head), len(body)) + head + body


def decode_lengths(prefix: bytes) -> tuple[int, int]:
    n_head, n_body = struct.unpack(">II", prefix)
    if n_head > MAX_HEADER or n_body > MAX_PAYLOAD:
        raise ProtocolError(f"message too large ({n_head} + {n_body} bytes)")
    return n_head, n_body


def _check_member(z: zipfile.ZipFile, info: zipfile.ZipInfo) -> None:
    """The member's npy header promises a plain numeric array of exactly the bytes the member holds."""
    if info.compress_type != zipfile.ZIP_STORED or info.compress_size != info.file_size:
        raise ProtocolError(f"{info.filename}: compressed members are refused")
    with z.open(info) as f:
        version = npy.read_magic(f)
        readers = {(1, 0): npy.read_array_header_1_0, (2, 0): npy.read_array_header_2_0}
        if version not in readers:
            raise ProtocolError(f"{info.filename}: npy version {version}")
        shape, _, dtype = readers[version](f)
        header_end = f.tell()
    if dtype.hasobject or dtype.fields is not None or dtype.kind not in ALLOWED_KINDS:
        raise ProtocolError(f"{info.filename}: dtype {dtype} is not a plain numeric type")
    count = 1
    for n in shape:
        if not isinstance(n, int) or n < 0:
            raise ProtocolError(f"{info.filename}: bad shape {shape}")
        count *= n
    if count * dtype.itemsize != info.file_size - header_end:
        raise ProtocolError(f"{info.filename}: its header says {shape} {dtype}, its data is "
                            f"{info.file_size - header_end} bytes")


def decode_arrays(body: bytes) -> dict[str, np.ndarray]:
    try:
        z = zipfile.ZipFile(io.BytesIO(body))
        infos = z.infolist()
    except (zipfile.BadZipFile, ValueError) as error:
        raise ProtocolError(f"bad payload: {error}") from None
    if len(infos) > MAX_ARRAYS or sum(i.file_size for i in infos) > MAX_PAYLOAD:
        raise ProtocolError(f"payload too large ({len(infos)} arrays, {sum(i.file_size for i in infos)} bytes)")
    try:
        for info in infos:
            if not info.filename.endswith(".npy"):
                raise ProtocolError(f"bad payload member {info.filename!r}")
            _check_member(z, info)
        with np.load(io.BytesIO(body), allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files}
    except ProtocolError:
        raise
    except Exception as error:  # noqa: BLE001 - any malformed payload is a protocol error
        raise ProtocolError(f"bad payload: {type(error).__name__}: {error}") from None


def decode_body(head: bytes, body: bytes) -> tuple[dict, dict[str, np.ndarray]]:
    try:
        header = json.loads(head.decode())
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as error:
        raise ProtocolError(f"bad header: {error}") from None
    if not isinstance(header, dict):
        raise ProtocolError("bad header: not an object")
    return header, (decode_arrays(body) if body else {})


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


# The shapes a numpy hook's result may have, flattened to arrays out0.. and back: one array, a tuple or a list
# of arrays (build_sat's (table, scale), build_mip_pyramid's levels), or a list of lists (build_rip_map's table).
def flatten(result) -> tuple[dict, dict[str, np.ndarray]]:
    if isinstance(result, (list, tuple)) and result and all(isinstance(r, (list, tuple)) for r in result):
        flat = [x for r in result for x in r]
        meta = {"shape": "rows", "rows": [len(r) for r in result]}
    elif isinstance(result, (list, tuple)):
        flat, meta = list(result), {"shape": type(result).__name__}
    else:
        flat, meta = [result], {"shape": "array"}
    meta["count"] = len(flat)
    return meta, {f"out{k}": np.asarray(r) for k, r in enumerate(flat)}


def unflatten(meta: dict, arrays: dict[str, np.ndarray]):
    """flatten's inverse, checking that the header and the arrays agree (ProtocolError otherwise)."""
    count, shape = meta.get("count"), meta.get("shape")
    if not isinstance(count, int) or sorted(arrays) != sorted(f"out{k}" for k in range(count)):
        raise ProtocolError("the arrays do not match the announced count")
    flat = [arrays[f"out{k}"] for k in range(count)]
    if shape == "array" and count == 1:
        return flat[0]
    if shape in ("list", "tuple"):
        return flat if shape == "list" else tuple(flat)
    rows = meta.get("rows")
    if shape == "rows" and isinstance(rows, list) and all(isinstance(r, int) and r >= 0 for r in rows) \
            and sum(rows) == count:
        starts = np.concatenate([[0], np.cumsum(rows)]).astype(int)
        return [flat[a:b] for a, b in zip(starts[:-1], starts[1:])]
    raise ProtocolError(f"bad result shape {shape!r}")


MAX_ERROR = 4000  # characters of an error message a worker sends


def serve(handle, first: dict) -> None:
    """The worker's side: answer `first` (its ready message), then each request with `handle(req, arrays, send,
    receive)` until "exit" or the end of stdin. The answers go out on a duplicate of stdout; fd 1 then points to
    stderr, so whatever the hooks print can never be taken for a frame by accident."""
    out = os.fdopen(os.dup(1), "wb", buffering=0)
    os.dup2(2, 1)
    inp = os.fdopen(0, "rb", buffering=0)

    def send(header: dict, arrays: dict | None = None) -> None:
        if "error" in header:
            header = {**header, "error": str(header["error"])[:MAX_ERROR]}
        header = {**header, "maxrss_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}  # for benchmarks
        out.write(encode(header, arrays))

    def receive():
        return read_message(inp)

    send(first)
    while True:
        msg = receive()
        if msg is None or msg[0].get("op") == "exit":
            return
        handle(msg[0], msg[1], send, receive)
