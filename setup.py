"""Packaging hook: the example scenes and textures go into the wheel as ``sintesis/examples/``.

Everything else is declared in pyproject.toml. The examples stay at the top of
the repository (``examples/``), where the tests, the docs and people browsing
the source use them; in an installed package, ``sintesis.gallery.examples_dir()``
finds this copy, so ``sintesis gallery`` works without a checkout.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

SHIPPED = ("scenes", "textures", "images", "notebooks")  # what gallery entries load and `sintesis examples` copies


class build_py_with_examples(build_py):
    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install reads examples/ in place
        root = Path("examples")
        for sub in SHIPPED:
            for f in sorted((root / sub).rglob("*")):
                if f.is_file() and "__pycache__" not in f.parts:
                    dst = Path(self.build_lib, "sintesis", "examples", f.relative_to(root))
                    self.mkpath(str(dst.parent))
                    self.copy_file(str(f), str(dst))


setup(cmdclass={"build_py": build_py_with_examples})
