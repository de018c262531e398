# Every set-up step lives here: a fresh clone needs only `make demo` and `make test`.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export SINTESIS_CACHE ?= $(CURDIR)/.cache

.PHONY: demo test bench fuzz soak clean venv system docs wheel-check book-map

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[all,test,docs]'
	touch $(STAMP)

venv: $(STAMP)

# Xvfb and xdotool for the window tests (Debian packages); best effort, tests skip with a reason without them.
system:
	@command -v Xvfb >/dev/null 2>&1 && command -v xdotool >/dev/null 2>&1 || \
	  { command -v apt-get >/dev/null 2>&1 && [ "$$(id -u)" = 0 ] && \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq xvfb xdotool >/dev/null) || \
	    echo "note: Xvfb/xdotool not installed; window tests will be skipped"; }

demo: $(STAMP)
	$(VENV)/bin/sintesis info
	$(VENV)/bin/sintesis render examples/scenes/crane.toml -o out/crane.png --size 800x600
	$(VENV)/bin/sintesis gallery -o out/gallery
	@echo "demo images written to out/ (open out/gallery/index.html)"

test: $(STAMP) system
	$(PY) -m pytest -q -n 2

# pyrender pins PyOpenGL==3.1.0; its EGL path and the viewer need a newer one, so it is put back after.
$(VENV)/.bench-installed: $(STAMP) pyproject.toml
	$(PY) -m pip install -q -e '.[all,test,bench]'
	$(PY) -m pip install -q 'PyOpenGL>=3.1.9'
	touch $@

bench: $(VENV)/.bench-installed
	$(PY) benchmarks/run.py

# The full fuzz campaign: 10,000 generated or mutated inputs per loader (the normal suite runs a fixed sample).
fuzz: $(STAMP)
	SINTESIS_FUZZ_EXAMPLES=$${SINTESIS_FUZZ_EXAMPLES:-10000} $(PY) -m pytest -q -m slow tests/fuzz

# The full leak soak: 10,000 frames and 1,000 scenes in one process (the normal suite runs a reduced one).
soak: $(STAMP)
	$(PY) -m pytest -q -m slow tests/gl/test_soak.py

# The documentation site, strict (a broken link, a missing image or an undocumented public name fails it).
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs build --strict -d site
	@echo "documentation written to site/ (open site/index.html)"

# Build the sdist and the wheel, install the wheel in a fresh venv and smoke-test it (a few minutes).
wheel-check: $(STAMP)
	$(PY) -m pytest -q -m slow tests/unit/test_wheel.py

# Regenerate docs/book_map.toml from the book, SPEC.md, FEATURES.md and the sources' citations.
book-map: $(STAMP)
	$(PY) docs/gen_book_map.py

clean:
	rm -rf $(VENV) out .cache build dist site *.egg-info src/*.egg-info
