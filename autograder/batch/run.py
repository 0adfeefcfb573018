"""The per-submission unit (`grade_one`: grade, write the student's folder, return the row) and the executors
that run it: a local pool of worker processes (`-j`), or a Dask cluster. Each batch worker keeps one Sandbox
(its GL worker: imports and a GL context, started once) for many submissions in turn, a fresh numpy runner and
a fresh deadline for each (Sandbox.load), and replaces it every RECYCLE submissions, a safety net: the GL worker
frees what a submission compiled and built when the next is loaded, but a long-lived llvmpipe context is what
ran out of memory before that (a MemoryError in 03's build_sat after many runs)."""

from __future__ import annotations

import os
import resource
import threading
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import ExitStack
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Callable, Iterable, Iterator

RECYCLE = int(os.environ.get("TEXGL_BATCH_RECYCLE", "20"))  # a fresh GL worker costs ~0.3 s: 1.5 % of 20 gradings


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
    return {"name": job.name, "digest": job.digest, "assignment": job.assignment, "status": "error", "error": "",
            "score": 0.0, "max_score": 0.0, "tests": {}, "mistakes": [], "seconds": 0.0, "timings": {}, **fields}


def grade_one(job: Job) -> dict:
    """Grade one submission into OUT/students/NAME/ (atomically) and return its record. Never raises for a
    bad submission: an unreadable one, or one that breaks the grader, is an error row."""
    from autograder.batch.store import Store
    from autograder.grade import grade
    from autograder.report import write_html, write_results

    store = Store(Path(job.out))
    scratch = store.scratch(job.name)
    t0 = time.perf_counter()
    if job.folder is None:
        record = _row(job, error=job.error)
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
            record = _row(job, status="graded", score=round(result.score, 4), max_score=result.max_score,
                          tests={o.nodeid.split("::", 1)[-1]: {"score": round(o.score, 4), "points": o.points,
                                                               "status": o.status} for o in result.outcomes},
                          mistakes=[[o.nodeid.split("::", 1)[-1], hint] for o in result.outcomes
                                    if o.status == "failed" for hint in o.mistakes],  # the judge's names
                          timings=timings)
        except Exception as error:  # the grader's own failure on this submission: its row says why, the rest go on
            _drop_sandbox()
            record = _row(job, error=f"{type(error).__name__}: {error}"[:2000], traceback=traceback.format_exc()[-4000:])
    record["seconds"] = round(time.perf_counter() - t0, 3)
    record["batch_worker_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    record["worker"] = {"pid": os.getpid(), "nth": getattr(_local, "count", 0)}  # benchmarks: growth per worker
    store.commit(job.name, scratch, record)
    return record


def _warm() -> None:
    """A pool worker's start: the grader's imports, before the first submission's clock starts."""
    import autograder.grade  # noqa: F401


def run_local(jobs: list[Job], workers: int) -> Iterator[dict]:
    """Records as they finish. A worker process that dies (killed, out of memory) breaks the pool: the jobs it
    took down are run again once in a fresh pool, then reported as error rows."""
    pending, tries = list(jobs), {j.name: 0 for j in jobs}
    while pending:
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=_warm) as pool:
            futures = {pool.submit(grade_one, job): job for job in pending}
            pending = []
            for future in as_completed(futures):
                job = futures[future]
                try:
                    yield future.result()
                except BrokenProcessPool:
                    tries[job.name] += 1
                    if tries[job.name] < 2:
                        pending.append(job)
                    else:
                        yield _committed(job, "the batch worker died while grading it (twice)")


def _committed(job: Job, error: str) -> dict:
    from autograder.batch.store import Store

    store, record = Store(Path(job.out)), _row(job, error=error)
    store.commit(job.name, store.scratch(job.name), record)
    return record


def run_dask(jobs: list[Job], scheduler: str | None, workers: int) -> Iterator[dict]:
    """The same unit on a Dask cluster: `scheduler` is its address (a Slurm or PBS cluster from dask-jobqueue
    gives one), or None for a LocalCluster of `workers` processes on this machine."""
    try:
        from dask.distributed import Client, LocalCluster, as_completed as dask_completed
    except ImportError:
        from framework.errors import TexglError

        raise TexglError("the dask executor needs Dask: pip install 'texgl[dask]'", where="--executor") from None
    with ExitStack() as stack:
        address = scheduler or stack.enter_context(
            LocalCluster(n_workers=workers, threads_per_worker=1, processes=True))
        try:
            client = stack.enter_context(Client(address, timeout="30s"))
        except (OSError, TimeoutError) as error:
            from framework.errors import TexglError

            raise TexglError(f"no Dask scheduler answers at {scheduler} ({error})", where="--scheduler") from None
        for future in dask_completed(client.map(grade_one, jobs, pure=False)):
            yield future.result()


def execute(jobs: list[Job], workers: int, executor: str = "local", scheduler: str | None = None,
            progress: Callable[[Iterable[dict]], Iterable[dict]] = lambda it: it) -> list[dict]:
    if not jobs:  # nothing to grade: no pool, no cluster
        return []
    stream = run_dask(jobs, scheduler, workers) if executor == "dask" else run_local(jobs, workers)
    return list(progress(stream))

