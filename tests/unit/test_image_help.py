"""``sintesis image grayscale --help`` describes the default it applies (issue 17)."""

import inspect
import re

from sintesis import imaging
from sintesis.passes.image.color import GREY_WEIGHTS


def _one_paragraph(text: str) -> str:
    return " ".join(text.split())


def test_grayscale_help_names_the_plain_average_as_the_default(run_cli):
    default = inspect.signature(imaging.grayscale).parameters["weights"].default
    assert default == "average" and GREY_WEIGHTS[default] == (1 / 3, 1 / 3, 1 / 3)  # the book's, section 9.1.3
    code, out, _ = run_cli("image", "grayscale", "--help")
    assert code == 0
    text = _one_paragraph(out)
    assert "by default r = g = b = (r + g + b) / 3" in text and "plain average" in text
    assert re.search(r"--weights \{average,rec709\} average \(default: the book's 1/3 each\)", text), text
    # A weighted mean is what rec709 gives, not the default.
    before, _, after = text.partition("weighted mean")
    assert "rec709" in before[-60:], text


def test_grayscale_in_the_list_of_effects_says_plain_average(run_cli):
    code, out, _ = run_cli("image", "--help")
    assert code == 0
    text = _one_paragraph(out)
    entry = text.split("grayscale (greyscale)", 1)[1].strip()[:80]
    assert entry.startswith("r = g = b = the plain average of r, g, b"), entry
    assert "weighted mean" not in entry
