"""What grading platforms and people read: Gradescope's results.json, JUnit XML, a self-contained HTML report."""

from __future__ import annotations

import base64
import html
import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from autograder.grade import STATUS_ORDER, GradeResult
from framework import strict_json

STUDENT_WARNING = "submission: "  # warnings about what the student sent (autograder/grade.py); the rest: the instructor's
GS_STATUS = {"passed": "passed", "failed": "failed", "not_implemented": "failed", "error": "failed"}


def results_json(result: GradeResult) -> dict:
    tests = []
    for number, o in enumerate(result.outcomes, 1):
        status_text = {"not_implemented": "not implemented", "error": "error"}.get(o.status, o.status)
        broken = "".join(f"\n\n{title}:\n{message}" for title, message in result.broken.items() if title in o.message)
        tests.append({
            "score": round(o.score, 4), "max_score": o.points, "status": GS_STATUS[o.status], "name": o.name,
            "number": str(number), "output": f"{status_text}" + (f"\n{o.message}" if o.message else "") + broken,
            "output_format": "text", "tags": [result.assignment] + (["hidden"] if o.hidden else []),
            "visibility": o.visibility,
            "extra_data": {"nodeid": o.nodeid, "texgl_status": o.status, "seconds": round(o.seconds, 4),
                           "isolation": result.isolation,
                           "images": [dict(name=i.name, **i.comparison.metrics()) for i in o.images]},
        })
    # Gradescope's Autograder Specifications (gradescope-autograders.readthedocs.io/en/latest/specs/, "Controlling
    # Test Case Visibility"): "If test cases are hidden, students will not be able to see their total score. Test
    # cases with visibility set to `hidden` don't affect this, since they should only be used for tests which don't
    # contribute points to the total"; a top-level "visibility" is the default a test's own overrides. So: the
    # graded hidden tests stay after_published (the total waits for publication with them), the top-level default
    # is after_published too (a test without its own setting shows nothing early; a compile error reaches the
    # student in the output of each visible test it fails, above), the top-level `output` holds no score that
    # counts hidden tests, and what is for the instructor (the sandbox's isolation level, its warnings) stays in
    # run_autograder's stdout (`texgl grade` prints them; "stdout_visibility": "hidden") and in extra_data ("extra
    # data to be stored", not shown).
    public = [o for o in result.outcomes if o.visibility == "visible"]
    output = "".join(f"{title}:\n{message}\n\n" for title, message in result.broken.items())
    if len(public) == len(result.outcomes):
        output += f"{result.assignment}: {result.score:.4g} / {result.max_score:g}"
    else:
        output += (f"{result.assignment}: {sum(o.score for o in public):.4g} / {sum(o.points for o in public):g} "
                   f"in the tests shown now; the other tests' results come with the published grades")
    output += f"\nstatus: {result.status}" + (f" ({result.status_reason})" if result.status_reason else "")
    student = [w for w in result.warnings if w.startswith(STUDENT_WARNING)]
    if student:
        output += "\n" + "\n".join(f"warning: {w}" for w in student)
    return {"score": round(result.score, 4), "execution_time": round(result.seconds, 3), "output": output,
            "output_format": "text", "visibility": "after_published", "stdout_visibility": "hidden",
            "tests": tests, "leaderboard": [], "extra_data": {"isolation": result.isolation, "status": result.status,
                                                             "status_reason": result.status_reason}}


def write_atomic(path: Path, data: bytes) -> None:
    """Write `path` whole or not at all: a temporary file beside it, then a rename over it. A reader (Gradescope)
    never sees half a file, and a file that was there is replaced, not written through (a link planted at the
    path is replaced too, never followed)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def write_results(result: GradeResult, path: Path) -> None:
    write_atomic(path, (strict_json.dumps(results_json(result), indent=2) + "\n").encode())


def write_junit(result: GradeResult, path: Path) -> None:
    fails = sum(o.status == "failed" for o in result.outcomes)
    errors = sum(o.status == "error" for o in result.outcomes)
    skipped = sum(o.status == "not_implemented" for o in result.outcomes)
    suite = ET.Element("testsuite", name=f"texgl.{result.assignment}", tests=str(len(result.outcomes)),
                       failures=str(fails + skipped), errors=str(errors), time=f"{result.seconds:.3f}")
    for o in result.outcomes:
        case = ET.SubElement(suite, "testcase", classname=f"{result.assignment}.{Path(o.nodeid.split('::')[0]).stem}",
                             name=o.nodeid.split("::", 1)[-1], time=f"{o.seconds:.3f}")
        ET.SubElement(case, "properties")
        props = case.find("properties")
        for k, v in (("points", o.points), ("score", o.score), ("visibility", o.visibility), ("status", o.status)):
            ET.SubElement(props, "property", name=k, value=str(v))
        if o.status == "failed":
            ET.SubElement(case, "failure", message=o.message.splitlines()[0] if o.message else "failed").text = o.message
        elif o.status == "not_implemented":  # a failure: it scores nothing (a skip would look harmless)
            ET.SubElement(case, "failure", type="not_implemented", message="not implemented").text = o.message
        elif o.status == "error":
            ET.SubElement(case, "error", message=o.message.splitlines()[0] if o.message else "error").text = o.message
    root = ET.Element("testsuites")
    root.append(suite)
    write_atomic(path, ET.tostring(root, encoding="utf-8", xml_declaration=True))


def _png_uri(pixels: np.ndarray) -> str:
    """sRGB-encoded 8-bit PNG as a data: URI, at the render's own size: the page shows it at SCALE×, nearest
    (CSS image-rendering: pixelated), so texels stay visible (encoding it upscaled cost 4× the time: 0.65 s of
    an 01 report)."""
    import OpenImageIO as oiio

    from framework.colour import linear_to_srgb

    rgb = np.clip(linear_to_srgb(np.clip(np.nan_to_num(pixels[..., :3]), 0, 1)), 0, 1)
    img = (rgb * 255 + 0.5).astype(np.uint8)
    import tempfile

    with tempfile.NamedTemporaryFile(suffix=".png") as f:
        oiio.ImageBuf(np.ascontiguousarray(img)).write(f.name)
        data = Path(f.name).read_bytes()
    return "data:image/png;base64," + base64.b64encode(data).decode()


SCALE = 2  # the images' display size, in screen pixels per rendered pixel
CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em;background:#fafafa;color:#222}
h1{font-size:20px}.score{font-size:28px;font-weight:600}
.test{background:#fff;border:1px solid #ddd;border-left:6px solid #999;border-radius:4px;margin:10px 0;padding:8px 12px}
.passed{border-left-color:#2a9d4b}.failed,.error{border-left-color:#d33}.not_implemented{border-left-color:#c0c}
.verdict{font-weight:600;text-transform:uppercase;font-size:12px;margin-right:8px}
pre{white-space:pre-wrap;background:#f3f3f3;padding:6px;margin:6px 0;font-size:12px}
.images{display:flex;gap:10px;flex-wrap:wrap}.images figure{margin:0;text-align:center;font-size:12px}
.images img{image-rendering:pixelated;border:1px solid #ccc;display:block}
.swap{position:relative}.swap img.alt{position:absolute;top:0;left:0;opacity:0}.swap:hover img.alt{opacity:1}
table.m{font-size:12px;border-collapse:collapse}table.m td{padding:1px 8px 1px 0}
"""


def write_html(result: GradeResult, path: Path) -> None:
    label = {"passed": "passed", "failed": "failed", "not_implemented": "not implemented", "error": "error"}
    parts = [f"<!doctype html><html lang='en'><meta charset='utf-8'><title>texgl {html.escape(result.assignment)}"
             f"</title><style>{CSS}</style><body><h1>texgl · {html.escape(result.assignment)} · "
             f"{html.escape(result.submission)}</h1><div class='score'>{result.score:.4g} / {result.max_score:g}"
             f" ({result.percent:.1f} %)</div><p>{sum(o.status == 'passed' for o in result.outcomes)} of "
             f"{len(result.outcomes)} tests passed in {result.seconds:.2f} s. Failures first. Hover the student "
             "image to see the reference in its place.</p>"]
    parts.append(f"<p>Status: <b>{html.escape(result.status)}</b>"
                 + (f" ({html.escape(result.status_reason)})" if result.status_reason else "")
                 + f". Isolation: {html.escape(result.isolation or 'not started')}.</p>")
    for title, message in result.broken.items():
        parts.append(f"<div class='test failed'><b>{html.escape(title)}</b>"
                     f"<pre>{html.escape(message)}</pre></div>")
    for w in result.warnings:
        parts.append(f"<p><b>warning:</b> {html.escape(w)}</p>")
    for o in sorted(result.outcomes, key=lambda o: (STATUS_ORDER[o.status], o.nodeid)):
        parts.append(f"<div class='test {o.status}'><span class='verdict'>{label[o.status]}</span>"
                     f"<b>{html.escape(o.nodeid.split('::', 1)[-1])}</b> — {html.escape(o.name)} "
                     f"<span style='float:right'>{o.score:.3g} / {o.points:g}"
                     f"{' · hidden' if o.hidden else ''}</span>")
        if o.message:
            parts.append(f"<pre>{html.escape(o.message)}</pre>")
        for img in o.images:
            s, r, d = _png_uri(img.student), _png_uri(img.reference), _png_uri(img.diff)
            h, w = img.student.shape[:2]
            size = f"width='{SCALE * w}' height='{SCALE * h}'"
            c = img.comparison
            rows = "".join(f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in (
                ("verdict", "pass" if c.passed else "FAIL"), ("mean", f"{c.meanerror:.4g}"),
                ("RMS", f"{c.rms_error:.4g}"), ("max", f"{c.maxerror:.4g} at ({c.maxx}, {c.maxy})"),
                ("pixels over", f"{c.nfail} ({c.failpercent:.3g} %, allowed {c.rule.failpercent:g} %)"),
                ("fail thr.", f"{c.rule.failthresh:g}"), ("hard fail", f"{c.rule.hardfail:g}"),
                ("FLIP mean", "n/a" if c.flip_mean is None else f"{c.flip_mean:.4g}"),
                ("PSNR", f"{c.psnr:.3g}")))
            parts.append(f"<div class='images'><figure><div class='swap'><img src='{s}' {size} alt='student'>"
                         f"<img class='alt' src='{r}' {size} alt='reference'></div>student (hover: reference)"
                         f"</figure><figure><img src='{r}' {size} alt='reference'>reference</figure>"
                         f"<figure><img src='{d}' {size} alt='diff'>|diff| ×16</figure>"
                         f"<figure><table class='m'>{rows}</table>{html.escape(img.name)}</figure></div>")
        parts.append("</div>")
    parts.append("</body></html>")
    write_atomic(path, "".join(parts).encode("utf-8", "backslashreplace"))  # a stray undecodable name shows escaped
