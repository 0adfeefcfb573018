"""Every key of the scene schema, and every parameter of every shape and procedure, gets wrong types, values
out of its range, NaN, ±infinity and huge values: each is exit code 2 from `texgl render --plan`, one message
naming the file and the key path, no traceback.

The keys are walked from the dataclasses' metadata (framework/scene/schema.py) and the bad values derived from
each key's kind, so a key added to the schema is tried here without being listed.
"""

from __future__ import annotations

import copy
import inspect
import json
import math
import re
from dataclasses import MISSING, fields
from typing import Any, Iterator

import pytest

from framework.cli import main
from framework.geometry import BUILDERS, MAX_VERTICES
from framework.scene import schema
from framework.scene.params import PROCEDURAL_PARAMS, SHAPE_PARAMS
from framework.scene.values import MAX_MAGNITUDE, Boolean, Choice, File, Integer, Invalid, Kind, Number, Vector
from framework.textures.limits import MAX_SQUARE
from framework.textures.procedural import PROCEDURAL
from tests.conftest import ROOT

# The smallest scene every case starts from; a case adds one key (and the shape or procedure it needs).
BASE = {"objects": [{"shape": "plane", "material": {"texture": {"procedural": "checker"}}}]}

KeyPath = tuple[str | int, ...]


def _walk(cls: type, path: KeyPath = ()) -> Iterator[tuple[KeyPath, Kind, dict[KeyPath, str]]]:
    """(key path, kind, the other keys the key needs) for every key under `cls`, from the fields' metadata."""
    for f in fields(cls):
        meta = f.metadata
        name = meta.get("key") or f.name
        if "kind" in meta:
            yield path + (name,), meta["kind"], {}
        elif "table" in meta:
            yield from _walk(meta["table"], path + (name,))
        elif "tables" in meta:
            yield from _walk(meta["tables"], path + (name, 0))
        elif "params" in meta:
            for owner, spec in meta["params"].items():
                for param, kind in spec.kinds.items():
                    yield path + (name, param), kind, {path + (meta["of"],): owner}


def _dotted(path: KeyPath) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p) for i, p in enumerate(path))


# "key path" or "key path (owner)" → (key path, kind, needs); a parameter's path is shared by several owners.
KEYS = {_dotted(path) + "".join(f" ({owner})" for owner in needs.values()): (path, kind, needs)
        for path, kind, needs in _walk(schema.Scene)}


def _valid(kind: Number | Integer) -> float | int:
    """Some value the kind accepts, for the components of a vector that a case leaves right."""
    for candidate in (1, 0.5, kind.low, kind.high):
        try:
            return kind.read(candidate)
        except Invalid:
            continue
    raise AssertionError(kind)


def _scalar_bad(kind: Kind) -> list[tuple[Any, str]]:
    """(value, what the message must say) for a kind's own bad values."""
    if isinstance(kind, Number):
        cases = [("text", "expected a number"), (True, "expected a number"), ([1.0], "expected a number"),
                 (math.nan, "NaN is not allowed"), (math.inf, "infinity is not allowed"),
                 (-math.inf, "infinity is not allowed"), (1e300, "must be between"), (-1e300, "must be between"),
                 (kind.low if kind.low_open else kind.low - 0.5, "must be between"),
                 (kind.high if kind.high_open else kind.high + 0.5, "must be between")]
        return cases + ([(0, "must be between")] if kind.nonzero else [])
    if isinstance(kind, Integer):
        return [("text", "expected an integer"), (True, "expected an integer"), (2.5, "expected an integer"),
                (math.nan, "NaN is not allowed"), (math.inf, "infinity is not allowed"),
                (-math.inf, "infinity is not allowed"), (10**18, "must be from"), (kind.low - 1, "must be from"),
                (kind.high + 1, "must be from")]
    if isinstance(kind, Boolean):
        return [(1, "expected true or false"), ("yes", "expected true or false"), (math.nan, "expected true or false")]
    if isinstance(kind, Choice):
        return [(3, "expected a string"), (math.nan, "expected a string"),
                ("no-such-" + kind.options[0], "not allowed")]
    if isinstance(kind, File):
        return [(3, "expected a file name"), (math.inf, "expected a file name"), ("", "expected a file name"),
                ("absent.png", "not found")]
    raise AssertionError(f"no bad values for {kind}: a new kind needs them here")


def _bad(kind: Kind) -> list[tuple[Any, str, str]]:
    """(value, needle, suffix of the key path the message names) for any kind, vectors included."""
    if not isinstance(kind, Vector):
        return [(raw, needle, "") for raw, needle in _scalar_bad(kind)]
    n, good = kind.n, _valid(kind.element)
    cases = [("text", "expected", ""), ([], "found an array of 0", ""),
             ([good] * (n + 1), f"found an array of {n + 1}", "")]
    if kind.broadcast:  # a single value stands for all n: judged as one element
        cases += [(raw, needle, "") for raw, needle in _scalar_bad(kind.element) if not isinstance(raw, list)]
    else:
        cases += [(math.nan, "NaN is not allowed", ""), (-math.inf, "infinity is not allowed", "")]
    for i in range(n):
        for raw, needle in _scalar_bad(kind.element):
            cases.append(([raw if j == i else good for j in range(n)], needle, f"[{i}]"))
    if kind.nonzero:
        cases.append(([0] * n, "must not be the zero vector", ""))
    return cases


def _toml(value: Any) -> str:
    """A value as TOML (tables inline), NaN and infinities as TOML spells them."""
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + " }"
    if isinstance(value, list):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return json.dumps(value) if isinstance(value, str) else repr(value)


def _scene_with(settings: dict[KeyPath, Any]) -> str:
    data = copy.deepcopy(BASE)
    for path, value in settings.items():
        node = data
        for part, following in zip(path, path[1:]):
            if isinstance(part, int):
                while len(node) <= part:
                    node.append({})
            else:
                node = node.setdefault(part, [] if isinstance(following, int) else {})
                continue
            node = node[part]
        node[path[-1]] = value
    return "".join(f"{k} = {_toml(v)}\n" for k, v in data.items())


def test_the_base_scene_and_its_owners_load(tmp_path, capsys):
    """Each case's scene is right but for the bad value: the base, with any shape or procedure, loads."""
    owners = {tuple(sorted(needs.items())) for _, _, needs in KEYS.values()}
    for needs in owners:
        path = tmp_path / "scene.toml"
        path.write_text(_scene_with(dict(needs)))
        assert main(["render", str(path), "--plan"]) == 0, capsys.readouterr().err
    capsys.readouterr()


@pytest.mark.parametrize("case", KEYS)
def test_every_bad_value_of_every_key_is_exit_2_naming_the_key(case, tmp_path, capsys):
    key, kind, needs = KEYS[case]
    scene = tmp_path / "scene.toml"
    for raw, needle, suffix in _bad(kind):
        scene.write_text(_scene_with({**needs, key: raw}))
        rc = main(["render", str(scene), "--plan"])
        out, err = capsys.readouterr()
        case = f"{_dotted(key)} = {_toml(raw)}: {err}"
        assert rc == 2 and out == "", case
        assert err.startswith(f"texgl: error: {scene.resolve()}: {_dotted(key)}{suffix}: "), case
        assert err.count("\n") == 1 and "Traceback" not in err, case
        assert needle in err, (needle, case)


def test_the_walk_reaches_every_section_and_every_parameter():
    """The walk is the schema's: a section, shape or procedure that it missed would go untested."""
    dotted = set(KEYS)
    for expected in ("size", "camera.fov", "lights[0].intensity", "objects[0].transform.scale",
                     "objects[0].material.shininess", "objects[0].material.texture.lod_bias", "objects[0].file"):
        assert expected in dotted
    owners = {owner for _, _, needs in KEYS.values() for owner in needs.values()}
    assert owners == {s for s, p in SHAPE_PARAMS.items() if p.kinds} | set(PROCEDURAL_PARAMS)


@pytest.mark.parametrize("table, functions", [(SHAPE_PARAMS, BUILDERS), (PROCEDURAL_PARAMS, PROCEDURAL)],
                         ids=["shapes", "procedures"])
def test_params_are_the_builders_arguments_and_their_defaults_are_allowed(table, functions):
    assert set(functions) <= set(table)
    for name, function in functions.items():
        signature = inspect.signature(function).parameters
        assert list(table[name].kinds) == list(signature), name
        for param, kind in table[name].kinds.items():
            default = signature[param].default
            if default is not None:  # zone_plate's k: None means "from the size"
                assert kind.read(list(default) if isinstance(default, tuple) else default) == default, (name, param)
        assert all(check(table[name].complete({})) is None for check in table[name].checks), name


def test_every_default_is_a_value_its_key_allows():
    for path, kind, _ in KEYS.values():
        if path[-2:-1] == ("params",):
            continue  # the builders' defaults: the test above
        cls = schema.Scene
        for part in path[:-1]:
            if isinstance(part, str):
                cls = next(f.metadata.get("table") or f.metadata.get("tables") for f in fields(cls)
                           if (f.metadata.get("key") or f.name) == part)
        field = next(f for f in fields(cls) if (f.metadata.get("key") or f.name) == path[-1])
        if field.default in (None, MISSING):
            continue
        default = list(field.default) if isinstance(field.default, tuple) else field.default
        assert kind.read(default) == field.default, _dotted(path)


def _scene_files_section() -> str:
    text = (ROOT / "README.md").read_text()
    return text[text.index("## Scene files"):].split("\n## ", 1)[0]


def test_the_readme_table_names_every_key_and_limit():
    section = _scene_files_section()
    names = {p for path, _, _ in KEYS.values() for p in path if isinstance(p, str)} - {"params"}
    for name in sorted(names):
        assert re.search(rf"[`\[.]{name}[`\] ]", section), name  # `name`, `name = …`, [name], [a.name]
    for limit in (f"at most {schema.MAX_LIGHTS}", f"1 to {schema.MAX_SIDE}", f"{MAX_VERTICES:,}",
                  f"{MAX_SQUARE}", f"{MAX_MAGNITUDE:.0e}".replace("e+0", "e"), f"at most {schema.MAX_OBJECTS}"):
        assert limit in section, limit


def test_lights_limit_is_the_shaders():
    glsl = (ROOT / "framework" / "shaders" / "glsl" / "lighting.glsl").read_text()
    assert int(re.search(r"#define TEXGL_MAX_LIGHTS (\d+)", glsl).group(1)) == schema.MAX_LIGHTS


def test_a_few_through_the_real_command(tmp_path):
    """The installed command line, in its own process: exit 2, one line, no traceback."""
    import os
    import subprocess
    import sys

    cases = {("camera", "fov"): (math.nan, "camera.fov: NaN is not allowed"),
             ("objects", 0, "params", "segments"): (100000, "objects[0].params: this sphere"),
             ("objects", 0, "material", "texture", "params", "size"): (20000, "must be from 1 to 4096")}
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for i, (key, (raw, needle)) in enumerate(cases.items()):
        scene = tmp_path / f"scene{i}.toml"
        needs = {("objects", 0, "shape"): "sphere"} if "segments" in key else {}
        scene.write_text(_scene_with({**needs, key: raw}))
        done = subprocess.run([sys.executable, "-m", "framework.cli", "render", str(scene), "--plan"],
                              capture_output=True, text=True, cwd=tmp_path, env=env, timeout=60)
        assert done.returncode == 2, done.stderr
        assert done.stdout == "" and "Traceback" not in done.stderr and done.stderr.count("\n") == 1, done.stderr
        assert needle in done.stderr and str(scene.resolve()) in done.stderr, done.stderr


def test_nine_lights_are_refused_eight_are_not(tmp_path, capsys):
    for count, rc in ((8, 0), (9, 2)):
        scene = tmp_path / "lights.toml"
        scene.write_text('[[objects]]\nshape = "sphere"\n' + "[[lights]]\n" * count)
        assert main(["render", str(scene), "--plan"]) == rc
    assert "lights: 9 entries; at most 8 are allowed" in capsys.readouterr().err

