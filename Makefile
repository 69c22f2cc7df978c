# One-command set-up and main job (`make run`) and tests (`make test`) on a fresh machine.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: install run test benchmark sim2sim frames heldout figures clean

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
FRAMES := flat:6000:3 flat_sac:6000:3 slopes:50001:2.5 stairs:50001:4 gaps:50001:3 terrain:50003:9 omni:7000:4 a1:51005:4
frames: $(STAMP)
	mkdir -p docs/frames
	for spec in $(FRAMES); do \
	  name=$${spec%%:*}; rest=$${spec#*:}; seed=$${rest%%:*}; at=$${rest#*:}; \
	  test -d models/$$name || continue; \
	  MPLBACKEND=Agg $(PY) load_sb3.py models/$$name --episodes 1 --seed $$seed --snapshot $$at \
	    --video-size 960 540 --out results/frames/$$name && cp results/frames/$$name/snapshot.png docs/frames/$$name.png; \
	done

# Every shipped policy's held-out measurement (about an hour on 2 cores): seeds 51000-51099, the
# training start noise, the strict course rule; the JSON lands beside each model.
SPEEDS := 0.5 0.75 1.0 1.25 1.5 1.75 2.0
OMNI_COMMANDS := 1.5,0,0 1.0,0,0 0.5,0,0 0.5,0.3,0 0.5,-0.3,0 0.8,0,0.6 0.8,0,-0.6 1.0,-0.3,0.5 1.0,0.3,-0.5 \
	-0.5,0,0 0,0.5,0 0,-0.5,0 0,0,1 0,0,-1 -0.3,0.2,-0.5
heldout: $(STAMP)
	$(PY) benchmarks/terrain_targets.py --policy models/terrain --episodes 100 --seed 51000 --out results/heldout/terrain
	$(PY) benchmarks/terrain_targets.py --policy models/gaps --courses gaps_20cm gaps_30cm --episodes 100 --seed 51000 --out results/heldout/gaps
	$(PY) benchmarks/terrain_targets.py --policy models/stairs --courses stairs_10cm stairs_15cm --episodes 100 --seed 51000 --out results/heldout/stairs
	$(PY) benchmarks/terrain_targets.py --policy models/slopes models/slopes_sac --courses slopes_20deg slopes_30deg --episodes 100 --seed 51000 --out results/heldout/slopes
	for m in terrain gaps stairs; do cp results/heldout/$$m/targets.json models/$$m/; done
	for m in slopes slopes_sac; do cp results/heldout/slopes/targets.json models/$$m/; done
	for m in terrain gaps stairs slopes slopes_sac; do \
	  $(PY) load_sb3.py models/$$m --episodes 100 --seed 51000 --out results/heldout/$${m}_eval && \
	  cp results/heldout/$${m}_eval/eval.json models/$$m/; done
	for m in flat_nominal flat flat_sac; do \
	  $(PY) load_sb3.py models/$$m --episodes 10 --seed 51000 --command $(SPEEDS) --out results/heldout/$$m && \
	  cp results/heldout/$$m/eval.json models/$$m/; done
	$(PY) load_sb3.py models/omni --episodes 10 --seed 51000 --command $(OMNI_COMMANDS) --out results/heldout/omni
	cp results/heldout/omni/eval.json models/omni/
	$(PY) benchmarks/a1_targets.py --policy models/a1 --episodes 20 --flat-episodes 10 --seed 51000 --out results/heldout/a1
	cp results/heldout/a1/a1_targets.json models/a1/eval.json
	$(PY) benchmarks/a1_targets.py --policy models/omni --episodes 20 --flat-episodes 10 --seed 51000 --out results/heldout/a1_omni
	cp results/heldout/a1_omni/a1_targets.json models/a1/baseline_omni.json
	$(PY) benchmarks/terrain_targets.py --policy models/terrain --courses mixed gaps_30cm stairs_15cm slopes_30deg \
	  stairs_20cm gaps_40cm --episodes 20 --seed 51000 --out results/heldout/a1_terrain
	cp results/heldout/a1_terrain/targets.json models/a1/baseline_terrain.json

# The README's figures and tables from the shipped models (after `make heldout` when a model changed).
figures: frames
	MPLBACKEND=Agg $(PY) benchmarks/terrain_sweep.py --terrain mixed --parameter difficulty --values 0.2 0.6 0.8 1.0 \
	  --policy models/terrain models/gaps models/stairs models/slopes --preset trot --episodes 10 --seed 51000 \
	  --episode-seconds 23 --out results/terrain_sweep/mixed
	cp results/terrain_sweep/mixed/success.png docs/terrain_mixed.png
	$(PY) benchmarks/readme_tables.py

clean:
	rm -rf $(VENV) results
