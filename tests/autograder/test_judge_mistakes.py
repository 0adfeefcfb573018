"""The judge names the wrong formula a rejected output matches (an expectation's `mistakes`), a neutral hint
when none matches, and which component is wrong in words. No GL: expectations and outputs are built here."""

from __future__ import annotations

import numpy as np

from autograder.expect import judge
from framework.oracles.expect import Expectation, mistake, mistake_matches

VALUE = np.array([[0.1, 0.5], [0.6, 0.25], [0.9, 0.75]])
TOL = 1e-4


def expectation() -> Expectation:
    exp = Expectation(value=VALUE, low=VALUE - TOL, high=VALUE + TOL, period=(1.0, None), components=("u", "v"))
    flipped_v = mistake(exp, "v measured from the top: v = 1 − θ/π", np.stack([VALUE[:, 0], 1 - VALUE[:, 1]], 1))
    u_only = mistake(exp, "u mirrored", np.stack([1 - VALUE[:, 0], VALUE[:, 1]], 1), compared=(0,))
    nan_u = mistake(exp, "NaN: guard the division", np.stack([np.full(3, np.nan), VALUE[:, 1]], 1), compared=(0,))
    return Expectation(value=exp.value, low=exp.low, high=exp.high, period=exp.period, components=exp.components,
                       mistakes=(flipped_v, u_only, nan_u))


def verdict(got):
    return judge("sphere_uv", expectation(), np.asarray(got, float), np.zeros(3, bool), {"p": np.arange(3.0)},
                 default_hint="v = θ/π, 0 at the north pole")


def test_each_mistake_gets_its_hint_and_no_other():
    exp = expectation()
    for k, m in enumerate(exp.mistakes):
        got = np.where(np.isinf(m.low), VALUE, m.value)  # the wrong formula where compared, right elsewhere
        v = verdict(got)
        assert not v.passed
        assert v.diagnosis[0] == m.hint, (m.hint, v.message)
        others = [o.hint for j, o in enumerate(exp.mistakes) if j != k]
        assert not any(o in v.message for o in others), v.message


def test_unmatched_output_gets_the_neutral_hint():
    got = VALUE + [0.0, 0.2]
    v = verdict(got)
    assert v.diagnosis == ()
    assert "v = θ/π, 0 at the north pole" in v.message
    assert not any(m.hint in v.message for m in expectation().mistakes)


def test_components_are_named_in_words():
    got = VALUE.copy()
    got[:, 1] += 0.2
    assert "v is wrong, u is right" in verdict(got).message
    got[:, 0] += 0.3
    assert "u and v are wrong" in verdict(got).message
    assert "u modulo 1" in verdict(got).message and "component 0" not in verdict(got).message


def test_a_mistake_matches_modulo_the_period_and_only_where_it_applies():
    exp = expectation()
    u_only = exp.mistakes[1]
    got = np.stack([1 - VALUE[:, 0] + 1.0, VALUE[:, 1] + 0.3], 1)  # one turn further, v anything
    assert mistake_matches(exp, u_only, got).all()
    assert not mistake_matches(exp, exp.mistakes[0], got).any()


def test_classes_count_the_wrong_rows():
    got = VALUE.copy()
    got[2, 1] = 0.0
    v = judge("sphere_uv", expectation(), got, np.zeros(3, bool), {"p": np.arange(3.0)},
              classes=np.array(["north", "north", "south"]))
    assert [(c.name, c.rows, c.wrong) for c in v.classes] == [("north", 2, 0), ("south", 1, 1)]
    assert "south: 1 of 1" in v.message


def test_the_formula_followed_everywhere_wins_over_one_that_agrees_only_where_it_is_wrong():
    """A missing y < 0 branch and a mirrored u give the same u for y < 0; only the first is right for y ≥ 0."""
    u = np.array([0.1, 0.3, 0.6, 0.8])  # y ≥ 0 for the first two
    a = np.where(u < 0.5, u, 1 - u)  # arccos(x/r)/2π
    value = np.stack([u, np.full(4, 0.5)], 1)
    exp = Expectation(value=value, low=value - TOL, high=value + TOL, period=(1.0, None), components=("u", "v"))
    mirrored = mistake(exp, "mirrored", np.stack([1 - u, value[:, 1]], 1), compared=(0,))
    branch = mistake(exp, "no y < 0 branch", np.stack([a, value[:, 1]], 1), compared=(0,))
    exp = Expectation(value=value, low=exp.low, high=exp.high, period=exp.period, mistakes=(mirrored, branch))
    for got, named in ((np.stack([a, value[:, 1]], 1), "no y < 0 branch"),
                       (np.stack([1 - u, value[:, 1]], 1), "mirrored")):
        v = judge("cylinder_uv", exp, got, np.zeros(4, bool), {"p": np.arange(4.0)})
        assert v.diagnosis == (named,), v.message


def test_repeated_inputs_are_shown_once():
    value = np.zeros((6, 2))
    exp = Expectation(value=value, low=value - TOL, high=value + TOL, components=("u", "v"))
    p = np.array([[0.0, 0.0, 1.0]] * 5 + [[1.0, 0.0, 0.0]])  # the pole five times
    v = judge("sphere_uv", exp, np.ones((6, 2)), np.zeros(6, bool), {"p": p})
    assert v.message.count("at p=(0, 0, 1)") == 1 and v.message.count("at p=(1, 0, 0)") == 1


def test_a_mistake_that_explains_part_of_the_wrong_rows_is_not_named():
    """v upside down on the second row, v off by 0.2 on the others: the flip explains 1 of 3 wrong rows (under
    COVER): neutral, with the wrong component counted."""
    got = VALUE.copy()
    got[:, 1] += 0.2
    got[1, 1] = 1 - VALUE[1, 1]
    v = verdict(got)
    assert v.diagnosis == ()
    assert "no known mistake explains them (3 wrong inputs): wrong v on 3" in v.message


def test_two_mistakes_the_inputs_cannot_tell_apart_are_not_named():
    exp = expectation()
    same = np.stack([VALUE[:, 0], 1 - VALUE[:, 1]], 1)
    twins = (mistake(exp, "v measured from the top", same), mistake(exp, "v mirrored by hand", same))
    exp = Expectation(value=exp.value, low=exp.low, high=exp.high, period=exp.period, components=exp.components,
                      mistakes=twins)
    v = judge("sphere_uv", exp, same, np.zeros(3, bool), {"p": np.arange(3.0)})
    assert not v.passed and v.diagnosis == (), v.message


def test_a_mistake_contradicted_where_the_submission_is_right_is_not_named():
    """u mirrored predicts a wrong u on every row; the output is wrong like it on one row only, right on the
    two others: the formula it follows is another one."""
    got = VALUE.copy()
    got[0, 0] = 1 - VALUE[0, 0]
    v = verdict(got)
    assert v.diagnosis == (), v.message


def test_two_mistakes_on_their_own_rows_are_named_together():
    """s and t swapped on the +Y face and on the −Y face (each a mistake of its own): neither explains 90 % of
    the wrong rows alone, both together do, and each is right where the other shows."""
    value = np.array([[0.1, 0.5], [0.2, 0.6], [0.3, 0.7], [0.4, 0.8]])
    exp = Expectation(value=value, low=value - TOL, high=value + TOL, components=("s", "t"))
    top, bottom = np.array([True, True, False, False]), np.array([False, False, True, True])
    swapped = value[:, ::-1]
    plus = mistake(exp, "swapped on +Y", np.where(top[:, None], swapped, value))
    minus = mistake(exp, "swapped on −Y", np.where(bottom[:, None], swapped, value))
    exp = Expectation(value=value, low=exp.low, high=exp.high, components=exp.components, mistakes=(plus, minus))
    v = judge("cube_face_uv", exp, swapped, np.zeros(4, bool), {"p": np.arange(4.0)})
    assert set(v.diagnosis) == {"swapped on +Y", "swapped on −Y"}, v.message
