# One-command set-up and main job (`make run`) and tests (`make test`) on a fresh machine.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: install run test benchmark sim2sim frames clean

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
	MPLBACKEND=Agg $(PY) -m pytest -n 2 --durations=25

benchmark: $(STAMP)
	MPLBACKEND=Agg $(PY) benchmarks/gait_table.py --out results/gait_table

sim2sim: $(STAMP)
	MPLBACKEND=Agg $(PY) benchmarks/sim2sim.py models/flat --episodes 10 --commands 0.5 1.0 1.5 --out results/sim2sim
	MPLBACKEND=Agg $(PY) benchmarks/sim2sim.py --preset trot trot-fast --episodes 5 --duration 10 --out results/sim2sim_cpg

# One 960 x 540 frame of each shipped policy on its own course (the README's pictures).
FRAMES := flat:6000:3 flat_sac:6000:3 slopes:50001:2.5 stairs:50001:4 gaps:50001:3 terrain:50003:9 omni:7000:4
frames: $(STAMP)
	mkdir -p docs/frames
	for spec in $(FRAMES); do \
	  name=$${spec%%:*}; rest=$${spec#*:}; seed=$${rest%%:*}; at=$${rest#*:}; \
	  test -d models/$$name || continue; \
	  MPLBACKEND=Agg $(PY) load_sb3.py models/$$name --episodes 1 --seed $$seed --snapshot $$at \
	    --video-size 960 540 --out results/frames/$$name && cp results/frames/$$name/snapshot.png docs/frames/$$name.png; \
	done

clean:
	rm -rf $(VENV) results
