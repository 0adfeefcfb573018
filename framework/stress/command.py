"""`texgl stress [--hooks DIR] [--hook NAME …] [--json] [--out DIR] [--quick]`: the tables of cases.py's groups,
measured here.

It measures against the oracles, which the student package leaves out: the CLI calls it as instructors'."""

from __future__ import annotations

import argparse
from collections.abc import Callable
import json
from pathlib import Path

from framework.errors import TexglError
from framework.hooks import SOLUTIONS


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--hooks", type=Path, default=SOLUTIONS,
                   help="a folder with ASSIGNMENT/hook files (default: solutions/)")
    p.add_argument("--hook", action="append", metavar="NAME", help="only this hook (repeatable)")
    p.add_argument("--json", action="store_true", help="JSON instead of the tables")
    p.add_argument("--out", type=Path, metavar="DIR", help="also write stress.md and stress.json here")
    p.add_argument("--quick", action="store_true",
                   help="without the large groups (summed-area tables of 4096² and 8192²: GiBs, a minute)")


def main(args: argparse.Namespace, open_context: Callable) -> int:
    """open_context: the GL context, opened once the options are known good."""
    from framework.stress import cases, measure, table  # the oracles: not in the student package

    wanted = args.hook or list(cases.BUILDERS)
    unknown = [h for h in wanted if h not in cases.BUILDERS]
    if unknown:
        raise TexglError(f"--hook {unknown[0]}: allowed are {', '.join(cases.BUILDERS)}")
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        raise TexglError(f"--out {args.out}: a file (allowed: a folder, made if missing)")
    if not args.hooks.is_dir():
        raise TexglError(f"--hooks {args.hooks}: not a folder (allowed: a folder with ASSIGNMENT/hook files)")
    from framework.probe import Prober

    context = open_context()
    prober = Prober(context.gl)
    outcomes = []
    for group in cases.groups(wanted, large=not args.quick):
        outcomes.append(measure.run(prober, args.hooks, group))
        del group  # before the next is built: a large group holds GiBs
    device = f"{context.gl.info['GL_RENDERER']} ({context.backend})"
    data, text = json.dumps(table.as_json(outcomes, device), indent=1), table.text(outcomes, device)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "stress.json").write_text(data + "\n")
        (args.out / "stress.md").write_text(text + "\n")
    print(data if args.json else text)
    return 0
