"""A face that behaves while it speaks (issue 19): every APML function mapped, blinks, gaze, head, styles.

The numbers checked are the ones the styles declare (expressions/styles/*.yaml): the tests read them
from the loaded style, so a linguist's edit of a style moves the test's bounds with it."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import EXAMPLES
from moue import api
from moue.face.expressions import frames_of

SENTENCE = ('<performative type="inform"><theme>la mamma mostra il quadro </theme>'
            '<rheme><emphasis x-pitchaccent="Hstar">bello</emphasis> alla nonna </rheme>'
            '<boundary type="LL"/></performative>\n')


def document(tmp_path, n: int, name: str = "doc.apml", body: str = SENTENCE) -> str:
    path = tmp_path / name
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<apml xml:lang="it">\n' + body * n + "</apml>\n")
    return str(path)


@pytest.fixture(scope="module")
def thirty(tmp_path_factory):
    """A 30-s Italian document (built-in timing)."""
    path = document(tmp_path_factory.mktemp("doc"), 12)
    res = api.animate(path).result
    assert 28 < res.utt.duration < 34
    return path, res


def style(kb, name="default"):
    return kb.models[kb.styles[name]]


def blinks_of(res):
    return [i for i in res.behaviour.instances if i.meaning == "blink"]


def test_paper_section5_example_shows_the_gen_spec_signal(kb):
    """<theme belief-relation="gen-spec" affect="anger" ...>: anger and the gen-spec brow raise, both on the
    theme's delayed 40 % window (paper §5: "the type of expression evaluated in the tag remains unchanged")."""
    res = api.animate(EXAMPLES / "anger.apml").result
    theme = [i for i in res.instances if i.tag == "theme"]
    assert sorted(i.meaning for i in theme) == ["anger", "eyebrows_raise"]
    gen = next(i for i in theme if i.meaning == "eyebrows_raise")
    anger = next(i for i in theme if i.meaning == "anger")
    assert (gen.start, gen.onset, gen.apex, gen.offset) == (anger.start, anger.onset, anger.apex, anger.offset)
    assert gen.intensity == 1.5
    # AU2 (outer brow raise) at 0.8 x 1.5 on raise_l_o_eyebrow (FAP 35), 360 FAPU at full; on the same
    # window as anger it gives way: the brows are one region, and the affect ranks above the belief
    # relation (expressions/face.yaml regions, issue 30), so the frown is not mixed with a raise
    assert gen.values[35] == pytest.approx(360 * 0.8 * 1.5)
    apex = gen.start + gen.onset + 1
    assert res.table.row(35)[apex] == 0 and res.table.row(33)[apex] == anger.values[33]


def test_every_function_of_the_dialects_has_a_mapping(run, kb_copy):
    assert "W107" not in run("validate").err + run("validate").out
    apml = kb_copy / "expressions" / "apml.yaml"
    text = apml.read_text()
    text = text.replace("  - {tag: meta-cognitive, attribute: type, values: {thinking: look_up_left, "
                        "remember: look_up_left, planning: look_left}}\n", "")
    text = text.replace("  - {tag: turnallocation, attribute: type, values: {give: turn-give}, at: end}\n", "")
    apml.write_text(text)
    r = run("validate", kb_copy)
    lines = [line for line in r.out.splitlines() if "W107" in line]
    where = f"{kb_copy / 'expressions' / 'apml.yaml'}:11:1"
    assert lines == [
        f'{where}: W107 APML functions without a mapping: <meta-cognitive type="planning">, '
        '<meta-cognitive type="thinking">, <meta-cognitive type="remember">',
        f'{where}: W107 APML functions without a mapping: <turnallocation type="give">']
    assert r.code == 0                                  # a warning: the KB still animates


def test_the_new_functions_show_their_signals(tmp_path):
    body = ('<performative type="implore">ti prego</performative> <meta-cognitive type="thinking">vediamo'
            '</meta-cognitive> <theme belief-relation="contrast">ma invece</theme> '
            '<emphasis adjectival="small">piccolo</emphasis> <topic-comment>il mare</topic-comment>\n')
    res = api.animate(document(tmp_path, 1, body=body), style="none").result
    shown = [(i.tag, i.meaning) for i in res.instances]
    assert shown == [("performative", "worry"), ("meta-cognitive", "look_up_left"), ("theme", "raise_brows"),
                     ("emphasis", "emphasis"), ("emphasis", "narrow_eyes")]


def test_blinks_per_minute_and_their_phases_stay_in_the_declared_ranges(kb, thirty):
    path, res = thirty
    b = style(kb).blink
    per_minute = len(blinks_of(res)) / res.utt.duration * 60
    assert b.rate.min <= per_minute <= b.rate.max
    # the phases, at 100 fps: the closed plateau of the upper lid lasts the apex (declared closed time),
    # the fall and rise the declared closing and opening times (within half a frame)
    fine = api.animate(path, fps=100).result
    lid = fine.table.row(19)
    half = 0.5 / 100
    bl = blinks_of(fine)
    assert len(bl) > 5
    for i in bl:
        assert b.closing.min - half <= i.onset / 100 <= b.closing.max + half
        assert b.closed.min - half <= i.apex / 100 <= b.closed.max + half
        assert b.opening.min - half <= i.offset / 100 <= b.opening.max + half
        top = i.start + i.onset
        plateau = lid[top:top + i.apex + 1]
        assert plateau.min() >= 0.999 * 940 and lid[i.start] < 0.5 * 940 and lid[i.end] < 0.5 * 940


def test_no_blink_inside_a_closed_eyes_expression(tmp_path):
    body = SENTENCE * 3 + ('<affective type="eyes_closed">' + "la mamma mostra il quadro bello alla nonna " * 4
                           + "</affective>" + SENTENCE * 2)
    path = document(tmp_path, 1, body=body)
    for seed in range(6):
        res = api.animate(path, seed=seed).result
        closed = next(i for i in res.instances if i.meaning == "eyes_closed")
        for i in blinks_of(res):
            assert i.end < closed.start or i.start > closed.end, (seed, i.tag, i.start)
        assert blinks_of(res)                          # blinks before and after it


def test_head_nods_inside_the_emphasis_window(tmp_path, kb):
    spec = (kb.root / kb.styles["default"]).read_text().replace("on: {accent: 0.6}", "on: {accent: 1.0}")
    nodding = tmp_path / "nodding.yaml"
    nodding.write_text(spec)
    path = document(tmp_path, 3)
    res = api.animate(path, style=str(nodding)).result
    nods = [i for i in res.behaviour.instances if i.tag == "head.nod.accent"]
    emph = [s for s in res.instances if s.tag == "emphasis"]
    assert len(nods) == len(emph) == 3
    pitch = res.table.row(48) - res.behaviour.added().row(48)
    amount = style(kb).head.nod.amount * 36000
    for nod, e in zip(nods, emph):
        window = slice(e.start, e.end + 1)
        assert pitch[window].max() == pytest.approx(amount)          # the apex falls inside the emphasis
        assert pitch[nod.start] == 0 and pitch[nod.end] == 0


def test_gaze_turns_away_when_taking_the_turn_and_back_when_giving_it(tmp_path, kb):
    body = ('<turnallocation type="take"><performative type="inform"><theme>la mamma mostra il quadro </theme>'
            '</performative></turnallocation> <rheme>' + "e la nonna va al mare " * 6 + '</rheme> '
            '<turnallocation type="give"><performative type="question">vieni anche tu al mare</performative>'
            '</turnallocation>\n')
    path = document(tmp_path, 1, body=body)
    g = style(kb).gaze
    for seed in range(4):
        res = api.animate(path, seed=seed).result
        eyes = np.abs(res.table.row(23)) + np.abs(res.table.row(25))
        take = next(i for i in res.behaviour.instances if i.tag == "gaze.turn-take")
        first = next(p for p in res.utt.phones if p.base != "pause")      # the take tag's speech starts here
        assert take.start == frames_of(first.start, 25)
        # away from the take for at least its hold (no later event turns it back sooner)
        assert take.end >= take.start + frames_of(g.on["turn-take"].for_, 25)
        away = eyes[take.start + take.onset + 1:take.end - take.offset]
        least = g.amount if isinstance(g.amount, (int, float)) else g.amount.min       # a range: each look draws
        assert len(away) >= 10 and away.min() > 0.5 * least * 40000
        give_end = round(res.utt.duration * 25) - 1
        give_from = give_end - round(g.on["turn-give"].for_ * 25)
        assert eyes[give_from + 2:give_end].max() == 0          # at the listener, after a shift back


def aversion_share(res) -> float:
    eyes = np.abs(res.table.row(23)) + np.abs(res.table.row(25))
    return float((eyes > 0).mean())


def test_two_styles_give_different_gaze(tmp_path, kb):
    path = document(tmp_path, 28)                      # about a minute
    shares = {}
    for name in ("default", "engaged"):
        runs = [aversion_share(api.animate(path, style=name, seed=s).result) for s in range(3)]
        shares[name] = float(np.mean(runs))
        assert abs(shares[name] - style(kb, name).gaze.aversion_ratio) < 0.2, (name, runs)
    assert shares["default"] - shares["engaged"] > 0.15


def test_same_seed_same_bytes_other_seed_other_blinks(tmp_path, thirty):
    path, _ = thirty
    a = api.animate(path, seed=7).data("fap")
    assert api.animate(path, seed=7).data("fap") == a
    b = api.animate(path, seed=8)
    assert b.data("fap") != a
    starts = lambda r: [i.start for i in blinks_of(r)]
    assert starts(api.animate(path, seed=7).result) != starts(b.result)


def test_style_none_and_unknown_style(run, tmp_path):
    r = run("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "a.fap", "--style", "none")
    assert r.code == 0
    res = api.animate(EXAMPLES / "anger.apml", style="none").result
    assert not any(n in res.table.used for n in (23, 24, 25, 26, 48, 49, 50)) and res.behaviour is None
    r = run("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "b.fap", "--style", "engagd")
    assert r.code == 2 and r.err.strip() == ("--style: IN010 unknown style 'engagd' (this KB has default, engaged, "
                                             "none; or give a style .yaml file); did you mean 'engaged'?")
    assert not (tmp_path / "b.fap").exists()


def test_a_style_file_is_checked_with_located_errors(run, tmp_path, kb):
    bad = tmp_path / "bad.yaml"
    bad.write_text((kb.root / kb.styles["default"]).read_text().replace("expression: blink", "expression: blinq")
                   .replace("on: {accent: 0.3,", "on: {acent: 0.3,"))
    r = run("animate", EXAMPLES / "anger.apml", "-o", tmp_path / "b.fap", "--style", bad)
    assert r.code == 1
    assert f"{bad}:12:15: KB026 unknown expression 'blinq'; did you mean 'blink'?" in r.err
    assert f"{bad}:19:8: KB026 unknown event 'acent'" in r.err


def test_explain_names_the_behaviour_and_its_rule(run, thirty):
    path, res = thirty
    blink = blinks_of(res)[0]
    at = (blink.start + blink.onset) / 25
    r = run("explain", path, "--at", f"{at:.2f}", "--fap", "close_t_l_eyelid")
    assert r.code == 0
    line = next(x for x in r.out.splitlines() if x.strip().startswith("blink ("))
    assert f"behaviour {blink.tag}" in line and "= 940.0 FAPU" in line
    rule = res.behaviour.origin(blink.rule)
    assert rule in line and rule == "expressions/styles/default.yaml:13"           # blink.rate
    r = run("explain", path, "--at", "5", "--fap", "head_yaw")
    assert "idle head motion (style default)" in r.out and "expressions/styles/default.yaml:" in r.out


# -- eye-head coordination, boundary tones, accents, sadness (issue 35) -------------------------------------

AU_DEG = 1e-5 * 180 / np.pi


def test_wide_looks_turn_the_head_after_the_eyes_and_the_gaze_stays_on_target(kb, thirty):
    """Greta's coordination (docs/sources.md#greta-gaze) as the default style declares it: a look wider
    than gaze.head.beyond turns the head by the part beyond, `lag` after the eyes, at about `speed`; the eyes
    come back in the head by as much, so eye + head = the look's angle; narrower looks leave the head alone."""
    from moue.face.behaviour.gaze import coordination, turn_degrees
    from moue.face.behaviour.head import idle
    st = style(kb)
    g = st.gaze
    _, res = thirty
    fps, n = 25.0, res.table.n_frames
    looks = [i for i in res.behaviour.instances if i.tag.startswith("gaze.") and i.values]
    wide = [i for i in looks if turn_degrees(i.values) > g.head.beyond + 1 and i.apex > 10]
    narrow = [i for i in looks if turn_degrees(i.values) < g.head.beyond - 1]
    assert wide and narrow
    # what the face gets added: the idle motion plus the head's part of the wide looks, nothing else
    joins = [(i, turn_degrees(i.values)) for i in looks if turn_degrees(i.values) > g.head.beyond]
    coord, idle_t = coordination(st, joins, n, fps), idle(st, n, fps, 0, res.utt.duration)
    both = res.behaviour.added()
    assert res.behaviour.gaze_head.used == coord.used and np.array_equal(res.behaviour.gaze_head.rows, coord.rows)
    for num in both.used:
        want = (coord.row(num) if num in coord.used else 0) + (idle_t.row(num) if num in idle_t.used else 0)
        assert np.allclose(both.row(num), want)
    assert coordination(st, [(i, turn_degrees(i.values)) for i in narrow], n, fps) is None
    for look in wide:
        angle = turn_degrees(look.values)
        one = coordination(st, [(look, angle)], n, fps)
        mid = look.start + look.onset + look.apex // 2
        yaw_eye = look.values.get(23, 0.0) * AU_DEG
        pitch_eye = look.values.get(25, 0.0) * AU_DEG
        share = (angle - g.head.beyond) / angle
        head_yaw, head_pitch = one.row(49)[mid] * AU_DEG, one.row(48)[mid] * AU_DEG
        assert np.hypot(head_yaw, head_pitch) == pytest.approx(angle - g.head.beyond, abs=1e-6)
        assert head_yaw == pytest.approx(yaw_eye * share, abs=1e-6)      # in the look's direction
        assert head_pitch == pytest.approx(pitch_eye * share, abs=1e-6)
        assert one.row(23)[mid] * AU_DEG + yaw_eye + head_yaw == pytest.approx(yaw_eye, abs=1e-6)   # gaze on target
        # the head starts `lag` after the eyes and turns at the declared speed (to the frame)
        row = np.hypot(one.row(49), one.row(48))
        moving = np.flatnonzero(row[look.start:mid] > 1e-9)
        assert moving[0] == round(g.head.lag * fps) + 1                  # its envelope's first frame is 0
        full = np.flatnonzero(row[look.start:mid] >= row[mid] - 1e-9)[0]
        assert (full - moving[0] + 1) / fps == pytest.approx((angle - g.head.beyond) / g.head.speed, abs=1 / fps)
    # the eyes' shift takes angle / eye_speed (at least `shift`)
    for look in looks:
        want = max(g.shift, turn_degrees(look.values) / g.eye_speed)
        assert look.onset == max(1, frames_of(want, fps))


def test_boundary_tones_move_the_head_down_at_low_and_up_at_high(tmp_path, kb):
    mv = style(kb).head.moves
    body = ('<performative type="inform"><theme>la mamma mostra il quadro<boundary type="LL"/></theme> '
            '<rheme>e il nonno arriva<boundary type="HH"/></rheme></performative>\n')
    seen = {"tone_low": 0, "tone_high": 0}
    for seed in range(6):
        res = api.animate(document(tmp_path, 1, body=body), seed=seed).result
        pitch = res.table.row(48)
        for inst in res.behaviour.instances:
            for name in seen:
                if inst.tag.startswith(f"head.{name}."):
                    seen[name] += 1
                    apex = inst.start + inst.onset + inst.apex // 2
                    want = -1 if name == "tone_high" else 1                # head_pitch + = down
                    assert np.sign(inst.values[48]) == want
                    assert abs(inst.values[48]) * AU_DEG == pytest.approx(
                        mv[name].amount * (25.09 if want < 0 else 36.0) * 1e3 * AU_DEG, rel=1e-6)
                    assert np.sign(pitch[apex]) == want or abs(pitch[apex]) < abs(inst.values[48])
    assert seen["tone_low"] >= 3 and seen["tone_high"] >= 3                # each chance is 0.8


def test_accents_sometimes_turn_the_head_aside_as_well_as_nod(kb, thirty):
    _, res = thirty
    aside = [i for i in res.behaviour.instances if i.tag.startswith("head.aside.")]
    nods = [i for i in res.behaviour.instances if i.tag.startswith("head.nod.")]
    assert aside and nods
    sides = {np.sign(i.values[49]) for i in aside}
    assert sides <= {-1.0, 1.0} and all(48 not in i.values for i in aside)
    accents = 12                                                       # one emphasis a sentence
    assert len(aside) <= accents


def test_sadness_lowers_the_head_and_the_gaze(tmp_path, kb):
    body = '<performative type="inform"><rheme affect="sadness">la mamma mostra il quadro alla nonna</rheme></performative>\n'
    res = api.animate(document(tmp_path, 1, body=body), style="none").result
    d = res.table.dense()
    sad = next(i for i in res.instances if i.meaning == "sadness")
    apex = sad.start + sad.onset + sad.apex // 2
    assert d[apex, 47] * AU_DEG > 3.0                                   # head pitched down (+ = down), degrees
    assert d[apex, 24] * AU_DEG > 5.0 and d[apex, 25] * AU_DEG > 5.0    # both eyes down
    neutral = api.animate(document(tmp_path, 1, body=body.replace(' affect="sadness"', ""), name="n.apml"),
                          style="none").result.table.dense()
    assert np.abs(neutral[:, 47]).max() == 0 and np.abs(neutral[:, 24]).max() == 0
