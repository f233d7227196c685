# Two-stage cable robot FMU. `make demo` and `make test` are the entry points (README).
# Every cargo build here runs with --locked: Cargo.lock is what gets built.
SHELL := /bin/bash
CARGO ?= cargo
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
FMU := target/fmu/TwoStageCableRobot.fmu
SHIP_FMU := target/fmu/ShipMotion.fmu
# pytest options for the host tests, e.g. `make test-host PYTEST_ARGS="-k osp -x"`
PYTEST_ARGS ?=
# pytest-xdist's processes for the host and operability tests (0: one process, no xdist)
PYTEST_JOBS ?= 2

.PHONY: all lint-python test test-quick test-msrv test-rust test-ops-quick test-node test-valgrind test-host test-platforms fmu venv-build bench bench-fmpy bench-ops bench-instructions bench-reach bench-contact bench-setup-amortized bench-release count-tests solver-accuracy demo venv clean fmt lint

all: fmu

## Every test, in the order a contributor meets them (docs/testing.md): the quick tier
## (`cargo test`, the README's), the declared minimum Rust, the Python linter, the Rust lints,
## then the full tier: the release-profile Rust tests with the long studies, the Node readers,
## valgrind, the host tests (fmpy, libcosim) and the campaigns, the kept smoke campaign, the
## packaged binaries. scripts/test-stages.sh runs them in turn, stops at the first that fails
## and prints each one's wall time (target/test-stages.tsv).
TEST_STAGES := test-quick test-msrv lint-python lint test-rust test-node test-valgrind \
	test-host test-ops-quick test-platforms
test:
	MAKE="$(MAKE)" scripts/test-stages.sh $(TEST_STAGES)

## The quick tier, as the README gives it: the debug profile, the long studies ignored.
test-quick:
	$(CARGO) test --locked

## The declared minimum Rust (`rust-version` in Cargo.toml) checks the workspace: its
## toolchain installed by rustup (minimal profile), its build kept apart in target/msrv.
MSRV := $(shell sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml)
test-msrv:
	rustup toolchain install $(MSRV) --profile minimal --no-self-update
	CARGO_TARGET_DIR=target/msrv $(CARGO) +$(MSRV) check --locked --workspace --all-targets

## The Rust tests in the release profile, the long studies that the quick tier leaves out
## (`#[ignore = "long study: run by make test"]`) included. The child-process helpers, ignored
## too, are no tests of their own (their parents run them): they are skipped here, reported
## as filtered out, and fail when run alone.
CHILD_TESTS := mcap_child::child fmu_log::child fmu_log::same_name_child \
	state_across_processes::child_serializes_and_continues
test-rust:
	$(CARGO) test --locked --release -- --include-ignored --exact $(addprefix --skip ,$(CHILD_TESTS))

## The step log of an FMU run (left by tests/fmu_log.rs) opened with @mcap/core's indexed
## reader under Node: the reader Foxglove itself uses; then cablesim's live view read by the npm
## Foxglove client (tests/node/live.mjs, a few seconds).
test-node: test-rust
	cd tests/node && npm ci --silent --no-audit --no-fund && node check.mjs ../../target/tmp/fmu-log/robot.mcap 1500
	cd tests/node && node live.mjs ../../target/release/cablesim

## valgrind memcheck of the ABI lifecycle with bad calls (installs valgrind if missing).
test-valgrind:
	scripts/valgrind.sh

## The Python environment of the host tests and the demo: .venv with the pinned requirements
## and the host package python/cablerobot_host. Rebuilt when either changes; the stamp file
## marks a complete install.
HOST_PKG := python/cablerobot_host
venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt $(HOST_PKG)/pyproject.toml $(wildcard $(HOST_PKG)/src/cablerobot_host/*.py) python/cableops/pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps --force-reinstall ./$(HOST_PKG)
	$(PY) -m pip install --quiet -e python/cableops
	touch $@

## Host tests: the real FMUs in fmpy and libcosim (tests/host). pytest's exit code 5 (no test
## collected) is a failure here, like any other non-zero code.
test-host: fmu venv
	$(PY) -m pytest tests/host tests/ops -ra -n $(PYTEST_JOBS) $(PYTEST_ARGS); rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "test-host: pytest collected no tests"; fi; exit $$rc

## The kept smoke test of the operability campaigns: examples/operability/quick.toml end to end
## (cableops run on a local Dask cluster of 2 workers, then cableops report) within a minute,
## its outputs checked (scripts/ops_quick.py; they land in target/ops-quick).
test-ops-quick: venv
	$(CARGO) build --locked --release --bin cablesim
	$(PY) scripts/ops_quick.py --out target/ops-quick --budget 60

## Build tools of the packaged binaries (cargo-zigbuild, zig) and pyelftools, pinned in
## requirements-build.txt, in the same .venv.
venv-build: $(VENV)/.build-installed

$(VENV)/.build-installed: requirements-build.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet -r requirements-build.txt
	touch $@

## The FMU packages, with the binaries for both platforms (docs/platforms.md): the Linux .so
## linked by zig against glibc 2.17, the Windows DLL linked by mingw-w64's gcc (its COFF symbol
## table stripped: the release profile strips only debug info). The host build
## (target/release) that `make test-rust` uses is not touched.
LINUX_TARGET := x86_64-unknown-linux-gnu
GLIBC_BASELINE := 2.17
WIN_TARGET := x86_64-pc-windows-gnu
fmu: venv-build
	scripts/cross-tools.sh
	PATH="$(abspath $(VENV))/bin:$$PATH" $(VENV)/bin/cargo-zigbuild zigbuild --locked --release --lib \
		--target $(LINUX_TARGET).$(GLIBC_BASELINE)
	CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
	CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS="-C strip=symbols" \
		$(CARGO) build --locked --release --lib --target $(WIN_TARGET)
	$(CARGO) build --locked --release --bin fmu-package
	./target/release/fmu-package --lib target/$(LINUX_TARGET)/release/libcablerobot.so \
		--win-lib target/$(WIN_TARGET)/release/cablerobot.dll --out target/fmu

## The packaged binaries: the glibc symbol versions of the .so (at most GLIBC_$(GLIBC_BASELINE)),
## and the Windows DLL run under Wine against the Linux .so (installs mingw-w64 and wine64).
test-platforms: fmu venv venv-build
	scripts/cross-tools.sh --wine
	GLIBC_BASELINE=$(GLIBC_BASELINE) $(PY) -m pytest tests/platforms -ra $(PYTEST_ARGS); rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "test-platforms: pytest collected no tests"; fi; exit $$rc

## Benchmarks, printing their figures.
bench:
	$(CARGO) bench --locked --bench core
	$(CARGO) bench --locked --bench abi
	$(CARGO) bench --locked --bench logging
	$(CARGO) bench --locked --bench allocation
	$(CARGO) bench --locked --bench live
	$(MAKE) bench-fmpy

## The robot FMU in fmpy, 10 ms communication steps (real-time factor).
bench-fmpy: fmu venv
	$(PY) scripts/bench_fmpy.py $(FMU)

## Operability campaigns: cases per minute on 1 and 2 workers, overhead against bare cablesim
## (8 short cases, then 4 of the published study's 1800 s cases).
bench-ops: venv
	$(CARGO) build --locked --release --bin cablesim
	$(PY) scripts/bench_ops.py
	$(PY) scripts/bench_ops.py --study --cases 4

## The error-controlled methods against the fixed 1 ms RK4 over 300 s of sea states 4 and 5
## (the figures of docs/performance.md; `make test` runs 60 s windows). Fails unless its three
## tests ran: a filter that matches nothing runs 0 tests, which libtest calls a success.
SOLVER_ACCURACY_TESTS := 3
solver-accuracy:
	set -o pipefail; SOLVER_ACCURACY_STOP=300 $(CARGO) test --locked --release --test suite \
		solver::the_adaptive_methods_match_rk4 -- --nocapture --test-threads 1 | tee target/solver-accuracy.log
	@n=$$(grep -o 'test result: ok\. [0-9]* passed' target/solver-accuracy.log | awk '{ s += $$4 } END { print s + 0 }'); \
	if [ "$$n" -ne $(SOLVER_ACCURACY_TESTS) ]; then \
		echo "solver-accuracy: $$n tests ran, expected $(SOLVER_ACCURACY_TESTS)"; exit 1; fi

# instructions per core step (callgrind): repeatable where wall times are not
bench-instructions:
	scripts/bench-instructions.sh

## `cablesim reach` along a moving task against `cablesim run` on the same scenario, medians and
## reach's instruction count (docs/performance.md, "Reach along a task").
bench-reach:
	scripts/bench-reach.sh

## The contact's cost on a study case, off and on at several deck stiffnesses (docs/performance.md, "Contact and set-down")
bench-contact: venv
	$(PY) scripts/bench_contact.py

## Instructions per simulated ms with the set-up amortized: the full benchmark runs (5 x 20 s)
## under callgrind (docs/performance.md, "Per step, with the set-up amortized").
bench-setup-amortized:
	scripts/bench-setup-amortized.sh

## The "at 0.1.0" instruction counts: the v0.1.0 tree built and measured beside this one.
bench-release:
	scripts/bench-release.sh v0.1.0

## The test counts of docs/testing.md, from the harness's lists.
count-tests:
	scripts/count-tests.sh

## The main job: scenarios in real FMI hosts, CSV, MCAP and plots under out/.
demo: fmu venv
	$(PY) scripts/demo.py

## Formatting, clippy and the API docs (broken intra-doc links fail), all warnings as errors.
lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --locked --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --locked --no-deps --lib

## The Python linter (ruff, pinned in requirements.txt; ruff.toml: pyflakes and syntax errors) over
## python/, tests/ and scripts/.
lint-python: venv
	$(VENV)/bin/ruff check --no-cache python tests scripts

fmt:
	$(CARGO) fmt --all

clean:
	rm -rf target out $(VENV)
