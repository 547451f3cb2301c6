# Two commands for a fresh machine (only Python 3.11 and the package registries):
#   make verify   the main job: execute and check every notebook, build the book (Sphinx)
#   make test     lint (ruff), type check (mypy), then unit tests, doctests and nbval (strict)
#                 over every notebook
# CI (.ci/run) also runs `make test-pythons`: the unit tests and doctests on Python 3.12 and 3.13,
# and the portability runs: `make verify-simd` (quatsym verify with numpy's best SIMD level,
# X86_V4 or X86_V3, switched off) and `make verify-pythons` (quatsym verify on 3.12 and 3.13).
# Both create .venv from constraints.txt on first use (installed by uv, itself
# installed from PyPI with pip and pinned in constraints.txt).
# JOBS: notebooks / pytest workers at a time (default: one per core);
# PYTHONS: the other Python versions test-pythons runs (PYTHONS= for none).

PYTHON  ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
JOBS    ?= $(shell nproc 2>/dev/null || echo 1)
PYTHONS := 3.12 3.13
export PYTHONHASHSEED := 0

.PHONY: verify test test-pythons verify-simd verify-pythons lint bench clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "quatsym needs Python >= 3.11"'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt uv
	$(BIN)/uv pip install --quiet --python $(BIN)/python --compile-bytecode -c constraints.txt -e '.[notebooks,test,reference,docs]'
	touch $(STAMP)

verify: $(STAMP)
	$(BIN)/quatsym verify notebooks --jobs $(JOBS) --book build/book

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(BIN)/python -m pytest -n $(JOBS) --dist loadfile --nbval --nbval-current-env --nbval-sanitize-with notebooks/sanitize.cfg quatsym tests notebooks

test-pythons: $(STAMP)
	$(BIN)/python scripts/test_pythons.py --uv $(BIN)/uv --jobs $(JOBS) $(PYTHONS)

# The highest of X86_V4 / X86_V3 that numpy reports on this machine (empty if neither).
SIMD_PROBE := from numpy._core._multiarray_umath import __cpu_features__ as f; \
	print(next((k for k in ("X86_V4", "X86_V3") if f.get(k)), ""))

verify-simd: $(STAMP)
	@level=$$($(BIN)/python -c '$(SIMD_PROBE)'); \
	if [ -z "$$level" ]; then \
		echo "verify-simd: numpy reports neither X86_V4 nor X86_V3 here: no SIMD level to switch off, not run"; \
	else \
		echo "verify-simd: quatsym verify with NPY_DISABLE_CPU_FEATURES=$$level (numpy's best SIMD level here, switched off)"; \
		NPY_DISABLE_CPU_FEATURES=$$level $(BIN)/python -c '$(SIMD_PROBE)' | grep -qvx "$$level" || \
			{ echo "verify-simd: numpy still reports $$level with it disabled"; exit 1; }; \
		NPY_DISABLE_CPU_FEATURES=$$level $(BIN)/quatsym verify notebooks --jobs $(JOBS); \
	fi

verify-pythons: $(STAMP)
	$(BIN)/python scripts/test_pythons.py --uv $(BIN)/uv --jobs $(JOBS) --verify $(PYTHONS)

bench: $(STAMP)
	$(BIN)/python scripts/benchmark.py

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) $(VENV)-py* build .pytest_cache .ruff_cache .mypy_cache
