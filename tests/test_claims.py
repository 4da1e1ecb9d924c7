"""The claims ledger: verdicts computed from the package, never typed."""

import json
from dataclasses import replace

import pytest

from tyrewave import claims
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
    assert {c.chapter for c in claims.CLAIMS} <= {"regimes", "dispersion", "mobility", "crossbelt", "measurement", "sidewall", "sidewall_dynamic", "coupled", "tyre_test"}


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
    assert claims._judge(claim, value)[0] is expected


def test_verdict_is_recomputed_from_the_model():
    c = claims.CLAIMS[0]
    moved = replace(c, model=lambda: c.model() * 10)
    assert claims._judge(moved, moved.model())[0] is False


def test_cli_claims_json(capsys):
    assert main(["claims", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {d["verdict"] for d in data} <= {"agrees", "disagrees"}
    assert len(data) == len(claims.CLAIMS)


def test_markdown_table_has_a_row_per_claim_and_a_note_per_explanation():
    verdicts = claims.ledger()
    lines = claims.markdown_table(verdicts).splitlines()
    assert sum(line.startswith("| P") for line in lines) == len(verdicts)
    assert sum(line[:1].isdigit() for line in lines) == len({v.note for v in verdicts if v.note})  # each once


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
        claims._render("{no_such_fact:.2g}")


def test_table_1_names_every_rows_use_and_writes_greek_as_tex():
    from tyrewave import report

    table = report.table_1_markdown()
    assert "$eta" not in table and "$rho" not in table and "$mu" not in table
    assert r"$\eta_{1}$" in table and r"$\rho$" in table
    rows = table.splitlines()[2:]
    assert all(row.rstrip(" |").split("|")[-1].strip() for row in rows)
    assert "m = 0 belt" not in table  # rho, I, B_s and l_s are used
