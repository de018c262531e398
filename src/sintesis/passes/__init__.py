"""Render passes: one book technique per module (chapters 7–9 and 12).

Chapter 7 (visual realism): :mod:`.transparency` (Listing 7.1, eqs 7.1–7.2),
:mod:`.oit` (weighted blended order-independent transparency),
:mod:`.reflection` (eq 7.3, Listing 7.2), :mod:`.planar_shadow` (eq 7.4),
:mod:`.shadow_map` (shadows on any receiver). Chapter 8 (advanced textures):
:mod:`.skybox` and :mod:`.environment` (Listings 8.1–8.2), :mod:`.lattice`
(Listing 8.3), :mod:`.solid_texture` (Listing 8.4), :mod:`.bump` (section
8.4), :mod:`.displacement` (section 8.5). Their scene-file keys are in
:mod:`.sections` (plain data, no GL). Image passes (chapter 9) are in
:mod:`.image`; the particle pass (section 12.3) is :mod:`.particles`.

Importing this package imports no GL; each pass module is imported by the
renderer the first time a scene uses it.
"""
