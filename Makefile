# The two commands of the README: `make demo` (set up, render the demo scenes, grade the solutions and the
# stubs of every assignment, 01_mapping to 07_solid, into out/grade/; in the student package, which has
# no solutions/, the student's own work, into out/grade/ASSIGNMENT/submission/) and `make test`.
# Each installs what is missing: Debian packages (Mesa's EGL, llvmpipe, OSMesa) and a virtual environment.
# Debian's interpreter when there is one: the grader's worker drops to `nobody`, who must be able to run the
# venv's interpreter (a pyenv or conda Python under /root, mode 700, is out of its reach).
PYTHON ?= $(shell [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || echo python3)
VENV := .venv
BIN := $(VENV)/bin
# chromium: the project's tests of `texgl serve`'s page (Playwright drives it); the student package has no tests/
DEBIAN_PACKAGES := python3-venv libegl1 libgl1-mesa-dri libosmesa6 xvfb xauth bubblewrap $(if $(wildcard tests),chromium)
ASSIGNMENTS := $(notdir $(wildcard assignments/0*))

.PHONY: demo test setup system clean

demo: setup
	$(BIN)/texgl demo --out out
	@# grade exits 1 when a test fails (the stubs fail them all): only an exit code over 1 stops the demo
	@for a in $(ASSIGNMENTS); do for who in solutions assignments; do \
		[ -d $$who/$$a ] || continue; \
		d=out/grade/$$a/$$( [ $$who = solutions ] && echo solutions || { [ -d solutions ] && echo stubs || echo submission; } ); \
		mkdir -p $$d; $(BIN)/texgl grade $$a --submission $$who/$$a --hidden --artifacts $$d/images \
			--results $$d/results.json --junit $$d/junit.xml --report $$d/report.html > $$d/table.txt; \
		code=$$?; grep " / " $$d/table.txt | tail -n 1; echo "  report: $$d/report.html"; \
		[ $$code -le 1 ] || { cat $$d/table.txt; exit 1; }; \
	done; done

# The project's tests; in the student package (no tests/), the public autograder tests of every assignment
# (each one's score, a summary line, then the worst exit code: 1 while a test fails or is not implemented, which
# make reports as "Error 1" after the summary).
test: setup
	@if [ -d tests ]; then $(BIN)/pytest -q -n 3 --dist loadfile; else \
		mkdir -p out; status=0; done=0; for a in $(ASSIGNMENTS); do \
			$(BIN)/texgl grade $$a > out/grade-$$a.txt; code=$$?; \
			grep " / " out/grade-$$a.txt | tail -n 1; \
			[ $$code -ne 0 ] || done=$$((done + 1)); [ $$code -le $$status ] || status=$$code; \
		done; \
		if [ $$status -eq 0 ]; then echo "make test: every public test of every assignment passes"; \
		elif [ $$status -eq 1 ]; then echo "make test: the set-up works; $$done of $(words $(ASSIGNMENTS)) assignments pass" \
			"every public test, the others have hooks left to write or to fix (out/grade/ASSIGNMENT/report.html)," \
			"so make says Error 1 below"; \
		else echo "make test: texgl grade could not run (exit $$status): see out/grade-ASSIGNMENT.txt"; fi; \
		exit $$status; fi

setup: system $(VENV)/.installed
	@# bytecode for the code the boxes run: they read it read-only and with -B, so without it every GL worker
	@# compiles the framework's modules from source at its start (a cold 01 grading 1.60 -> 1.45 s, measured)
	@$(BIN)/python -m compileall -q framework autograder > /dev/null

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
