"""Claims of the chapter "regimes" (P1 section 1): the frequencies at which the tyre's behaviour changes."""

from ..parameters import TABLE_1
from ._ledger import ORDER_OF, Kind, claim
from ._shared import SPEED_OF_SOUND_AIR


@claim(
    "P1-1-horn-frequency", "P1 section 1",
    "At frequencies of the order of 1 kHz the acoustic half-wavelength corresponds to the belt width.",
    1000.0, "Hz", Kind.ORDER_OF, ORDER_OF,
    how="c_air / (2 b) with c_air = {c_air:.0f} m/s, b = {b:g} m",
)
def horn_frequency(c_air=SPEED_OF_SOUND_AIR, b=TABLE_1.width):
    return c_air / (2 * b)
