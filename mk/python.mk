# The Python package (python/); see docs/python.md.
#
#   make wheel        target/wheels/trampedach-VERSION-cp39-abi3-*.whl, built by
#                     maturin (from PyPI, in a venv of its own): one wheel for
#                     every CPython from 3.9 on
#   make python-test  that wheel installed in a fresh venv, then, on a PATH
#                     without cargo: pytest python/tests (the C ABI's numbers,
#                     warnings, exceptions, and every docstring's Examples as
#                     doctests, checked by numpydoc's validator), the user
#                     script under mypy --strict, and stubtest on _core.pyi

PY_TOOLS  := target/py-tools
PY_VENV   := target/py-venv
WHEEL_DIR := target/wheels
PY_WHEEL   = $(wildcard $(WHEEL_DIR)/trampedach-$(VERSION)-cp39-abi3-*.whl)
PY_TEST_DEPS := pytest numpydoc mypy typing_extensions
# The PATH less every directory that holds cargo or rustc: the tests run
# where a user without Rust would (programs run by absolute path, so an
# empty PATH also works, as when cargo is in /usr/bin).
PY_NO_RUST_PATH := $(shell p=; IFS=:; for d in $$PATH; do [ -x "$$d/cargo" ] || [ -x "$$d/rustc" ] || p="$$p$${p:+:}$$d"; done; echo "$$p")

.PHONY: wheel

wheel: | $(BUILD)
	@if [ ! -x $(PY_TOOLS)/bin/maturin ]; then rm -rf $(PY_TOOLS) && python3 -m venv $(PY_TOOLS) \
	  && $(PY_TOOLS)/bin/pip install --quiet "maturin>=1.5,<2" > $(BUILD)/maturin-pip.log 2>&1 \
	  || { cat $(BUILD)/maturin-pip.log; rm -rf $(PY_TOOLS); exit 1; }; fi
	@rm -f $(WHEEL_DIR)/trampedach-*.whl
	@cd python && ../$(PY_TOOLS)/bin/maturin build --release --quiet --out ../$(WHEEL_DIR) > ../$(BUILD)/maturin.log 2>&1 \
	  || { cat ../$(BUILD)/maturin.log; exit 1; }
	@ls $(WHEEL_DIR)/trampedach-$(VERSION)-cp39-abi3-*.whl > /dev/null 2>&1 \
	  || { echo "maturin built no abi3 wheel:"; ls $(WHEEL_DIR); exit 1; }
	@echo "make wheel: $$(ls $(WHEEL_DIR)/trampedach-*.whl)"

python-test: wheel lib $(CURVED)
	@echo "== python: the wheel in a fresh venv ($(PY_VENV)), tests on a PATH without cargo"
	@rm -rf $(PY_VENV) && python3 -m venv $(PY_VENV)
	@$(PY_VENV)/bin/pip install --quiet $(PY_WHEEL) $(PY_TEST_DEPS) > $(BUILD)/pip.log 2>&1 || { cat $(BUILD)/pip.log; exit 1; }
	@$(QUIET) PATH="$(PY_NO_RUST_PATH)" /bin/sh -c '! command -v cargo && ! command -v rustc' > /dev/null \
	  && $(QUIET) PATH="$(PY_NO_RUST_PATH)" $(PY_VENV)/bin/python -c "import trampedach, sys; \
	    sys.exit(0 if trampedach.__file__.startswith('$(CURDIR)/$(PY_VENV)/') else 'imported from ' + trampedach.__file__)" \
	  && echo "no cargo or rustc on the PATH; trampedach imported from the wheel in $(PY_VENV): 1 passed, 0 failed" \
	  || { echo "0 passed, 1 failed"; exit 1; }
	$(call run_quiet,python: pytest python/tests (the C ABI's numbers; warnings; exceptions; docstrings and their Examples),\
	  $(QUIET) PATH="$(PY_NO_RUST_PATH)" TRAMPEDACH_SKIPPED=$(CURDIR)/$(BUILD)/skipped.txt TRAMPEDACH_LIB=$(LIB) TRAMPEDACH_SYNTHETIC=$(CURDIR)/$(CURVED) \
	  TRAMPEDACH_REAL=$(CURDIR)/data/TtauFeH0.dat $(PY_VENV)/bin/python -m pytest -q -p no:cacheprovider -W error python/tests)
	$(call run_quiet,python: mypy --strict on a user script (and the script run); stubtest on the extension's stub,\
	  $(QUIET) PATH="$(PY_NO_RUST_PATH)" $(PY_VENV)/bin/python python/tests/typing/check.py $(CURDIR)/$(BUILD)/mypy-cache)
