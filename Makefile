# Quick start: `make run` (main job) and `make test` (every test). Both create .venv and
# install from the lock (requirements/*.txt, exact versions); `make lock` refreshes it.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
LOCK   := requirements
RUN_STAMP  := $(VENV)/.installed-run
TEST_STAMP := $(VENV)/.installed-test
PIP_COMPILE = CUSTOM_COMPILE_COMMAND='make lock' $(BIN)/pip-compile --quiet --allow-unsafe \
              --strip-extras --no-emit-index-url --no-emit-find-links --annotation-style=line

.PHONY: run test test-fast lint docs bench lock margins clean

# The main job's environment: the runtime lock and the package (built with the locked
# setuptools, not a fresh download).
$(RUN_STAMP): $(LOCK)/pip.txt $(LOCK)/run.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -r $(LOCK)/pip.txt
	$(BIN)/python -m pip install --quiet -r $(LOCK)/run.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

# Every test, lint, type and docs tool on top of it, from the same lock.
$(TEST_STAMP): $(RUN_STAMP) $(LOCK)/test.txt
	$(BIN)/python -m pip install --quiet -r $(LOCK)/test.txt
	touch $@

run: $(RUN_STAMP)
	$(BIN)/rotorelastic section examples/baseline.yaml
	$(BIN)/rotorelastic reproduce --out out

test: $(TEST_STAMP)
	$(BIN)/ruff check src tests benchmarks examples
	$(BIN)/python -m mypy
	$(BIN)/python -m pytest
	$(BIN)/lint-imports
	$(BIN)/python tests/validation_status.py
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

# The docs site (site/): API reference from the docstrings, the case-file reference from
# the schema; warnings are errors.
docs: $(TEST_STAMP)
	$(BIN)/python -m rotorelastic.config.reference
	$(BIN)/python tests/validation_status.py
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict

# The unit tier without the slow cases: under a minute, for the edit-test loop.
test-fast: $(TEST_STAMP)
	$(BIN)/python -m pytest tests/unit -m "not slow" -q

lint: $(TEST_STAMP)
	$(BIN)/ruff check src tests benchmarks examples

bench: $(TEST_STAMP)
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 \
	$(BIN)/python -m pytest benchmarks -o python_files='bench_*.py' --benchmark-only \
	    -p no:cacheprovider --benchmark-json=benchmarks/results.json
	$(BIN)/python benchmarks/report.py benchmarks/results.json

# Refresh the lock on purpose: the newest versions pyproject.toml allows, for Python 3.11.
# The runtime and installer locks are constrained by the test lock, so the main job runs
# the versions the tests ran. tests/unit/test_lock.py checks the lock against pyproject.toml.
lock: $(TEST_STAMP)
	$(PIP_COMPILE) --upgrade --all-build-deps --extra test --extra lock \
	    -o $(LOCK)/test.txt pyproject.toml
	$(PIP_COMPILE) --all-build-deps -c $(LOCK)/test.txt -o $(LOCK)/run.txt pyproject.toml
	$(PIP_COMPILE) --upgrade -c $(LOCK)/test.txt -o $(LOCK)/pip.txt $(LOCK)/pip.in

clean:
	rm -rf $(VENV) build *.egg-info src/*.egg-info .pytest_cache
