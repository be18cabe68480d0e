"""The lip model: each pass against hand-computed values, and properties over random utterances."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as hs

from conftest import EXAMPLES
from moue.kb.model.base import PARAMS
from moue.kb.model.symbols import LangSymbols
from moue.lips.coarticulation import coefficient, rising
from moue.lips.run import run_lips
from moue.lips.state import APEX
from moue.utterance import Phone, Utterance

P = {p: i for i, p in enumerate(PARAMS)}


def utt_of(kb, spec, lang="it"):
    """spec: [(symbol, duration)] -> Utterance starting at 0."""
    sym = LangSymbols.of(kb.language(lang).manifest)
    t, phones = 0.0, []
    for s, d in spec:
        base, stressed = sym.parse(s)
        phones.append(Phone(s, base, stressed, t, t + d))
        t += d
    return Utterance(lang, phones)


# -- the logistic function (paper §8) --------------------------------------------------------------
def test_logistic_runs_from_0_to_1_and_is_concave():
    t = np.linspace(0, 1, 101)
    for b in (2.5, 3.5, 4.5):
        y = rising(t, b)
        assert y[0] == pytest.approx(0, abs=1e-12) and y[-1] == pytest.approx(1, abs=1e-12)
        assert np.all(np.diff(y) > 0) and np.all(np.diff(y, 2) < 0)
    # a steeper slope (strong) rises faster: more influence early
    assert rising(np.array(0.2), 4.5) > rising(np.array(0.2), 3.5) > rising(np.array(0.2), 2.5) > 0.2


def test_logistic_constants_are_the_papers_form():
    b, t = 4.5, np.linspace(0, 1, 11)
    c = (1 + math.exp(-b)) / (math.exp(-b) - 1)   # Greta CalculationCoarticulation.java, docs/sources.md#greta-logistic
    a = -2 * c
    assert np.allclose(rising(t, b), a / (1 + np.exp(-b * t)) + c)
    c2 = (math.exp(b) + 1) / (math.exp(b) - 1)    # carry-over form
    assert np.allclose(a / (1 + np.exp(-b * t)) + c, rising(t, b))
    assert np.allclose(-2 * c2 / (1 + np.exp(-b * (t - 1))) + c2, rising(1 - t, b))


def test_coefficient_directions():
    t = np.array([0.25])
    assert coefficient(t, np.array([0.0]), np.array([True]))[0] == pytest.approx(0.75)       # linear
    carry = coefficient(t, np.array([4.5]), np.array([True]))[0]
    antic = coefficient(t, np.array([4.5]), np.array([False]))[0]
    assert carry > 0.75 > antic                     # V1 dominant keeps k high; V2 dominant drops it


# -- eq. 1 and Fig. 7: /'ostra/, UP -------------------------------------------------------------------
def test_ostra_up_follows_equation_1(kb):
    utt = utt_of(kb, [("#", 0.2), ("m", 0.06), ("o1", 0.1), ("s", 0.08), ("t", 0.085), ("r", 0.04),
                      ("a", 0.07), ("#", 0.3)])
    st = run_lips(kb, utt)
    table = kb.language("it").visemes["neutral"]
    up = P["UP"]
    o1_apex = st.kp_t[2, APEX, up]
    a_apex = st.kp_t[6, APEX, up]
    ks = []
    for i, c in ((3, "s"), (4, "t"), (5, "r")):
        cv1 = table.consonants[c]["o"].UP.apex
        cv2 = table.consonants[c]["a"].UP.apex
        t = (st.kp_t[i, APEX, up] - o1_apex) / (a_apex - o1_apex)
        k = rising(np.array(1 - t), 4.5)        # /'o/ dominates UP strongly (carry-over)
        ks.append(float(k))
        assert st.targets[i, 0, up, 0] == cv1 and st.targets[i, 1, up, 0] == cv2
        # speech rate scales every non-bilabial target by the same factor
        f = st.rate_used[2]
        assert st.kp_v[i, APEX, up] == pytest.approx(f * (k * cv1 + (1 - k) * cv2), rel=1e-9)
    assert ks[0] > ks[1] > ks[2] and ks[0] > 0.9     # the influence of /'o/ decays over s t r
    # the protrusion of /o/ is carried into /s/ and /t/: more than their values in /a/ context
    assert st.kp_v[3, APEX, up] > table.consonants["s"]["a"].UP.apex


# -- correlation: compression ------------------------------------------------------------------------
def test_bilabial_closure_and_compression(kb):
    utt = utt_of(kb, [("#", 0.2), ("a1", 0.12), ("b", 0.07), ("a", 0.08), ("#", 0.3)])
    st = run_lips(kb, utt)
    assert st.kp_v[2, APEX, P["ULH"]] <= 0 and st.kp_v[2, APEX, P["LLH"]] <= 0
    # compression: outer upper-lip FAPs (51, 55, 56) get a x3 gain at the bilabial (Greta G2)
    g = st.gain_faps.index(51)
    assert st.kp_g[2, APEX, g] == pytest.approx(3.0)
    f = int(round(st.kp_t[2, APEX, P["ULH"]] * st.fps))
    outer = st.faps[f, 50]
    inner = st.faps[f, 3]
    assert outer > 0 and inner > 0 and outer > inner    # the outer contour is pressed further down


def test_vowel_next_to_bilabial_blends_its_contexts(kb):
    # /'aba/: a1 between pause (left) and b (right); the bilabial group acts on ULH with a mild slope
    utt = utt_of(kb, [("#", 0.3), ("a1", 0.115), ("b", 0.066), ("a", 0.064), ("#", 0.4)])
    st = run_lips(kb, utt, rate=kb.language("it").manifest.speech_rate.normal)  # rate factor 1
    table = kb.language("it").visemes["neutral"]
    ulh = P["ULH"]
    tl = st.kp_t[0, APEX, ulh]
    tr = st.kp_t[2, APEX, ulh]
    t = (st.kp_t[1, APEX, ulh] - tl) / (tr - tl)
    k = 1 - rising(np.array(t), 3.5)     # the right consonant's group (bilabial, mild) anticipates
    expected = k * table.vowels["a1"]["pause"].ULH.apex + (1 - k) * table.vowels["a1"]["b"].ULH.apex
    assert st.kp_v[1, APEX, ulh] == pytest.approx(float(expected), rel=1e-9)


def test_curves_start_and_end_at_rest_and_frame_count(kb):
    utt = utt_of(kb, [("m", 0.07), ("a1", 0.12), ("m", 0.05), ("m", 0.05), ("a", 0.07)])
    st = run_lips(kb, utt, fps=25)
    assert len(st.frames) == math.ceil(utt.duration * 25) + 1
    assert np.all(st.curves[0] == 0) and np.all(st.curves[-1] == 0)


def test_speech_rate_pulls_toward_rest_but_keeps_closure(kb):
    spec = [("#", 0.2), ("a1", 0.12), ("m", 0.07), ("a", 0.08), ("#", 0.3)]
    slow = run_lips(kb, utt_of(kb, spec), rate=10.0)
    fast = run_lips(kb, utt_of(kb, spec), rate=30.0)
    # slow speech reaches the measured targets and does not pass them (issue 30); fast speech undershoots
    assert fast.rate_used[2] < 1.0 == slow.rate_used[2]
    assert fast.kp_v[1, APEX, P["JAW"]] < slow.kp_v[1, APEX, P["JAW"]]
    # the closure is kept at every rate, and pressed harder when slow (§8.1: "lip compression is stronger")
    assert slow.kp_v[2, APEX, P["ULH"]] < fast.kp_v[2, APEX, P["ULH"]] <= 0


# -- properties ---------------------------------------------------------------------------------------
SYMBOLS = ["a", "a1", "e", "E1", "i1", "o", "O1", "u", "u1", "p", "b", "m", "f", "v", "t", "d", "s", "z",
           "S", "tS", "dZ", "ts", "k", "g", "n", "J", "L", "l", "r", "j", "w", "nf", "ng", "#"]


@given(hs.lists(hs.tuples(hs.sampled_from(SYMBOLS), hs.floats(0.02, 0.25)), min_size=1, max_size=30),
       hs.sampled_from([25.0, 30.0, 60.0]))
def test_properties_over_random_utterances(kb, spec, fps):
    utt = utt_of(kb, spec)
    st = run_lips(kb, utt, fps=fps)
    again = run_lips(kb, utt, fps=fps)
    assert np.array_equal(st.curves, again.curves) and np.array_equal(st.faps, again.faps)   # deterministic
    assert len(st.frames) == math.ceil(utt.duration * fps - 1e-9) + 1
    assert np.all(np.isfinite(st.curves)) and np.all(np.isfinite(st.faps))
    assert np.all(np.abs(st.curves) < 40) and np.all(np.abs(st.faps) < 4096)               # declared ranges
    assert st.curves[:, P["JAW"]].min() >= -1e-9                                            # JAW >= 0
    opening = st.curves[:, P["ULH"]] + st.curves[:, P["LLH"]]
    for i, ph in enumerate(utt.phones):                                                     # closures kept
        if ph.base in ("p", "b", "m"):
            frames = np.flatnonzero((st.frames >= ph.start - 1e-9) & (st.frames < ph.end - 1e-9))
            if len(frames):
                assert opening[frames].min() <= 0, (i, ph)


# -- the commands --------------------------------------------------------------------------------------
def test_curves_csv_and_json(run, tmp_path):
    r = run("curves", EXAMPLES / "mamma.tsv")
    assert r.code == 0
    lines = r.out.splitlines()
    duration = float((EXAMPLES / "mamma.tsv").read_text().splitlines()[-1].split("\t")[2])
    assert lines[0] == "time,ULH,LLH,JAW,LW,UP,LP,CR" and len(lines) == 1 + math.ceil(duration * 25) + 1
    out = tmp_path / "c.json"
    assert run("curves", EXAMPLES / "mamma.tsv", "--format", "json", "-o", out, "--fps", "50").code == 0
    doc = json.loads(out.read_text())
    assert doc["fps"] == 50 and doc["frames"] == len(doc["time"]) == len(doc["curves"]["ULH"])


def test_explain_names_passes_rules_and_positions(run):
    r = run("explain", EXAMPLES / "mamma.tsv", "--at", "0.52", "--param", "LLH")
    assert r.code == 0
    assert "inside segment 5 'm' [0.5166, 0.5645] s" in r.out
    assert "correlation: rule it.corr.bilabial_closure @ rules/it/correlation.yaml:9" in r.out
    assert "'m' in context 'a' @ visemes/it/neutral.yaml:" in r.out
    value = float(r.out.splitlines()[1].split("=")[1].split()[0])
    curves = run("curves", EXAMPLES / "mamma.tsv").out.splitlines()
    row = next(line for line in curves if line.startswith("0.5200,"))
    assert value == pytest.approx(float(row.split(",")[2]), abs=1e-4)   # explain = the normal run


BAD = {
    "unknown.tsv": ("#\t0\t0.3\nmx\t0.3\t0.4\n", "unknown.tsv:2:1: IN003 interval 2 at 0.3 s: unknown phoneme 'mx' "
                    "for language 'it'; did you mean 'm'?"),
    "overlap.tsv": ("a\t0\t0.3\nm\t0.2\t0.4\n", "overlap.tsv:2:1: IN004 interval 2: starts at 0.2 s, before the "
                    "previous interval ends (0.3 s)"),
    "negative.tsv": ("a\t-0.1\t0.3\n", "negative.tsv:1:1: IN004 interval 1: negative time (-0.1, 0.3)"),
    "empty.tsv": ("\n\n", "empty.tsv: IN001 no phonemes in the input"),
    "fields.tsv": ("a 0 0.3\n", "fields.tsv:1:1: IN002 expected SYMBOL<TAB>START<TAB>END, got 1 field(s): 'a 0 0.3'"),
    "number.tsv": ("a\tzero\t0.3\n", "number.tsv:1:3: IN002 start and end must be numbers (seconds), got 'zero' and '0.3'"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_timing_input_is_located_and_writes_nothing(name, run, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text, expected = BAD[name]
    (tmp_path / name).write_text(text)
    r = run("curves", name, "-o", "out.csv")
    assert r.code == 1 and r.err.strip() == expected
    assert not (tmp_path / "out.csv").exists()


def test_unreadable_file(run, tmp_path):
    r = run("curves", tmp_path / "nope.tsv")
    assert r.code == 1 and r.err.strip() == f"{tmp_path}/nope.tsv: IN001 file not found"


def test_unknown_emotion_and_qualifier(run):
    r = run("curves", EXAMPLES / "aba.tsv", "--emotion", "mild-jy")
    assert r.code == 1 and "IN010 unknown emotion 'mild-jy'; did you mean 'mild-joy'?" in r.err
    r = run("curves", EXAMPLES / "aba.tsv", "--tension", "strng")
    assert r.code == 1 and "IN010 unknown tension degree 'strng'; did you mean 'strong'?" in r.err


@pytest.mark.parametrize("flag,value", [("--fps", "0"), ("--fps", "-5"), ("--fps", "x"), ("--rate", "0")])
def test_bad_rates_are_usage_errors(run, flag, value, capsys):
    with pytest.raises(SystemExit) as exc:
        run("curves", EXAMPLES / "aba.tsv", flag, value)
    assert exc.value.code == 2
    assert f"argument {flag}:" in capsys.readouterr().err


def test_pass_method_defaults_are_their_models_defaults():
    """registry.PASSES carries each method's defaults so that running needs no pydantic; they must be
    the parameter model's."""
    from moue.lips import params as P
    from moue.lips.registry import PASSES
    for methods in PASSES.values():
        for m in methods.values():
            plain = {k: list(v) if isinstance(v, tuple) else v for k, v in m.defaults}
            assert plain == getattr(P, m.params)().model_dump()


def test_gains_by_signature_equal_gains_rule_by_rule(kb, monkeypatch):
    """The correlation pass makes the FAP gains once per distinct set of matching rules; applying each
    rule's gains one by one (the path for very many rules) gives the same numbers."""
    from moue.lips import correlation
    from moue.lips.run import run_lips
    from moue.speech.builtin import text_to_utterance
    utt = text_to_utterance(kb.language("it"), "la mamma mostra il quadro nuovo, bello davvero")
    fast = run_lips(kb, utt, emotion="joy")
    assert fast.gain_rows is not None                # the gains as rows of the signatures' table
    monkeypatch.setattr(correlation, "COUNTED_BITS", 0)
    sorted_ = run_lips(kb, utt, emotion="joy")       # the distinct signatures by sorting, not counting
    monkeypatch.setattr(correlation, "MAX_GAIN_BITS", 0)
    slow = run_lips(kb, utt, emotion="joy")
    assert slow.gain_rows is None
    for other in (sorted_, slow):
        assert np.array_equal(fast.kp_g, other.kp_g) and np.array_equal(fast.fap_table.rows, other.fap_table.rows)
    assert (fast.kp_g != 1).any()                    # the sentence has bilabials: some gains apply


@given(hs.integers(0, 2**32 - 1), hs.sampled_from([25.0, 30.0, 29.97, 24.0, 60.0, 12.5]))
def test_frame_interval_search_equals_searchsorted(seed, fps):
    """The long-utterance interval search (first frame of each knot, counted) is searchsorted's."""
    from moue.lips.interpolation import frame_times, interval_of
    rng = np.random.default_rng(seed)
    tf = frame_times(float(rng.uniform(0.05, 20.0)), fps)
    x = np.sort(np.concatenate([[0.0], rng.uniform(0, tf[-1] * 1.05, rng.integers(1, 300)),
                                rng.choice(tf, 5)]))              # knots exactly on frames too
    assert np.array_equal(interval_of(x, tf, fps), interval_of(x, tf))


@given(hs.integers(0, 2**32 - 1))
def test_hermite_rows_end_to_end_equals_channel_by_channel(seed):
    """The short path (equal-length channels as rows laid end to end) is bit for bit the
    channel-by-channel result, and both pass through the knots."""
    from moue.lips.interpolation import _end_to_end, hermite
    rng = np.random.default_rng(seed)
    tf = np.arange(rng.integers(2, 60)) / 25
    k, c = int(rng.integers(0, 10)), int(rng.integers(1, 6))
    inner = rng.uniform(0.001, tf[-1] - 0.001, (c, k))
    on_frames = rng.random((c, k)) < 0.4       # knots on frame times and one ulp either side of them too
    near = rng.choice(tf[1:-1] if len(tf) > 2 else tf, on_frames.sum())
    inner[on_frames] = np.nextafter(near, near + rng.choice([-1.0, 0.0, 1.0], len(near)))
    x = np.sort(np.concatenate([np.zeros((c, 1)), inner, np.full((c, 1), tf[-1])], axis=1), axis=1)
    y = rng.normal(size=x.shape)
    if not ((x[:, 1:] - x[:, :-1]) > 1e-9).all():
        return
    for kind in ("monotone", "zero"):
        rows = _end_to_end(x, y, tf, kind)
        for r in range(c):
            assert np.array_equal(rows[r], hermite(x[r], y[r], tf, kind))
            on_knot = np.isin(tf, x[r])
            assert np.allclose(rows[r][on_knot], y[r][np.searchsorted(x[r], tf[on_knot])], atol=1e-12)


@given(hs.integers(0, 2**32 - 1))
def test_hermite_channels_sharing_knot_times_equal_channel_by_channel(seed):
    """The long path shares the work of channels on the same knot times (intervals, widths, weights,
    offsets): each row is bit for bit `hermite` of its channel alone, whichever channel it shares with."""
    from moue.lips.interpolation import frame_times, hermite, hermite_channels
    rng = np.random.default_rng(seed)
    tf = frame_times(float(rng.uniform(0.2, 8.0)), 25.0)
    xs = [np.sort(np.concatenate([[0.0], rng.uniform(0, tf[-1], rng.integers(0, 40)), [tf[-1]]])) for _ in range(3)]
    xs = [x for x in xs if ((x[1:] - x[:-1]) > 1e-9).all()]
    if not xs:
        return
    channels, shares = [], []
    for c in range(6):
        k = c % len(xs)
        channels.append((xs[k], rng.normal(size=len(xs[k])) * (c != 4)))     # a flat channel too
        shares.append(k if c >= len(xs) else None)
    for kind in ("monotone", "zero"):
        rows = hermite_channels(channels, tf, kind, 25.0, shares)
        for r, (x, y) in enumerate(channels):
            assert np.array_equal(rows[r], hermite(x, y, tf, kind))


def test_interpolation_long_path_one_curve_at_a_time_is_hermite_of_each_curve(kb, monkeypatch):
    """An hour's curves are interpolated one curve's knots at a time (past moue.lips.interpolation
    SHORT): each parameter's curve is bit for bit `hermite` of its key points with the rest points,
    and each gain curve `hermite` of its gains on the ULH times (closures left out: they move frames);
    the short path (every curve at once, laid end to end) gives the same curves."""
    from moue.lips import interpolation
    from moue.lips.interpolation import frame_times, hermite
    from moue.lips.registry import plan
    from moue.lips.run import build_state
    spec = [("#", 0.2), ("p", 0.06), ("a1", 0.12), ("m", 0.07), ("u", 0.1), ("b", 0.05), ("i", 0.09),
            ("l", 0.06), ("o1", 0.15), ("f", 0.08), ("E", 0.1), ("#", 0.3), ("m", 0.05), ("a", 0.2)]
    monkeypatch.setattr(interpolation, "SHORT", 0)
    st = build_state(kb, utt_of(kb, spec))
    for m, params in plan(kb.pipeline):
        if m.run is interpolation.hermite_v1:
            break
        st = m.run(st, params)
    ok = st.kp_ok.ravel()
    kp_t, kp_v, g = st.kp_t.reshape(-1, 7)[ok], st.kp_v.reshape(-1, 7)[ok], st.kp_g.reshape(-1, st.kp_g.shape[2])[ok]
    st = interpolation.hermite_v1(st, {**params, "closures": []})
    tf = frame_times(st.duration, st.fps)
    assert np.array_equal(st.frames, tf) and st.gains.shape[1] > 0
    rest = lambda v, end: np.concatenate([[0.0], v, [end]])
    for p in range(7):
        ref = hermite(rest(kp_t[:, p], st.duration), rest(kp_v[:, p], 0.0), tf, params["tangents"])
        assert np.array_equal(st.curves[:, p], ref), p
    for c in range(g.shape[1]):
        ref = hermite(rest(kp_t[:, P["ULH"]], st.duration), rest(g[:, c] - 1.0, 0.0), tf, params["tangents"])
        assert np.array_equal(st.gains[:, c], 1.0 + ref), c
    long_curves, long_gains = st.curves, st.gains
    monkeypatch.setattr(interpolation, "SHORT", 10**9)            # and the short path: the same curves
    st = build_state(kb, utt_of(kb, spec))
    for m, params in plan(kb.pipeline):
        if m.run is interpolation.hermite_v1:
            break
        st = m.run(st, params)
    st = interpolation.hermite_v1(st, {**params, "closures": []})
    assert np.array_equal(st.curves, long_curves) and np.array_equal(st.gains, long_gains)


def test_table_rows_read_as_the_gathered_targets_and_cannot_be_written():
    """TableRows (the targets while they are a table's rows) reads as rows[keys] in every index form
    the passes use, and refuses a write (a pass that changes targets takes writable_targets)."""
    from types import SimpleNamespace

    from moue.lips.state import TableRows, writable_targets
    rng = np.random.default_rng(7)
    rows = rng.normal(size=(30, 7, 4))
    keys = rng.integers(0, 30, size=(50, 2))
    t, full = TableRows(rows, keys), rows[keys]
    segs = np.array([3, 0, 49, 3])
    for index in [(slice(None), 0, slice(None), 2), (segs, slice(None), slice(None), 0), (segs,), 5,
                  (5, 1, 3, 0), (slice(10, 20),), (segs, 1), (slice(None), slice(None), 2, 3)]:
        assert np.array_equal(t[index], full[index]), index
    assert t.shape == full.shape and len(t) == 50 and np.array_equal(np.asarray(t), full)
    with pytest.raises(TypeError):
        t[0, 0, 0, 0] = 1.0
    st = SimpleNamespace(targets=t)
    out = writable_targets(st)
    assert isinstance(out, np.ndarray) and out is st.targets and np.array_equal(out, full)
    out[0] = 0.0
    assert np.array_equal(rows[keys[0]], full[0])            # the table's rows are not written


@given(hs.lists(hs.sampled_from(SYMBOLS), min_size=1, max_size=25),
       hs.sampled_from(["neutral", "joy", "anger", "sadness", "surprise", "fear", "disgust"]))
def test_targets_rows_equal_the_tables_read_segment_by_segment(kb, symbols, emotion):
    """targets.lookup reads one row table per viseme table; here each segment reads the compiled
    table itself: a vowel in its two non-vowel contexts, a consonant in its two flanking vowels' (a
    missing pause context takes the other side's; both missing, the weakest vowel's), a pause 0 with
    apex time 0.5."""
    from moue.lips.compiled import compiled
    from moue.lips.targets import _weakest_vowel, lookup_v1
    from moue.lips.run import build_state
    utt = utt_of(kb, [(s, 0.1) for s in symbols])
    st = build_state(kb, utt, emotion=emotion)
    lang = compiled(kb, "it")
    lookup_v1(st, {})
    for emo, table in st.tables.items():
        got = st.lookup(table)
        for i in range(st.n):
            l, r = st.left[i], st.right[i]
            cl = st.base[l] if l >= 0 else 0
            cr = st.base[r] if r >= 0 else 0
            b = st.base[i]
            if st.is_vowel[i]:
                want = [table.vowel[b, int(st.stressed[i]), cl], table.vowel[b, int(st.stressed[i]), cr]]
            elif st.is_pause[i]:
                pause = np.zeros((7, 4))
                pause[:, 2] = 0.5
                want = [pause, pause]
            else:
                t1, t2 = table.consonant[b, cl], table.consonant[b, cr]
                if np.isnan(t1[0, 0]):
                    t1 = t2
                if np.isnan(t2[0, 0]):
                    t2 = t1
                if np.isnan(t1[0, 0]):
                    t1 = t2 = table.consonant[b, _weakest_vowel(lang)]
                want = [t[:, [0, 0, 1, 0]] for t in (t1, t2)]
            assert np.array_equal(got[i], np.array(want), equal_nan=True), (i, symbols, emo)


@pytest.mark.parametrize("block", [1, 3, 2048])
def test_qualifiers_scale_values_by_segment_and_never_the_time(kb, monkeypatch, block):
    """Tension and articulation (paper §7.1), in blocks of segments: amplitude scales apex, middle and
    offset-side value; compression the negative ULH/LLH ones, stretching the positive LW ones; the
    apex time column is never touched."""
    from moue.lips import qualifiers
    from moue.lips.run import build_state
    from moue.lips.targets import lookup_v1
    monkeypatch.setattr(qualifiers, "BLOCK", block)
    spec = [(s, 0.1) for s in ["#", "p", "a1", "m", "u", "l", "E1", "v", "i", "#", "b", "o1", "r", "a"]]
    degrees = ["strong", "light", None, "normal"]
    arts = ["hyper", "hypo", "medium", None, "hypo"]
    st = build_state(kb, utt_of(kb, spec), tensions=[degrees[i % 4] for i in range(len(spec))],
                     articulations=[arts[i % 5] for i in range(len(spec))])
    lookup_v1(st, {})
    before = st.targets.copy()
    qualifiers.tension_articulation_v1(st, {})
    q = kb.qualifiers
    tnames, anames = list(q.tension), list(q.articulation)
    for i in range(st.n):
        comp, stretch = q.tension[tnames[st.tension[i]]].compression, q.tension[tnames[st.tension[i]]].stretching
        amp = q.articulation[anames[st.articulation[i]]].amplitude
        for side in (0, 1):
            for p in range(7):
                for k in range(4):
                    x = before[i, side, p, k]
                    if k != 2:
                        x = x * amp
                        if p in (P["ULH"], P["LLH"]) and x < 0:
                            x = x * comp
                        if p == P["LW"] and x > 0:
                            x = x * stretch
                    assert st.targets[i, side, p, k] == x, (i, side, p, k)
    assert (st.tension != st.tension[0]).any() and (st.articulation != st.articulation[0]).any()


@given(hs.lists(hs.tuples(hs.sampled_from(SYMBOLS), hs.floats(0.02, 0.25)), min_size=1, max_size=30))
def test_vowel_coarticulation_in_blocks_equals_all_at_once(kb, spec):
    """consonant_groups computes BLOCK vowels at a time (cache-sized temporaries) and reads each
    slope's normaliser from a table: both give the numbers of one evaluation over every vowel."""
    from moue.lips import coarticulation
    from moue.lips.coarticulation import coefficient, normaliser
    utt = utt_of(kb, spec)
    saved = coarticulation.BLOCK
    try:
        coarticulation.BLOCK = 2
        small = run_lips(kb, utt)
        coarticulation.BLOCK = 10**9
        whole = run_lips(kb, utt)
    finally:
        coarticulation.BLOCK = saved
    assert np.array_equal(small.kp_v, whole.kp_v) and np.array_equal(small.curves, whole.curves)
    t = np.linspace(-0.2, 1.2, 15)[:, None]
    slope, first = np.array([[0.0, 2.5, 4.5]]), np.array([[True, False, True]])
    norm = normaliser(np.where(slope > 0, slope, 1.0))
    assert np.array_equal(coefficient(t, slope, first, norm), coefficient(t, slope, first))
