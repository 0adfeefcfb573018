"""`texgl grade` and `texgl references` (framework/cli.py parses, this runs)."""

from __future__ import annotations

import argparse
from pathlib import Path

from framework.errors import TexglError
from framework.hooks import ASSIGNMENTS, SOLUTIONS


def _check_assignment(name: str) -> None:
    from autograder.plugin import TESTS

    known = sorted(p.name for p in TESTS.iterdir() if p.is_dir() and not p.name.startswith(("_", ".")))
    if name not in known:
        raise TexglError(f'no assignment "{name}"; there are: {", ".join(known)}', where="ASSIGNMENT")


def _shown(folder: Path) -> str:
    """A folder as the person at the terminal would write it: relative to where they are, when inside it."""
    folder = folder.resolve()
    return folder.relative_to(Path.cwd()).as_posix() if folder.is_relative_to(Path.cwd()) else str(folder)


def grade_command(args: argparse.Namespace) -> int:
    from autograder.grade import grade, table
    from autograder.report import write_html, write_junit, write_results
    from autograder.sandbox import WorkerError

    from autograder.isolation import IsolationError, choose

    _check_assignment(args.assignment)
    try:
        choose()  # a level asked for that cannot run here is bad input, said before any test runs
    except IsolationError as error:
        raise TexglError(str(error), where=error.where) from None
    submission = Path(args.submission) if args.submission else None
    if submission is not None and not submission.is_dir():
        raise TexglError(f"submission folder not found (resolved to {submission.resolve()})", where="--submission")
    print(f"grading {_shown(submission)} (--submission)" if submission is not None
          else f"grading {_shown(ASSIGNMENTS / args.assignment)} (your hooks)")
    try:
        result = grade(args.assignment, submission, hidden=args.hidden,
                       artifacts=Path(args.artifacts) if args.artifacts else Path("out/grade"))
    except WorkerError as error:
        raise TexglError(f"the grading worker failed: {error}") from None
    print(table(result))
    for option, writer in ((args.results, write_results), (args.junit, write_junit), (args.report, write_html)):
        if option:
            writer(result, Path(option))
            print(f"wrote {option}")
    return 0 if result.all_passed else 1


def references_command(args: argparse.Namespace) -> int:
    from autograder import recording, references
    from autograder.sandbox import Sandbox

    names = args.assignments or references.assignments()
    for name in names:
        if name not in references.assignments() or not (SOLUTIONS / name).is_dir():
            raise TexglError(f'no assignment "{name}" with scenes and solutions; there are: '
                             f'{", ".join(references.assignments())}', where="ASSIGNMENT")
    problems = []
    with Sandbox() as sandbox:
        for name in names:
            if args.check:
                problems += references.check(name, sandbox)
            else:
                written = references.write(name, sandbox)
                print(f"autograder/references/{name}: {len(written)} file(s): images, the oracles' recordings, "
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


def grade_batch_command(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from autograder.batch import discover, report, run, similarity, store
    from autograder.isolation import IsolationError, choose, close_to_boxes, sweep
    from autograder.submission import expected_files

    _check_assignment(args.assignment)
    try:
        level, _ = choose()
    except IsolationError as error:
        raise TexglError(str(error), where=error.where) from None
    root, out = Path(args.submissions), Path(args.out)
    if not root.is_dir():
        raise TexglError(f"not a folder of submissions (resolved to {root.resolve()})", where="SUBMISSIONS")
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
        entries = discover.discover(root, out / "unpacked")
    except ValueError as error:
        raise TexglError(str(error), where="SUBMISSIONS") from None
    jobs = []
    for e in entries:
        d = store.digest(e, args.assignment, args.hidden)
        if args.force or not kept.done(e.name, d):
            jobs.append(run.Job(e.name, str(e.folder) if e.folder else None, e.error, d, args.assignment,
                                args.hidden, str(out), args.timeout))
    print(f"{len(entries)} submissions in {_shown(root)}: {len(entries) - len(jobs)} already graded, "
          f"{len(jobs)} to grade with {args.jobs} worker(s) ({args.executor})")
    try:
        run.execute(jobs, args.jobs, args.executor, args.scheduler,
                    progress=lambda it: tqdm(it, total=len(jobs), unit="sub", disable=not jobs))
    finally:
        sweep()  # what the boxes of a batch worker that died (killed, out of memory) left: processes, files
    records = [r for r in (kept.record(e.name) for e in entries) if r is not None]
    folders = {e.name: e.folder for e in entries if e.folder is not None}
    stubs = {f: (ASSIGNMENTS / args.assignment / f).read_text() for f in expected_files(args.assignment)
             if (ASSIGNMENTS / args.assignment / f).is_file()}
    pairs = similarity.similar_pairs(folders, expected_files(args.assignment), stubs)
    report.write_class(out, args.assignment, records, pairs)
    errors = sum(r["status"] == "error" for r in records)
    print(f"{len(records)} rows ({errors} error rows), {len(pairs)} similar pair(s): "
          f"{_shown(out)}/class.csv, class.json, class.html")
    return 0
