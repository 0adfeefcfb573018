"""The grader's own memory bound: whatever a box answers, the grading process cannot grow past it.

The protocol bounds every answer before it is decoded (protocol.MAX_ELEMENTS: 32 Mi elements of at most 8
bytes); what the grader then computes from it (a float64 copy, a difference, a mask) is a few times that. The
soft RLIMIT_AS of the grading process is its address space once its imports are done (thread stacks and
malloc arenas included, which grow with the core count) plus HEADROOM: an answer that would make it allocate
more fails its test with a MemoryError, and results.json is still written. The soft limit only: the grader
runs no student code, and restores it after the grading.
"""

from __future__ import annotations

import contextlib
import resource
from typing import Iterator

# the largest answer (32 Mi float64, 256 MiB) read from the pipe, joined, decoded, then a float64 difference with
# a float64 reference made from it: 1,009 MiB measured (2026-12-23; 625 MiB for 32 Mi float32); twice that
HEADROOM = 2 << 30


def address_space() -> int:
    """This process's address space now, in bytes (VmSize)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) << 10
    raise OSError("no VmSize in /proc/self/status")


@contextlib.contextmanager
def bounded() -> Iterator[int]:
    """Run the block with the soft RLIMIT_AS at most the address space now plus HEADROOM; yields the limit."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = address_space() + HEADROOM
    if soft != resource.RLIM_INFINITY:
        limit = min(limit, soft)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    try:
        yield limit
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
