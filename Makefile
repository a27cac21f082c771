# apfplan — the two commands of the README do all of their own set-up:
#   make demo   pictures of traditional vs paper on the bundled scenes, written to out/
#   make test   Rust core tests, a wasm32 build check, and the Python test suite
# Both create .venv and build the Rust extension into it on first use.

PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.apfplan-installed
SOURCES := $(shell find crates python -name '*.rs' -o -name '*.py' -o -name '*.pyi' -o -name '*.yaml' -o -name 'Cargo.toml' 2>/dev/null) pyproject.toml Cargo.toml

.PHONY: demo test test-rust fuzz fuzz-smoke test-python wasm-check bench install clean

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

test: test-rust fuzz-smoke wasm-check test-python

test-rust:
	cargo test -p apfplan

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
	$(PY) -m pytest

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
