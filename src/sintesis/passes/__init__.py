"""The techniques: one book technique per module (chapters 7–9 and 12), and the list the renderer runs.

Each module declares one :class:`~sintesis.render.technique.Technique` (its
scene-file section, the stage it runs at, what it adds to an object's
program, its GPU state); :data:`TECHNIQUES` lists them, and a renderer runs
this list unless it is given another (``Renderer(techniques=...)``). Their
scene-file keys are plain data in :mod:`sintesis.scene.sections`.

Chapter 7 (visual realism): :mod:`.transparency` (Listing 7.1, eqs 7.1–7.2),
:mod:`.oit` (weighted blended order-independent transparency),
:mod:`.reflection` (eq 7.3, Listing 7.2), :mod:`.planar_shadow` (eq 7.4) and
:mod:`.shadow_map` (shadows on any receiver), both under :mod:`.shadows`.
Chapter 8 (advanced textures): :mod:`.skybox` and :mod:`.environment`
(Listings 8.1–8.2), :mod:`.lattice` (Listing 8.3), :mod:`.solid_texture`
(Listing 8.4), :mod:`.bump` (section 8.4), :mod:`.displacement` (section 8.5).
Chapter 9: :mod:`.post` runs the image passes of :mod:`.image` on the frame.
Chapter 12: :mod:`.animate` (shader animation, section 12.1) and
:mod:`.particles` (section 12.3).
Teaching overlays (C13.7): :mod:`.debug` draws the ``[debug]`` section over the scene.
"""

from __future__ import annotations

from . import (animate, bump, debug, displacement, environment, lattice, oit, particles, post, reflection, shadows,
               skybox, solid_texture, transparency)

#: The built-in techniques, in the order they run within each stage.
TECHNIQUES = (
    skybox.SKYBOX,                  # background: the environment behind everything (8.1)
    shadows.SHADOWS,                # before the opaque objects: the light's view, or projected shadows (7.3)
    reflection.MIRRORS,             # ... then the mirrored scene inside each mirror (7.2)
    transparency.SORTED,            # transparent objects: sorted back to front (Listing 7.1)
    oit.WEIGHTED,                   # ... or weighted blended, in any order
    particles.PARTICLES,            # after the transparent objects (12.3)
    debug.DEBUG,                    # ... then the teaching overlays of [debug], over everything (C13.7)
    post.POST_PROCESSING,           # on the finished frame (chapter 9)
    lattice.LATTICE,                # material features (chapter 8, section 12.1)
    solid_texture.SOLID_TEXTURE,
    bump.BUMP,
    displacement.DISPLACEMENT,
    environment.ENVIRONMENT,
    animate.ANIMATE,
)

__all__ = ["TECHNIQUES"]
