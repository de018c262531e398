"""Texture units the chapter 7–8 techniques bind to (chapter 6's textures use 0–3, animation 14–15)."""

SOLID_UNIT = 8
BUMP_UNIT = 9
DISPLACEMENT_UNIT = 10
ENVIRONMENT_UNIT = 11
SHADOW_UNIT = 12
