"""Post-processing (chapter 9): ``[render] post = [...]`` runs image effects on the finished frame.

The renderer hands the resolved colour texture to the image chain
(:func:`sintesis.imaging.apply_post`) and reads back once, at the end: the
frame never goes through numpy between the scene and its effects. The steps
are made once per renderer and kept while the scene's ``post`` list and the
files of its shader steps stay the same (a reader's shader is read and
checked when its step is made, not every frame).
"""

from __future__ import annotations

from ..render.technique import POST, Technique


class _Steps:
    """The passes made for one ``post`` list, and what they were made from."""

    def __init__(self):
        self.key = None
        self.passes: list = []

    def release(self) -> None:
        self.key, self.passes = None, []


def _files_stamp(passes) -> tuple:
    from ..watch import stamp
    return tuple((f, stamp(f)) for p in passes for f in getattr(getattr(p, "source", None), "files", ()))


class PostProcessing(Technique):
    name = "post"
    stage = POST

    def active(self, scene) -> bool:
        return bool(scene.post)

    def create_state(self, renderer) -> _Steps:
        return _Steps()

    def process(self, renderer, texture, scene, time: float = 0.0):
        from ..imaging import apply_post, make_pass  # the image passes load only for scenes that use them
        steps = renderer.technique_state(self)
        if steps.key is None or steps.key[0] != repr(scene.post) or steps.key[1] != _files_stamp(steps.passes):
            passes = [make_pass(s) for s in scene.post]
            steps.key, steps.passes = (repr(scene.post), _files_stamp(passes)), passes
        return apply_post(texture, steps.passes, time=time)


POST_PROCESSING = PostProcessing()
