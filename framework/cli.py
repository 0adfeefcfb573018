"""The `texgl` command: info, render, view, serve, demo, grade (and the instructors': handout, references, bench, stress…).

Bad input exits with code 2 and one message naming the file, the key and what is allowed; `--verbose` adds
the traceback.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import traceback
from pathlib import Path

from framework.errors import TexglError, did_you_mean
from framework.hooks import ROOT
from framework.output_paths import check_output_file

DEMO_SCENES = ROOT / "scenes"


def _context(args: argparse.Namespace):
    from framework.platforms import create_context

    return create_context(args.backend)


def cmd_info(args: argparse.Namespace) -> int:
    isolation = _isolation()  # a level below the minimum asked for is said before a GL context is made
    ctx = _context(args)
    gl = ctx.gl
    info = {
        "backend": ctx.backend, "gl_version": gl.info["GL_VERSION"], "renderer": gl.info["GL_RENDERER"],
        "vendor": gl.info["GL_VENDOR"], "max_texture_size": gl.info["GL_MAX_TEXTURE_SIZE"],
        "max_anisotropy": gl.max_anisotropy, "compute_shaders": gl.version_code >= 430,
    }
    ctx.release()
    info.update(isolation)
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        for k, v in info.items():
            for line in (v if isinstance(v, list) else [v]):
                print(f"{k:17} {line}")
    return 0


def _isolation() -> dict:
    """The isolation level a grading would run at here, and its warnings (autograder/isolation/): a level
    below TEXGL_SANDBOX_MIN or TEXGL_SANDBOX_STRICT is bad input, so that a set-up script stops on it."""
    from autograder.isolation import IsolationError, choose, fresh_uids
    from autograder.isolation.cgroups import available

    try:
        level, warnings = choose()
    except IsolationError as error:
        raise TexglError(str(error), where=error.where) from None
    return {"isolation": level, "fresh_uids": fresh_uids(), "cgroups": available() or "none",
            "isolation_warnings": warnings}


def _scene(path: Path):
    """A scene file the user named, with something in it: an empty file or one without objects (a misspelt
    [[object]]) would render the background alone without a word (the framework's own tests render such scenes)."""
    from framework.scene import load_scene

    scene = load_scene(path)
    if not scene.objects:
        raise TexglError("none; a scene draws at least one object ([[objects]] with a shape, as in "
                         "scenes/sphere.toml)", file=path, where="objects")
    return scene


def _load(args: argparse.Namespace, path: Path):
    from framework.scene.load import parse_size

    scene = _scene(path)
    if args.size is not None:  # an empty --size is an error, not "no override"
        scene = dataclasses.replace(scene, size=parse_size(args.size))
    return scene


def _hooks(args: argparse.Namespace, needed: tuple[str, ...] = ()):
    """The hook resolver of --hooks DIR|ZIP (checked against the `needed` hook files), --solution or the stubs."""
    from framework.hooks import hook_folder, resolver

    if args.solution:
        require_instructor("--solution", "option", "compare with the reference instead: texgl render NAME --compare")
    if not args.hooks:
        return resolver(solution=args.solution)

    def say(note: str) -> None:
        print(f"texgl: note: {note}", file=sys.stderr)

    hooks = hook_folder(Path(args.hooks), needed)
    for note in hooks.notes:
        say(note)
    return resolver(hooks=hooks, say=say)


def _renderer(args: argparse.Namespace, needed: tuple[str, ...] = ()):
    from framework.renderer import Renderer

    hooks = _hooks(args, needed)  # a hook folder that will not do is said before a GL context is made
    return Renderer(_context(args), hooks)


def _render_compare(args: argparse.Namespace) -> int:
    """SCENE (a public test's scene) rendered at its reference's size, beside the reference and their diff."""
    from autograder.side_by_side import find, side_by_side
    from framework.features import plan_scene
    from framework.scene import load_scene
    from framework.textures.image_file import read_image, write_image

    if args.size is not None:
        raise TexglError("the render has the reference image's size: leave out --size", where="--compare")
    if args.plan:
        raise TexglError("renders and compares, it prints no plan: leave out --plan", where="--compare")
    scene_file, reference_file = find(args.scene)
    reference = read_image(reference_file)
    scene = dataclasses.replace(load_scene(scene_file), size=(reference.shape[1], reference.shape[0]))
    out = Path(args.output) if args.output else Path("out") / f"{scene_file.stem}_compare.png"
    if out.suffix.lower() not in (".png", ".exr"):
        raise TexglError(f'"{out}": --compare writes .png or .exr', where="-o")
    check_output_file(out, "-o")
    renderer = _renderer(args, plan_scene(scene).hook_files())
    image, measures = side_by_side(renderer.render(scene).pixels, reference)
    write_image(out, image)
    print(f"{out}: your render | the reference | the difference ×16  ({measures})")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    from framework.features import plan_scene

    if args.compare:
        return _render_compare(args)
    scene = _load(args, Path(args.scene))
    plan = plan_scene(scene)
    if args.plan:
        print(plan.to_json())
        return 0
    out = Path(args.output) if args.output else Path("out") / (Path(args.scene).stem + ".png")
    if out.suffix.lower() not in (".png", ".exr", ".jpg", ".jpeg", ".tif", ".tiff", ".hdr"):
        raise TexglError(f'"{out}": unknown image type; use .png, .exr, .jpg, .tif or .hdr', where="-o")
    check_output_file(out, "-o")
    renderer = _renderer(args, plan.hook_files())
    renderer.render(scene, plan).save(out)
    print(f"{out}  ({scene.size[0]}×{scene.size[1]}, {renderer.context.backend})")
    return 0


def require_display(command: str) -> None:
    """A window needs an X or Wayland display: without one, glfw prints its own error before ours."""
    import os

    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise TexglError(f"texgl {command} opens a window and there is no display here (DISPLAY is not set): run "
                         f"`xvfb-run -a texgl {command} ...` for a virtual one, or `texgl serve SCENE` and open the "
                         "page it prints in a browser")


def cmd_view(args: argparse.Namespace) -> int:
    from framework.look import target
    from framework.features import plan_scene
    from framework.viewer import KEYS, view

    if unknown := sorted(set(args.keys) - set(KEYS)):
        raise TexglError(f"{''.join(unknown)!r}: the keys are 1, 2, 3, space, +, -, 0, r, s, q", where="--keys")
    shown = target(args.scene)
    hooks = _hooks(args, plan_scene(_scene(shown.scene)).hook_files() if args.hooks else ())
    require_display("view")  # after what the command line itself got wrong
    screenshot = Path(args.screenshot) if args.screenshot else None
    return view(shown, hooks, frames=args.frames, screenshot=screenshot, keys=args.keys)


def cmd_serve(args: argparse.Namespace) -> int:
    from framework.look import target
    from framework.serve.server import serve

    if not 0 <= args.port <= 65535:
        raise TexglError(f"{args.port}: a port number, 0 (any free one) to 65535", where="--port")
    shown = target(args.scene)
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"texgl serve: listening on {args.host}: anyone who reaches this machine sees your work")
    from framework.features import plan_scene

    needed = plan_scene(_scene(shown.scene)).hook_files() if args.hooks else ()
    return serve(shown, _renderer(args, needed), host=args.host, port=args.port)


def cmd_demo(args: argparse.Namespace) -> int:
    out = Path(args.out)
    scenes = sorted(DEMO_SCENES.glob("*.toml"))
    renderer = _renderer(args)
    for path in scenes:
        scene = _load(args, path)
        renderer.render(scene).save(out / (path.stem + ".png"))
    print(f"rendered {len(scenes)} scenes into {out.resolve()}/ with {renderer.context.backend}")
    return 0


def cmd_handout(args: argparse.Namespace) -> int:
    from framework import handout
    from framework.hooks import ASSIGNMENTS, SOLUTIONS

    require_instructor("texgl handout")
    names = args.assignments or sorted(p.name for p in SOLUTIONS.iterdir() if p.is_dir())
    for name in names:
        if not (SOLUTIONS / name).is_dir():
            allowed = ", ".join(sorted(p.name for p in SOLUTIONS.iterdir() if p.is_dir()))
            raise TexglError(f'no assignment "{name}" in solutions/{did_you_mean(name, allowed.split(", "))}; '
                             f'there are: {allowed}', where="ASSIGNMENT")
        written = handout.write(SOLUTIONS / name, ASSIGNMENTS / name, force=args.force)
        print(f"assignments/{name}: {len(written)} file(s) written" + (f" ({', '.join(written)})" if written else ""))
    return 0


def cmd_package_student(args: argparse.Namespace) -> int:
    from framework import student_package

    require_repository("package-student")
    require_instructor("texgl package-student")
    written = student_package.write(Path(args.dir), force=args.force)
    print(f"{args.dir}: the student repository, {len(written)} files (public tests and references only; "
          "no solutions/, hidden tests or hidden references)")
    return 0


def require_repository(command: str) -> None:
    """texgl runs from its repository (an editable install, or PYTHONPATH): the scenes, assignments,
    autograder tests and references are files beside framework/, not package data. A non-editable install
    (`pip install .`) has only the Python packages: say so rather than fail on a missing file later."""
    from framework.hooks import ROOT

    missing = [p for p in ("assignments", "scenes", "autograder/assignments") if not (ROOT / p).is_dir()]
    if missing:
        raise TexglError(f"texgl {command} needs the texgl repository (or the student package) around it, and "
                         f"{ROOT} has no {', '.join(p + '/' for p in missing)}: texgl is used from its repository: "
                         "`pip install -e .` in it (a plain `pip install .` copies only the Python code)")


def require_instructor(what: str, kind: str = "command", instead: str = "") -> None:
    """The student package has no solutions/: say that `what` is the instructors', in one line (exit 2)."""
    from framework.hooks import SOLUTIONS

    if not SOLUTIONS.is_dir():
        raise TexglError(f"{what} is an instructors' {kind}; it needs the instructor's repository (this is the "
                         f"student package, without solutions/){'; ' + instead if instead else ''}")


def cmd_bench(args: argparse.Namespace) -> int:
    from framework.bench import command

    require_instructor("texgl bench", instead="its tables are in the instructors' docs/bench.md")  # it runs the solutions
    return command.main(args, args.backend)


def cmd_stress(args: argparse.Namespace) -> int:
    from framework.stress import command

    require_instructor("texgl stress")
    return command.main(args, lambda: _context(args))


def cmd_grade(args: argparse.Namespace) -> int:
    from autograder import cli as grader

    require_repository("grade")
    return grader.grade_command(args)


def cmd_classroom(args: argparse.Namespace) -> int:
    from autograder import cli as grader

    require_repository("classroom")
    return grader.classroom_command(args)


def cmd_grade_batch(args: argparse.Namespace) -> int:
    from autograder import cli as grader

    require_repository("grade-batch")
    require_instructor("texgl grade-batch")
    return grader.grade_batch_command(args)


def cmd_references(args: argparse.Namespace) -> int:
    from autograder import cli as grader

    require_repository("references")
    require_instructor("texgl references")
    return grader.references_command(args)


def cmd_gradescope(args: argparse.Namespace) -> int:
    from autograder import cli as grader

    require_instructor("texgl gradescope")
    return grader.gradescope_command(args)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="texgl", description="Textures and aliasing: render, look, grade.")
    parser.add_argument("--verbose", action="store_true", help="show tracebacks")
    parser.add_argument("--backend", choices=("auto", "egl", "osmesa"),
                        help="headless OpenGL backend (default: $TEXGL_BACKEND or auto: EGL, then OSMesa)")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("info", help="the OpenGL backend, version, renderer and limits")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_info)

    def hook_options(p: argparse.ArgumentParser) -> None:
        g = p.add_mutually_exclusive_group()
        g.add_argument("--hooks", metavar="DIR", help="render with the hook files in DIR (a folder, or a zip of it)")
        g.add_argument("--solution", action="store_true", help="render with the reference solutions")
        p.add_argument("--size", metavar="WxH", help="override the scene's image size")

    p = sub.add_parser("render", help="render a scene file")
    p.add_argument("scene")
    p.add_argument("-o", "--output", help="output image (.png, .exr, ...); default out/SCENE.png")
    p.add_argument("--plan", action="store_true", help="print the render plan as JSON and stop")
    p.add_argument("--compare", action="store_true",
                   help="SCENE is a public test's scene (its name: texgl render sphere --compare): your render, the "
                        "reference image and their diff, side by side in one PNG (default out/SCENE_compare.png)")
    hook_options(p)
    p.set_defaults(run=cmd_render)

    p = sub.add_parser("view", help="show a scene in a window; it re-renders when the scene or a hook changes; "
                       "NAME (a public test's scene): with its reference and the difference (keys 1, 2, 3, space)")
    p.add_argument("scene", metavar="SCENE|NAME")
    p.add_argument("--frames", type=int, help="close after this many frames (for scripts)")
    p.add_argument("--keys", default="", help="keys to press first, one character each (for scripts): "
                   "1 2 3 modes, space flip, + - 0 zoom")
    p.add_argument("--screenshot", metavar="PNG", help="save what the window shows when it closes")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--hooks", metavar="DIR", help="render with the hook files in DIR (a folder, or a zip of it)")
    g.add_argument("--solution", action="store_true", help="render with the reference solutions")
    p.set_defaults(run=cmd_view)

    p = sub.add_parser("serve", help="what view shows, on a local web page (no display needed): your render, the "
                       "reference, the difference, a slider, zoom, pixel values, the last grade's failing tests")
    p.add_argument("scene", metavar="SCENE|NAME")
    p.add_argument("--port", type=int, default=8765, help="default 8765; 0: any free port")
    p.add_argument("--host", default="127.0.0.1", help="the address to listen on (default 127.0.0.1: this machine "
                   "only; over SSH, forward the port: ssh -L 8765:127.0.0.1:8765 HOST)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--hooks", metavar="DIR", help="render with the hook files in DIR")
    g.add_argument("--solution", action="store_true", help="render with the reference solutions")
    p.set_defaults(run=cmd_serve)

    p = sub.add_parser("handout", help="generate the student version in assignments/ from solutions/")
    p.add_argument("--stubs", action="store_true", required=True, help="replace solution blocks by their stubs")
    p.add_argument("--force", action="store_true", help="replace files changed since they were generated")
    p.add_argument("assignments", nargs="*", metavar="ASSIGNMENT")
    p.set_defaults(run=cmd_handout)

    p = sub.add_parser("demo", help="render every scene in scenes/ into out/")
    p.add_argument("--out", default="out")
    hook_options(p)
    p.set_defaults(run=cmd_demo)

    p = sub.add_parser("grade", help="grade a submission: table, score, results.json, JUnit, HTML report")
    p.add_argument("assignment", metavar="ASSIGNMENT")
    p.add_argument("--submission", metavar="DIR", help="the hook folder, or a zip of it (default "
                   "assignments/ASSIGNMENT)")
    p.add_argument("--results", metavar="FILE", help="write Gradescope's results.json (default "
                   "out/grade/ASSIGNMENT/results.json)")
    p.add_argument("--report", metavar="FILE", help="write the HTML report (default out/grade/ASSIGNMENT/report.html)")
    p.add_argument("--junit", metavar="FILE", help="write JUnit XML")
    p.add_argument("--hidden", action="store_true", help="run the hidden tests too")
    p.add_argument("-k", metavar="EXPR", dest="select", help="run only the tests whose names match EXPR (pytest's "
                   "-k: `-k cylinder`, `-k 'sat and not box'`): a check of the hooks at hand, whose score is "
                   "theirs alone")
    p.add_argument("--artifacts", metavar="DIR", help="where diff images go (default out/grade)")
    p.add_argument("--classroom-output", metavar="FILE", help="append GitHub Classroom's runner result "
                   "(result=BASE64) to FILE, as a workflow step does to $GITHUB_OUTPUT (texgl classroom)")
    p.set_defaults(run=cmd_grade)

    p = sub.add_parser("classroom", help="write GitHub Classroom's autograding workflow for an assignment")
    p.add_argument("assignment", metavar="ASSIGNMENT")
    p.add_argument("-o", "--output", default=".github/workflows/classroom.yml", metavar="FILE",
                   help="default .github/workflows/classroom.yml")
    p.add_argument("--force", action="store_true", help="replace FILE if it exists")
    p.set_defaults(run=cmd_classroom)

    p = sub.add_parser("grade-batch", help="grade a class: a folder of submission folders or zips (or "
                       "Gradescope's export), in parallel, resumable; class CSV, JSON and HTML")
    p.add_argument("submissions", metavar="SUBMISSIONS")
    p.add_argument("--assignment", required=True)
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("-j", "--jobs", type=int, default=1, help="workers at once (default 1)")
    p.add_argument("--hidden", action="store_true", help="run the hidden tests too")
    p.add_argument("--force", action="store_true", help="regrade every submission, done or not")
    p.add_argument("--timeout", type=float, default=120.0, metavar="S",
                   help="seconds one submission may take in all (default 120; a healthy one takes under 10)")
    p.add_argument("--executor", choices=("local", "dask"), default="local")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler (default: a LocalCluster of -j workers)")
    p.set_defaults(run=cmd_grade_batch)

    p = sub.add_parser("references", help="render the autograder's reference images from solutions/")
    p.add_argument("assignments", nargs="*", metavar="ASSIGNMENT")
    p.add_argument("--check", action="store_true", help="only check that the committed references are current")
    p.set_defaults(run=cmd_references)

    p = sub.add_parser("gradescope", help="package an assignment's autograder as Gradescope's zip")
    p.add_argument("assignment", metavar="ASSIGNMENT")
    p.add_argument("-o", "--output", default="autograder.zip")
    p.add_argument("--isolation", choices=("bwrap", "uid-fallback"), default="uid-fallback",
                   help="the weakest isolation level Gradescope's machine may grade at: setup.sh fails the build "
                        "below it (default uid-fallback; Docker's default profile allows no namespaces)")
    p.set_defaults(run=cmd_gradescope)

    p = sub.add_parser("package-student", help="write the student repository into DIR: no solutions, no hidden "
                       "tests or references")
    p.add_argument("dir", metavar="DIR", help="an empty or new folder outside this repository")
    p.add_argument("--force", action="store_true", help="write into DIR even if it is not empty")
    p.set_defaults(run=cmd_package_student)

    p = sub.add_parser("bench", help="run time against error of every filtering method, and what each feature costs")
    from framework.bench.options import add_arguments

    add_arguments(p)
    p.set_defaults(run=cmd_bench)

    p = sub.add_parser("stress", help="every solution hook against its float64 oracle on adversarial inputs: "
                                      "max error, worst input, NaN/Inf and out-of-range results, a table per hook")
    from framework.stress.command import add_arguments as stress_arguments

    stress_arguments(p)
    p.set_defaults(run=cmd_stress)
    for p in sub.choices.values():  # `texgl grade X --verbose` as well as `texgl --verbose grade X`
        p.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS, help="show tracebacks")
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except TexglError as error:
        if args.verbose:
            traceback.print_exc()
        print(f"texgl: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
