"""`texgl grade` and `texgl references` (framework/cli.py parses, this runs)."""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

from framework.errors import TexglError, did_you_mean
from framework.hooks import ASSIGNMENTS, SOLUTIONS
from framework.output_paths import check_output_file, check_output_folder, write_failed


def _check_assignment(name: str, where: str = "ASSIGNMENT") -> None:
    from autograder.assignments import names

    known = names()
    if name not in known:
        raise TexglError(f'no assignment "{name}"{did_you_mean(name, known)}; there are: {", ".join(known)}',
                         where=where)


def _shown(folder: Path) -> str:
    """A folder as the person at the terminal would write it: relative to where they are, when inside it."""
    folder = folder.resolve()
    return folder.relative_to(Path.cwd()).as_posix() if folder.is_relative_to(Path.cwd()) else str(folder)


def grade_command(args: argparse.Namespace) -> int:
    from autograder.isolation import IsolationError, choose
    from autograder.sandbox import Sandbox, WorkerError
    from autograder.submission import SubmissionError, read_submission

    _check_assignment(args.assignment)
    try:
        choose()  # a level asked for that cannot run here is bad input, said before any test runs
    except IsolationError as error:
        raise TexglError(str(error), where=error.where) from None
    submission = Path(args.submission) if args.submission else None
    if submission is not None:
        try:  # said now, in one line; the grading reads it again, by the same rules
            read_submission(submission, args.assignment)
        except SubmissionError as error:
            raise TexglError(str(error), where="--submission") from None
    outputs = [(flag, Path(path)) for flag, path in (("--results", args.results), ("--junit", args.junit),
                                                      ("--report", args.report),
                                                      ("--classroom-output", args.classroom_output)) if path]
    for flag, path in outputs:
        check_output_file(path, flag)
    artifacts = Path(args.artifacts) if args.artifacts else Path("out/grade")
    check_output_folder(artifacts, "--artifacts")
    print(f"grading {_shown(submission)} (--submission)" if submission is not None
          else f"grading {_shown(ASSIGNMENTS / args.assignment)} (your hooks)")
    try:
        with Sandbox() as sandbox:
            sandbox.spawn()  # the GL worker starts while pytest is imported: the grader's start overlaps its own
            from autograder import classroom
            from autograder.grade import SelectionError, grade, table
            from autograder.report import write_html, write_junit, write_results

            result = grade(args.assignment, submission, hidden=args.hidden, sandbox=sandbox, artifacts=artifacts,
                           select=args.select)
    except WorkerError as error:
        raise TexglError(f"the grading worker failed: {error}") from None
    except SelectionError as error:
        raise TexglError(str(error), where="-k") from None
    print(table(result))
    writers = {"--results": write_results, "--junit": write_junit, "--report": write_html,
               "--classroom-output": classroom.append_output}
    for flag, path in outputs:
        writer = writers[flag]
        try:
            writer(result, path)
        except OSError as error:
            raise write_failed(path, flag, error) from None
        print(f"wrote {path}")
    # and by default the HTML report and results.json (`texgl serve` lists the last grade's failing tests), where
    # the current folder allows: not writing them never changes the grade
    own = Path("out/grade") / args.assignment
    for given, default, writer in ((args.results, own / "results.json", write_results),
                                   (args.report, own / "report.html", write_html)):
        if not given:
            try:
                writer(result, default)
                print(f"wrote {default}")
            except OSError as error:
                print(f"could not write {default} ({error.strerror or error}): give --report or --results elsewhere")
    return 0 if result.all_passed else 1


def references_command(args: argparse.Namespace) -> int:
    from autograder import recording, references
    from autograder.assignments import get
    from autograder.sandbox import Sandbox

    known = references.assignments()
    names = args.assignments or known
    for name in names:
        if name not in known or not (SOLUTIONS / name).is_dir():
            raise TexglError(f'no assignment "{name}" with scenes and solutions{did_you_mean(name, known)}; '
                             f'there are: {", ".join(known)}', where="ASSIGNMENT")
    problems = []
    with Sandbox() as sandbox:
        for name in names:
            if args.check:
                problems += references.check(name, sandbox)
            else:
                written = references.write(name, sandbox)
                print(f"{get(name).relative}/references: {len(written)} file(s): images, the oracles' recordings, "
                      "probes.npz, manifest.json")
                for v in recording.violations(name):
                    print(f"warning: oracle contract: {v}")
    for p in problems:
        print(p)
    return 1 if problems else 0


def gradescope_command(args: argparse.Namespace) -> int:
    from autograder import gradescope

    _check_assignment(args.assignment)
    names = gradescope.build(args.assignment, Path(args.output), args.isolation)
    print(f"{args.output}: {len(names)} files (setup.sh, run_autograder at the root)")
    return 0


def classroom_command(args: argparse.Namespace) -> int:
    from autograder import classroom

    _check_assignment(args.assignment)
    out = Path(args.output)
    if out.exists() and not args.force:
        raise TexglError(f"{out} exists: give --force to replace it", where="-o")
    check_output_file(out, "-o")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(classroom.workflow_text(args.assignment), encoding="utf-8")
    except OSError as error:
        raise write_failed(out, "-o", error) from None
    print(f"{out}: GitHub Classroom's workflow for {args.assignment} (commit it in the template repository; each "
          "push is graded with the public tests and its points reach Classroom)")
    return 0


def grade_batch_command(args: argparse.Namespace) -> int:
    """SIGINT and SIGTERM stop the batch from its first line on (exit 130 or 143, the class files written)."""
    from autograder.batch import run

    with run.stop_on_signals():
        return _grade_batch(args)


def _grade_batch(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from autograder.batch import discover, report, run, similarity, store
    from autograder.isolation import IsolationError, choose, close_to_boxes, sweep
    from autograder.submission import expected_files

    _check_assignment(args.assignment, "--assignment")
    try:
        level, _ = choose()
    except IsolationError as error:
        raise TexglError(str(error), where=error.where) from None
    root, out = Path(args.submissions), Path(args.out)
    if not root.is_dir():
        raise TexglError(f"not a folder of submissions (resolved to {root.resolve()})", where="SUBMISSIONS")
    check_output_folder(out, "--out")
    close_to_boxes(level, root)  # a box must not read the classmates' hook files
    if not args.timeout > 0:
        raise TexglError(f"--timeout {args.timeout:g}: seconds, more than 0", where="--timeout")
    if args.jobs < 1:
        raise TexglError(f"-j {args.jobs}: the number of workers is 1 or more", where="-j")
    if args.scheduler and args.executor != "dask":
        raise TexglError("--scheduler is for --executor dask", where="--scheduler")
    kept = store.Store(out)
    close_to_boxes(level, out)  # nor their reports
    kept.clean()
    try:
        entries = discover.discover(root, args.assignment)
    except ValueError as error:
        raise TexglError(str(error), where="SUBMISSIONS") from None
    jobs = []
    for e in entries:
        d = store.digest(e, args.assignment, args.hidden)
        if args.force or not kept.done(e.name, d):
            jobs.append(run.Job(e.name, str(e.folder) if e.folder else None, e.error, d, args.assignment,
                                args.hidden, str(out), args.timeout, e.status, e.display))
    head = f"{len(entries)} submissions in {_shown(root)}: {len(entries) - len(jobs)} already graded, {len(jobs)} to grade"
    engine = {"executor": args.executor, "workers": 0}

    def announce(workers: int) -> None:  # the pool's or the cluster's own count, once it is up
        engine["workers"] = workers
        print(f"{head} with {workers} worker(s) ({args.executor})", flush=True)

    if not jobs:
        print(f"{head} ({args.executor})")
    stopped = 0
    try:
        run.execute(jobs, args.jobs, args.executor, args.scheduler, announce=announce,
                    progress=lambda it: tqdm(it, total=len(jobs), unit="sub", disable=not jobs))
    except run.Stopped as stop:
        stopped = stop.signum
    finally:
        sweep()  # what the boxes of a batch worker that died (killed, out of memory) left: processes, files
    records = [r for r in (kept.record(e.name) for e in entries) if r is not None]
    folders = {e.name: e.folder for e in entries if e.folder is not None}
    bases = {f: {kind: (top / args.assignment / f).read_text() for kind, top in (("solution", SOLUTIONS),
                 ("stub", ASSIGNMENTS)) if (top / args.assignment / f).is_file()} for f in expected_files(args.assignment)}
    similar = similarity.compare(folders, expected_files(args.assignment), bases)
    report.write_class(out, args.assignment, records, similar, engine)
    not_graded = sum(r["status"] != "graded" for r in records)
    print(f"{len(records)} rows ({not_graded} not graded), {len(similar.pairs)} similar pair(s): "
          f"{_shown(out)}/class.csv, class.json, class.html")
    if stopped:
        left = sum(not kept.done(j.name, j.digest) for j in jobs)
        print(f"stopped by {signal.Signals(stopped).name}: {left} submission(s) not graded; "
              "run the same command again to grade them", file=sys.stderr)
        return 128 + stopped
    return 0
