"""Post-processing (chapter 9): ``[render] post = [...]`` runs image effects on the finished frame.

The renderer hands the resolved colour texture to the image chain
(:func:`sintesis.imaging.apply_post`) and reads back once, at the end: the
frame never goes through numpy between the scene and its effects.
"""

from __future__ import annotations

from ..render.technique import POST, Technique


class PostProcessing(Technique):
    name = "post"
    stage = POST

    def active(self, scene) -> bool:
        return bool(scene.post)

    def process(self, renderer, texture, scene, time: float = 0.0):
        from ..imaging import apply_post  # the image passes load only for scenes that use them
        return apply_post(texture, scene.post, time=time)


POST_PROCESSING = PostProcessing()
