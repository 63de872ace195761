# footpath_nav: `make demo` and `make test` are all a fresh Debian 12 machine needs.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
# A pyenv python3 may shadow Debian's; ROS 1 here is Debian's and needs /usr/bin/python3.
export PATH := /usr/bin:$(PATH)
export PYTHONDONTWRITEBYTECODE := 1
# The venv of MuJoCo and the training libraries, for the installed tools too (src/footpath_nav/venv.py).
export FOOTPATH_NAV_VENV ?= $(CURDIR)/.venv

COLCON_BUILD_ARGS := --base-paths . --event-handlers console_direct+ \
  --cmake-args -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3
ROS_ENV := source install/setup.bash
SCENE_BAG := rosbags/footpath_scene.bag
DEMO_OUT ?= output/perception_demo

.PHONY: setup sim-setup train-setup build lint check-install testdata test demo demo-bag replay soak eval bench sim-bench seg-bench sim-screenshots models train-models clean

setup:
	bash scripts/setup_system.sh

# The simulator's .venv (MuJoCo 4.0.1 over Debian's numpy/rospy/cv2); sim_node runs in it.
sim-setup:
	bash scripts/setup_python.sh

# The segmentation tools (Debian's torch 1.13 + segmentation_models_pytorch) in the same .venv.
train-setup: sim-setup
	bash scripts/setup_training.sh

build: setup sim-setup
	colcon build $(COLCON_BUILD_ARGS)

# The procedural RealSense bag (a few MB, regenerated rather than committed).
$(SCENE_BAG): scripts/make_test_bag.py src/footpath_nav/footpath_scene.py
	.venv/bin/python scripts/make_test_bag.py --output $@

# Short simulator bags (deterministic by seed, ~10 MB each, regenerated rather than committed).
SIM_BAGS := rosbags/sim_outdoor_grass.bag rosbags/sim_indoor_glass.bag rosbags/sim_outdoor_materials_seam.bag
MAKE_SIM_BAG := MUJOCO_GL=egl .venv/bin/python scripts/make_sim_bags --out rosbags --bags
rosbags/sim_%.bag: scripts/make_sim_bags $(wildcard src/footpath_nav/sim/*.py) worlds/%.yaml
	$(MAKE_SIM_BAG) $*
# A second bag of outdoor_materials (its seam, seed 1): the pattern needs worlds/NAME.yaml.
rosbags/sim_outdoor_materials_seam.bag: scripts/make_sim_bags $(wildcard src/footpath_nav/sim/*.py) worlds/outdoor_materials.yaml
	$(MAKE_SIM_BAG) outdoor_materials_seam

testdata: setup sim-setup
	$(MAKE) --no-print-directory $(SCENE_BAG) $(SIM_BAGS)

# The tiny stand-in ONNX models in models/test are committed; this remakes them byte for byte.
models: setup sim-setup
	.venv/bin/python scripts/make_test_models.py --output-dir models/test

# clang-format and flake8 (scripts/lint.sh); part of make test.
lint: setup
	bash scripts/lint.sh

# The install space without the source tree (scripts/check_install.sh); part of make test.
check-install: build
	bash scripts/check_install.sh

test: lint build testdata train-setup
	bash scripts/check_install.sh
	rm -rf build/footpath_nav/test_results
	colcon test --base-paths . --event-handlers console_direct+ --return-code-on-test-failure
	colcon test-result --verbose --test-result-base build/footpath_nav/test_results | tee build/test-summary.txt
	@grep -Eq '^Summary: [1-9][0-9]* tests' build/test-summary.txt || { echo "make test: no test ran"; exit 1; }
	MUJOCO_GL=egl .venv/bin/python -m pytest -q -p no:cacheprovider test/sim
	.venv/bin/python -m pytest -q -p no:cacheprovider test/training
	MUJOCO_GL=egl .venv/bin/python -m pytest -q -p no:cacheprovider test/navigation

# The main job: the simulated Jackal in outdoor_grass, perception + navigation in one manager,
# fused mode, the shipped outdoor model, a goal relative to the start. One result line, PNGs.
demo: build
	$(ROS_ENV) && scripts/run_trial --world outdoor_grass --mode fused --out output/demo

# The perception chain on the replayed procedural RealSense bag (the first stage's demo).
demo-bag: build testdata
	$(ROS_ENV) && bash scripts/run_perception_demo.sh $(SCENE_BAG) $(DEMO_OUT)

# Any bag with the robot's topics through footpath_nav.launch on the bag's clock; rates and
# latencies of mask, obstacle cloud, scan and costmap once a second and a summary at the end
# (README "Bag replay"): make replay [BAG=...] [RATE=1] [LOOP=1] [RVIZ=1] [MODE=fused] [ENVIRONMENT=outdoor]
# [REPLAY_ARGS="velodyne_points:=/mid/points topics:='...'"] (more of launch/replay.launch's args)
BAG ?= rosbags/sim_outdoor_grass.bag
RATE ?= 1
LOOP ?= 0
RVIZ ?= 0
MODE ?= fused
ENVIRONMENT ?= outdoor
DURATION ?= 0
REPLAY_ARGS ?=
yes = $(if $(filter 1 true yes,$(1)),true,false)
replay: build $(filter $(SIM_BAGS),$(BAG))
	$(ROS_ENV) && roslaunch footpath_nav replay.launch bag:=$(abspath $(BAG)) rate:=$(RATE) \
	  loop:=$(call yes,$(LOOP)) rviz:=$(call yes,$(RVIZ)) mode:=$(MODE) environment:=$(ENVIRONMENT) duration:=$(DURATION) $(REPLAY_ARGS)

# 30 minutes of a 10-s grass bag looped at 4x: the manager's memory and the chain's stalls.
SOAK_BAG := rosbags/sim_outdoor_grass_long.bag
$(SOAK_BAG): scripts/make_sim_bags $(wildcard src/footpath_nav/sim/*.py) worlds/outdoor_grass.yaml
	$(MAKE_SIM_BAG) outdoor_grass_long
SOAK_ARGS ?=
soak: build $(SOAK_BAG)
	$(ROS_ENV) && scripts/replay_soak --bag $(SOAK_BAG) $(SOAK_ARGS)

# The paper's experiment (docs/results.md); EVAL_ARGS="--worlds outdoor_grass --trials 1" for a subset.
EVAL_ARGS ?=
eval: build
	$(ROS_ENV) && scripts/evaluate_navigation --out output/eval $(EVAL_ARGS)

# Benchmarks run from the build tree (not installed: they read the source tree's models).
BENCH_BIN := build/footpath_nav/devel/lib/footpath_nav
# The perception path (with the shipped U-Nets at their size), the costmap, and the U-Net's
# size / decoder trade-off table against smp's default decoder at 256x320 (models/README.md).
bench: build train-setup
	$(ROS_ENV) && $(BENCH_BIN)/perception_bench
	$(BENCH_BIN)/costmap_bench
	.venv/bin/python bench/segmentation_bench.py --sizes 256x320,192x256,160x224,128x160 --decoders "default;64,32,16,16,8"

seg-bench: train-setup
	.venv/bin/python bench/segmentation_bench.py

sim-bench: sim-setup
	MUJOCO_GL=egl .venv/bin/python bench/sim_bench.py

# docs/images/sim/: a camera view and a top-down view of each scenario.
sim-screenshots: sim-setup
	MUJOCO_GL=egl .venv/bin/python scripts/sim_screenshots.py

# Retrains the shipped models from scratch (hours on 2 cores; models/README.md).
train-models: train-setup
	bash scripts/train_shipped_models.sh all

clean:
	rm -rf build install log output $(SCENE_BAG)
