# Both targets do the whole set-up when needed and are safe to run twice.
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: run test setup system-libs browser clean

run: setup
	$(VENV)/bin/robotstadium run

test: setup
	$(PY) -m pytest -n 2 -q

setup: system-libs browser $(STAMP)

# Headless OpenGL for MuJoCo's renderer: EGL first, OSMesa as the fallback.
# Installed only when run as root and only when the libraries are missing.
system-libs:
	@if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	  if ! ldconfig -p | grep -q 'libEGL.so.1' || ! ldconfig -p | grep -q 'libOSMesa.so' \
	     || ! ldconfig -p | grep -q 'libGL.so.1'; then \
	    echo "installing headless OpenGL libraries (EGL, OSMesa)"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libosmesa6 >/dev/null; \
	  fi; \
	fi

# Debian's Chromium and its driver, for the test that opens a replay in the web viewer, and
# Xvfb, a virtual screen for the test of MuJoCo's live viewer.
# Installed only when run as root and only when missing.
browser:
	@if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	  if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1 \
	     || ! command -v Xvfb >/dev/null 2>&1; then \
	    echo "installing Chromium, ChromeDriver and Xvfb (Debian packages chromium chromium-driver xvfb)"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      chromium chromium-driver xvfb >/dev/null; \
	  fi; \
	fi

$(STAMP): pyproject.toml
	@test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	@touch $(STAMP)

clean:
	rm -rf $(VENV) runs
