# toonflect: the two commands a new user runs are `make verify` and `make test`.
.PHONY: setup verify test pack check bench clean fresh-check
PY := .venv/bin/python
TOONFLECT := .venv/bin/toonflect

setup:
	@bash scripts/setup.sh

# Build and validate the whole pack, then render every canonical scene on every runtime and
# compare with the reference runtime and the committed goldens (report: build/report/index.html).
verify: setup
	$(TOONFLECT) build
	$(TOONFLECT) verify

test: setup
	$(PY) -m pytest -q -n auto --dist loadgroup $(PYTEST_ARGS)

check: setup
	$(TOONFLECT) build --check

bench: setup
	$(PY) bench/bench_build.py
	$(PY) bench/bench_tools.py
	$(PY) bench/bench_render.py
	@$(PY) -c 'import matplotlib' 2>/dev/null || $(PY) -m pip install -q --disable-pip-version-check matplotlib==3.11.2
	$(PY) bench/bench_reflect.py
	$(PY) bench/bench_type_v.py
	$(PY) bench/bench_skip.py
	$(PY) bench/bench_outline.py
	$(PY) bench/bench_math.py
	$(PY) bench/bench_scale.py
	$(PY) bench/bench_browser.py
	$(PY) bench/gallery_screenshot.py
	$(PY) bench/bench_threejs.py

# A new Debian 12 root (debootstrap), this repository's HEAD cloned into it, then `make setup`,
# `make verify` and `make test` there, each timed (docs/figures/fresh-check.md). Root; minutes.
fresh-check:
	@bash scripts/fresh_check.sh

clean:
	rm -rf build
