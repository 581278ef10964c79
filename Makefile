# clothwild: the two Quick start commands are `make demo` and `make test`.
PYTHON ?= python3.11
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.clothwild-installed

.PHONY: install demo test lint bench fuzz clean chromium viewer

$(PY):
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "need $(PYTHON) (Python 3.11)"; exit 1; }
	$(PYTHON) -m venv $(VENV)

# torch is pinned to 2.13.0 (the CPU wheel); installing it first keeps pip from
# resolving a CUDA build for anny's unpinned torch requirement.
$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet "torch==2.13.0"
	$(PY) -m pip install --quiet -e ".[dev]"
	@# build Anny's model cache once per machine (~80 s the first time, then ~1 s)
	$(PY) -c "from clothwild.body.anny import AnnyBody; AnnyBody()" >/dev/null 2>&1
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) -m clothwild demo -o out/demo

# Debian's chromium runs the viewer test headless; installed here when apt-get can (the
# test is skipped, with its reason, where it cannot)
chromium:
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 \
	  && apt-get install -y -q chromium >/dev/null 2>&1; } \
	  || echo "note: chromium not installed; the viewer test will be skipped"

test: $(STAMP) chromium
	$(PY) -m pytest -q

lint: $(STAMP)
	$(VENV)/bin/ruff check clothwild tests

bench: $(STAMP)
	$(PY) -m clothwild -v bench decode

fuzz: $(STAMP)
	$(PY) -m clothwild.bench.fuzz_image --inputs 10000

# rebuild clothwild/assets/viewer/viewer.js from viewer/main.js and three.js (npm)
viewer:
	viewer/build.sh

clean:
	rm -rf out .pytest_cache .ruff_cache
