"""Closed forms of the closures that tests and validation scripts compare
against."""


def boyer_viscosity_ratio(alpha, alpha_max=0.625):
    """nu_eff/nu_f of Eq. 7 (BoyerEtAl, away from the 1e-3 clamp of the
    denominator near alpha_max)."""
    return 1 + 2.5 * alpha / (1 - alpha / alpha_max)
