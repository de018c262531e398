"""Image-processing passes of chapter 9, one effect family per module.

- :mod:`.core`        textures, framebuffers, the full-screen pass
- :mod:`.chain`       ping-pong chains (fused by :mod:`.fusion`), tiles, chains on GL textures
- :mod:`.color`       brightness, negative, greyscale, blend, difference (section 9.1)
- :mod:`.convolution` m×n filters, Table 9.1 presets, the separable fast path (section 9.2)
- :mod:`.geometric`   flips, scale, swirl, mesh warp and morph (sections 9.1, 9.4)
- :mod:`.antialias`   multisampled drawing and FXAA (section 9.3)

The public, numpy-facing API is :mod:`sintesis.imaging`.
"""
