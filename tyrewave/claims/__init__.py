"""The claims ledger: every checkable number in the papers' text, set beside the model's.

Each entry says where the statement stands, what it says, the paper's value,
how the model's value is computed (a function of the package, evaluated when
the ledger is built) and the tolerance that the statement's wording is taken
to mean. The verdict is computed, never typed.

One module per book chapter, named as the chapter's notebook, holds that
chapter's claims (named functions registered by :func:`claim`), the facts their
notes quote and the helpers they share; :mod:`tyrewave.claims._ledger` holds the
tolerance policy, the judges (:class:`Kind`), the templates and the tables.
"""

from . import _ledger
from ._ledger import (ABOUT, ARITHMETIC, CAUSE_KINDS, EQUAL_PARTS, EXPLANATIONS, FACTS, NO_PROPAGATION, NO_RESONANCE,
                      ORDER_OF, PURELY_REAL, SPECTRUM, STIFFNESS_PHASE, Claim, Kind, Verdict, chapters, format_value,
                      ledger, markdown_table, method_table, summary)
from ._shared import SPEED_OF_SOUND_AIR

# The chapter modules, in the book's order (_toc.yml): importing them registers their claims in that order.
from . import regimes, dispersion, mobility, crossbelt, measurement
from . import sidewall_static, sidewall_dynamic, coupled, tyre_test, ring

#: The chapter modules, in the book's order.
CHAPTER_MODULES = (regimes, dispersion, mobility, crossbelt, measurement, sidewall_static, sidewall_dynamic, coupled,
                   tyre_test, ring)

#: Every claim, chapter by chapter in the book's order.
CLAIMS = _ledger.all_claims()

#: The kind of cause of each claim that the model does not reproduce, by id (a test checks that every
#: disagreeing claim has one). Chosen from the claim's note, not from its value; held on the claim.
CAUSES = {c.id: c.cause for c in CLAIMS if c.cause}

__all__ = ["Claim", "Verdict", "Kind", "CLAIMS", "CHAPTER_MODULES", "FACTS", "EXPLANATIONS", "CAUSES", "CAUSE_KINDS",
           "ledger", "chapters", "summary", "markdown_table", "method_table", "format_value", "SPEED_OF_SOUND_AIR",
           "ABOUT", "ARITHMETIC", "ORDER_OF", "PURELY_REAL", "EQUAL_PARTS", "STIFFNESS_PHASE", "NO_PROPAGATION",
           "NO_RESONANCE", "SPECTRUM"]
