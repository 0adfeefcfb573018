# The two commands of the README: `make demo` (set up, render the demo scenes) and `make test`.
# Each installs what is missing: Debian packages (Mesa's EGL, llvmpipe, OSMesa) and a virtual environment.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
DEBIAN_PACKAGES := libegl1 libgl1-mesa-dri libosmesa6 xvfb xauth

.PHONY: demo test setup system clean

demo: setup
	$(BIN)/texgl demo --out out

test: setup
	$(BIN)/pytest -q

setup: system $(VENV)/.installed

# Debian packages, only those missing (needs root or sudo when something is).
system:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
		echo "installing Debian packages: $$missing"; \
		SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
		$$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	touch $@

clean:
	rm -rf $(VENV) out
