# apfplan — the two commands of the README do all of their own set-up:
#   make demo   pictures of traditional vs paper on the bundled scenes, written to out/
#   make test   Rust core tests, a wasm32 build check, the Python test suite and the
#               browser playground's tests (headless Chromium; chromium installed with apt)
# Both create .venv and build the Rust extension into it on first use.

PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.apfplan-installed
SOURCES := $(shell find crates python -name '*.rs' -o -name '*.py' -o -name '*.pyi' -o -name '*.yaml' -o -name 'Cargo.toml' 2>/dev/null) pyproject.toml Cargo.toml

.PHONY: demo test test-rust test-python test-browser lint-rust lint-python fuzz fuzz-smoke wasm-check wasm wasm-opt playground chromium bench install wheel clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip

# Build the extension in release mode into the venv, with the test extras.
$(STAMP): $(PY) $(SOURCES)
	$(PY) -m pip install -q "maturin>=1.9,<2"
	$(VENV)/bin/maturin develop --release -q -E test
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/apfplan demo -o out

test: lint-rust test-rust fuzz-smoke lint-python test-browser test-python
# (test-browser has run tests/test_playground.py already: the Python suite skips it here)
test: PYTEST_ARGS = --ignore=tests/test_playground.py

# Gates: formatting and clippy with warnings as errors over every target of both crates.
lint-rust: $(PY)
	@rustup component list --installed 2>/dev/null | grep -q '^clippy' || rustup component add clippy rustfmt
	cargo fmt --all --check
	PYO3_PYTHON=$(abspath $(PY)) cargo clippy --workspace --all-targets -- -D warnings

test-rust:
	# The fuzz harness runs once, optimised, in fuzz-smoke.
	cargo test -p apfplan -p apfplan-wasm -- --skip fuzz_

# The fuzz harness (crates/apfplan/tests/fuzz.rs, stable Rust): scenario text and map files,
# both targets side by side for FUZZ_SECONDS each, optimized. `make fuzz` is the long run
# (failing inputs are kept in target/fuzz-findings/; replay one with
# FUZZ_REPLAY=path cargo test --release -p apfplan --test fuzz); `fuzz-smoke`, part of
# `make test`, runs 25 seconds.
FUZZ_SECONDS ?= 600
FUZZ_SEED ?= 1

fuzz:
	FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_SEED=$(FUZZ_SEED) cargo test --release -p apfplan --test fuzz -- --nocapture

fuzz-smoke:
	FUZZ_SECONDS=25 cargo test --release -q -p apfplan --test fuzz -- --nocapture

# The core must stay buildable for the browser; skipped (with a note) where the target
# cannot be installed.
wasm-check:
	@if rustup target list --installed 2>/dev/null | grep -q wasm32-unknown-unknown || timeout 120 rustup target add wasm32-unknown-unknown >/dev/null 2>&1; then \
		cargo build -q -p apfplan --target wasm32-unknown-unknown && echo "wasm32-unknown-unknown: core builds"; \
	else echo "wasm32-unknown-unknown: target not installable here, check skipped"; fi

test-python: $(STAMP)
	$(PY) -m pytest $(PYTEST_ARGS)

# The browser playground (web/): the core built for wasm32 (crates/apfplan-wasm, profile
# `wasm`: opt-level z, fat LTO), optimised by binaryen's wasm-opt (-O2: 13 % smaller, speed kept;
# copied as built where binaryen cannot be installed) into web/ (git-ignored); the bundled scenes are
# embedded in it (include_str!), and the bundled map files copied to web/maps/ (git-ignored) for
# the scenes on a map. Cargo does nothing when nothing changed.
WASM_BIN := target/wasm32-unknown-unknown/wasm/apfplan_wasm.wasm
# The features rustc enables for wasm32-unknown-unknown (wasm-opt reads none from a stripped module).
WASM_FEATURES := --enable-bulk-memory --enable-sign-ext --enable-nontrapping-float-to-int --enable-mutable-globals --enable-reference-types --enable-multivalue
wasm: wasm-opt
	@rustup target list --installed 2>/dev/null | grep -q wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
	cargo build -q -p apfplan-wasm --target wasm32-unknown-unknown --profile wasm
	@if command -v wasm-opt >/dev/null 2>&1; then \
		wasm-opt -O2 $(WASM_FEATURES) $(WASM_BIN) -o web/apfplan.wasm.part && mv web/apfplan.wasm.part web/apfplan.wasm; \
	else cp $(WASM_BIN) web/apfplan.wasm.part && mv web/apfplan.wasm.part web/apfplan.wasm; fi
	@# the bundled map files (not the scenes, which are embedded), fetched by the page: web/maps/
	@mkdir -p web/maps && for f in python/apfplan/scenarios/maps/*; do case "$$f" in *-map.yaml|*.py|*.scen) ;; *) cp -p "$$f" web/maps/ ;; esac; done
	@echo "web/apfplan.wasm: $$(wc -c < web/apfplan.wasm) bytes ($$(gzip -9 -c web/apfplan.wasm | wc -c) gzipped; cargo's build $$(wc -c < $(WASM_BIN)) bytes)"

# Debian's binaryen for wasm-opt.
wasm-opt:
	@command -v wasm-opt >/dev/null 2>&1 || \
		{ echo "installing binaryen (apt)"; (apt-get update -qq && apt-get install -y -qq binaryen) >/dev/null 2>&1 || \
		  sudo -n sh -c 'apt-get update -qq && apt-get install -y -qq binaryen' >/dev/null 2>&1 || \
		  echo "binaryen could not be installed: web/apfplan.wasm is cargo's build, not optimised"; }

# Serve the playground on http://127.0.0.1:8000/ (PORT=...).
PORT ?= 8000
playground: $(STAMP) wasm
	$(PY) -c 'from apfplan.playground import serve; serve($(PORT))'

# Debian's chromium for the browser tests (Playwright's own download is not used).
chromium:
	@command -v chromium >/dev/null 2>&1 || [ -x /usr/bin/chromium ] || \
		{ echo "installing chromium (apt)"; (apt-get update -qq && apt-get install -y -qq chromium) >/dev/null 2>&1 || \
		  sudo -n sh -c 'apt-get update -qq && apt-get install -y -qq chromium' >/dev/null 2>&1 || \
		  echo "chromium could not be installed: the browser tests will be skipped"; }

# The playground in headless Chromium (Playwright): loads, plans as the Python package does,
# edits, errors, share links, a screenshot for docs/img/playground.png.
test-browser: $(STAMP) chromium wasm
	$(PY) -m pytest tests/test_playground.py -rs

# The Python gates: ruff (rules and line length in pyproject.toml), mypy on the package, and
# stubtest of python/apfplan/_core.pyi against the built extension.
lint-python: $(STAMP)
	$(VENV)/bin/ruff check python tests examples benchmarks
	$(PY) -m mypy
	$(PY) -m mypy.stubtest apfplan._core

# An abi3 wheel (one for every Python >= 3.9) in dist/.
wheel: $(STAMP)
	$(VENV)/bin/maturin build --release -q -o dist

# The benchmark: criterion (core), the Python call, the sweep timings, and the planner
# comparison on the generated families (200 scenarios each) with the baselines, which
# regenerates docs/benchmarks.md and its plots.
bench: $(STAMP)
	$(PY) -m pip install -q "ompl>=2" pyarrow
	cargo bench -p apfplan --bench planner
	$(PY) benchmarks/bench_plan.py
	$(PY) benchmarks/bench_sweep.py
	$(PY) benchmarks/make_benchmarks_md.py --count 200

clean:
	rm -rf $(VENV) target out
