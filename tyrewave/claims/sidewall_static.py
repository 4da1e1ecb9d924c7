"""Claims of the chapter "sidewall_static" (P2 section 2): the sidewall's geometry and static stiffness."""

from dataclasses import replace
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from .. import sidewall as _sidewall
from ..analysis import geometric_mean
from ..parameters import B_S_TABLE_1, BAR, SIDEWALL_FIG7, SIDEWALL_TABLE_1
from ._ledger import ABOUT, ARITHMETIC, Kind, claim, explanation, fact, model_value
from ._shared import static_stiffness, with_table_1_bending, theta0


def _exponent(make, values):
    """d ln K / d ln x at the middle of two values of a Sidewall parameter (a centred log difference)."""
    k = [static_stiffness(make(v)) for v in values]
    return float(np.log(k[1] / k[0]) / np.log(values[1] / values[0]))


#: The sidewalls of the papers' figures: P1 Table 1, and l_s = 0.08 m with b = 0.1, 0.15, 0.2 m (P2 Figures 7, 8, 15).
_PAPER_SIDEWALLS = (SIDEWALL_TABLE_1,) + tuple(replace(SIDEWALL_FIG7, width=b) for b in (0.1, 0.15, 0.2))


@lru_cache(maxsize=None)
def _eq25_series_coefficient():
    """The leading coefficient c of (25)'s small-angle series, K_b ~ c B_s / (theta_0^2 l_s^3), by sympy (P2 (26))."""
    from .. import derivations  # sympy, only when a note quotes it

    r, s = derivations.sidewall_arc_bending(), derivations.sidewall_symbols()
    return float(r["series"] * s["theta"] ** 2 * s["ls"] ** 3 / s["Bs"])


def _eq25_over_series():
    """(25) over its series' leading term at theta_0, P1 Table 1 sidewall [-]."""
    t = theta0()
    series = _sidewall.arc_bending_stiffness_small_angle(t, SIDEWALL_TABLE_1, coefficient=_eq25_series_coefficient())
    return float(_sidewall.arc_bending_stiffness(t, SIDEWALL_TABLE_1).real / series.real)


@claim(
    "P2-2-eq8-error-45", "P2 section 2, eq. (8)",
    "The small-angle ratio (8) has a 6 % error around typical equilibrium angles of 45 degrees.",
    0.06, "-", Kind.ABOUT, ABOUT,
    how="|(8) / (6) - 1| at {theta:.0f degrees}, both as printed",
    note="Between the paper's own two forms. Against the ratio that follows from (3)-(5), (8) is wrong by a "
         "factor of {eq8_factor_45:.2g} at 45 degrees (see the errata, P2-eq6-ratio).",
)
def eq8_error_45(theta=np.pi / 4):
    return float(abs(_sidewall.displacement_ratio_small_angle(theta) / _sidewall.displacement_ratio_printed(theta) - 1))


@claim(
    "P2-2-eq8-error-90", "P2 section 2, eq. (8)",
    "At the limit of pi/2 the error of (8) is a maximum of 50 %.",
    0.50, "-", Kind.ABOUT, ABOUT,
    how="|(8) / (6) - 1| at {theta:.0f degrees}, both as printed",
)
def eq8_error_90(theta=np.pi / 2):
    return float(abs(_sidewall.displacement_ratio_small_angle(theta) / _sidewall.displacement_ratio_printed(theta) - 1))


@claim(
    "P2-2-eq20-aspect", "P2 section 2.3, eq. (20)",
    "At the unloaded equilibrium the stiffness is approximately K_T = (3P/2)(b/l_s)^3.",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="(20) / (17) at theta_0, P1 Table 1 sidewall (l_s/b = {ls_b_table:.3g})",
    note="(20) takes theta_0 = l_s/b and the leading term of (18); at l_s/b = {ls_b_table:.3g}, theta_0 = "
         "{theta_table:.0f} degrees is not small and (20) is {eq20_low:.0%} low. It is the small-angle limit (the "
         "tests check it for l_s/b <= 0.2).",
    cause="approximation",
)
def eq20_aspect():
    return float(_sidewall.tension_stiffness_aspect(SIDEWALL_TABLE_1)
                 / _sidewall.tension_stiffness(_sidewall.equilibrium_angle(SIDEWALL_TABLE_1),
                                               SIDEWALL_TABLE_1).real)


@claim(
    "P2-2-eq21-minimum", "P2 section 2.3, eq. (21)",
    "The stiffness takes its minimum P pi / 4 at theta = pi/2.",
    float(SIDEWALL_TABLE_1.pressure * np.pi / 4), "N/m^2", Kind.ABOUT, ARITHMETIC,
    how="smallest K_T of (17) over (0, pi/2], {sidewall.pressure:.0f bar}",
)
def eq21_minimum(sidewall=SIDEWALL_TABLE_1):
    return float(np.min(_sidewall.tension_stiffness(np.linspace(0.05, np.pi / 2, 500), sidewall).real))


@claim(
    "P2-2-tension-table-1", "P2 (2), (56) against P1 Table 1",
    "The sidewall tension N_y = P l_s / (2 theta_0) (P1 Table 1 gives N_s = 2.0e4 N/m, static).",
    2.0e4, "N/m", Kind.ABOUT, ABOUT,
    how="P l_s / (2 theta_0) at {sidewall.pressure:.0f bar}, l_s = {sidewall.length:g} m, b = {sidewall.width:g} m",
)
def tension_table_1(sidewall=SIDEWALL_TABLE_1):
    return float(_sidewall.sidewall_tension(_sidewall.equilibrium_angle(sidewall), sidewall))


@claim(
    "P2-2-ring-400", "P2 section 2.4, eq. (28)",
    "With the parameters of P1 Table 1 the ring frequency is around 400 Hz.",
    400.0, "Hz", Kind.ABOUT, ABOUT,
    how="(28) with E_s = {sidewall.modulus:.2g} N/m^2 (P2 Figure 12), rho_s = {sidewall.density:.2g} kg/m^3",
)
def ring_400(sidewall=SIDEWALL_TABLE_1):
    return float(_sidewall.ring_frequency(sidewall))


@claim(
    "P2-1-ring-500", "P2 section 1",
    "The sidewall model is not accurate between about 200 Hz and the ring frequency of the sidewall around 500 Hz.",
    500.0, "Hz", Kind.ABOUT, ABOUT,
    how="(28), as above",
    note="The paper gives the ring frequency as about 300 Hz, 400 Hz and 500 Hz in different places; its E_s is "
         "not given with Table 1. With E_s = 6.7e7 N/m^2 it is {ring_frequency:.0f} Hz; 500 Hz needs E_s = "
         "{Es_for_500:.2g} N/m^2.",
    cause="inconsistent",
)
def ring_500():
    return float(_sidewall.ring_frequency(SIDEWALL_TABLE_1))


@claim(
    "P2-2-bending-low-pressure", "P2 section 2.4, Figure 7",
    "Only at low pressures does the sidewall bending become significant (at 2 bar its share is small).",
    0.2, "-", Kind.AT_MOST, 0.0,
    how="K_b / (K_b + K_T) at {sidewall.pressure:.0f bar}, l_s = {sidewall.length:g} m, b = {sidewall.width:g} m; "
        "'small' taken as at most 20 %",
    note="[[thin-plate]]",
)
def bending_low_pressure(sidewall=SIDEWALL_FIG7):
    return float(_sidewall.arc_bending_stiffness(_sidewall.equilibrium_angle(sidewall), sidewall).real
                 / static_stiffness(sidewall))


@claim(
    "P2-2-proportional-pressure", "P2 section 2.4, Figure 7",
    "The stiffness is proportional to the pressure.",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="d ln K_s(0) / d ln P at {sidewall.pressure:.0f bar}, l_s = {sidewall.length:g} m, b = {sidewall.width:g} m",
    note="The exponent is the pressure's share of the stiffness, K_T / (K_b + K_T) = 1 - {share_fig7:.3f}: the "
         "arc's bending K_b does not grow with P [[thin-plate]].",
)
def proportional_pressure(sidewall=SIDEWALL_FIG7):
    return _exponent(lambda p: replace(sidewall, pressure=p), (1.9 * BAR, 2.1 * BAR))


@claim(
    "P2-2-cube-aspect", "P2 section 2.4, Figure 8",
    "The stiffness increases roughly in accordance with the cube of b/l_s.",
    3.0, "-", Kind.ABOUT, ABOUT,
    how="d ln K_s(0) / d ln b at b = 0.15 m, l_s = {sidewall.length:g} m, {sidewall.pressure:.0f bar}",
    note="Even the pressure's share alone rises only as (b/l_s)^{cube_pressure:.1f} here: the cube law (20) is "
         "the small-angle limit, and theta_0 = {theta_fig8:.0f} degrees at b = 0.15 m. P1 Table 1's B_s = "
         "{Bs_table:.0f} N m lowers the exponent further, to {cube_table:.1f}.",
    cause="approximation",
)
def cube_aspect(sidewall=SIDEWALL_FIG7):
    return _exponent(lambda b: replace(sidewall, width=b), (0.14, 0.16))


@claim(
    "P2-2-typical-angle-45", "P2 section 2, after eq. (8)",
    "Typical equilibrium angles are around 45 degrees.",
    45.0, "deg", Kind.ABOUT, ABOUT,
    how="geometric mean of theta_0 of (12) over the papers' sidewalls: P1 Table 1 (l_s/b = 0.1/0.16) and P2 "
        "Figures 7, 8 and 15 (l_s = 0.08 m; b = 0.1, 0.15, 0.2 m)",
    note="The papers' own geometries give theta_0 = {theta_table:.1f} degrees (P1 Table 1) and {theta_b10:.1f}, "
         "{theta_fig8:.1f} and {theta_b20:.1f} degrees (l_s = 0.08 m with b = 0.1, 0.15, 0.2 m): {theta_b20:.0f} "
         "to {theta_b10:.0f} degrees. 45 degrees needs l_s / b = {ls_b_45:.3g}, a sidewall longer than the belt "
         "is wide. The 6 % error of (8) 'around 45 degrees' (P2-2-eq8-error-45) is then quoted at an angle none "
         "of the papers' tyres has.",
    cause="inconsistent",
)
def typical_angle_45():
    return geometric_mean([np.degrees(_sidewall.equilibrium_angle(s)) for s in _PAPER_SIDEWALLS])


@claim(
    "P2-2-eq14-volume-maximum", "P2 section 2.2, eqs. (12)-(14)",
    "dV/d theta of (14) vanishes where theta / cos theta = l_s / b: the cavity volume (13) is largest at the "
    "equilibrium angle theta_0.",
    float(np.degrees(_sidewall.equilibrium_angle(SIDEWALL_TABLE_1))), "deg", Kind.ABOUT, ARITHMETIC,
    how="the angle of the largest cavity_volume (13) over (0, pi/2), found numerically, P1 Table 1 sidewall; the "
        "paper value is theta_0 of (12)",
)
def eq14_volume_maximum():
    return float(np.degrees(minimize_scalar(lambda t: -_sidewall.cavity_volume(t, SIDEWALL_TABLE_1),
                                            bounds=(1e-3, np.pi / 2), method="bounded",
                                            options={"xatol": 1e-10}).x))


@claim(
    "P2-2-eq26-small-angle", "P2 section 2.4, eqs. (25)-(26)",
    "Making use of the small-angle approximation, (25) becomes K_b = 32 B_s / (theta_0^2 l_s^3), (26).",
    1.0, "-", Kind.ABOUT, ABOUT,
    how="(26) as printed over (25) at theta_0 = {theta_table:.1f} degrees, P1 Table 1 sidewall",
    note="The series of (25) starts with {eq25_series_coefficient:.0f}, not 32 (see the errata, "
         "P2-eq26-coefficient); at {theta_table:.0f} degrees the higher terms raise (25) by {eq25_rise:.0%} above "
         "the series' leading term, so the printed 32 happens to lie within {eq26_printed_off:.0%} of it and the "
         "leading term {eq26_series_below:.0%} below.",
)
def eq26_small_angle():
    return float(_sidewall.arc_bending_stiffness_small_angle(_sidewall.equilibrium_angle(SIDEWALL_TABLE_1),
                                                             SIDEWALL_TABLE_1).real
                 / _sidewall.arc_bending_stiffness(_sidewall.equilibrium_angle(SIDEWALL_TABLE_1),
                                                   SIDEWALL_TABLE_1).real)


# -- the facts the notes quote (FACTS) -----------------------------------------------------------------

@fact
def _Bs():
    return SIDEWALL_TABLE_1.bending_stiffness


@fact
def _Bs_table():
    return B_S_TABLE_1


@fact
def _share_table():
    return float(_sidewall.arc_bending_stiffness(theta0(SIDEWALL_FIG7), with_table_1_bending(SIDEWALL_FIG7)).real
                 / static_stiffness(with_table_1_bending(SIDEWALL_FIG7)))


@fact
def _pressure_exponent_table():
    return _exponent(lambda p: replace(with_table_1_bending(SIDEWALL_FIG7), pressure=p), (1.9 * BAR, 2.1 * BAR))


@fact
def _cube_pressure():
    narrow, wide = replace(SIDEWALL_FIG7, width=0.14), replace(SIDEWALL_FIG7, width=0.16)
    return float(np.log(_sidewall.tension_stiffness(theta0(wide), wide).real
                        / _sidewall.tension_stiffness(theta0(narrow), narrow).real) / np.log(0.16 / 0.14))


@fact
def _cube_table():
    return _exponent(lambda b: replace(with_table_1_bending(SIDEWALL_FIG7), width=b), (0.14, 0.16))


@fact
def _theta_fig8():
    return float(np.degrees(theta0(replace(SIDEWALL_FIG7, width=0.15))))


@fact
def _ring_frequency():
    return float(_sidewall.ring_frequency(SIDEWALL_TABLE_1))


@fact
def _eq8_factor_45():
    theta = eq8_error_45.inputs["theta"]
    return float(_sidewall.displacement_ratio_small_angle(theta) / _sidewall.displacement_ratio(theta))


@fact
def _ls_b_table():
    return SIDEWALL_TABLE_1.length / SIDEWALL_TABLE_1.width


@fact
def _theta_table():
    return float(np.degrees(theta0()))


@fact
def _theta_b10():
    return float(np.degrees(theta0(replace(SIDEWALL_FIG7, width=0.1))))


@fact
def _theta_b20():
    return float(np.degrees(theta0(replace(SIDEWALL_FIG7, width=0.2))))


@fact
def _ls_b_45():
    return brentq(lambda r: theta0(replace(SIDEWALL_TABLE_1, width=SIDEWALL_TABLE_1.length / r))
                  - np.pi / 4, 0.1, 10.0, xtol=1e-12)


@fact
def _eq20_low():
    return 1 - model_value(eq20_aspect)


@fact
def _Es_for_500():
    return brentq(lambda e: float(_sidewall.ring_frequency(replace(SIDEWALL_TABLE_1, modulus=e)))
                  - 500.0, 1e6, 1e10, xtol=1e3)


@fact
def _share_fig7():
    return model_value(bending_low_pressure)


fact(_eq25_series_coefficient, name="eq25_series_coefficient")


@fact
def _eq25_rise():
    return _eq25_over_series() - 1


@fact
def _eq26_printed_off():
    return abs(model_value(eq26_small_angle) - 1)


@fact
def _eq26_series_below():
    return 1 - 1 / _eq25_over_series()


# -- the explanation the chapter's notes share (EXPLANATIONS) ---------------------------------------------

explanation(
    "thin-plate", "the preset's thin-plate sidewall",
    "The preset takes B_s = E_s t_s^3 / 12 = {Bs:.2g} N m, the thin plate of P2's own E_s and t_s (Figure 12; "
    "parameters.SIDEWALL_TABLE_1 says why). With P1 Table 1's {Bs_table:.0f} N m the arc's bending would be "
    "{share_table:.0%} of the static stiffness at 2 bar, and the stiffness would rise with the pressure only as "
    "P^{pressure_exponent_table:.2f}.",
)
