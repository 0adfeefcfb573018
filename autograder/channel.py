"""One boxed worker process and its two pipes, with a deadline on every read *and* every write.

A worker that stops reading its stdin (a hook that swaps or blocks it) would block a plain `write` once the
pipe's buffer is full, and the grader with it: writes go through a non-blocking descriptor and `select`, like
reads. Whatever the worker says on stderr is kept in a file the grader opened, and only its bounded tail is
ever quoted.
"""

from __future__ import annotations

import os
import select
import signal
import subprocess
import tempfile
import time

import numpy as np

from autograder.isolation import Box
from autograder.protocol import ProtocolError, decode_body, decode_lengths, encode

MAX_WORDS = 400  # characters of a worker's stderr quoted in a message
EXIT_WAIT = 2.0


class WorkerError(Exception):
    """The worker crashed, timed out, or answered nonsense. The test that asked fails (not the run)."""


class WorkerTimeout(WorkerError):
    """A request or the whole run went past its deadline: the submission's status is "timed out"."""


class Channel:
    def __init__(self, box: Box) -> None:
        self.box = box
        self.log = tempfile.TemporaryFile()  # the worker's stderr, opened by the grader, written through the fd
        self.proc: subprocess.Popen | None = box.popen(self.log)
        os.set_blocking(self.proc.stdin.fileno(), False)

    @property
    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def last_words(self, n: int = MAX_WORDS) -> str:
        self.log.seek(0, os.SEEK_END)
        size = self.log.tell()
        self.log.seek(max(0, size - n))
        return self.log.read().decode(errors="replace").strip()

    def exit_reason(self) -> str:
        if self.proc is None:
            return ""
        try:
            code = self.proc.wait(timeout=1)
        except subprocess.TimeoutExpired:
            return ""
        reason = {-signal.SIGXCPU: " (CPU time limit)", -signal.SIGKILL: " (killed)",
                  -signal.SIGSEGV: " (segmentation fault)"}.get(code, f" (exit code {code})")
        tail = self.last_words()
        return reason + (f"; its last words: {tail}" if tail else "")

    def send(self, header: dict, arrays: dict[str, np.ndarray] | None, deadline: float, what: str) -> None:
        data = memoryview(encode(header, arrays))
        fd = self.proc.stdin.fileno()
        while data:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([], [fd], [], left)[1]:
                self.kill()
                raise WorkerError(f"{what}: the worker stopped reading its requests: it was killed")
            try:
                n = os.write(fd, data[: 1 << 16])
            except BlockingIOError:
                continue
            except OSError:  # it closed its end of the pipe: it exited, or let go of its requests
                reason = self.exit_reason()
                self.kill()
                raise WorkerError(f"the worker died before {what}" + reason) from None
            data = data[n:]

    def _read_exact(self, n: int, deadline: float, what: str) -> bytes:
        fd = self.proc.stdout.fileno()
        chunks, got = [], 0
        while got < n:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                raise TimeoutError
            chunk = os.read(fd, min(n - got, 1 << 20))
            if not chunk:
                raise WorkerError(f"the worker died during {what}" + self.exit_reason())
            chunks.append(chunk)
            got += len(chunk)
        return b"".join(chunks)

    def receive(self, deadline: float, what: str, limit: str) -> tuple[dict, dict[str, np.ndarray]]:
        """The next message; `limit` says in words which deadline applies, for the message when it passes."""
        try:
            n_head, n_body = decode_lengths(self._read_exact(8, deadline, what))
            head = self._read_exact(n_head, deadline, what)
            body = self._read_exact(n_body, deadline, what) if n_body else b""
            return decode_body(head, body)
        except TimeoutError:
            self.kill()
            raise WorkerTimeout(f"{what} took longer than {limit}: the worker was killed "
                              "(an endless loop in a hook?)") from None
        except ProtocolError as error:
            self.kill()
            raise WorkerError(f"the worker's answer to {what} was malformed: {error}") from None

    def kill(self) -> None:
        proc, self.proc = self.proc, None
        if proc is None:
            return
        self.box.kill(proc)
        for f in (proc.stdin, proc.stdout):
            try:
                f.close()
            except OSError:
                pass
        self.box.cleanup()

    def close(self) -> None:
        if self.alive:
            try:
                self.send({"op": "exit"}, None, time.monotonic() + EXIT_WAIT, "exit")
                self.proc.wait(timeout=EXIT_WAIT)
            except (WorkerError, subprocess.TimeoutExpired):
                pass
        self.kill()
        self.log.close()
