"""Parameters, presets and derived quantities (docs/physics.md E4, "Rounding")."""

from __future__ import annotations

import math

import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.params import Normalized, Params, normalized_preset, preset


def test_prl2017_preset_matches_printed_parameters(pv):
    p = preset("prl2017")
    assert_allclose(math.degrees(p.theta0), pv("parameters.theta0").value, rtol=1e-15)
    assert_allclose(p.l, pv("parameters.l").value * 1e-3, rtol=1e-15)
    assert_allclose(p.m, pv("parameters.m").value * 1e-3, rtol=1e-15)
    assert_allclose(p.k, pv("parameters.k").value, rtol=1e-15)
    assert_allclose(p.k_theta, pv("parameters.k_theta").value, rtol=1e-15)
    assert_allclose(p.copper_radius, pv("parameters.copper_radius").value * 1e-3, rtol=1e-15)


def test_alpha_of_the_two_presets_E4(pv):
    alpha = pv("parameters.alpha")
    # prl2017 chooses J so that alpha = l sqrt(m/J) is the printed 1.70 (to rounding of J)
    assert_allclose(preset("prl2017").alpha, alpha.value, rtol=1e-12)
    assert_allclose(preset("prl2017").J, 22.04e-9, rtol=2e-4)  # docs/physics.md: 22.04 g mm^2
    # the printed J gives 1.876, not 1.70 ...
    printed = preset("prl2017-printed")
    assert_allclose(printed.J, pv("parameters.J").value * 1e-9, rtol=1e-15)
    assert_allclose(printed.alpha, 1.876, atol=5e-4)
    assert not math.isclose(printed.alpha, alpha.value, rel_tol=alpha.rtol)
    # ... while l cos(theta0) sqrt(m/J) with the printed J is 1.70 (to the printed 3 digits)
    assert_allclose(
        printed.l * math.cos(printed.theta0) * math.sqrt(printed.m / printed.J),
        alpha.value,
        rtol=alpha.rtol,
    )


def test_derived_K_rounds_to_printed_value(pv):
    K = pv("parameters.K")
    assert_allclose(preset().K, K.value, rtol=K.rtol)  # 0.07293 vs printed 0.073
    assert preset().K != K.value  # the normalised preset uses 0.073 exactly
    assert normalized_preset("prl2017").K == K.value


def test_scales():
    p = preset()
    assert_allclose(p.a, 10.000e-3, atol=5e-7)  # a = 2 l cos(theta0) = 10.000 mm
    assert_allclose(p.edge, p.l * math.sqrt(2), rtol=1e-15)
    assert_allclose(p.time_scale, math.sqrt(p.m / p.k), rtol=1e-15)
    assert_allclose(p.velocity_scale, p.a * math.sqrt(p.k / p.m), rtol=1e-15)
    n = p.normalized()
    assert (n.theta0, n.K, n.alpha) == (p.theta0, p.K, p.alpha)


def test_drawn_mass_is_close_to_measured_mass():
    # Only the drawing uses the densities; a 10 mm deep PDMS square with its copper insert
    # weighs within 5% of the measured m, so the assumed thickness is plausible.
    p = preset()
    assert_allclose(p.drawn_mass, p.m, rtol=0.05)


@pytest.mark.parametrize(
    ("field", "value", "match"),
    [
        ("theta0", -0.1, "theta0 = -0.1 rad"),
        ("theta0", math.radians(45.0), "allowed 0 <= theta0 < pi/4"),
        ("k", -1.0, "k = -1.0 N/m is out of range: allowed k > 0"),
        ("J", 0.0, "J = 0.0 kg m"),
        ("m", math.nan, "m = nan"),
        ("copper_radius", 4e-3, "copper_radius"),
    ],
)
def test_params_validation(field, value, match):
    with pytest.raises(ValueError, match=match):
        Params(**{field: value})


def test_normalized_validation():
    with pytest.raises(ValueError, match=r"K = -0\.1 is out of range"):
        Normalized(0.4, -0.1, 1.7)
    with pytest.raises(ValueError, match="alpha"):
        Normalized(0.4, 0.07, 0.0)
    with pytest.raises(ValueError, match="theta0"):
        Normalized(0.9, 0.07, 1.7)


def test_unknown_preset_and_field():
    with pytest.raises(ValueError, match="unknown preset 'x': allowed prl2017, prl2017-printed"):
        preset("x")
    with pytest.raises(ValueError, match="unknown parameter 'kk'"):
        preset().replace(kk=1.0)
    assert preset().replace(k=2.0).k == 2.0


def test_the_printed_inertia_needs_an_implausible_square_E7():
    """docs/physics.md, E7: with the measured m, J = 18.11 g mm^2 takes a square 26.6 mm thick
    with a 3.0 mm copper slug (0.43 g of excess mass); the geometric preset's J gives back its
    own full-depth core (an independent check of the two linear equations); J above m l^2/3
    is no square of this make."""
    from evs.mjcf_gen.params import geometric, square_of_inertia

    thickness, slug = square_of_inertia(18.11e-9)
    assert round(thickness * 1e3, 1) == 26.6 and round(slug * 1e3, 1) == 3.0
    p = preset()
    excess = (p.m * p.l**2 / 3 - 18.11e-9) / (p.l**2 / 3 - p.copper_radius**2 / 2)
    assert round(excess * 1e3, 2) == 0.43
    g = geometric()
    thickness, slug = square_of_inertia(g.J)
    assert thickness == pytest.approx(g.thickness, rel=1e-12) and slug == pytest.approx(thickness)
    with pytest.raises(ValueError, match=r"J = 2\.2\d+e-08 kg m\^2: no square of this make"):
        square_of_inertia(p.J)  # prl2017's, above m l^2/3
