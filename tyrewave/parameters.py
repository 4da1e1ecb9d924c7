"""Frozen parameter sets, in SI units, and the preset of P1 Table 1.

Every field carries its unit and the paper's symbol. Parameter studies use
:func:`dataclasses.replace`, e.g. ``replace(TABLE_1, tension=0.0)``; nothing
here is ever mutated.
"""

from dataclasses import dataclass, fields, replace

import numpy as np

__all__ = ["Belt", "Sidewall", "plate_bending_stiffness", "TABLE_1", "P1_TEST_TYRE", "SIDEWALL_TABLE_1",
           "SIDEWALL_FIG7", "belt_tension_from_pressure", "BAR", "TABLE_1_ROWS", "B_S_TABLE_1", "BELT_MODULUS_X",
           "RUBBER_DENSITY", "SECOND_MOMENT_PER_WIDTH", "BELT_WAVE_SPEED", "HUB_MASS", "PAD_DIAMETER", "PAD_MASS",
           "MEASURED_PAD_STIFFNESS", "MEASURED_WHEEL_HOP", "MEASURED_BELT_RESONANCES",
           "MEASURED_CAVITY_RESONANCE", "P1_MODAL_LIMIT", "P2_MODAL_LIMIT", "SPEED_OF_SOUND_AIR",
           "SIDEWALL_MODULUS_SECTION_3", "LOSS_FACTOR", "SIDEWALL_FIG14", "with_table_1_bending", "Experiment",
           "P1_EXPERIMENT"]

#: One bar [Pa].
BAR = 1.0e5

#: B_s of P1 Table 1 (sidewall, 700 Hz) [N m]: the alternative to the presets' thin plate, shown beside it.
B_S_TABLE_1 = 17.0


def _check(name, value, *, low=0.0, low_open=True, allow_inf=False):
    """Raise ``ValueError`` unless ``value`` is a real number in the range."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    bound = f"> {low}" if low_open else f">= {low}"
    upper = "inf]" if allow_inf else "inf)"
    if np.isnan(v) or (np.isinf(v) and not allow_inf) or v < low or (low_open and v == low):
        raise ValueError(
            f"{name} must be {bound} and {'at most inf' if allow_inf else 'finite'} "
            f"(valid range {'(' if low_open else '['}{low}, {upper}), got {value!r}"
        )


@dataclass(frozen=True, kw_only=True)
class Belt:
    """The tyre belt of Pinnington & Briscoe (2002), per unit width.

    All stiffnesses, tensions and inertias are per unit width of belt, as in
    P1 section 2 and Table 1. Loss factors enter as complex moduli
    ``X (1 + i eta)`` (P1 Appendix A, :mod:`tyrewave.conventions`).

    ``shear_stiffness=np.inf`` gives a belt without shear deformation (an
    Euler-Bernoulli beam when ``rotary_inertia=0`` too); ``rotary_inertia=0``
    turns rotary inertia off; ``tension=0`` is the unpressurised belt.
    """

    bending_stiffness: float  #: B_x, bending stiffness per width [N m]
    shear_stiffness: float  #: S_x, shear stiffness per width [N/m]; inf allowed
    tension: float  #: N_x, circumferential tension per width [N/m]
    mass_per_area: float  #: mu_x, mass per unit area of belt [kg/m^2]
    rotary_inertia: float  #: rho I, rotary inertia per width [kg] (kg m^2 per m^2)
    width: float  #: b, belt width [m]
    radius: float  #: R, belt radius, used in N_x = P R, P1 (21) [m]
    bending_loss_factor: float = 0.0  #: eta_1 on B_x [-]
    shear_loss_factor: float = 0.0  #: eta_2 on S_x [-]
    tension_loss_factor: float = 0.0  #: eta_3 on N_x [-]
    bending_stiffness_y: float = 1.0  #: B_y, cross-belt bending stiffness per width [N m]
    shear_stiffness_y: float = np.inf  #: S_y, cross-belt (y-z) transverse shear stiffness per width [N/m]; inf allowed
    tension_y: float = 0.0  #: N_y, cross-belt tension per width [N/m]
    rotary_inertia_y: float = 0.0  #: rho I_y, rotary inertia per area of the rotation psi_y about x [kg]

    def __post_init__(self):
        positive = ("bending_stiffness", "mass_per_area", "width", "radius", "bending_stiffness_y")
        for name in positive:
            _check(name, getattr(self, name))
        for name in ("shear_stiffness", "shear_stiffness_y"):
            _check(name, getattr(self, name), allow_inf=True)
        for f in fields(self):
            if f.name not in positive and f.name not in ("shear_stiffness", "shear_stiffness_y"):
                _check(f.name, getattr(self, f.name), low_open=False)

    def lossless(self):
        """The same belt with all three loss factors zero."""
        return replace(self, bending_loss_factor=0.0, shear_loss_factor=0.0, tension_loss_factor=0.0)


def belt_tension_from_pressure(pressure, radius):
    """Belt tension per width from the inflation pressure, P1 (21).

    .. math::

        N_x = P R

    P1 section 2.3 evaluates it as 5.4e4 N/m for 2 bar and 0.3 m; the product is 6.0e4 N/m
    (errata P1-eq21-arithmetic; the preset keeps Table 1's 5.9e4 N/m).

    Parameters
    ----------
    pressure : array_like
        Inflation pressure P (gauge) [Pa], finite and ``>= 0``.
    radius : float
        Belt radius R [m], finite and ``> 0`` (P1 Table 1's "diameter" is a radius, errata
        P1-table1-radius).

    Returns
    -------
    ndarray of float, shape of pressure
        N_x [N/m]: the hoop tension of a thin cylinder, the sidewalls' share neglected (P1
        section 2.3).
    """
    p = np.asarray(pressure, dtype=float)
    if np.any(~np.isfinite(p)) or np.any(p < 0):
        raise ValueError(f"pressure must be finite and >= 0 [Pa], got {pressure!r}")
    _check("radius", radius)
    return p * radius


#: P1 Table 1 as printed (SI units), one row per line of the table and of its
#: note: (characteristic, symbol, tyre part and direction, static or frequency,
#: value, unit, the ``Belt`` field it feeds or ``None``). The book renders
#: Table 1 from these rows beside the values the preset takes.
TABLE_1_ROWS = (
    ("Young's modulus", "E_x", "Belt, x", "Static", 3.2e8, "N/m^2", None),
    ("Young's modulus", "E_y", "Belt, y", "Static", 7.50e8, "N/m^2", None),
    ("Bending stiffness/m", "B_x", "Belt, x", "Static", 106.9, "N m", "bending_stiffness"),
    ("Bending stiffness/m", "B_y", "Belt, y", "Static", 3.8, "N m", "bending_stiffness_y"),
    ("Bending stiffness/m", "B_s", "Sidewall", "700 Hz", B_S_TABLE_1, "N m", None),
    ("Tension/m", "N_x", "Belt, x", "Static", 5.90e4, "N/m", "tension"),
    ("Tension/m", "N_s", "Sidewall", "Static", 2.00e4, "N/m", "tension_y"),
    ("Shear stiffness/m", "S_x", "Belt, x", "100 Hz", 6.0e5, "N/m", None),
    ("Shear stiffness/m", "S_x", "Belt, x", "1000 Hz", 3.0e5, "N/m", "shear_stiffness"),
    ("Shear stiffness/m", "S_x", "Belt, x", "5000 Hz", 1.0e6, "N/m", None),
    ("Bending loss factor", "eta_1", "Sidewall", "Dynamic", 0.15, "-", "bending_loss_factor"),
    ("Shear loss factor", "eta_2", "Belt rubber", "Dynamic", 0.25, "-", None),
    ("Second moment of area/width", "I", "Belt", "Note", 1.0e-6, "m^3", None),
    ("Density of tyre rubber", "rho", "Belt", "Note", 1.6e3, "kg/m^3", None),
    ("Mass per unit area", "mu_x", "Belt", "Note", 16.0, "kg/m^2", "mass_per_area"),
    ("Sidewall length", "l_s", "Sidewall", "Note", 0.1, "m", None),
    ("Belt width", "b", "Belt", "Note", 0.16, "m", "width"),
    ("Belt 'diameter' (used as radius)", "R", "Belt", "Note", 0.3, "m", "radius"),
)

def _table_1_value(symbol, condition="Note"):
    """The value of one row of :data:`TABLE_1_ROWS`, by its symbol and its static-or-frequency column."""
    (value,) = [r[4] for r in TABLE_1_ROWS if r[1] == symbol and r[3] == condition]
    return value


#: E_x, the belt's longitudinal Young's modulus of P1 Table 1 [N/m^2] (P1 (15): the neutral axis's wave).
BELT_MODULUS_X = _table_1_value("E_x", "Static")
#: rho, the density of the tyre rubber of P1 Table 1's note [kg/m^3] (belt and sidewall alike).
RUBBER_DENSITY = _table_1_value("rho")
#: I, the belt's second moment of area per width of P1 Table 1's note [m^3].
SECOND_MOMENT_PER_WIDTH = _table_1_value("I")

#: c_x, the belt wave speed of P2 Figures 14 and 15 under which P2 computes the straightened
#: sidewall above its ring frequency, k_x = omega / c_x (P2 (59)-(62)) [m/s].
BELT_WAVE_SPEED = 100.0

#: The test rig of P2 section 5: the central hub mass [kg].
HUB_MASS = 30.0
#: The excitation pad's diameter b_p [m] (P2 section 5).
PAD_DIAMETER = 0.15
#: The mass of "the honeycomb pad and the belt with immediate contact" (P2 section 5.1) [kg].
PAD_MASS = 0.66
#: The stiffness under the pad that P2 measured on the rig (P2 section 5.1) [N/m].
MEASURED_PAD_STIFFNESS = 3.16e5
#: The wheel hop P2 measured on the rig, "seen between 15 and 30 Hz in Figure 24" (P2 section 5.2) [Hz].
MEASURED_WHEEL_HOP = (15.0, 30.0)
#: The belt resonances P2 measured: "the acceleration above 100 Hz displays resonances associated with waves
#: propagating around the belt" (Figure 20), "some resonances associated with modes around the belt are seen until
#: 400 Hz" (Figure 21) (P2 section 5.1) [Hz].
MEASURED_BELT_RESONANCES = (100.0, 400.0)
#: The "sharp resonant feature at about 220 Hz" of P2 Figure 24, which P2 reads as the air cavity's mode of one
#: acoustic wavelength round the circumference (P2 section 5.2) [Hz].
MEASURED_CAVITY_RESONANCE = 220.0
#: P1's limit of modal behaviour: "valid for the prediction of tyre response above about 400 Hz when for a car tyre
#: the modal behaviour is observed to cease" (P1 abstract; also sections 1 and 5) [Hz].
P1_MODAL_LIMIT = 400.0
#: P2's: the belt resonances "have completely disappeared by 500 Hz due to the high damping. A modal model would no
#: longer be appropriate above this frequency" (P2 section 5.1) [Hz].
P2_MODAL_LIMIT = 500.0
#: Speed of sound in air at 20 degC [m/s]: P1 sections 1 and 2.3 (the horn, subsonic waves) and P2's
#: cavity resonance (section 5.2).
SPEED_OF_SOUND_AIR = 343.0
#: P1 section 6: "realistic loss factors of 0.15 were used in the modelling" [-]; the presets put it on
#: the rubber's bending and shear (TABLE_1 says why not on the tensions).
LOSS_FACTOR = 0.15
#: The sidewall modulus E_s [N/m^2] that P2 section 3 uses for its longitudinal wave speed and its
#: estimate of the regime change (56); P2 Figure 12's caption gives 6.7e7 (the presets' E_s).
SIDEWALL_MODULUS_SECTION_3 = 3.0e7


#: P1 Table 1 in SI units, with the choices the table leaves open:
#:
#: * shear_stiffness: the 1 kHz value 3.0e5 N/m, "the 1 kHz value was used in
#:   the modelling" (P1 section 2.2); Table 1 also gives 6.0e5 (100 Hz) and
#:   1.0e6 (5 kHz).
#: * tension: the Table 1 value 5.90e4 N/m. P1 (21) at 2 bar and R = 0.3 m gives
#:   6.0e4 N/m (the text's 5.4e4 is an arithmetic slip, see the errata).
#: * loss factors: 0.15 on bending and shear, the "realistic loss factors of
#:   0.15 [that] were used in the modelling" (P1 section 6), and 0 on the
#:   tensions N_x and N_y. Neither paper gives a tension loss factor. The
#:   tensions are the inflation pressure's membrane stress (N_x = P R, P1 (21);
#:   N_y = P l_s / (2 theta_0), P2 (2)): the air stores that energy and returns
#:   it, with a loss far below the rubber's, whose hysteresis acts on the belt's
#:   own strains, bending and shear. So the rubber's 0.15 goes on B and S only.
#:   Table 1 lists 0.15 for bending (sidewall) and 0.25 for the belt rubber in
#:   shear; the book shows the sensitivity to both and to a lossy tension
#:   (``replace(TABLE_1, tension_loss_factor=0.15)``, the first edition's preset).
#: * rotary_inertia: rho I = 1.6e3 kg/m^3 * 1e-6 m^3 = 1.6e-3 kg (Table 1 note).
#: * radius: 0.3 m. The note calls it "belt diameter", but the text uses it
#:   as the radius in N_x = P R, and 0.3 m radius with 2 bar gives the table's
#:   tension; a 0.3 m diameter is not a car tyre.
#: * cross-belt: B_y = 3.8 N m (Table 1); S_y = S_x and rho I_y = rho I_x
#:   (the rubber and the section are the same in both directions; the paper
#:   gives no values); N_y = N_s = 2.0e4 N/m, the sidewall tension of Table 1,
#:   which pulls on the belt edges across the width. The exact plate strip
#:   (``form="plate"``, P1 section 4) needs S_y and rho I_y finite, and these
#:   are the values it takes, for these reasons. rho I_y is the section's
#:   rotary inertia for the rotation psi_y, ``int rho (z - z_n)^2 dz`` through
#:   the thickness: it does not depend on the direction of the rotation, only on
#:   the mass distribution and the neutral axis, which P1 puts "within the
#:   mid-plane of the stiffening wires" (section 2.2) and Table 1 gives one I
#:   for (P1 (40) writes I_y but "mu and density rho are unaltered"), so
#:   rho I_y = rho I_x = 1.6e-3 kg. The transverse shear S_y is carried, as
#:   S_x is, by "the softer shear moduli ... of the unstiffened elastomers"
#:   (P1 section 2.2): the cords stiffen bending, not the rubber layers'
#:   shear, and the rubber is isotropic, so S_y = S_x = 3.0e5 N/m (the 1 kHz
#:   value, as for S_x). Where S_y = inf and rho I_y = 0 (the
#:   :class:`Belt` defaults), the plate is the eliminated form.
TABLE_1 = Belt(
    bending_stiffness=_table_1_value("B_x", "Static"),
    shear_stiffness=_table_1_value("S_x", "1000 Hz"),
    tension=_table_1_value("N_x", "Static"),
    mass_per_area=_table_1_value("mu_x"),
    rotary_inertia=RUBBER_DENSITY * SECOND_MOMENT_PER_WIDTH,
    width=_table_1_value("b"),
    radius=_table_1_value("R"),
    bending_loss_factor=LOSS_FACTOR,
    shear_loss_factor=LOSS_FACTOR,
    tension_loss_factor=0.0,
    bending_stiffness_y=_table_1_value("B_y", "Static"),
    shear_stiffness_y=_table_1_value("S_x", "1000 Hz"),
    tension_y=_table_1_value("N_s", "Static"),
    rotary_inertia_y=RUBBER_DENSITY * SECOND_MOMENT_PER_WIDTH,
)


#: The tyre of P1 section 5's wave-speed measurements: "an empty treaded tyre", "freely
#: suspended". A tyre off its rim holds no pressure (P2's inflated tyre, by contrast, is
#: "mounted on a lightweight aluminum hub"), so its belt carries no pressure tension:
#: N_x = N_y = 0, otherwise TABLE_1. P1 also reads its measured 140 m/s group velocity as
#: "a 70 m/s phase speed for bending", half of it, which is the untensioned belt's relation. The
#: measurement chapter runs the virtual experiment on the inflated TABLE_1 beside it.
P1_TEST_TYRE = replace(TABLE_1, tension=0.0, tension_y=0.0)


@dataclass(frozen=True, kw_only=True)
class Sidewall:
    """The tyre sidewall of Pinnington (2002), P2, per unit length of belt.

    An inextensible pressurised membrane arc of length l_s spanning, with its
    twin on the other side, a belt of width b (P2 Figure 2), with a bending
    stiffness, and a longitudinal modulus, density and thickness for the waves
    above its ring frequency (P2 section 3).
    """

    length: float  #: l_s, length of the sidewall arc [m]
    width: float  #: b, width of the belt the two sidewalls hold [m]
    pressure: float  #: P, inflation pressure (gauge) [Pa]
    bending_stiffness: float  #: B_s, bending stiffness per width of sidewall [N m]
    modulus: float  #: E_s, longitudinal (Young's) modulus of the sidewall [N/m^2]
    density: float  #: rho_s, density of the sidewall [kg/m^3]
    thickness: float  #: t_s, thickness of the sidewall [m]
    bending_loss_factor: float = 0.0  #: eta on B_s [-]
    tension_loss_factor: float = 0.0  #: eta on the pressure-borne tension stiffness [-]

    def __post_init__(self):
        for name in ("length", "width", "bending_stiffness", "modulus", "density", "thickness"):
            _check(name, getattr(self, name))
        for name in ("pressure", "bending_loss_factor", "tension_loss_factor"):
            _check(name, getattr(self, name), low_open=False)

    def lossless(self):
        """The same sidewall with both loss factors zero."""
        return replace(self, bending_loss_factor=0.0, tension_loss_factor=0.0)

    @property
    def mass_per_area(self):
        """mu_s = rho_s t_s [kg/m^2]."""
        return self.density * self.thickness

    @property
    def modal_mass(self):
        """m_s, modal mass per unit length of belt, "approximately the mass/2" of a sidewall [kg/m]."""
        return self.mass_per_area * self.length / 2


def plate_bending_stiffness(modulus, thickness):
    r"""Bending stiffness per width of a thin plate [N m] (Poisson's ratio neglected, as for the belt's B_x of P1).

    .. math::

        B = \frac{E t^3}{12}

    The presets' sidewall bending stiffness B_s with E_s and t_s of the caption of P2 Figure 12.

    Parameters
    ----------
    modulus : float
        Young's modulus E [N/m^2], ``> 0``.
    thickness : float
        Thickness t [m], ``> 0``.

    Returns
    -------
    float
        B [N m].
    """
    if not modulus > 0:
        raise ValueError(f"modulus must be > 0 N/m^2, got {modulus!r}")
    if not thickness > 0:
        raise ValueError(f"thickness must be > 0 m, got {thickness!r}")
    return modulus * thickness**3 / 12


#: E_s = 6.7e7 N/m^2 and t_s = 7e-3 m of the caption of P2 Figure 12 (P1 gives none; the text of
#: P2 section 3 also uses E_s = 3e7 N/m^2).
_E_S, _T_S = 6.7e7, 7e-3

#: The sidewall of P1 Table 1 at 2 bar: l_s = 0.1 m, b = 0.16 m, bending loss factor 0.15,
#: rho_s = 1.6e3 kg/m^3 (the tyre rubber of Table 1), E_s and t_s of P2 Figure 12.
#:
#: * bending_stiffness: B_s = E_s t_s^3 / 12 = 1.9 N m, the thin plate of P2's own E_s and
#:   t_s, not the 17 N m (700 Hz) of P1 Table 1. P2's text says which one it computed with:
#:   "only at low pressures does the sidewall bending become significant" and "the stiffness
#:   is proportional to the pressure" (Figure 7) need the arc's bending (25) to be a small
#:   share of the pressure's (17) at 2 bar, and "roughly in accordance with the cube of
#:   b / l_s" (Figure 8) is the pressure's law (20), while bending (26) goes as the square;
#:   with 17 N m the two shares are about equal at 2 bar. At 0 bar only bending holds the
#:   belt, and P2 calls its 0-bar cut-on (about 60 Hz, Figure 23) "rather low because a
#:   pinned-pinned sidewall value was assumed": a small B_s. Its regime change (56) at
#:   1300 Hz needs B_s below 1 N m (with its E_s = 3e7), far from 17 N m. The chapters show 17 N m beside it.
#: * tension_loss_factor: 0, for the reason of TABLE_1's (the pressure's tension).
SIDEWALL_TABLE_1 = Sidewall(
    length=_table_1_value("l_s"), width=_table_1_value("b"), pressure=2 * BAR,
    bending_stiffness=plate_bending_stiffness(_E_S, _T_S), modulus=_E_S, density=RUBBER_DENSITY, thickness=_T_S,
    bending_loss_factor=_table_1_value("eta_1", "Dynamic"),
)

#: The sidewall of P2 Figures 7 and 8 (b = 0.2 m, l_s = 0.08 m, 2 bar), otherwise as SIDEWALL_TABLE_1.
SIDEWALL_FIG7 = replace(SIDEWALL_TABLE_1, length=0.08, width=0.2)
#: The sidewall of P2 Figures 14 and 15 (l_s = 0.08 m, b = 0.16 m, 2 bar), otherwise as SIDEWALL_TABLE_1.
SIDEWALL_FIG14 = replace(SIDEWALL_FIG7, width=SIDEWALL_TABLE_1.width)


def with_table_1_bending(sidewall):
    """The sidewall with P1 Table 1's B_s = 17 N m (700 Hz) in place of the presets' thin plate.

    The alternative the chapters show beside the presets' B_s = E_s t_s^3 / 12 (SIDEWALL_TABLE_1
    says why the presets take the thin plate).

    Parameters
    ----------
    sidewall : Sidewall
        Any sidewall.

    Returns
    -------
    Sidewall
        ``replace(sidewall, bending_stiffness=B_S_TABLE_1)``.
    """
    return replace(sidewall, bending_stiffness=B_S_TABLE_1)


@dataclass(frozen=True, kw_only=True)
class Experiment:
    """The set-up of P1 section 5's wave-speed measurements, as the virtual experiment takes it.

    P1 gives the analyser span (0-6.4 kHz), the transducers' distance from the pad and their
    spacing (P1 Figures 12, 14); the averages and the noise floor stand for a careful
    measurement (the paper gives neither); the seed makes the book's runs repeatable.
    """

    first: float = 0.3  #: distance of the first transducer (pair) from the pad [m]
    spacing: float = 0.15  #: spacing Delta x of the two transducers (pairs) [m]
    averages: int = 40  #: number of averaged records [-]
    noise: float = 0.01  #: noise floor, as a fraction of the signal [-]
    seed: int = 0  #: random seed of the noise
    span: float = 6400.0  #: analyser span [Hz], 0-6.4 kHz (P1 section 5)


#: P1 section 5's set-up (:class:`Experiment`): the virtual experiment's defaults.
P1_EXPERIMENT = Experiment()
