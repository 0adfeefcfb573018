"""Run time of each shipped scene: `python benchmarks/bench_scenes.py [--runs N] [--json]` (same as `texgl bench`).

The logic lives in framework/bench.py so that the `texgl bench` command can run it too.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # run from a checkout without installing

from framework.bench.scene_times import add_arguments, main  # noqa: E402
from framework.errors import TexglError  # noqa: E402

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--backend", choices=("auto", "egl", "osmesa"))
    add_arguments(parser)
    args = parser.parse_args()
    try:
        sys.exit(main(args, args.backend))
    except TexglError as error:
        print(f"bench_scenes: error: {error}", file=sys.stderr)
        sys.exit(2)
