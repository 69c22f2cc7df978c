# One-command set-up and main job (`make run`) and tests (`make test`) on a fresh machine.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: install run test benchmark clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet torch==2.13.0
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

install: $(STAMP)

run: $(STAMP)
	MPLBACKEND=Agg $(PY) run_cpg.py --gait trot --duration 10 --seed 0 --out results/trot --video

test: $(STAMP)
	MPLBACKEND=Agg $(PY) -m pytest

benchmark: $(STAMP)
	MPLBACKEND=Agg $(PY) benchmarks/gait_table.py --out results/gait_table

clean:
	rm -rf $(VENV) results
