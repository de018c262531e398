"""GL objects of the image passes are released; framebuffers are read back and stored (Listing 9.4)."""

import moderngl
import numpy as np
import pytest

from sintesis import imaging
from sintesis.errors import ParameterError
from sintesis.gl.context import get_context
from sintesis.gl.target import RenderTarget
from sintesis.images import read_image

FACTORIES = ("texture", "buffer", "framebuffer", "vertex_array", "renderbuffer", "depth_texture", "sampler")


@pytest.fixture
def live_objects(monkeypatch):
    """Every GL object made through the context while the test runs, to see which are still alive."""
    made = []
    for name in FACTORIES:
        original = getattr(moderngl.Context, name)

        def factory(self, *args, _original=original, **kwargs):
            obj = _original(self, *args, **kwargs)
            made.append(obj)
            return obj
        monkeypatch.setattr(moderngl.Context, name, factory)
    return lambda: [o for o in made if not isinstance(o.mglo, moderngl.InvalidObject)]


def _everything(img):
    imaging.chain(img, ["grayscale", "convolve:edges", ("convolve", np.ones((5, 5)) / 25), "swirl", "warp", "fxaa",
                        ("scale", 0.5)])
    imaging.convolve(img, np.ones((5, 5)), normalize=True, tile=9)
    imaging.blend(img, img[::-1].copy(), 0.3)
    list(imaging.morph_frames(img, img[::-1].copy(), 3, (4, 4), pairs=[[5, 5, 8, 8]]))
    imaging.draw_lines([(1, 1, 20, 9)], (24, 16), samples=4)
    imaging.apply_post(img, ["negative"])


def test_image_passes_release_what_they_make(live_objects):
    img = np.random.default_rng(0).integers(0, 256, (23, 37, 3), dtype=np.uint8)
    _everything(img)                  # programs and the full-screen rectangle are cached on first use
    before = len(live_objects())
    _everything(img)
    assert len(live_objects()) == before


def test_apply_post_texture_is_the_callers(live_objects):
    ctx = get_context()
    src = ctx.texture((8, 4), 4, np.full((4, 8, 4), 200, np.uint8))
    imaging.apply_post(src, ["negative"]).release()  # warm up
    n = len(live_objects())
    out = imaging.apply_post(src, ["negative"])
    assert len(live_objects()) == n + 1 and out in live_objects()  # only the result texture lives on
    out.release()
    src.release()


def test_save_framebuffer_writes_what_was_drawn(tmp_path):
    # 37 pixels wide: 111 bytes a row, so row alignment 4 would skew the picture.
    tri = np.array([(0, 0), (37, 0), (0, 23)], float)
    img, _ = imaging.draw_triangles(tri, (37, 23), color=(1.0, 0.5, 0.0, 1.0), background=(0.0, 0.0, 1.0, 1.0))
    with RenderTarget(get_context(), 37, 23) as t:
        t.clear((0.0, 0.0, 1.0, 1.0))
        np.testing.assert_array_equal(imaging.read_framebuffer(t), t.read()[..., :3])
        imaging.save_framebuffer(t, tmp_path / "clear.rgb")
        raw = np.frombuffer((tmp_path / "clear.rgb").read_bytes(), np.uint8)
        assert raw.size == 37 * 23 * 3
        np.testing.assert_array_equal(raw.reshape(23, 37, 3), np.broadcast_to([0, 0, 255], (23, 37, 3)))
    assert img[0, 0, :3].tolist() == [255, 128, 0] and img[-1, -1, :3].tolist() == [0, 0, 255]
    with RenderTarget(get_context(), 37, 23) as t:
        t.clear((0.2, 0.4, 0.6, 1.0))
        imaging.save_framebuffer(t, tmp_path / "clear.png")
        np.testing.assert_array_equal(read_image(tmp_path / "clear.png"), t.read()[..., :3])
    with pytest.raises(ParameterError):
        imaging.read_framebuffer("not a framebuffer")
