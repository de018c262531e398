"""Chapter 7: visual realism — transparency, planar reflections, projective shadows, shadow maps, OIT."""

from __future__ import annotations

import numpy as np

from . import entry, render_file
from .compose import tile


@entry("figure-7.1", "Transparent cylinder, alpha = 0.1, 0.4, 0.7 (figure 7.1)", spec=("C7.1",), chapter=7,
       source="Figure 7.1, Listing 7.1, eq 7.1")
def figure_7_1() -> np.ndarray:
    imgs = [render_file("ch7_transparency.toml", sets=(f"objects.2.alpha={a}",)) for a in (0.1, 0.4, 0.7)]
    return tile(imgs, ["α = 0.1", "α = 0.4", "α = 0.7"])


@entry("blend-alpha-additive", "Overlapping transparent discs: alpha (eq 7.1) vs additive (eq 7.2) blending",
       spec=("C7.1",), chapter=7, source="Eqs 7.1, 7.2")
def blend_modes() -> np.ndarray:
    alpha = render_file("ch7_blending.toml")
    additive = render_file("ch7_blending.toml", sets=tuple(f"objects.{i}.blend=additive" for i in range(3)))
    return tile([alpha, additive], ["alpha (eq 7.1)", "additive (eq 7.2)"])


@entry("figure-7.2-7.3", "A floor mirror: reflection without and with the stencil (figures 7.2, 7.3)",
       spec=("C7.2",), chapter=7, source="Figures 7.2, 7.3, eq 7.3, Listing 7.2")
def figure_7_2_7_3() -> np.ndarray:
    without = render_file("ch7_mirror.toml", sets=("mirrors.0.stencil=false",))
    with_ = render_file("ch7_mirror.toml")
    perfect = render_file("ch7_mirror.toml", sets=("mirrors.0.alpha=0",))
    return tile([without, with_, perfect], ["no stencil", "stencil, α = 0.35", "stencil, perfect mirror"])


@entry("figure-7.4", "Projective shadows: opaque, translucent, and without stencil or polygon offset (figure 7.4)",
       spec=("C7.3",), chapter=7, source="Figure 7.4, eq 7.4")
def figure_7_4() -> np.ndarray:
    opaque = render_file("ch7_shadows.toml", sets=("shadows.alpha=1",))
    translucent = render_file("ch7_shadows.toml")
    no_stencil = render_file("ch7_shadows.toml", sets=("shadows.stencil=false",))
    no_offset = render_file("ch7_shadows.toml", sets=("shadows.polygon_offset=false",))
    return tile([opaque, translucent, no_stencil, no_offset],
                ["opaque", "translucent α = 0.45", "no stencil: twice", "no offset: stitching"], cols=4)


@entry("shadows-planar-vs-map", "A curved receiver: projective shadow (eq 7.4) vs shadow map with PCF",
       spec=("C7.3",), chapter=7, source="Section 7.3 (beyond: shadow mapping)")
def shadows_curved() -> np.ndarray:
    planar = render_file("ch7_shadow_map.toml", sets=('shadows.method="planar"',))
    mapped = render_file("ch7_shadow_map.toml")
    return tile([planar, mapped], ["planar: tangent plane", "shadow map, PCF 3×3"])


@entry("oit-sorted-weighted", "Interpenetrating transparent objects: sorted (Listing 7.1) vs weighted blended OIT",
       spec=("C7.1",), chapter=7, source="Section 7.1 (beyond: McGuire & Bavoil 2013)")
def oit() -> np.ndarray:
    sorted_ = render_file("ch7_oit.toml", sets=('render.transparency="sorted"',))
    weighted = render_file("ch7_oit.toml")
    return tile([sorted_, weighted], ["sorted by object", "weighted blended OIT"])
