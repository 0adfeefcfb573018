"""The grader ↔ worker protocol: length-prefixed messages on two pipes, a JSON header and an npz payload.

Only data crosses: JSON (parsed, never evaluated) and arrays. A hostile worker controls every byte it sends,
so the grader checks each array's dtype, shape and size from its npy header *before* it decodes anything: the
payload is a zip whose members must be stored (never deflated: a 1 MB deflated member can claim 3 GB), whose
sizes add up to at most MAX_PAYLOAD, and whose headers promise exactly the bytes they carry. No pickles
(allow_pickle=False), no object or structured dtypes, at most 8 bytes an element and MAX_ELEMENTS elements in
all (so that whatever the grader computes from an answer in float64 stays within 8 bytes an element of it). The
zip's central directory is measured from its end record before zipfile reads it: zipfile builds an object per
entry it lists, and 256 MiB of entries would be millions of them.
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
MAX_ELEMENTS = 1 << 25  # 32 Mi elements in one answer: 03's rip map of a 1024² RGBA texture holds 5.1 × 4 Mi
MAX_ITEMSIZE = 8  # float64, int64: a longdouble (16 bytes) is no hook's result
ALLOWED_KINDS = "biuf"  # bool, int, uint, float: what hooks and renders return
END_RECORD = struct.Struct("<4s4H2LH")  # the zip's end of central directory record, without a comment
CENTRAL_ENTRY = 46 + 64 + 64  # bytes a central directory entry may take: fixed part, a name, extra fields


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


def _check_directory(body: bytes) -> None:
    """The zip ends with a plain end record (no comment, no zip64: MAX_PAYLOAD needs neither) that lists at
    most MAX_ARRAYS entries in a central directory of their size, just before it."""
    if len(body) < END_RECORD.size:
        raise ProtocolError("bad payload: shorter than a zip's end record")
    magic, _, _, _, entries, size, offset, comment = END_RECORD.unpack(body[-END_RECORD.size:])
    if magic != b"PK\x05\x06" or comment:
        raise ProtocolError("bad payload: no zip end record at its end")
    if entries > MAX_ARRAYS:
        raise ProtocolError(f"payload too large ({entries} arrays; at most {MAX_ARRAYS})")
    if size > entries * CENTRAL_ENTRY or offset + size != len(body) - END_RECORD.size:
        raise ProtocolError(f"bad payload: its directory claims {entries} entries in {size} bytes at {offset}")


def _check_member(z: zipfile.ZipFile, info: zipfile.ZipInfo) -> int:
    """The member's npy header promises a plain numeric array of exactly the bytes the member holds; its
    element count."""
    if info.compress_type != zipfile.ZIP_STORED or info.compress_size != info.file_size:
        raise ProtocolError(f"{info.filename}: compressed members are refused")
    with z.open(info) as f:
        version = npy.read_magic(f)
        readers = {(1, 0): npy.read_array_header_1_0, (2, 0): npy.read_array_header_2_0}
        if version not in readers:
            raise ProtocolError(f"{info.filename}: npy version {version}")
        shape, _, dtype = readers[version](f)
        header_end = f.tell()
    if dtype.hasobject or dtype.fields is not None or dtype.kind not in ALLOWED_KINDS or dtype.itemsize > MAX_ITEMSIZE:
        raise ProtocolError(f"{info.filename}: dtype {dtype} is not a plain numeric type")
    if len(shape) > 32:  # numpy's own limit on dimensions
        raise ProtocolError(f"{info.filename}: {len(shape)} dimensions")
    count = 1
    for n in shape:
        if not isinstance(n, int) or n < 0:
            raise ProtocolError(f"{info.filename}: bad shape {shape}")
        count *= n
    if count * dtype.itemsize != info.file_size - header_end:
        raise ProtocolError(f"{info.filename}: its header says {shape} {dtype}, its data is "
                            f"{info.file_size - header_end} bytes")
    return count


def decode_arrays(body: bytes) -> dict[str, np.ndarray]:
    _check_directory(body)
    try:
        z = zipfile.ZipFile(io.BytesIO(body))
        infos = z.infolist()
    except (zipfile.BadZipFile, ValueError) as error:
        raise ProtocolError(f"bad payload: {error}") from None
    if len(infos) > MAX_ARRAYS or sum(i.file_size for i in infos) > MAX_PAYLOAD:
        raise ProtocolError(f"payload too large ({len(infos)} arrays, {sum(i.file_size for i in infos)} bytes)")
    try:
        elements = 0
        for info in infos:
            if not info.filename.endswith(".npy"):
                raise ProtocolError(f"bad payload member {info.filename!r}")
            elements += _check_member(z, info)
        if elements > MAX_ELEMENTS:
            raise ProtocolError(f"payload too large ({elements} elements; at most {MAX_ELEMENTS})")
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
    if not isinstance(count, int) or count != len(arrays) or sorted(arrays) != sorted(f"out{k}" for k in range(count)):
        raise ProtocolError("the arrays do not match the announced count")
    flat = [arrays[f"out{k}"] for k in range(count)]
    if shape == "array" and count == 1:
        return flat[0]
    if shape in ("list", "tuple"):
        return flat if shape == "list" else tuple(flat)
    rows = meta.get("rows")
    if shape == "rows" and isinstance(rows, list) and len(rows) <= MAX_ARRAYS \
            and all(isinstance(r, int) and 0 <= r <= count for r in rows) and sum(rows) == count:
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
