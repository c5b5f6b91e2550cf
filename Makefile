# Every target that runs code first makes .venv and installs the project into it.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed

.PHONY: venv gl xvfb test test-slow demo lint format clean

venv: $(STAMP)

# Headless rendering (movies) needs Mesa's EGL, which renders on the CPU. Install it from
# Debian's packages if the library is missing (CI and a fresh machine run as root).
gl:
	@ldconfig -p | grep -q 'libEGL.so.1' && ldconfig -p | grep -q 'libEGL_mesa.so.0' || \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 >/dev/null; }

# `evs view`'s test opens MuJoCo's viewer on a virtual X display (Xvfb) and takes a screenshot
# with xwd (x11-apps). Install them if Xvfb is not on PATH, as the EGL libraries above.
xvfb:
	@command -v Xvfb >/dev/null && command -v xwd >/dev/null || \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    xvfb x11-apps >/dev/null; }

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

test: venv gl xvfb
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/pytest

test-slow: venv gl xvfb
	$(BIN)/pytest -m slow

demo: venv gl
	$(BIN)/evs reproduce

lint: venv
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: venv
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache
