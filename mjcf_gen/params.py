"""Physical parameters of the rotating-squares sample, their presets and the normalisation.

Everything is in SI units. The normalisation of Deng et al. (2017), SM after (S7), is done
here and only here:

- length scale ``a = 2 l cos(theta0)`` (the lattice spacing; ``U = u / a``, ``X = x / a``);
- time scale ``sqrt(m / k)`` (``T = t sqrt(k / m)``);
- velocity scale ``a sqrt(k / m)`` (docs/physics.md E5: the SM says ``2 l sqrt(k/m)``, but the
  printed ``c_g^max = 0.8670`` is in units of ``a sqrt(k/m)``);
- ``K = k_theta / (k l^2)`` and ``alpha = l sqrt(m / J)``.

Two kinds of parameter sets exist (docs/physics.md, "Rounding"):

- :class:`Params`, dimensional, for the engine and the lattice ODE; it derives its own
  :class:`Normalized` through :meth:`Params.normalized`;
- :class:`Normalized` ``(theta0, K, alpha)``, for the chain, continuum and dispersion models.
  The paper's normalised results use the printed ``(25 deg, 0.073, 1.70)``:
  :func:`normalized_preset`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

_THETA0_RANGE = "0 <= theta0 < pi/4 rad (0 to 45 deg; 0: the open, symmetric lattice)"


def _check_theta0(theta0: float) -> None:
    if not (0.0 <= theta0 < math.pi / 4):
        raise ValueError(
            f"theta0 = {theta0!r} rad ({math.degrees(theta0):.4g} deg) is out of range: "
            f"allowed {_THETA0_RANGE}"
        )


def _check_positive(name: str, value: float, unit: str) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} = {value!r} {unit} is out of range: allowed {name} > 0")


@dataclass(frozen=True)
class Normalized:
    """Dimensionless parameters of the chain and continuum models, (S8).

    Attributes:
        theta0: rad, rest angle of the square diagonals, 0 <= theta0 < pi/4.
        K: 1, ``k_theta / (k l^2)``, K >= 0.
        alpha: 1, ``l sqrt(m / J)``, alpha > 0.
    """

    theta0: float  # rad, p.1
    K: float  # 1, k_theta/(k l^2), p.3
    alpha: float  # 1, l sqrt(m/J), p.3 and docs/physics.md E4

    def __post_init__(self) -> None:
        _check_theta0(self.theta0)
        if not (math.isfinite(self.K) and self.K >= 0):
            raise ValueError(f"K = {self.K!r} is out of range: allowed K >= 0")
        _check_positive("alpha", self.alpha, "")


@dataclass(frozen=True)
class Params:
    """Dimensional parameters of one rigid square and its hinges (SI units).

    The defaults are the ``prl2017`` preset (docs/physics.md E4): J is chosen so that
    ``alpha = l sqrt(m/J) = 1.70``, which is what the paper's dimensional results use.
    """

    # geometry
    theta0: float = math.radians(25.0)  # rad, p.1 and Fig. 1(a)
    l: float = 5.517e-3  # m, half diagonal, SM "Estimation of k and k_theta"
    # inertia
    m: float = 2.093e-3  # kg, p.2 and SM (measured)
    J: float = 2.093e-3 * (5.517e-3 / 1.70) ** 2  # kg m^2, = m l^2/alpha^2, E4 (printed: 18.11e-9)
    # mechanics
    k: float = 19235.0  # N/m, p.2 and (S34)
    k_theta: float = 0.0427  # N m/rad, p.2 and Fig. S9
    # the make of a square: drawing, and m and J of prl2017-geometric (geometric(), E7); the
    # other presets set m and J explicitly
    copper_radius: float = 2.38e-3  # m, p.1
    thickness: float = 10.0e-3  # m, out-of-plane, assumed: makes the drawn mass ~ m (drawn_mass)
    rho_pdms: float = 1030.0  # kg/m^3, Sylgard 184 datasheet (cured PDMS)
    rho_copper: float = 8960.0  # kg/m^3, handbook value for copper

    def __post_init__(self) -> None:
        _check_theta0(self.theta0)
        for f in dataclasses.fields(self):
            if f.name != "theta0":
                _check_positive(f.name, getattr(self, f.name), _UNITS[f.name])
        if self.copper_radius >= self.edge / 2:
            raise ValueError(
                f"copper_radius = {self.copper_radius!r} m is out of range: allowed "
                f"0 < copper_radius < edge/2 = {self.edge / 2:.6g} m"
            )

    # derived quantities
    @property
    def edge(self) -> float:
        """m, edge of the square, ``l sqrt(2)`` (p.1: "approximately 8 mm")."""
        return self.l * math.sqrt(2.0)

    @property
    def K(self) -> float:
        """1, ``k_theta / (k l^2)``."""
        return self.k_theta / (self.k * self.l**2)

    @property
    def alpha(self) -> float:
        """1, ``l sqrt(m / J)`` (the SM's definition; E4)."""
        return self.l * math.sqrt(self.m / self.J)

    @property
    def a(self) -> float:
        """m, lattice spacing ``2 l cos(theta0)``."""
        return 2.0 * self.l * math.cos(self.theta0)

    @property
    def time_scale(self) -> float:
        """s, ``sqrt(m / k)``: ``t = T * time_scale``."""
        return math.sqrt(self.m / self.k)

    @property
    def velocity_scale(self) -> float:
        """m/s, ``a sqrt(k / m)`` (E5)."""
        return self.a / self.time_scale

    @property
    def drawn_mass(self) -> float:
        """kg, mass of the drawn square: PDMS square with a copper cylinder, ``thickness`` deep."""
        disc = math.pi * self.copper_radius**2
        return self.thickness * ((self.edge**2 - disc) * self.rho_pdms + disc * self.rho_copper)

    @property
    def drawn_inertia(self) -> float:
        """kg m^2, polar moment of inertia of the drawn square about its centre: the PDMS square
        (area moment ``edge^4 / 6``) less the hole, plus the copper cylinder (``pi r^4 / 2``),
        ``thickness`` deep (docs/physics.md, E7)."""
        sq = self.edge**4 / 6.0
        disc = math.pi * self.copper_radius**4 / 2.0
        return self.thickness * ((sq - disc) * self.rho_pdms + disc * self.rho_copper)

    def normalized(self) -> Normalized:
        """The dimensionless ``(theta0, K, alpha)`` derived from these parameters."""
        return Normalized(theta0=self.theta0, K=self.K, alpha=self.alpha)

    def replace(self, **changes: float) -> Params:
        """A copy with some fields changed (validated again)."""
        unknown = sorted(set(changes) - set(_UNITS))
        if unknown:
            raise ValueError(f"unknown parameter {unknown[0]!r}: allowed {', '.join(_UNITS)}")
        return dataclasses.replace(self, **changes)


_UNITS = {
    "theta0": "rad",
    "l": "m",
    "m": "kg",
    "J": "kg m^2",
    "k": "N/m",
    "k_theta": "N m/rad",
    "copper_radius": "m",
    "thickness": "m",
    "rho_pdms": "kg/m^3",
    "rho_copper": "kg/m^3",
}


def geometric(base: Params | None = None) -> Params:
    """E7: m and J that follow from the geometry. The square is PDMS with a copper cylinder of
    ``copper_radius`` through its whole thickness (the assumption: the paper gives neither the
    insert's height nor the sample's thickness), and the thickness is the one that makes the
    drawn mass the measured m = 2.093 g; J is then that body's polar moment of inertia
    (:attr:`Params.drawn_inertia`), far below both the printed 18.11 g mm^2 and the bound
    ``m l^2 / 3`` of a uniform square."""
    base = base or Params()
    thickness = base.m / (base.drawn_mass / base.thickness)  # drawn mass is linear in it
    p = base.replace(thickness=thickness)
    return p.replace(J=p.drawn_inertia)


def square_of_inertia(J: float, base: Params | None = None) -> tuple[float, float]:
    """E7: the square of the sample's make (PDMS with a copper slug of ``copper_radius`` at its
    centre) that has mass ``base.m`` and inertia ``J``: its thickness and the slug's height (m).

    With ``dm`` the slug's mass in excess of the PDMS it replaces, ``m = rho_pdms A d + dm`` and
    ``J = rho_pdms A d l^2/3 + dm R^2/2`` (A = 2 l^2 the square's area, l^2/3 its mean squared
    radius, R^2/2 the slug's), so ``dm = (m l^2/3 - J) / (l^2/3 - R^2/2)``.

    Raises:
        ValueError: ``J`` is above ``m l^2/3`` (no slug can raise it) or so low that the slug
            would need more mass than m.
    """
    p = base or Params()
    r2, l2 = p.copper_radius**2, p.l**2
    excess = (p.m * l2 / 3.0 - J) / (l2 / 3.0 - r2 / 2.0)
    if not 0.0 <= excess < p.m:
        raise ValueError(
            f"J = {J!r} kg m^2: no square of this make has it: allowed "
            f"{p.m * r2 / 2.0:.4g} < J <= m l^2/3 = {p.m * l2 / 3.0:.4g} kg m^2"
        )
    thickness = (p.m - excess) / (p.rho_pdms * p.edge**2)
    return thickness, excess / ((p.rho_copper - p.rho_pdms) * math.pi * r2)


PRESETS: dict[str, Params] = {
    "prl2017": Params(),
    "prl2017-printed": Params(J=18.11e-9),  # J as printed on p.2; then alpha = 1.876 (E4)
    "prl2017-geometric": geometric(),  # m and J of a PDMS square with its copper core (E7)
}
DEFAULT_PRESET = "prl2017"


def preset(name: str = DEFAULT_PRESET) -> Params:
    """The dimensional parameter preset ``name`` (``prl2017``, ``prl2017-printed`` or
    ``prl2017-geometric``)."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"unknown preset {name!r}: allowed {', '.join(PRESETS)}") from None


def normalized_preset(name: str = DEFAULT_PRESET) -> Normalized:
    """The normalised parameters for preset ``name``.

    ``prl2017`` gives the values the paper prints and uses for its normalised results,
    ``(theta0, K, alpha) = (25 deg, 0.073, 1.70)`` (p.3). Its dimensional preset derives
    K = 0.07293 instead (docs/physics.md, "Rounding"). ``prl2017-printed`` derives all three
    from the printed dimensional values, so alpha = 1.876 (E4).
    """
    if name == "prl2017":
        return Normalized(theta0=math.radians(25.0), K=0.073, alpha=1.70)
    return preset(name).normalized()
