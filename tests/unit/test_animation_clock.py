"""Frame ranges and frame times."""

import pytest

from sintesis.animation.clock import FrameRange, check_fps, frame_time
from sintesis.errors import ParameterError


def test_range_is_half_open_with_step():
    assert FrameRange.parse("0:240").frames() == list(range(240))
    assert FrameRange.parse(" 10 : 20 : 3 ").frames() == [10, 13, 16, 19]
    assert len(FrameRange.parse("10:20:3")) == 4
    assert str(FrameRange.parse("2:9:2")) == "2:9:2"


def test_frame_time_is_k_over_fps():
    assert frame_time(48, 24) == 2.0
    assert FrameRange(0, 4).times(8) == [0.0, 0.125, 0.25, 0.375]


@pytest.mark.parametrize("text", ["5:2", "3:3", "-1:4", "0:4:0", "0:4:-1", "a:b", "4", "0:4:1:2", "", "1.5:3"])
def test_bad_ranges(text):
    with pytest.raises(ParameterError):
        FrameRange.parse(text)


@pytest.mark.parametrize("fps", [0, -24, float("nan"), float("inf"), "x"])
def test_bad_fps(fps):
    with pytest.raises(ParameterError, match="fps"):
        check_fps(fps)
