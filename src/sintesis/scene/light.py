"""Lights (chapter 5): directional, point (positional) and spot.

A light's ``direction`` is the way its rays travel, from the light into the
scene; L in the Phong equation points from the surface to the light, so for a
directional light L = −direction. Spot: the cone test uses the angle between
−L and the spot direction S, cut-off δ and exponent (Errata). Attenuation
1/(a + b·d + c·d²) applies to point and spot lights.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Mapping

import numpy as np

from ..errors import ParameterError
from .arguments import checked_init

LIGHT_TYPES = ("directional", "point", "spot")
LIGHT_ALIASES = {"positional": "point"}  # the book's word for a point light


def _vec(v, name: str, n: int = 3) -> tuple[float, ...]:
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.size == 1 and n == 3:
        a = np.repeat(a, 3)
    if a.size != n or not np.all(np.isfinite(a)):
        raise ParameterError(f"light {name}: expected {n} finite numbers, got {v!r}")
    return tuple(float(x) for x in a)


@checked_init
@dataclass
class Light:
    """A light (chapter 5): directional, point or spot, with its ambient, diffuse and specular colours.

    Parameters
    ----------
    type : ``"directional"``, ``"point"`` or ``"spot"``.
    position : where a point or spot light is (world space).
    direction : the way a directional or spot light's rays travel, into the scene.
    La, Ld, Ls : ambient, diffuse and specular intensities (RGB).
    attenuation : (a, b, c) of 1 / (a + b·d + c·d²), for point and spot lights.
    cutoff : a spot's half-angle, in degrees; ``exponent`` its fall-off.
    expressions : expression components of position or direction, evaluated each frame
        (``{"position": [0, "5 * cos(time)", 0]}``).
    """

    type: str = "directional"
    position: tuple[float, float, float] = (0.0, 10.0, 10.0)
    direction: tuple[float, float, float] = (0.0, -1.0, -1.0)
    La: tuple[float, float, float] = (0.2, 0.2, 0.2)
    Ld: tuple[float, float, float] = (1.0, 1.0, 1.0)
    Ls: tuple[float, float, float] = (1.0, 1.0, 1.0)
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    cutoff: float = 30.0  # degrees, half-angle of the spot cone
    exponent: float = 0.0
    name: str = ""
    # Expression components of position/direction (animated lights, C12.1): {"position": [x, "5*cos(time)", z]}.
    expressions: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        self.type = LIGHT_ALIASES.get(self.type, self.type)
        if self.type not in LIGHT_TYPES:
            raise ParameterError(f"light type {self.type!r}: expected one of {', '.join(LIGHT_TYPES)}")
        self.position = _vec(self.position, "position")
        self.direction = _vec(self.direction, "direction")
        if np.linalg.norm(self.direction) == 0:
            raise ParameterError("light direction must not be the zero vector")
        self.La, self.Ld, self.Ls = (_vec(v, k) for k, v in (("La", self.La), ("Ld", self.Ld), ("Ls", self.Ls)))
        self.attenuation = _vec(self.attenuation, "attenuation")
        if any(c < 0 for c in self.attenuation) or sum(self.attenuation) == 0:
            raise ParameterError(f"light attenuation (a, b, c) must be ≥ 0 and not all zero, got {self.attenuation}")
        if not 0.0 <= self.cutoff <= 90.0:
            raise ParameterError(f"spot cut-off must be in [0, 90] degrees, got {self.cutoff}")
        if self.exponent < 0:
            raise ParameterError(f"spot exponent must be ≥ 0, got {self.exponent}")

    def at(self, env: Mapping[str, float]) -> "Light":
        """This light with its expression components evaluated in ``env`` (itself when it has none)."""
        if not self.expressions:
            return self
        from .expressions import value
        changes = {k: tuple(value(x, env) for x in v) for k, v in self.expressions.items()}
        return replace(self, expressions={}, **changes)
