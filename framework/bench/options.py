"""`texgl bench`'s options, apart from the bench itself: the CLI builds its parser for every command, and
importing the bench (its scenes, methods, numpy and OpenImageIO) for that cost `texgl grade` a few tenths of
a second at each start."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--quick", action="store_true", help="fewer methods, runs and ground-truth samples (< 1 min)")
    parser.add_argument("--runs", type=int, help="interleaved frames per method (at least 5; default 9, quick 5)")
    parser.add_argument("--size", default="512x512", metavar="WxH", help="render size (default 512x512)")
    parser.add_argument("--out", type=Path, metavar="DIR", help="write bench.json, bench.md and pareto.png here")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    parser.add_argument("--update-readmes", action="store_true",
                        help="write the tables and chart into the READMEs' bench blocks and docs/bench/")
