"""The per-submission unit (`grade_one`: grade, write the student's folder, return the row) and the executors
that run it: a local pool of worker processes (`-j`), or a Dask cluster. Each batch worker keeps one Sandbox
(its GL worker: imports and a GL context, started once) for many submissions in turn, a fresh numpy runner and
a fresh deadline for each (Sandbox.load), and replaces it every RECYCLE submissions, a safety net: the GL worker
frees what a submission compiled and built when the next is loaded, but a long-lived llvmpipe context is what
ran out of memory before that (a MemoryError in 03's build_sat after many runs).

Stopping (SIGINT, a real Ctrl-C to the process group or to this process alone; SIGTERM, a cancelled CI job or
a Slurm limit): the batch stops taking results, terminates its workers (their boxes die with them) and the
caller writes the class files from the records already committed. A grading that did not finish leaves no
record (it is graded on the next run): workers never turn a signal into a result (they note it, and
grade_one then commits nothing), and a result with tests missing is not final. A second signal exits at once."""

from __future__ import annotations

import multiprocessing
import os
import resource
import signal
import threading
import time
import shutil
import traceback
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Callable, Iterable, Iterator

import pytest

from autograder.status import GRADER_ERROR

RECYCLE = int(os.environ.get("TEXGL_BATCH_RECYCLE", "20"))  # a fresh GL worker costs ~0.3 s: 1.5 % of 20 gradings
POLL = 0.2  # seconds between looks at the stop flag while results are awaited


class Stopped(Exception):
    """The batch was asked to stop (a signal): `signum` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


_stop = {"signum": 0}  # this process's: set by a signal handler, read between results (and by grade_one)


@dataclass(frozen=True)
class Job:
    name: str
    folder: str | None
    error: str
    digest: str
    assignment: str
    hidden: bool
    out: str
    timeout: float  # seconds for the whole submission (the Sandbox's run deadline)
    status: str = GRADER_ERROR  # the row's status when `folder` is None (not a submission, name collision)
    display: str = ""


_local = threading.local()  # per thread: Dask may run several jobs in one process (processes=False)


def _sandbox():
    from autograder.sandbox import Sandbox

    count = getattr(_local, "count", 0)
    if getattr(_local, "sandbox", None) is None or count >= RECYCLE:
        if getattr(_local, "sandbox", None) is not None:
            _local.sandbox.close()
        _local.sandbox, _local.count = Sandbox(), 0
    _local.count += 1
    return _local.sandbox


def _drop_sandbox() -> None:
    """After a failure the worker's state is unknown: the next submission starts a fresh one."""
    if getattr(_local, "sandbox", None) is not None:
        _local.sandbox.close()
        _local.sandbox = None


def _row(job: Job, **fields) -> dict:
    return {"name": job.name, "display": job.display or job.name, "digest": job.digest,
            "assignment": job.assignment, "status": GRADER_ERROR, "error": "", "score": 0.0, "max_score": 0.0,
            "tests": {}, "failing": [], "mistakes": [], "seconds": 0.0, "timings": {}, **fields}


def grade_one(job: Job) -> dict:
    """Grade one submission into OUT/students/NAME/ (atomically) and return its record. Never raises for a
    bad submission: an unreadable one is a row with its status, one that breaks the grader a grader error row."""
    from autograder.batch.store import Store
    from autograder.grade import grade
    from autograder.report import write_html, write_results

    if _stop["signum"]:
        raise Stopped(_stop["signum"])
    store = Store(Path(job.out))
    scratch = store.scratch(job.name)
    t0 = time.perf_counter()
    if job.folder is None:
        record = _row(job, status=job.status, error=job.error)
    else:
        try:
            sandbox = _sandbox()
            sandbox.run_timeout = job.timeout  # the deadline starts at the submission's load
            compiled_before = sandbox.compile_s  # the Sandbox's account runs over all its submissions
            result = grade(job.assignment, Path(job.folder), hidden=job.hidden, sandbox=sandbox,
                           artifacts=scratch / "images")
            result.timings["compile"] = sandbox.compile_s - compiled_before
            write_results(result, scratch / "results.json")
            t = time.perf_counter()
            write_html(result, scratch / "report.html")
            timings = {**result.timings, "report": time.perf_counter() - t}
            if _stop["signum"] or result.pytest_exit == pytest.ExitCode.INTERRUPTED:
                raise Stopped(_stop["signum"] or signal.SIGINT)  # a partial grading: no record at all
            record = _row(job, status=result.status, error=result.status_reason, score=round(result.score, 4),
                          max_score=result.max_score,
                          tests={o.nodeid.split("::", 1)[-1]: {"score": round(o.score, 4), "points": o.points,
                                                               "status": o.status} for o in result.outcomes},
                          failing=[o.nodeid.split("::", 1)[-1] for o in result.outcomes if o.status != "passed"],
                          mistakes=[[o.nodeid.split("::", 1)[-1], hint] for o in result.outcomes
                                    if o.status == "failed" for hint in o.mistakes],  # the judge's names
                          timings=timings)
        except Stopped:
            shutil.rmtree(scratch, ignore_errors=True)
            raise
        except Exception as error:  # the grader's own failure on this submission: its row says why, the rest go on
            _drop_sandbox()
            record = _row(job, error=f"{type(error).__name__}: {error}"[:2000], traceback=traceback.format_exc()[-4000:])
    record["seconds"] = round(time.perf_counter() - t0, 3)
    record["batch_worker_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    record["worker"] = {"pid": os.getpid(), "nth": getattr(_local, "count", 0)}  # benchmarks: growth per worker
    if _stop["signum"]:  # noted while this grading ran: whatever it holds may be the signal's doing
        shutil.rmtree(scratch, ignore_errors=True)
        raise Stopped(_stop["signum"])
    store.commit(job.name, scratch, record)
    return record


def _note(signum, frame) -> None:
    _stop["signum"] = signum


def _worker_exit(signum, frame) -> None:
    """SIGTERM from the batch: the sandbox's boxes go first, then this process, whatever it was doing."""
    try:
        _drop_sandbox()
    finally:
        os._exit(128 + signum)


def _warm() -> None:
    """A pool worker's start: a Ctrl-C to the process group is noted, not raised (a KeyboardInterrupt inside
    pytest would end the grading early, and that partial result look final); the batch then terminates it.
    Then the grader's imports, before the first submission's clock starts."""
    signal.signal(signal.SIGINT, _note)
    signal.signal(signal.SIGTERM, _worker_exit)
    import autograder.grade  # noqa: F401


def _stopping() -> None:
    if _stop["signum"]:
        raise Stopped(_stop["signum"])


def _kill_children(sig: int) -> None:
    for child in multiprocessing.active_children():
        if child.pid is not None:
            try:
                os.kill(child.pid, sig)
            except ProcessLookupError:
                pass


@contextmanager
def stop_on_signals():
    """In the batch's main process: SIGINT and SIGTERM ask the batch to stop (Stopped is raised between
    results); a second one terminates the workers and exits at once (130 or 143)."""

    def handler(signum, frame):
        if _stop["signum"]:
            _kill_children(signal.SIGKILL)
            os._exit(128 + signum)
        _stop["signum"] = signum

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def run_local(jobs: list[Job], workers: int, announce: Callable[[int], None]) -> Iterator[dict]:
    """Records as they finish. A worker process that dies (killed, out of memory) breaks the pool: the jobs it
    took down are run again once in a fresh pool, then reported as grader error rows. On a stop, the workers are
    terminated at once (a grading in flight leaves no record)."""
    pending, tries = list(jobs), {j.name: 0 for j in jobs}
    announce(workers)
    while pending:
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=_warm) as pool:
            futures = {pool.submit(grade_one, job): job for job in pending}
            pending = []
            try:
                waiting = set(futures)
                while waiting:
                    _stopping()
                    done, waiting = wait(waiting, timeout=POLL, return_when=FIRST_COMPLETED)
                    for future in done:
                        job = futures[future]
                        try:
                            yield future.result()
                        except BrokenProcessPool:
                            tries[job.name] += 1
                            if tries[job.name] < 2:
                                pending.append(job)
                            else:
                                yield _committed(job, "the batch worker died while grading it (twice)")
            except BaseException:
                pool.shutdown(wait=False, cancel_futures=True)
                _kill_children(signal.SIGTERM)
                raise


def _committed(job: Job, error: str) -> dict:
    from autograder.batch.store import Store

    store, record = Store(Path(job.out)), _row(job, error=error)
    store.commit(job.name, store.scratch(job.name), record)
    return record


# A LocalCluster's Dask settings. Dask's defaults suit long numeric tasks watched from a dashboard; a grading is
# a thread that mostly waits on its GL worker, on 2 cores shared with that worker. Measured on 01_mapping, 40
# submissions, -j 2 (benchmarks/bench_batch.py): the worker's 10 ms stack sampler alone made the batch 25.4 s
# instead of 21.7; idle, a cluster's periodic checks (the 20 ms event-loop tick, the 100 ms memory monitor, the
# 500 ms system monitor) took 2.1 s of CPU in 20 s, 0.33 s with these intervals.
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def _dask_warm() -> None:
    """A Dask worker's counterpart of the pool's warm-up: the grader's imports before the first submission."""
    import autograder.grade  # noqa: F401


def run_dask(jobs: list[Job], scheduler: str | None, workers: int,
             announce: Callable[[int], None]) -> Iterator[dict]:
    """The same unit on a Dask cluster: `scheduler` is its address (a Slurm or PBS cluster from dask-jobqueue
    gives one), or None for a LocalCluster of `workers` processes on this machine. `announce` gets the
    cluster's own count of workers. On a stop, the futures are cancelled (a LocalCluster's workers are shut
    down with it; a task already running on a remote worker may still commit its finished record)."""
    try:
        import dask
        from dask.distributed import Client, LocalCluster
    except ImportError:
        from framework.errors import TexglError

        raise TexglError("the dask executor needs Dask: pip install 'texgl[dask]'", where="--executor") from None
    with ExitStack() as stack:
        if scheduler is None:  # a remote cluster keeps its own settings (the README says which to set)
            stack.enter_context(dask.config.set(LOCAL_CLUSTER_CONFIG))
        address = scheduler or stack.enter_context(
            LocalCluster(n_workers=workers, threads_per_worker=1, processes=True))
        try:
            client = stack.enter_context(Client(address, timeout="30s"))
        except (OSError, TimeoutError) as error:
            from framework.errors import TexglError

            raise TexglError(f"no Dask scheduler answers at {scheduler} ({error})", where="--scheduler") from None
        announce(len(client.scheduler_info().get("workers", {})))
        client.run(_dask_warm)
        waiting = client.map(grade_one, jobs, pure=False)
        try:
            while waiting:
                _stopping()
                done = [f for f in waiting if f.done()]
                waiting = [f for f in waiting if not f.done()]
                for future in done:
                    yield future.result()
                if not done:
                    time.sleep(POLL)
        except BaseException:
            client.cancel(waiting)
            raise


def execute(jobs: list[Job], workers: int, executor: str = "local", scheduler: str | None = None,
            progress: Callable[[Iterable[dict]], Iterable[dict]] = lambda it: it,
            announce: Callable[[int], None] = lambda n: None) -> list[dict]:
    """The jobs' records, as they finish. Raises Stopped when a signal asked the batch to stop."""
    _stopping()
    if not jobs:  # nothing to grade: no pool, no cluster
        return []
    stream = (run_dask(jobs, scheduler, workers, announce) if executor == "dask"
              else run_local(jobs, workers, announce))
    return list(progress(stream))

