"""The papers' errors found so far, each with its evidence and the test that guards it.

The book's errata appendix renders this list; the evidence named here is
computed there (sympy, numbers from the package), and each ``test`` would fail
if the package used the printed form.
"""

from dataclasses import dataclass

from . import coupled as _coupled
from . import crossbelt as _crossbelt
from . import sidewall as _sidewall
from .belt import crossover_frequencies
from .parameters import B_S_TABLE_1, SIDEWALL_TABLE_1, TABLE_1, with_table_1_bending

__all__ = ["Erratum", "ERRATA"]

_F_TB, _F_BS = (crossover_frequencies(TABLE_1)[k] for k in ("tension-bending", "bending-shear"))
#: P2's sidewall with P1 Table 1's B_s under the P1 Table 1 belt: its own resonance, the ring frequency, and
#: the m = 6 cut-on without and with it [Hz] (P1-eq44-sidewall-sign).
_S17 = with_table_1_bending(SIDEWALL_TABLE_1)
_F_OWN, _F_RING = _sidewall.own_resonance(_S17), _sidewall.ring_frequency(_S17)
_F_ROT = _crossbelt.rotational_cut_on_frequency(TABLE_1, m=0)
_F_YROT_M2 = next(c.frequency for c in _crossbelt.cut_on_frequencies(TABLE_1, m=2) if c.kind == "y-rotation")
_F6_FREE, _F6_HELD = _crossbelt.cut_on_frequency(TABLE_1, m=6), _coupled.cut_on_frequency(TABLE_1, _S17, m=6)


@dataclass(frozen=True)
class Erratum:
    id: str
    where: str  #: paper, section, equation
    printed: str  #: what the paper prints (LaTeX)
    corrected: str  #: what the package implements (LaTeX)
    evidence: str  #: why, in words
    test: str  #: the test (module::function) that fails with the printed form


ERRATA = (
    Erratum(
        "P1-eq17-sign", "P1 section 2.1, eq. (17)",
        r"k^4(1+\Phi) + k^2(\dots) + \left(k_{bx}^4 - k_{sx}^2k_{cx}^2 - \tfrac{i\omega Z_s}{bB_x}\right) = 0",
        r"k^4(1+\Phi) + k^2(\dots) - \left(k_{bx}^4 - k_{sx}^2k_{cx}^2 - \tfrac{i\omega Z_s}{bB_x}\right) = 0",
        r"Substituting $w = We^{-ikx}$ into (16) turns $\partial^4/\partial x^4$ into $k^4$ and "
        r"$\partial^2/\partial x^2$ into $-k^2$; multiplying by $-1$ to make the $k^4$ coefficient positive flips "
        r"the constant term too. With the printed sign a tensionless Euler beam would obey $k^4 = -k_{bx}^4$ and "
        "carry no propagating wave, against the paper's own Figure 4.",
        "tests/test_derivations.py::test_printed_equation_17_has_the_constant_term_sign_wrong",
    ),
    Erratum(
        "P1-eq10-foundation", "P1 section 2.1, eqs. (9)-(10), (16)-(17)",
        r"\dots + w\left(\frac{\mu_x\omega^2}{B_x} - \frac{i\omega Z_s}{bB_x} - \dots\right) = 0",
        r"\dots + \frac{\partial^2 w}{\partial x^2}\left(\dots - \frac{\mu_x\omega^2 - K}{S_x}\right) "
        r"+ w\left(\frac{\mu_x\omega^2 - K}{B_x} - \frac{\omega^2\rho I\,(\mu_x\omega^2 - K)}{S_xB_x}\right) "
        r"= 0,\quad K = \frac{i\omega Z_s}{b} = \frac{2K_s}{b}",
        r"The foundation of (9) turns the vertical balance (3) into itself with $\mu_x\omega^2$ replaced by "
        r"$\mu_x\omega^2 - K$, so eliminating the bending rotation replaces every $\mu_x\omega^2$ of (8): three, "
        r"where (10) replaces one. The two missing terms, $(K/S_x)\,\partial^2 w/\partial x^2$ and "
        r"$K\omega^2\rho I\,w/(B_xS_x)$ (in the dispersion relation (17): $Kk^2/S_x$ and "
        r"$-K\omega^2\rho I/(B_xS_x)$), vanish for a belt rigid in shear. On the static stiffness of P2's preset "
        r"sidewall ($K/S_x$ about 100 m$^{-2}$) they move root 1 "
        "by about 6 % at 100 Hz and by less than 1 % from 1 kHz up; P1 computes no belt on a "
        "sidewall. The package implements the derived form (for a mode m > 0 its default, the exact plate strip, "
        "carries its foundation K_y in the same way) and offers the paper's as form='paper'.",
        "tests/test_derivations.py::test_paper_form_misses_the_foundation_coupling_terms",
    ),
    Erratum(
        "P1-eq18-units", "P1 section 2.2, eq. (18)",
        r"c_B = \sqrt{\omega\left(\frac{B_x}{\mu_x}\right)^{1/4}}",
        r"c_B = \sqrt{\omega}\left(\frac{B_x}{\mu_x}\right)^{1/4}",
        r"The printed form has units m$^{1/2}$ s$^{-3/4}$, not m/s. From (12), $c_B = \omega/k_{bx} = "
        r"\omega^{1/2}(B_x/\mu_x)^{1/4}$.",
        "tests/test_errata.py::test_bending_phase_speed_is_sqrt_omega_times_fourth_root",
    ),
    Erratum(
        "P1-eq2-moment", "P1 section 2.1, eq. (2)",
        r"M = -B_x\frac{\partial^2 w}{\partial x^2}",
        r"M = -B_x\frac{\partial \beta_x}{\partial x}\quad\text{(eq. (6))}",
        r"In a Timoshenko beam the moment follows the bending rotation $\beta_x$, not the total slope; "
        r"(2) is the Euler-Bernoulli special case $\alpha_x = 0$. The paper uses (6) from then on.",
        "tests/test_errata.py::test_the_moment_of_equation_2_does_not_give_equation_8",
    ),
    Erratum(
        "P1-eq35-symbol", "P1 section 3, eq. (35)",
        r"\frac{\dot w}{F} = \frac{k_{rx}}{2\omega\mu_x}",
        r"\frac{\dot w}{F} = \frac{k_{tx}}{2\omega\mu_x} = \frac{1}{2\sqrt{N_x\mu_x}}",
        "The asymptote is that of the tensioned string: the tension wavenumber $k_{tx}$ of (11).",
        "tests/test_belt.py::test_string_input_mobility_is_equation_35",
    ),
    Erratum(
        "P1-eq21-arithmetic", "P1 section 2.3, after eq. (21)",
        r"N_x = PR = 5.4\times10^4\ \mathrm{N/m}\ \ (P = 2\ \mathrm{bar},\ R = 0.3\ \mathrm{m})",
        r"N_x = PR = 2\times10^5 \times 0.3 = 6.0\times10^4\ \mathrm{N/m}",
        r"An arithmetic slip; Table 1's $5.9\times10^4$ N/m is consistent with $6.0\times10^4$. "
        r"The preset keeps Table 1.",
        "tests/test_errata.py::test_tension_from_pressure",
    ),
    Erratum(
        "P1-table1-radius", "P1 Table 1, note",
        r"\text{belt diameter } R = 0.3\ \mathrm{m}",
        r"\text{belt radius } R = 0.3\ \mathrm{m}",
        "Section 2.3 uses $R = 0.3$ m as the radius in $N_x = PR$, which reproduces Table 1's tension; a "
        "car tyre belt of 0.3 m diameter would be far too small.",
        "tests/test_errata.py::test_tension_from_pressure",
    ),
    Erratum(
        "P1-regime-boundaries-inconsistent", "P1 sections 2.3, 3 and 6 (an inconsistency, not an equation)",
        r"\text{2.3: tension} < 200\ \mathrm{Hz} < \text{bending} < 4\ \mathrm{kHz} < \text{shear};\quad "
        r"\text{3: tension} < 100\ \mathrm{Hz} < \text{bending} < 2000\ \mathrm{Hz} < \text{shear};\quad "
        r"\text{6: tension} < 100\ \mathrm{Hz},\ \text{shear} > 2\ \mathrm{kHz}",
        r"f_{tb} = \frac{N_x}{2\pi\sqrt{\mu_xB_x}} = " + f"{_F_TB:.0f}" + r"\ \mathrm{Hz}\ (k_{tx} = k_{bx}), \quad "
        r"f_{bs} = \frac{S_x}{2\pi\sqrt{\mu_xB_x}} = " + f"{_F_BS:.0f}" + r"\ \mathrm{Hz}\ (k_{bx} = k_{sx})",
        "The paper places the ends of its three regimes in three places with one parameter set: section 2.3 (from "
        "Figures 4 and 6) at 200 Hz and 4 kHz, section 3 (Figure 8) at 100 and 2000 Hz, the conclusions at 100 Hz and "
        "2 kHz; section 2.2 puts the bending-shear transition of the untensioned belt between 1 and 1.5 kHz. "
        "Sections 3 and 6 agree with each other; section 2.3 differs from them by a factor 2 at both ends, beyond "
        "any 'about'. "
        "The model's crossovers, where the characteristic "
        f"wavenumbers (11)-(13) meet, are {_F_TB:.0f} Hz and {_F_BS:.0f} Hz: the first agrees with section 2.3, the "
        "second with section 2.2 and with neither 2 kHz nor 4 kHz. The mobility asymptotes (35)-(37) cross at exactly "
        f"half the wavenumber crossovers ({_F_TB / 2:.0f} Hz and {_F_BS / 2:.0f} Hz), which may be where section 3's "
        "100 Hz comes from. The claims ledger judges the statements about waves (2.3, 6) against the wavenumber "
        "crossovers and section 3's statements about the mobility against the crossings of its asymptotes, each with "
        "the 'about' tolerance.",
        "tests/test_errata.py::test_the_papers_regime_boundaries_are_inconsistent",
    ),
    Erratum(
        "P1-eq44-sidewall-sign", "P1 section 4, eqs. (44)-(45)",
        r"\left\{B'_x k_{mx}^4 + B'_y\left(\tfrac{m\pi}{l_y}\right)^4 + T'_x k_{mx}^2 "
        r"+ T'_y\left(\tfrac{m\pi}{l_y}\right)^2 - \mu'\omega^2 - K_m\right\} w_m = 0",
        r"\left\{B'_x k_{mx}^4 + B'_y\left(\tfrac{m\pi}{b}\right)^4 + T'_x k_{mx}^2 "
        r"+ T'_y\left(\tfrac{m\pi}{b}\right)^2 - \mu'\omega^2 + K_m\right\} w_m = 0",
        "The sidewalls push back on the belt: their pressure is $-K_sw$ at the edges (P1 (45) prints $+K_s$), so "
        "moved to the left of (41) it enters with a plus sign, $K_m = 4K_s/b$ ($2K_s/b$ for $m = 0$). With the "
        "printed $-K_m$, (44) for $m = 0$ would contradict the paper's own (10), where the sidewall adds stiffness (a "
        "belt/sidewall resonance, P2), and a sidewall spring ($K_s > 0$) would lower the cut-on of every mode "
        "instead of raising it. P2's sidewall is a dynamic stiffness, not a spring: it is stiffness-like "
        rf"($\mathrm{{Re}}\,K_s > 0$) below its own resonance ({_F_OWN:.0f} Hz with P1 Table 1's "
        rf"$B_s = {B_S_TABLE_1:.0f}$ N m) and mass-like ($\mathrm{{Re}}\,K_s < 0$) above it, up to the ring "
        f"frequency ({_F_RING:.0f} Hz); straightened above that "
        "it passes through a series of resonances across its length, stiffness-like and mass-like in turn. A mode "
        "that cuts on where the sidewall "
        "is mass-like is lowered, "
        rf"with the corrected sign: $m = 6$, {_F6_FREE:.0f} Hz $\to$ {_F6_HELD:.0f} Hz. "
        "(44) also writes the width as $l_y$; it is the belt width $b$ of (42).",
        "tests/test_errata.py::test_a_stiffness_like_sidewall_raises_every_cut_on_and_a_mass_like_one_lowers_it",
    ),
    Erratum(
        "P1-eq48-prefactor", "P1 section 4, eq. (48)",
        r"\frac{F_0}{b}\,\delta(x, y) = \sum_{m=0,2,4,\dots} P_m \cos\left(\frac{m\pi y}{b}\right)",
        r"F_0\,\delta(x)\,\delta(y) = \sum_{m=0,2,4,\dots} P_m(x) \cos\left(\frac{m\pi y}{b}\right)",
        r"A point force $F_0$ is the pressure $F_0\,\delta(x)\,\delta(y)$; the extra $1/b$ gives the wrong units "
        r"(N/m$^3$). Projecting the corrected form gives (49), $P_0 = F_0/b$ and $P_m = 2F_0/b$, as printed.",
        "tests/test_crossbelt.py::test_modal_forces_by_projecting_a_smoothed_point_load",
    ),
    Erratum(
        "P1-fig4-cut-on", "P1 section 2.2, Figure 4",
        r"f_{\text{rotational cut-on}} = 1.5\ \mathrm{kHz}",
        r"f = \frac{1}{2\pi}\sqrt{\frac{S_x}{\rho I}} = 2.18\ \mathrm{kHz}\ (S_x = 3\times10^5\ \mathrm{N/m})",
        "The rotational wave cuts on where the constant term of (17) vanishes. With the paper's "
        r"parameters this is 2.18 kHz; 1.5 kHz needs $S_x = 1.4\times10^5$ N/m, below all three Table 1 values. "
        "The conclusions' 'about 2 kHz' agrees with the model. The paper's 1.5 kHz is what its "
        r"two-dimensional equation (44) gives if the term $-\rho I_yk_{sy}^2$ of $\mu'$ (39) is kept, which the "
        r"text says is omitted: with $S_y = S_x$ and $\rho I_y = \rho I_x$ it doubles $k_{sx}^2k_{cx}^2$, and the "
        r"cut-on falls to $\frac{1}{2\pi}\sqrt{S_x/(2\rho I)}$ = 1541 Hz for $m = 0$ and 1660 Hz for $m = 2$ (the "
        "'slightly higher' $m = 2$ of Figure 10). The figures seem to have been computed with that term. The exact "
        "plate strip (the package's default form for $m > 0$) keeps the rotational (x-rotation) cut-on at "
        rf"{_F_ROT / 1e3:.2f} kHz for every $m$; the $m = 2$ wave that Figure 10 draws is its y-rotation-coupled "
        rf"cut-on, at {_F_YROT_M2 / 1e3:.2f} kHz without that term, where (44) as printed puts it too.",
        "tests/test_errata.py::test_the_papers_rotational_cut_on_needs_the_dropped_term",
    ),
    Erratum(
        "P2-eq6-ratio", "P2 section 2, eqs. (6), (8)-(10), (27)",
        r"\frac{w_s}{w} = \frac{\theta}{2}\,\frac{\theta\cos\theta + \sin\theta}{\theta\cos\theta - \sin\theta} "
        r"\approx -\frac{3}{\theta} + \theta",
        r"\frac{w_s}{w} = \frac{d\hat w_s/d\theta}{d\hat w/d\theta} "
        r"= \frac{\theta\sin\theta - 1 + \cos\theta}{2(\theta\cos\theta - \sin\theta)} \approx -\frac{3}{4\theta}",
        "Differentiating the height (3) and the bulge (4) of the arc and dividing, as (5) says, gives the "
        "second form (sympy: tyrewave.derivations.sidewall_displacement_ratio); the printed (6) is about four "
        "times larger at small angles. (8), the tension (9), the dynamic force (10) and the mass term of (27) "
        "carry the printed ratio. The lumped equilibrium mass of (10) with the derived ratio is form='equilibrium' "
        "of sidewall.dynamic_mass; the package's default mass is one sidewall's kinetic energy (P2-eq27-mass). "
        "The sidewall chapter computes what each moves.",
        "tests/test_sidewall.py::test_printed_equation_6_does_not_follow_from_3_to_5",
    ),
    Erratum(
        "P2-eq27-mass", "P2 section 2, eqs. (1)-(2), (10), (27)",
        r"K_s = \dots - \omega^2 m_s\left(1 + \frac{3}{\theta_0^2}\,"
        r"\frac{6 - 5\theta_0^2 + \theta_0^4}{6 - \theta_0^2}\right) \approx \dots - \omega^2\,\frac{3m_s}{\theta_0^2}",
        r"K_s = \dots - \omega^2 m_{dyn},\quad m_{dyn} = \frac{\mu_s\int_0^{l_s}|\partial\mathbf r/\partial\theta|^2ds}"
        r"{(d\hat w/d\theta)^2} = \mu_sl_s\,\frac{4\theta^3 + 3\theta^2\sin2\theta + 9\theta\cos2\theta + 3\theta"
        r" - 6\sin2\theta}{12\theta(\theta\cos\theta - \sin\theta)^2} \approx m_s\left(\frac{3}{5\theta_0^2}"
        r" + \frac{61}{175}\right)",
        "(15) halves the static force of (10) to give one sidewall's stiffness, but (27) adds the inertia term of "
        "(10) whole, and (10) is the force of both sidewalls: it comes from the belt's equilibrium (1), held by "
        r"$2N_y\cos\theta$, with one arc's horizontal equilibrium (2). The coupled belt then counts that inertia "
        "twice ($2K_s/b$). Halving it is not enough: the lumped equilibrium (1)-(2), which keeps the arc circular "
        "under a point inertia force, is not energy-consistent (the force an arc's lateral inertia passes to the "
        r"belt, $-(m_s/2)(w_s/w)\cot\theta$, is not the virtual-work conjugate $m_s(w_s/w)^2$), and (27) also "
        "carries the misprinted ratio (6) (P2-eq6-ratio). Rayleigh's principle on the arc of fixed length $l_s$ "
        r"swinging with $\theta$, hub end fixed, belt edge moving radially (sympy: "
        "tyrewave.derivations.sidewall_dynamic_mass; checked by integrating the kinetic energy numerically) gives "
        r"one sidewall's mass, leading term $(3/10)\mu_sl_s/\theta^2 = (8/15)\mu_sl_s(3/(4\theta))^2$, the "
        "parabolic bulge's modal mass times $(w_s/w)^2$. The printed coefficient's leading term is five times that "
        r"(2.5 times halved). For the P1 Table 1 sidewall ($\theta_0 = 0.537$ rad) one sidewall's mass is 1.36 kg/m "
        "against 5.29 kg/m printed (2.65 halved) and 1.82 kg/m from (10) with the derived (6) (0.91 halved); "
        "the sidewall chapter shows the resonances each gives.",
        "tests/test_derivations.py::test_printed_mass_of_27_is_not_one_sidewalls_kinetic_energy",
    ),
    Erratum(
        "P2-eq16-derivatives", "P2 section 2.3, eq. (16)",
        r"\frac12\frac{dF}{d\theta} = -\frac{Pl_s}{2\theta}\left(\sin\theta\,\frac{\cos\theta}{\theta}\right), "
        r"\quad \frac{d\hat w}{d\theta} = \frac1\theta\left(\cos\theta - \frac{\sin\theta}{\theta}\right)",
        r"\frac12\frac{dF}{d\theta} = -\frac{Pl_s}{2\theta}\left(\sin\theta + \frac{\cos\theta}{\theta}\right), "
        r"\quad \frac{d\hat w}{d\theta} = \frac{l_s}{\theta}\left(\cos\theta - \frac{\sin\theta}{\theta}\right)",
        "A plus sign printed as a product and a missing $l_s$: the derivatives of (11) and (3). Their ratio, (17), "
        "is printed correctly.",
        "tests/test_sidewall.py::test_tension_stiffness_is_force_slope_over_height_slope",
    ),
    Erratum(
        "P2-eq26-coefficient", "P2 section 2.4, eq. (26)",
        r"K_b \approx \frac{32B_s}{\theta_0^2 l_s^3}",
        r"K_b \approx \frac{30B_s}{\theta_0^2 l_s^3}",
        r"The denominator of (25), $4\theta_0 + 2\theta_0\cos2\theta_0 - 3\sin2\theta_0$, vanishes to third order; "
        r"its series starts at $(8/15)\theta_0^5$, which gives 30. The truncations (7) applied to $\sin2\theta_0$ and "
        r"$\cos2\theta_0$ do not reach that order. The package uses (25) itself.",
        "tests/test_sidewall.py::test_arc_bending_stiffness_against_the_strain_energy_integrated_numerically",
    ),
    Erratum(
        "P2-eq50-sign", "P2 section 3.2, eqs. (48), (50)",
        r"K_Q = B_sk_1k_e\left\{\frac{ik_e(1 + \alpha)(k_1^2 + \chi_y)}{(k_e^2 + k_1^2)(1 - \alpha)} "
        r"- \frac{k_1(k_e^2 + \chi)}{k_e^2 + k_1^2}\right\}",
        r"K_Q = B_sk_1k_e\left\{\frac{ik_e(1 + \alpha)(k_1^2 + \chi_y)}{(k_e^2 + k_1^2)(1 - \alpha)} "
        r"- \frac{k_1(k_e^2 - \chi_y)}{k_e^2 + k_1^2}\right\}, \quad k_e^2 - \chi_y = k_1^2",
        r"Carrying (45)-(47) through (48)-(49) gives $k_e^2 - \chi_y$ in the second term (and "
        r"$F = -(Q + N_y\,dw/dy)$, the sign of P1 (27); (48) drops it). The corrected (50) equals the pinned strip "
        r"solved exactly with all four waves to $10^{-4}$ from $k_el_s = 3$; for the P1 Table 1 sidewall the printed "
        "one is about half the exact stiffness at 300 Hz and twice it at 1 kHz (modulus of the ratio 0.52 and 2.1). "
        "(53) is right.",
        "tests/test_sidewall.py::test_equation_50_corrected_is_the_exact_strip",
    ),
    Erratum(
        "P2-eq61-symbol", "P2 section 3.2, eqs. (61)-(63)",
        r"k'_L = -ik_e = -i(k_x^2 - k_t^2)^{1/2}, \qquad \dots\ \frac{\omega_2\mu_s}{k_e}\ \dots",
        r"k'_L = -ik_e = -i(k_x^2 - k_L^2)^{1/2}, \qquad \dots\ \frac{\omega^2\mu_s}{k_e}\ \dots",
        "The evanescent in-plane wave is that of the longitudinal wavenumber $k_L$ (P2 (59) with $k = k_L$), and "
        r"(62)'s $\omega_2$ is $\omega^2$. (62) and (63) are (57) and (58) with $k' = -ik_e$; the package evaluates "
        "(34)-(35) with the normal wavenumbers of (59) throughout.",
        "tests/test_sidewall.py::test_oblique_evanescent_rod_is_a_stiffness_not_the_printed_mass",
    ),
    Erratum(
        "P2-eq57-oblique", "P2 section 3.2, eqs. (57)-(58) with (59)-(63)",
        r"K = \frac{i\omega^2\mu_s}{k'}\,\frac{1 + \alpha}{1 - \alpha}, "
        r"\quad K_T = -\frac{i\omega^2\mu_s}{k'}\,\frac{2\alpha^{1/2}}{1 - \alpha}, \quad k' = (k^2 - k_x^2)^{1/2}",
        r"K = iTk'\,\frac{1 + \alpha}{1 - \alpha}, \quad K_T = -iTk'\,\frac{2\alpha^{1/2}}{1 - \alpha}, "
        r"\quad T = \frac{\omega^2\mu_s}{k^2} = N_y \text{ or } E_st_s, \quad \alpha = e^{-2ik'l_s}",
        r"A membrane of tension $N_y$ (or the rod $E_st_s$) carrying the belt's wave $e^{-ik_xx - ik'y}$ obeys "
        r"$N_y(k'^2 + k_x^2) = \mu_s\omega^2$, and its edge force is $N_y\,dw/dy$: the line stiffness is "
        r"$iN_yk'(1 + \alpha)/(1 - \alpha)$. The printed $i\omega^2\mu_s/k' = iN_yk_t^2/k'$ equals it only at "
        r"$k_x = 0$ (normal incidence, where (57) is right). Where the field across the sidewall is evanescent "
        r"($k_x > k$, $k' = -ik_e$) the printed form is a mass, $-\omega^2\mu_s/k_e$ ((62)'s 'mass loading'), where "
        r"the field gives a stiffness $Tk_e\coth(k_el_s)$. The pinned tensioned strip solved exactly, with "
        r"$B_s \to 0$, gives the consistent form at every $k_x$. The printed form stays as form='paper'.",
        "tests/test_sidewall.py::test_oblique_membrane_and_rod_are_the_exact_strip_without_bending",
    ),
    Erratum(
        "P2-eq55-half", "P2 section 3.2, eq. (55)",
        r"K_Q = \frac{i\omega^2\mu_s}{k_b}\left(\frac{1 + \alpha}{1 - \alpha} + i\right), "
        r"\quad K_{QT} = \frac{-i\omega^2\mu_s}{k_b}\,\frac{2\alpha^{1/2}}{1 - \alpha}",
        r"K_Q = \frac{i\omega^2\mu_s}{2k_b}\left(\frac{1 + \alpha}{1 - \alpha} + i\right), "
        r"\quad K_{QT} = \frac{-i\omega^2\mu_s}{2k_b}\,\frac{2\alpha^{1/2}}{1 - \alpha}",
        r"With bending alone, $k_1 = k_e = k_b$ and the corrected (50) and (53) carry a factor "
        r"$k_1^2/(k_e^2 + k_1^2) = 1/2$. A semi-infinite pinned beam end driven by a displacement has "
        r"$K = (iB_sk_b^3/2)(1 + i)$, not $iB_sk_b^3(1 + i)$. The exact strip agrees with the halved form to "
        r"$10^{-5}$.",
        "tests/test_sidewall.py::test_bending_limit_of_the_strip_is_half_of_equation_55",
    ),
    Erratum(
        "P2-eq43b-limits", "P2 section 3.2, eq. (43b)",
        r"k_2^2 = -\frac{\chi_y k_{by}^2}{\chi_y + k_{by}^2}",
        r"k_2^2 \approx -(\chi_y + k_{by}^2) \quad (\text{exactly } k_2^2 = -(k_1^2 + \chi_y))",
        r"The printed interpolation tends to $-k_{by}^2$ where tension dominates and to $-\chi_y$ where bending does: "
        r"the opposite of its own limits (41b), $k_2 = -i\chi_y^{1/2}$, and (42b), $k_2 = -ik_{by}$. The sum has both.",
        "tests/test_sidewall.py::test_approximate_wavenumbers_43_in_their_limits",
    ),
    Erratum(
        "P2-eq44-reflected", "P2 section 3.2, eq. (44)",
        r"w = Ae^{-ik_1y} + r\alpha Ae^{-ik_1y} + Be^{-k_ey}",
        r"w = Ae^{-ik_1y} + r\alpha Ae^{ik_1y} + Be^{-k_ey}",
        r"The wave reflected from the hub travels towards the belt edge, $e^{+ik_1y}$ under $e^{+i\omega t}$. As "
        r"printed, both travelling terms are the same wave, and with $r = -1$ their sum $A(1 - \alpha)e^{-ik_1y}$ "
        "does not vanish at the pinned hub $y = l_s$. (45), which P2 derives from (44), has the right sign.",
        "tests/test_derivations.py::test_printed_equation_44_reflected_wave_does_not_vanish_at_the_hub",
    ),
    Erratum(
        "P2-eq58-sign", "P2 section 3, eqs. (35), (58), (63)",
        r"\frac{F_T}{w} = -K_{QT}\sin^2\theta_0 + K_{NT}\cos^2\theta_0",
        r"\frac{F_T}{w} = -\left(K_{QT}\sin^2\theta_0 + K_{NT}\cos^2\theta_0\right) "
        r"\quad (K_{QT}, K_{NT} \text{ both the force put in at the hub})",
        r"The out-of-plane and in-plane paths are the same straight strip, inclined at $\theta_0$ at the belt and at "
        "the hub alike, so a radial belt displacement reaches the hub through both with one sign: statically "
        r"$(N_y/l_s)\sin^2\theta_0 + (E_st_s/l_s)\cos^2\theta_0$. The printed relative minus sign comes with (53)'s "
        "$K_{QT}$, whose (48) "
        "drops the minus sign of P1 (27); with one sign convention for both, (58) sets the paths against each "
        "other. Figure 12 plots the two terms separately, so it is unaffected.",
        "tests/test_sidewall.py::test_both_paths_push_the_hub_the_same_way_statically",
    ),
    Erratum(
        "P2-eq64-mass", "P2 section 4, eq. (64) and the text before it",
        r"f = \frac{1}{2\pi}\sqrt{\frac{2K_s}{b\mu_s}}, \quad \text{springs of stiffness } 2K_s/m",
        r"f = \frac{1}{2\pi}\sqrt{\frac{2K_s}{b\mu_x}}, \quad \text{springs of stiffness } 2K_s/b \text{ per area}",
        r"The resonance is 'the belt mass ... with the sidewall stiffness': the belt's mass per area $\mu_x$ "
        r"(16 kg/m$^2$), not the sidewall's $\mu_s$ (11.2 kg/m$^2$ here), and the Winkler foundation of two sidewalls "
        "under a belt of width $b$ is $2K_s/b$ per area (P1 (9), (46)). With a massless sidewall the $m = 0$ root "
        "passes through $k = 0$ exactly at this frequency; the sidewalls' own dynamic mass (P2-eq27-mass) lowers it "
        "further.",
        "tests/test_coupled.py::test_equation_64_is_the_cut_on_with_a_massless_sidewall",
    ),
    Erratum(
        "P2-eq66-units", "P2 section 5.2, eqs. (65)-(66)",
        r"\frac{a_4}{a_1} = \frac{K_T}{K_s - \omega^2 M}",
        r"\frac{a_4}{a_1} = \frac{2b_pK_T}{2b_pK_s - \omega^2 M}, \quad b_p \text{ the pad diameter}",
        r"$K_T$ and $K_s$ are stiffnesses per unit length (N/m$^2$) and $\omega^2M$ a stiffness (N/m): the sidewalls "
        "under the pad, $2b_pK$ of (65) (where P2 reuses $b$, the belt width, for the pad diameter), are meant. The "
        "hub mass on that two-port, driven by the pad's displacement, gives exactly this ratio; the wheel hop is "
        r"$2b_pK_s = \omega^2M$.",
        "tests/test_coupled.py::test_equation_66_is_the_two_mass_model",
    ),
    Erratum(
        "P2-sec4-kHz", "P2 section 4, after Figure 17",
        r"\text{cut-on frequencies of the } m = 2, 4, 6 \text{ bending waves between 300 Hz and 1.6 Hz}",
        r"\dots \text{ between 300 Hz and 1.6 kHz}",
        "The $m = 2, 4, 6$ cut-ons lie between a few hundred hertz and about a kilohertz (P1 Figure 10, P2 Figure 18); "
        "1.6 Hz is a dropped 'k'.",
        "tests/test_coupled.py::test_cut_on_of_higher_modes_is_a_root",
    ),
)
