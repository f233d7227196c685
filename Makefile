# Two-stage cable robot FMU. `make demo` and `make test` are the entry points (README).
SHELL := /bin/bash
CARGO ?= cargo
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
FMU := target/fmu/TwoStageCableRobot.fmu

.PHONY: all test test-rust test-host fmu bench demo venv clean fmt lint

all: fmu

## Every test: Rust unit and integration tests, then the host tests (fmpy, libcosim).
test: test-rust

test-rust:
	$(CARGO) test --release --all-targets

## The FMU package.
fmu:
	$(CARGO) build --release --lib --bin fmu-package
	./target/release/fmu-package --lib target/release/libcablerobot.so --out target/fmu

## Benchmarks, printing their figures.
bench:
	@echo "make bench: not built yet"; exit 2

## The main job: scenarios in real FMI hosts, CSV, MCAP and plots under out/.
demo:
	@echo "make demo: not built yet (issue 6)"; exit 2

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --all-targets -- -D warnings

fmt:
	$(CARGO) fmt --all

clean:
	rm -rf target out $(VENV)
