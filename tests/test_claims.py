"""The claims ledger: verdicts computed from the package, never typed."""

import importlib
import json
import re
import string
from dataclasses import replace

import numpy as np
import pytest

from tyrewave import claims
from tyrewave.claims import _ledger
from tyrewave.__main__ import main


def test_every_claim_evaluates_to_a_finite_value_and_a_verdict():
    verdicts = claims.ledger()
    assert len(verdicts) == len(claims.CLAIMS) >= 20
    for v in verdicts:
        assert v.model_value == v.model_value  # not NaN
        assert isinstance(v.agrees, bool)


def test_ids_are_unique_and_chapters_known():
    ids = [c.id for c in claims.CLAIMS]
    assert len(ids) == len(set(ids))
    assert {c.chapter for c in claims.CLAIMS} <= {"regimes", "dispersion", "mobility", "crossbelt", "measurement",
                                                  "sidewall_static", "sidewall_dynamic", "coupled",
                                                  "tyre_test", "ring"}


def test_disagreements_carry_an_explanation():
    for v in claims.ledger():
        if not v.agrees:
            assert v.claim.note, v.claim.id


@pytest.mark.parametrize(
    "kind, paper, tol, value, expected",
    [("about", 60.0, 0.2, 71.0, True), ("about", 60.0, 0.2, 73.0, False),
     ("at_least", 100.0, 0, 99.0, False), ("at_most", 0.5, 0, 0.4, True),
     ("within", (1.0, 2.0), 0, 2.5, False), ("order_of", 1000.0, 2.0, 1900.0, True),
     ("order_of", 1000.0, 2.0, 450.0, False), ("angle", -45.0, 10.0, -27.0, False)],
)
def test_the_verdict_follows_the_value(kind, paper, tol, value, expected):
    claim = replace(claims.CLAIMS[0], kind=kind, paper_value=paper, tolerance=tol, model=lambda: value)
    assert claim.kind.judge(claim, value)[0] is expected


def test_verdict_is_recomputed_from_the_model():
    c = claims.CLAIMS[0]
    moved = replace(c, model=lambda: c.model() * 10)
    assert moved.kind.judge(moved, moved.model())[0] is False


def test_cli_claims_json(capsys):
    assert main(["claims", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {d["verdict"] for d in data} <= {"agrees", "disagrees"}
    assert len(data) == len(claims.CLAIMS)


def test_markdown_table_has_a_row_per_claim_and_a_note_per_explanation():
    verdicts = claims.ledger()
    lines = claims.markdown_table(verdicts).splitlines()
    assert sum(line.startswith("| P") for line in lines) == len(verdicts)
    own = {v.claim.note for v in verdicts if _ledger._render(v.claim.note, refer=lambda name: "")}
    shared = {name for v in verdicts for name in v.shared}
    assert sum(line[:1].isdigit() for line in lines) == len(own) + len(shared)  # each once


def test_every_disagreement_has_a_kind_of_cause_and_the_summary_counts_them():
    verdicts = claims.ledger()
    assert set(claims.CAUSES) <= {c.id for c in claims.CLAIMS}
    assert set(claims.CAUSES.values()) <= set(claims.CAUSE_KINDS)
    off = [v for v in verdicts if not v.agrees]
    assert all(v.claim.id in claims.CAUSES for v in off), [v.claim.id for v in off if v.claim.id not in claims.CAUSES]
    line = claims.summary(verdicts)
    assert f"{len(verdicts) - len(off)} of {len(verdicts)}" in line and f"the {len(off)} that do not" in line
    folded = claims.markdown_table(verdicts, fold=True)
    assert folded.startswith(line) and ":::{dropdown}" in folded and folded.endswith(":::")


def test_regime_edges_are_values_not_bounds():
    """'Tension dominates below 100 Hz' places the crossover at about 100 Hz; as a bound it would check nothing."""
    edges = ("P1-2.3-tension-dominates-200", "P1-2.3-shear-above-4000", "P1-3-tension-below-100",
             "P1-3-shear-above-2000", "P1-6-tension-below-100", "P1-6-shear-above-2000")
    by_id = {c.id: c for c in claims.CLAIMS}
    for i in edges:
        assert (by_id[i].kind, by_id[i].tolerance) == ("about", claims.ABOUT), i


def test_every_note_quotes_only_computed_facts():
    """A note's numbers that depend on the model are facts computed from the package, filled in when rendered."""
    for v in claims.ledger():
        assert "{" not in v.note and "}" not in v.note, v.claim.id
    assert set(claims.FACTS) and all(callable(f) for f in claims.FACTS.values())
    with pytest.raises(KeyError, match="not registered"):
        _ledger._render("{no_such_fact:.2g}")


def test_table_1_names_every_rows_use_and_writes_greek_as_tex():
    from tyrewave import report

    table = report.table_1_markdown()
    assert "$eta" not in table and "$rho" not in table and "$mu" not in table
    assert r"$\eta_{1}$" in table and r"$\rho$" in table
    rows = table.splitlines()[2:]
    assert all(row.rstrip(" |").split("|")[-1].strip() for row in rows)
    assert "m = 0 belt" not in table  # rho, I, B_s and l_s are used


# -- the notes: computed numbers, each explanation once ------------------------------------------------

def _quoted_facts(text, inputs=()):
    """The facts a template quotes: its fields' names (``{belt.width:g}`` names ``belt``), less the claim's inputs."""
    fields = {re.split(r"[.\[]", field)[0] for _, field, _, _ in string.Formatter().parse(text) if field}
    return fields - set(inputs)


def _texts():
    """Every template's facts: the notes, the shared explanations and the how texts (less each claim's inputs)."""
    return ([_quoted_facts(c.note) for c in claims.CLAIMS]
            + [_quoted_facts(text) for _, text in claims.EXPLANATIONS.values()]
            + [_quoted_facts(c.how, c.inputs) for c in claims.CLAIMS])


def test_every_fact_a_note_quotes_is_registered_and_renders_and_every_fact_is_quoted():
    quoted = set().union(*_texts())
    assert quoted <= set(claims.FACTS), sorted(quoted - set(claims.FACTS))
    assert set(claims.FACTS) <= quoted, f"facts no note quotes: {sorted(set(claims.FACTS) - quoted)}"
    for name in quoted:
        assert np.isfinite(_ledger._FACT_VALUES[name]), name


def test_every_shared_explanation_is_registered_and_shared():
    """A note leans only on registered explanations; one that a single claim uses belongs in its note."""
    users = {}
    for c in claims.CLAIMS:
        for name in _ledger._shared(c.note):
            users.setdefault(name, []).append(c.id)
    assert set(users) == set(claims.EXPLANATIONS), set(claims.EXPLANATIONS) ^ set(users)
    assert all(len(ids) >= 2 for ids in users.values()), users
    for _, text in claims.EXPLANATIONS.values():
        assert "[[" not in text  # explanations do not lean on each other
    with pytest.raises(KeyError, match="not in EXPLANATIONS"):
        _ledger._render("see [[no-such-explanation]]")


def _sentences(text):
    return {s.strip() for s in re.split(r"(?<=[.;:])\s+", re.sub(r"\(note \d+\)", "", text)) if len(s.strip()) >= 40}


@pytest.mark.parametrize("chapter", sorted({c.chapter for c in claims.CLAIMS}))
def test_a_chapters_notes_say_each_thing_once(chapter):
    """No two notes of a chapter's table are the same, none repeats a sentence of another, and each shared
    explanation is written once however many claims lean on it."""
    verdicts = claims.ledger(chapter)
    table = claims.markdown_table(verdicts)
    notes = [line.split(". ", 1)[1] for line in table.splitlines() if re.match(r"\d+\. ", line)]
    assert len(notes) == len(set(notes))
    seen = {}
    for n, note in enumerate(notes, 1):
        for sentence in _sentences(note):
            assert sentence not in seen, f"{chapter}: notes {seen.get(sentence)} and {n} both say {sentence!r}"
            seen[sentence] = n
    for name in {name for v in verdicts for name in v.shared}:
        text = _ledger._render(claims.EXPLANATIONS[name][1])
        assert table.count(text) == 1, (chapter, name)
        number = re.search(rf"^(\d+)\. \*\*[^\n]*{re.escape(text)}", table, re.M).group(1)
        refs = [re.search(r"\(notes? ([\d, ]+)\) \|$", line) for line in table.splitlines() if line.startswith("| P")]
        citing = [v for v, r in zip(verdicts, refs, strict=True) if r and number in r.group(1).split(", ")]
        assert citing == [v for v in verdicts if name in v.shared], (chapter, name)


def test_the_whole_ledger_writes_each_shared_explanation_once():
    table = claims.markdown_table(claims.ledger(), fold=False)
    for name, (_, text) in claims.EXPLANATIONS.items():
        assert table.count(_ledger._render(text)) == 1, name
    assert "[[" not in table and "{" not in table


def test_what_a_note_says_is_needed_gives_the_papers_number():
    """The notes' "the paper's X needs Y": putting Y into the model gives X (inverting the package, not retyping)."""
    from tyrewave import belt, coupled, crossbelt, sidewall
    from tyrewave.parameters import SIDEWALL_TABLE_1, TABLE_1

    F = _ledger._FACT_VALUES
    assert belt.rotational_cut_on(replace(TABLE_1, shear_stiffness=F["S_for_1500"])) == pytest.approx(1500.0)
    assert (crossbelt.cut_on_frequency(replace(TABLE_1, tension_y=F["Ny_for_300"]), m=2)
            == pytest.approx(300.0, rel=1e-3))
    assert sidewall.ring_frequency(replace(SIDEWALL_TABLE_1, modulus=F["Es_for_500"])) == pytest.approx(500.0, rel=1e-4)
    assert sidewall.equilibrium_angle(replace(SIDEWALL_TABLE_1, width=SIDEWALL_TABLE_1.length / F["ls_b_45"])) \
        == pytest.approx(np.pi / 4)
    for f, name in ((1000.0, "Bs_for_1k"), (1300.0, "Bs_for_1300")):
        assert sidewall.regime_frequency(replace(SIDEWALL_TABLE_1, bending_stiffness=F[name])) == pytest.approx(f)
    # (64) with a sidewall stiffness 2 K_s = Ks_130 is P2's 130 Hz
    stiff = F["Ks_130"] / 2 / sidewall.dynamic_stiffness(0.0, SIDEWALL_TABLE_1).real
    held = replace(SIDEWALL_TABLE_1, pressure=SIDEWALL_TABLE_1.pressure * stiff,
                   bending_stiffness=SIDEWALL_TABLE_1.bending_stiffness * stiff)  # K_s(0) = K_T + K_b scales
    assert coupled.winkler_resonance(TABLE_1, held) == pytest.approx(130.0, rel=1e-6)


def test_the_words_of_the_notes_follow_their_facts():
    """Where a note says 'half', 'inside', 'outside' or 'times the limit', the numbers beside it say so too."""
    from tyrewave import belt
    from tyrewave.parameters import TABLE_1

    F = _ledger._FACT_VALUES
    # regime edges: the mobility asymptotes cross at half of each wavenumber crossover
    assert F["f_35_36"] == pytest.approx(F["f_tb"] / 2, rel=1e-6)
    assert F["f_36_37"] == pytest.approx(F["f_bs"] / 2, rel=1e-6)
    # (37) over the high-frequency limit of (34) with tension
    w = 2 * np.pi * 1e6
    b = TABLE_1.lossless()
    assert abs(belt.shear_mobility(w, b) / belt.input_mobility(w, b)) == pytest.approx(F["eq37_factor"], rel=1e-5)
    # root 1 stays below its limit; at 4 kHz it is short of it; root 2's limit lies above root 1's
    assert F["cp1_max"] < F["c_limit"] and 0 < F["c4k_short"] < 0.05 and F["c_c"] > F["c_limit"]
    # the wheel hop: below P2's band with the preset at 0 bar, inside with P1's B_s, inside with P2's 4.5e5 N/m
    lo, hi = next(c for c in claims.CLAIMS if c.id == "P2-5-wheel-hop-0bar").paper_value
    assert F["wheel_hop_0bar_table"] > lo and lo <= F["wheel_hop_p2"] <= hi and F["wheel_hop_0bar_table"] <= hi
    # the absorber's dip: outside the 'about' tolerance of 700 Hz, inside it with P2's section 3 as printed
    assert abs(F["dip_off_700"]) > claims.ABOUT >= abs(F["dip_off_700_paper"])
    # the cut-on rises from 2 to 3 bar about as the square root of the pressure
    assert F["cut_on_rise_2_3"] == pytest.approx(np.sqrt(1.5) - 1, abs=0.03)
    # the pressure's exponent is one minus the bending's share (P2-2-proportional-pressure)
    by_id = {v.claim.id: v.model_value for v in claims.ledger("sidewall_static")}
    assert by_id["P2-2-proportional-pressure"] == pytest.approx(1 - F["share_fig7"], abs=0.005)


def test_the_words_of_the_ring_notes_follow_their_facts():
    """The ring chapter's notes: 'above', 'below', 'inside', 'only at', 'jumps', 'rises', 'about', by their numbers."""
    F = _ledger._FACT_VALUES
    value = {v.claim.id: v.model_value for v in claims.ledger("ring")}
    paper = {c.id: c.paper_value for c in claims.CLAIMS}
    lo, hi = next(c for c in claims.CLAIMS if c.id == "P2-5-ring-wheel-hop-0bar").paper_value
    # 0 bar: the ring's hop above (66)'s, below P2's band, inside it with P1 Table 1's B_s; the belt spreads the hold
    assert F["ring_hop_66_0bar"] < value["P2-5-ring-wheel-hop-0bar"] < lo <= F["ring_hop_0bar_table"] <= hi
    assert F["ring_pad_spread_0bar"] > 1
    # 2 bar: below (66)'s, and the belt's mass added to the hub brings (66) closer to the ring's hop
    hop = value["P2-5-ring-wheel-hop-2bar"]
    assert hop < F["ring_hop_66_2bar"]
    assert abs(F["ring_hop_66_2bar_tyre"] / hop - 1) < abs(F["ring_hop_66_2bar"] / hop - 1)
    # the hop rises with the pressure
    assert F["ring_hop_0bar"] < F["ring_hop_1bar"] < hop < F["ring_hop_3bar"]
    # 10 Hz: the estimate 1 / (1 - (f / f_hop)^2) is about the ratio, which is nearer one at half the frequency
    ratio = value["P2-5-ring-rigid-body-10Hz"]
    assert F["ring_rigid_estimate"] == pytest.approx(ratio, rel=0.01) and 1 < F["ring_ratio_low"] < ratio
    # the curved ring stays off the infinite belt longer, by more than the tolerance at 400 Hz
    assert F["ring_ripple_curved"] > value["P2-5-ring-resonances-gone-500"]
    assert F["ring_curved_offset_400"] > claims.NO_RESONANCE
    # the switch: the overlap factor jumps across 1 there, and without it reaches 1 only above P2's 500 Hz
    assert F["ring_overlap_below_switch"] < 1 < F["ring_overlap_above_switch"]
    assert F["ring_overlap_below"] > paper["P2-5-ring-modal-model-500"]
    assert value["P2-5-ring-modal-model-500"] == pytest.approx(F["ring_sidewall_ring_frequency"], rel=2e-3)
    # the last distinct mode lies below the switch, its overlap below 1; the lossy tension lands inside P1's 500 Hz
    assert value["P2-5-ring-modes-until-400"] < F["ring_sidewall_ring_frequency"] and F["ring_last_overlap"] < 1
    assert F["ring_overlap_lossy_tension"] <= paper["P1-3-ring-modal-above-500"] < value["P1-3-ring-modal-above-500"]


def test_a_failed_bound_says_what_the_statement_needs_not_a_false_inequality():
    bounds = [v for v in claims.ledger() if v.claim.kind in ("at_least", "greater", "at_most", "within")]
    assert any(not v.agrees for v in bounds) and any(v.agrees for v in bounds)
    for v in bounds:
        assert v.deviation.startswith(f"model {v.model_value:.4g}")
        assert ("the statement needs" in v.deviation) == (not v.agrees), v.deviation


# -- the judges: one function per kind, dispatched on the Kind enum --------------------------------------

@pytest.mark.parametrize(
    "kind, paper, tol, passing, failing",
    [(claims.Kind.ABOUT, 100.0, 0.2, (80.0, 120.0), (79.0, 121.0)),
     (claims.Kind.ORDER_OF, 1000.0, 2.0, (500.0, 2000.0), (499.0, 2001.0)),
     (claims.Kind.AT_LEAST, 1.0, 0.0, (1.0, 5.0), (0.99,)),
     (claims.Kind.GREATER, 1.0, 0.0, (1.01,), (1.0, 0.5)),
     (claims.Kind.AT_MOST, 0.5, 0.0, (0.5, -1.0), (0.51,)),
     (claims.Kind.WITHIN, (15.0, 30.0), 0.0, (15.0, 22.0, 30.0), (14.9, 30.1)),
     (claims.Kind.ANGLE, -45.0, 10.0, (-55.0, -35.0), (-56.0, -34.0))],
)
def test_each_kind_judges_values_on_both_sides_of_its_edge(kind, paper, tol, passing, failing):
    claim = replace(claims.CLAIMS[0], kind=kind, paper_value=paper, tolerance=tol)
    for value in passing:
        assert kind.judge(claim, value)[0] is True, (kind, value)
    for value in failing:
        assert kind.judge(claim, value)[0] is False, (kind, value)


def test_kind_is_a_str_enum_with_one_judge_each_and_json_keeps_its_name():
    assert set(_ledger._JUDGES) == set(claims.Kind)
    assert len(set(_ledger._JUDGES.values())) == len(claims.Kind)  # one function per kind
    assert claims.Kind("about") is claims.Kind.ABOUT and json.dumps(claims.Kind.ABOUT) == '"about"'
    assert all(isinstance(c.kind, claims.Kind) for c in claims.CLAIMS)
    assert {v.as_dict()["kind"] for v in claims.ledger("regimes")} == {"order_of"}
    with pytest.raises(ValueError):
        replace(claims.CLAIMS[0], kind="roughly")


def test_a_cause_must_be_a_known_kind():
    with pytest.raises(ValueError, match="cause must be one of"):
        replace(claims.CLAIMS[0], cause="typo")


# -- a claim's chapter is its module -------------------------------------------------------------------

def test_a_claims_chapter_is_the_module_its_model_is_defined_in():
    for c in claims.CLAIMS:
        assert c.model.__module__ == f"tyrewave.claims.{c.chapter}", c.id
        module = importlib.import_module(c.model.__module__)
        assert getattr(module, c.model.__name__) is c  # the module's name for the claim is its model's name


def test_the_chapters_are_the_books_in_its_order_and_every_chapter_module_is_one():
    from pathlib import Path

    toc = (Path(__file__).parents[1] / "_toc.yml").read_text()
    book = re.findall(r"file: book/(\w+)", toc)
    names = tuple(m.__name__.rpartition(".")[2] for m in claims.CHAPTER_MODULES)
    assert names == claims.chapters() == tuple(n for n in book if n in names)
    assert [c.chapter for c in claims.CLAIMS] == sorted((c.chapter for c in claims.CLAIMS), key=names.index)
    files = {p.stem for p in Path(claims.__file__).parent.glob("*.py") if not p.stem.startswith("_")}
    assert files == set(names)


def test_a_claim_outside_a_chapter_module_or_with_a_used_id_is_refused():
    def model():
        return 1.0

    with pytest.raises(ValueError, match="chapter module"):
        _ledger.claim("X-1", "nowhere", "a statement", 1.0, "-", claims.Kind.ABOUT, claims.ABOUT, how="")(model)
    model.__module__ = "tyrewave.claims.regimes"
    with pytest.raises(ValueError, match="registered twice"):
        _ledger.claim(claims.CLAIMS[0].id, "nowhere", "a statement", 1.0, "-", claims.Kind.ABOUT, claims.ABOUT,
                      how="")(model)
    assert len(claims.ledger()) == len(claims.CLAIMS)


def test_ledger_takes_a_chapter_modules_name_and_the_old_sidewall_name_warns():
    with pytest.raises(ValueError, match="chapter must be one of regimes, dispersion, .*tyre_test"):
        claims.ledger("sidewall_statics")
    new = claims.ledger("sidewall_static")
    with pytest.warns(DeprecationWarning, match='"sidewall" is now "sidewall_static"'):
        old = claims.ledger("sidewall")
    assert old == new and {v.claim.chapter for v in new} == {"sidewall_static"}


# -- templates: how texts and notes quote computed values -------------------------------------------

def test_a_how_text_quotes_the_inputs_its_model_is_evaluated_with():
    from tyrewave.claims import dispersion, mobility

    c = dispersion.phase_speed_bending
    assert c.inputs == {"f": pytest.approx(np.sqrt(200 * 4000))}
    how = {v.claim.id: v.how for v in claims.ledger("dispersion")}
    assert how[c.id] == f"omega / Re k1 at {np.sqrt(200 * 4000):.0f} Hz"
    assert c(f=c.inputs["f"]) == claims.ledger("dispersion")[[v.claim for v in claims.ledger("dispersion")].index(c)
                                                              ].model_value
    assert c(f=2000.0) != _ledger.model_value(c)  # the input is what the model evaluates
    band = mobility.eq36_bending_regime.inputs["band"]
    assert _ledger._how(mobility.eq36_bending_regime).endswith(f"({band[0]:.0f} Hz to {band[1] / 1e3:.3g} kHz)")


def test_a_template_writes_an_si_value_in_the_unit_its_field_names():
    fill = _ledger._fill
    assert fill("at {f:.2g kHz}", {"f": 3873.0}) == "at 3.9 kHz"
    assert fill("{f:.0f Hz}, {t:.0f mm}, {p:.0f bar}, {x:.0f %}", {"f": 894.4, "t": 0.007, "p": 2e5, "x": 0.1}) \
        == "894 Hz, 7 mm, 2 bar, 10 %"
    assert fill("{a:.0f degrees}; {b:.0e} Pa; {c: .1f}", {"a": np.pi / 4, "b": 2e5, "c": 1.25}) \
        == "45 degrees; 2e5 Pa;  1.2"
    with pytest.raises(KeyError, match="not registered"):
        _ledger._how(replace(claims.CLAIMS[0], how="{no_such_input:g}"))


#: Units a typed number may carry in a template, and the factor to SI.
_SCALE = {"kHz": 1e3, "mm": 1e-3, "bar": 1e5, "%": 1e-2}
_QUANTITY = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?(?:e[-+]?\d+)?)(?:\s*(kHz|Hz|m/s|N/m\^2|N/m/m|N/m|N m|kg/m\^3|kg/m|kg"
                       r"|mm|m|bar|Pa|degrees|deg|%)(?![\w^/]))?")
#: What in a template is not a quantity: equation and figure numbers, claim ids, sections, subscripts, exponents,
#: mode orders, roots.
_STRUCTURE = re.compile(r"\{[^}]*\}|\[\[[^]]*\]\]|P[12]-[\w.-]*\w|\(\d+\)|Figures? [\d, and]+"
                        r"|(?:eqs?\.|[Ss]ections?|Table|Appendix) [\d.]+(?:(?:, | and )[\d.]+)*"
                        r"|(?<![\d.])[A-Za-z]_?\d+|_\w+|\^\(?[\d/]+\)?|m [=>] [\d, and]+|roots? \d|P2 \(\d+\)")


def _typed_numbers(text):
    """The numbers a text types (not its fields): (text, value in SI, half the last typed digit in SI)."""
    out = []
    for m in _QUANTITY.finditer(_STRUCTURE.sub(" ", text)):
        number, unit = m.group(1), m.group(2)
        if unit is None and re.fullmatch(r"\d+", number):
            continue  # a formula's integer: 2 b, / 12, a factor 2
        mantissa = number.split("e")[0]
        digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
        exponent = int(number.split("e")[1]) if "e" in number else 0
        scale = _SCALE.get(unit, 1.0)
        out.append((m.group(0), float(number) * scale, 0.5 * 10.0 ** (exponent - digits) * scale * (1 + 1e-9)))
    return out


def _papers_inputs():
    """The papers' own inputs, which a text may type as the paper's: P1 Table 1 as printed (its values and its
    frequencies), and the numbers P2 states for its sidewall, its figures and its rig."""
    from tyrewave import parameters as p

    table_1 = [row[4] for row in p.TABLE_1_ROWS] + [100.0, 700.0, 1000.0, 5000.0]
    p2 = [p.SIDEWALL_TABLE_1.modulus, p.SIDEWALL_TABLE_1.thickness, claims._shared.E_S_SECTION_3,
          p.SIDEWALL_FIG7.length, 0.1, 0.15, 0.2,  # P2 Figures 7, 8 and 15: l_s = 0.08 m, b = 0.1, 0.15, 0.2 m
          p.HUB_MASS, p.PAD_DIAMETER, p.PAD_MASS, p.BELT_WAVE_SPEED, p.MEASURED_PAD_STIFFNESS,
          0.0, 1 * p.BAR, 2 * p.BAR, 3 * p.BAR]  # P2's test pressures (Figures 22-24)
    return table_1 + p2


def _paper_numbers(c):
    values = [v for _, v, _ in _typed_numbers(c.statement)]
    values += list(c.paper_value) if isinstance(c.paper_value, tuple) else [c.paper_value]
    return values + [c.tolerance]


def _untyped(text, allowed):
    return [typed for typed, value, half in _typed_numbers(text)
            if not any(abs(abs(value) - abs(a)) <= half for a in allowed)]


def test_no_how_text_or_note_types_a_number_the_package_computes():
    """Every number left typed in a template is the paper's: in the claim's statement or paper value (for a note,
    any claim's, which it may quote), or one of the papers' inputs. Every other number is a field, filled from the
    model's inputs or a fact."""
    inputs = _papers_inputs()
    every = [v for c in claims.CLAIMS for v in _paper_numbers(c)] + inputs
    for c in claims.CLAIMS:
        assert _untyped(c.how, _paper_numbers(c) + inputs) == [], (c.id, c.how)
        assert _untyped(c.note, every) == [], (c.id, c.note)
    for name, (_, text) in claims.EXPLANATIONS.items():
        assert _untyped(text, every) == [], name


def test_the_typed_number_check_finds_a_typed_model_number():
    c = next(c for c in claims.CLAIMS if c.id == "P1-2.3-phase-speed-bending")
    allowed = _paper_numbers(c) + _papers_inputs()
    assert _untyped("omega / Re k1 at 894 Hz", allowed) == ["894 Hz"]
    assert _untyped("the geometric centre of the band (227 Hz to 1.15 kHz)", allowed) == ["227 Hz", "1.15 kHz"]
    assert _untyped("l_s/b = 0.625, theta_0 = 30.8 degrees", allowed) == ["0.625", "30.8 degrees"]
    assert _untyped("|(35) / (34)| at {f:.0f Hz}, root 1 of m = 2, k_1^2, P2 Figure 12, 2 b", allowed) == []
    assert _untyped("between 200 Hz and 4 kHz, b = 0.16 m, S = 3e5 N/m", allowed) == []

