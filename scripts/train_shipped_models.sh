#!/usr/bin/env bash
# Reproduces the shipped models/footpath_{outdoor,indoor}.onnx and every number of models/README.md:
# the synthetic data sets, training, export (with its parity gate) and evaluation.
#
#   bash scripts/train_shipped_models.sh [datasets|real|recipes|indoor_levers|indoor_real|indoor_balanced|indoor_glass_weighted|indoor_side_walls|photo_lever|viewpoint_lever|grounds_lever|train|finetune|stage3|export|evaluate|sizes|all] [outdoor|indoor|both]
#
# Work goes to $WORK (default output/shipped_models); models/ is written only by `export`.
# Training is CPU-bound and long on 2 cores (about an hour per model): it runs at nice 10 with one
# torch thread per model so that both models train side by side; a GPU is used when present.
set -eo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="$PWD/src${PYTHONPATH:+:$PYTHONPATH}"  # the footpath_nav package of this tree
STAGE=${1:-all}
WHICH=${2:-both}
WORK=${WORK:-output/shipped_models}
CAMVID=${CAMVID:-../shared/data/camvid}
H=${H:-160}
W=${W:-224}
DECODER=${DECODER:-64,32,16,16,8}
THREADS=${THREADS:-1}
OUTDOOR_EPOCHS=${OUTDOOR_EPOCHS:-15}   # ~136 steps per epoch (720 synthetic + 367 CamVid images)
INDOOR_EPOCHS=${INDOOR_EPOCHS:-22}     # ~90 steps per epoch (720 synthetic images)
TIME_LIMIT=${TIME_LIMIT:-100}          # minutes: a cap for a machine slower than planned
CV='labels=4:1,11:ignore,*:0'   # CamVid: pavement = footpath, unlabelled ignored, all else background
# CamVid's sequence 0006R0 (101 frames of its train split) is held out whole: frames of one
# sequence look alike, so only another sequence measures how a model does on streets it never saw.
CV_HELDOUT="$CAMVID;split=train;prefix=0006R0;$CV"
CV_TRAIN=("$CAMVID;split=train;exclude=0006R0;$CV" "$CAMVID;split=val;$CV")
REAL_INDOOR_SRC=${REAL_INDOOR_SRC:-../shared/data/real_indoor_labelme}
D=$WORK/datasets
PY=.venv/bin/python
export MUJOCO_GL=egl

kinds() { case $WHICH in both) echo outdoor indoor;; outdoor|indoor) echo "$WHICH";; *) echo "unknown: $WHICH" >&2; exit 2;; esac; }

# mk NAME ARGS...: make_dataset into $D/NAME unless it is there.
mk() { [ -f "$D/$1/splits.txt" ] || $PY scripts/make_dataset --out "$D/$1" "${@:2}"; }
outdoor_sets() {
  mk outdoor_train --kind outdoor --count 800 --seed 1 --val-fraction 0.1
  mk outdoor_test --kind outdoor --count 240 --seed 101 --val-fraction 0
  mk outdoor_scenarios_test --kind scenarios --scenarios outdoor --count 200 --per-world 25 --seed 201 --val-fraction 0
}

datasets() {
  # Training worlds (seeds 1, 2) and held-out test worlds (seeds 101, 102: other layouts, widths,
  # materials, shadows, patches), and the seven scenarios with random textures (never trained on).
  outdoor_sets
  mk indoor_train --kind indoor --count 800 --seed 2 --val-fraction 0.1
  # Glass leaves across the corridor (three per world, half frameless): stage 2 of the indoor model.
  mk indoor_glass_train --kind indoor --count 480 --seed 3 --glass-doors 3 --val-fraction 0.1
  # Rooms with tables, chairs, boxes, plants, pillars, a rug, a walker, glass leaves, 40 % of the
  # views close to a piece or a pane (seed 4, 240 worlds): the indoor model's stage 3.
  mk indoor_furniture_train --kind indoor --count 2400 --seed 4 --glass-doors 2 --furniture 8 --walkers 1 \
     --near-obstacles 0.4 --val-fraction 0.05
  # More random outdoor worlds (seed 5, 320 worlds) for the outdoor model's stage 3.
  mk outdoor_extra --kind outdoor --count 3200 --seed 5 --val-fraction 0.05
  mk indoor_test --kind indoor --count 240 --seed 102 --val-fraction 0
  mk indoor_scenarios_test --kind scenarios --scenarios indoor --count 210 --per-world 30 --seed 202 --val-fraction 0
  real_sets
}

# The ten real corridor photos (LabelMe, evaluation only) as a dataset folder.
real_sets() {
  [ -f "$D/real_indoor/splits.txt" ] || scripts/import_labels --labelme "$REAL_INDOOR_SRC" --out "$D/real_indoor" \
      --labels 'ground=footpath,not ground=background' --split test
}

# What makes real frames transfer, measured on CamVid alone (no synthetic data) with the
# 0006R0 sequence held out: the earlier augmentation against the one for real cameras (the
# low-camera viewpoint warp of the dashboard frames, camera effects, Dice per image), the same
# steps and seed, side by side on the 2 cores.
recipes() {
  local common=(--height "$H" --width "$W" --decoder-channels "$DECODER" --batch-size 8 --lr 2e-3
                --dice-weight 1.0 --seed 0 --threads 1 --steps "${RECIPE_STEPS:-360}" --time-limit "$TIME_LIMIT"
                --ckpt-every 50 --no-progress --resume auto --val-data "$CV_HELDOUT")
  local train=()
  for s in "${CV_TRAIN[@]}"; do train+=(--data "$s;horizon=0.45"); done
  nice -n 10 scripts/train_segmentation "${train[@]}" "${common[@]}" --output "$WORK/recipe_baseline" \
    > "$WORK/recipe_baseline.train.out" 2>&1 &
  local a=$!
  nice -n 10 scripts/train_segmentation "${train[@]}" "${common[@]}" --output "$WORK/recipe_realcam" \
    --viewpoint-p 0.5 --camera-p 0.5 --dice-per-image > "$WORK/recipe_realcam.train.out" 2>&1 &
  local b=$!
  wait $a; wait $b
  for r in recipe_baseline recipe_realcam; do
    scripts/export_onnx "$WORK/$r/last.pt" --output "$WORK/$r.onnx" --parity-data "$CV_HELDOUT" --parity-images 8
    for spec in "$CV_HELDOUT" "$D/real_indoor"; do
      [ -d "${spec%%;*}" ] || continue
      echo "$r $(basename "${spec%%;*}"): $(scripts/evaluate_segmentation --model "$WORK/$r.onnx" --data "$spec" --quiet | grep '^overall')"
    done
  done | tee "$WORK/recipes.txt"
}

train_args() {
  case $1 in
    outdoor) echo --data "$D/outdoor_train;split=train" --data "$CAMVID;split=train;$CV" \
                  --val-data "$D/outdoor_train;split=val" --val-data "$CAMVID;split=val;$CV" \
                  --epochs "$OUTDOOR_EPOCHS";;
    indoor) echo --data "$D/indoor_train;split=train" --val-data "$D/indoor_train;split=val" \
                 --epochs "$INDOOR_EPOCHS";;
  esac
}

train() {
  local pids=()
  for k in $(kinds); do
    # Word splitting of train_args is wanted (the specs hold no spaces).
    # shellcheck disable=SC2046
    nice -n 10 scripts/train_segmentation $(train_args "$k") --output "$WORK/$k" --height "$H" --width "$W" \
      --decoder-channels "$DECODER" --batch-size 8 --lr 2e-3 --dice-weight 1.0 --seed 0 \
      --threads "$THREADS" --time-limit "$TIME_LIMIT" --ckpt-every 50 --no-progress --resume auto > "$WORK/$k.train.out" 2>&1 &
    pids+=($!)
    echo "train_shipped_models: training $k (log $WORK/$k/train.log)"
  done
  for p in "${pids[@]}"; do wait "$p"; done
}

# Stage 2 of the outdoor model: the synthetic + CamVid run learnt the synthetic paths and almost
# none of CamVid's pavement (val IoU 0.04: 367 real images drowned among the synthetic ones), so
# it is fine-tuned from its weights with CamVid three times over (fresh optimizer and schedule).
# Stage 2 of the indoor model: stage 1 never saw a pane across the corridor (random worlds had
# glass side walls only) and labelled the floor seen through indoor_glass's door leaf footpath, so
# the robot drove into it; it is fine-tuned with the glass-door set added.
finetune_args() {
  case $1 in
    outdoor) echo --init-from "$WORK/outdoor/last.pt" \
                  --data "$D/outdoor_train;split=train" --data "$CAMVID;split=train;$CV" \
                  --data "$CAMVID;split=train;$CV" --data "$CAMVID;split=train;$CV" \
                  --val-data "$D/outdoor_train;split=val" --val-data "$CAMVID;split=val;$CV" \
                  --epochs "${FT_EPOCHS:-3}";;
    indoor) echo --init-from "$WORK/indoor/last.pt" \
                 --data "$D/indoor_train;split=train" --data "$D/indoor_glass_train;split=train" \
                 --val-data "$D/indoor_train;split=val" --val-data "$D/indoor_glass_train;split=val" \
                 --epochs "${INDOOR_FT_EPOCHS:-6}";;
  esac
}

finetune() {
  for k in $(kinds); do
    # shellcheck disable=SC2046
    nice -n 10 scripts/train_segmentation $(finetune_args "$k") --output "$WORK/${k}_ft" --height "$H" --width "$W" \
      --decoder-channels "$DECODER" --batch-size 8 --lr 1e-3 --warmup-steps 20 --dice-weight 1.0 --seed 1 \
      --threads "$THREADS" --time-limit "$TIME_LIMIT" --ckpt-every 50 --no-progress --resume auto > "$WORK/${k}_ft.train.out" 2>&1
  done
}

# Stage 3 of the outdoor model: stage 2 fell short on the held-out random worlds (98.30 % pixel
# accuracy, missing far, thin path ends) and on CamVid (IoU 0.544), so it is fine-tuned again
# with 320 more random worlds (outdoor_extra, four times outdoor_train) and CamVid five times over. It starts from
# stage 2's export, as the shipped model did (--init-from re-splits its folded BatchNorm,
# onnx_weights.py).
stage3() {
  [ "$WHICH" = indoor ] || outdoor_stage3
  [ "$WHICH" = outdoor ] || indoor_stage3
}

outdoor_stage3() {
  local s2=$WORK/outdoor_ft.onnx
  [ -f "$s2" ] || scripts/export_onnx "$WORK/outdoor_ft/last.pt" --output "$s2" \
      --parity-data "$CAMVID;split=val;$CV" --parity-images 16
  local cv=()
  for _ in 1 2 3 4 5; do cv+=(--data "$CAMVID;split=train;$CV"); done
  train_stage3 outdoor "$s2" \
    --data "$D/outdoor_train;split=train" --data "$D/outdoor_extra;split=train" "${cv[@]}" \
    --val-data "$D/outdoor_train;split=val" --val-data "$D/outdoor_extra;split=val" --val-data "$CAMVID;split=val;$CV"
}

# train_stage3 KIND INIT_ONNX DATA_ARGS...: the third stage's settings, shared by both models,
# into $WORK/KIND_ft3.
train_stage3() {
  local kind=$1 init=$2
  shift 2
  nice -n 10 scripts/train_segmentation --init-from "$init" "$@" \
    --output "$WORK/${kind}_ft3" --height "$H" --width "$W" --decoder-channels "$DECODER" --batch-size 8 \
    --epochs "${FT3_EPOCHS:-6}" --lr 1e-3 --warmup-steps 50 --dice-weight 1.0 --seed 2 --threads "${FT3_THREADS:-2}" \
    --time-limit "$TIME_LIMIT" --ckpt-every 50 --no-progress --resume auto > "$WORK/${kind}_ft3.train.out" 2>&1
}

# Stage 2 of the indoor model as ONNX, where the later indoor runs start: exported from its run
# here, or without that run the file as committed in 4c24c6e (the indoor model shipped before).
indoor_stage2_onnx() {
  local s2=$WORK/indoor_ft.onnx
  if [ ! -f "$s2" ]; then
    if [ -f "$WORK/indoor_ft/last.pt" ]; then
      scripts/export_onnx "$WORK/indoor_ft/last.pt" --output "$s2" --parity-data "$CAMVID;split=val;$CV" \
        --parity-images 16 >&2
    else
      git show 4c24c6e:models/footpath_indoor.onnx > "$s2.tmp" && mv "$s2.tmp" "$s2"
    fi
  fi
  echo "$s2"
}

# Stage 3 of the indoor model: stage 2 lost the table and chair legs of indoor_corners (96.7 %)
# and indoor_glass's leaf at close range; random corridors had no furniture at all. Fine-tuned
# from stage 2's export with indoor_furniture_train added. NOT SHIPPED (models/README.md, "Not
# shipped"): it is exported to $WORK/indoor_ft3.onnx and evaluated there, never written to models/.
indoor_stage3() {
  local s2
  s2=$(indoor_stage2_onnx)
  train_stage3 indoor "$s2" \
    --data "$D/indoor_train;split=train" --data "$D/indoor_glass_train;split=train" \
    --data "$D/indoor_furniture_train;split=train" \
    --val-data "$D/indoor_train;split=val" --val-data "$D/indoor_glass_train;split=val" \
    --val-data "$D/indoor_furniture_train;split=val"
  scripts/export_onnx "$WORK/indoor_ft3/last.pt" --output "$WORK/indoor_ft3.onnx" \
    --parity-data "$CAMVID;split=val;$CV" --parity-images 16 --report "$WORK/indoor_ft3.export.json"
  real_sets
  for spec in $(test_specs indoor); do
    local by=(); [ -f "$spec/sources.txt" ] && by=(--by-source)
    scripts/evaluate_segmentation --model "$WORK/indoor_ft3.onnx" --data "$spec" "${by[@]}" --quiet \
      --json "$WORK/eval_indoor_ft3_on_$(spec_name "$spec").json" | tee "$WORK/eval_indoor_ft3_on_$(spec_name "$spec").txt"
  done
}

# The last stage of each model: what export_models ships.
shipped_checkpoint() {
  case $1 in
    outdoor) echo "$WORK/outdoor_ft3/last.pt";;
    indoor) echo "$WORK/indoor_glass_weighted/last.pt";;
  esac
}

# Every evaluation reports the real sets beside the synthetic ones: CamVid's held-out sequence
# (and val, a sequence that is also in train) for the outdoor model, the real corridors for both.
test_specs() {
  case $1 in
    outdoor) echo "$D/outdoor_test" "$D/outdoor_scenarios_test" "$CV_HELDOUT" "$CAMVID;split=val;$CV" "$D/real_indoor";;
    indoor) echo "$D/indoor_test" "$D/indoor_scenarios_test" "$D/real_indoor";;
  esac
}

# What the indoor model lacks on real corridors (it calls walls, doors and people floor), measured
# by fine-tuning the shipped indoor model: synthetic corridors with camera effects alone, against
# the same plus CamVid's real streets with the whole ground plane (road and pavement) as floor:
# real photographs of what is ground and what stands on it. Scored on the real corridors (never
# trained on) and the synthetic test sets.
CV_GROUND='labels=3:1,4:1,11:ignore,*:0'
# All of CamVid (train + val) with its ground as floor, seen from a low camera: the indoor stages' streets.
CV_FLOOR=(--data "$CAMVID;split=train;$CV_GROUND;horizon=0.45" --data "$CAMVID;split=val;$CV_GROUND;horizon=0.45")
indoor_levers() {
  local s2
  s2=$(indoor_stage2_onnx)
  local common=(--init-from "$s2" --height "$H" --width "$W" --decoder-channels "$DECODER"
                --batch-size 8 --lr 1e-3 --warmup-steps 20 --dice-weight 1.0 --dice-per-image --seed 3 --threads 1
                --steps "${LEVER_STEPS:-250}" --camera-p 0.5 --viewpoint-p 0.5 --ckpt-every 50
                --no-progress --resume auto --data "$D/indoor_train;split=train" --data "$D/indoor_glass_train;split=train")
  nice -n 10 scripts/train_segmentation "${common[@]}" --output "$WORK/lever_indoor_synthetic" \
    > "$WORK/lever_indoor_synthetic.train.out" 2>&1 &
  local a=$!
  nice -n 10 scripts/train_segmentation "${common[@]}" --output "$WORK/lever_indoor_streets" "${CV_FLOOR[@]}" \
    > "$WORK/lever_indoor_streets.train.out" 2>&1 &
  local b=$!
  wait $a; wait $b
  score_levers indoor_levers "$D/real_indoor" "$D/real_indoor $D/indoor_test $D/indoor_scenarios_test" \
    lever_indoor_synthetic lever_indoor_streets
}

# score_levers TXT PARITY_SPEC "SPECS" RUN...: export each run's last checkpoint (parity on
# PARITY_SPEC) and print its overall line on each of SPECS (space-separated), into $WORK/TXT.txt.
score_levers() {
  local txt=$1 parity=$2 specs=$3
  shift 3
  for r in "$@"; do
    scripts/export_onnx "$WORK/$r/last.pt" --output "$WORK/$r.onnx" --parity-data "$parity" --parity-images 8
    for spec in $specs; do
      echo "$r $(spec_name "$spec"): $(scripts/evaluate_segmentation --model "$WORK/$r.onnx" --data "$spec" --quiet | grep '^overall')"
    done
  done | tee "$WORK/$txt.txt"
}

# The indoor model with real ground: the shipped indoor model fine-tuned on every synthetic indoor
# set (corridors, glass leaves, furniture: stage 3's data) plus CamVid's road and pavement as floor
# three times over (about 30 % of the images: indoor_levers' streets run, which moved the real
# corridors, had the synthetic sets drop 2 points in 250 steps), camera effects and the low-camera
# warp. The real corridors are the per-epoch validation, reported only: the last checkpoint is
# exported, never the best on them.
indoor_real() {
  real_sets
  local data=(--data "$D/indoor_train;split=train" --data "$D/indoor_glass_train;split=train"
              --data "$D/indoor_furniture_train;split=train")
  for _ in 1 2 3; do data+=("${CV_FLOOR[@]}"); done
  local s2
  s2=$(indoor_stage2_onnx)
  finetune_indoor indoor_real "$s2" "${REAL_LR:-1e-3}" 50 4 "${REAL_STEPS:-1200}" "${data[@]}"
}

# finetune_indoor NAME INIT LR WARMUP SEED STEPS --data ...: the indoor real-ground fine-tune
# (camera effects, low-camera warp, Dice per image, the real corridors as per-epoch validation)
# into $WORK/NAME, then exported and scored (export_and_score_indoor).
finetune_indoor() {
  local name=$1 init=$2 lr=$3 warmup=$4 seed=$5 steps=$6
  shift 6
  nice -n 10 scripts/train_segmentation --init-from "$init" --height "$H" --width "$W" \
    --decoder-channels "$DECODER" --batch-size 8 --lr "$lr" --warmup-steps "$warmup" --dice-weight 1.0 \
    --dice-per-image --seed "$seed" --threads "${REAL_THREADS:-2}" --steps "$steps" --camera-p 0.5 \
    --viewpoint-p 0.5 --ckpt-every 50 --no-progress --resume auto --time-limit "$TIME_LIMIT" "$@" \
    --val-data "$D/real_indoor" --output "$WORK/$name" > "$WORK/$name.train.out" 2>&1
  export_and_score_indoor "$name"
}

# export_and_score_indoor NAME: $WORK/NAME/last.pt to $WORK/NAME.onnx (parity-gated), scored on
# the indoor test sets and the real corridors.
export_and_score_indoor() {
  scripts/export_onnx "$WORK/$1/last.pt" --output "$WORK/$1.onnx" \
    --parity-data "$CAMVID;split=val;$CV" --parity-images 16 --report "$WORK/$1.export.json"
  for spec in $(test_specs indoor); do
    local by=(); [ -f "$spec/sources.txt" ] && by=(--by-source)
    scripts/evaluate_segmentation --model "$WORK/$1.onnx" --data "$spec" "${by[@]}" --quiet \
      --json "$WORK/eval_$1_on_$(spec_name "$spec").json" | tee "$WORK/eval_$1_on_$(spec_name "$spec").txt"
  done
}

# indoor_real weighed back towards the synthetic views it got wrong (floor seen through glass side
# walls, blank walls up close): its last checkpoint fine-tuned at a third of its learning rate with
# the corridors twice, the glass set three times and the streets twice over (16 % of the images).
indoor_balanced() {
  real_sets
  local data=(--data "$D/indoor_train;split=train" --data "$D/indoor_train;split=train"
              --data "$D/indoor_glass_train;split=train" --data "$D/indoor_glass_train;split=train"
              --data "$D/indoor_glass_train;split=train" --data "$D/indoor_furniture_train;split=train")
  for _ in 1 2; do data+=("${CV_FLOOR[@]}"); done
  finetune_indoor indoor_balanced "$WORK/indoor_real/last.pt" "${BALANCED_LR:-3e-4}" 20 6 "${BALANCED_STEPS:-500}" "${data[@]}"
}

# The shipped indoor model's last stage: indoor_balanced passed indoor_glass's door leaf nearer
# than 0.1 m in 3 of its 6 closed-loop trials with walkers (models/README.md), marking the leaf
# less from 2-2.5 m than stage 2. Its last checkpoint fine-tuned at a lower rate with the
# glass-leaf corridors four times over (34 %) and the streets once (9 %).
indoor_glass_weighted() {
  real_sets
  local data=(--data "$D/indoor_train;split=train" --data "$D/indoor_furniture_train;split=train")
  for _ in 1 2 3 4; do data+=(--data "$D/indoor_glass_train;split=train"); done
  data+=("${CV_FLOOR[@]}")
  finetune_indoor indoor_glass_weighted "$WORK/indoor_balanced/last.pt" "${GLASS_LR:-2e-4}" 20 7 "${GLASS_STEPS:-300}" "${data[@]}"
}

# Stage 5 labels more of the generated worlds' glass side walls footpath than stage 2 and touches
# two of them in the closed loop (models/README.md): its last checkpoint fine-tuned 200 steps at
# half its rate with the corridors (a fifth of their worlds have glass side walls) four times
# over, the glass leaves twice, the furniture rooms and the streets once. Measured, not shipped.
indoor_side_walls() {
  real_sets
  local data=()
  for _ in 1 2 3 4; do data+=(--data "$D/indoor_train;split=train"); done
  data+=(--data "$D/indoor_glass_train;split=train" --data "$D/indoor_glass_train;split=train"
         --data "$D/indoor_furniture_train;split=train" "${CV_FLOOR[@]}")
  finetune_indoor indoor_side_walls "$WORK/indoor_glass_weighted/last.pt" "${SIDE_LR:-1e-4}" 20 8 "${SIDE_STEPS:-200}" "${data[@]}"
  for w in indoor_glass random_indoor_905 random_indoor_908 random_indoor_911 random_indoor_913 random_indoor_900; do
    $PY scripts/check_glass_leaf --world "$w" --along-route 0.5 --model "$WORK/indoor_side_walls.onnx" | tail -n 1
  done | tee "$WORK/indoor_side_walls_panes.txt"
}

# outdoor_lever_args STEPS: into the caller's `common`, the training options the outdoor levers
# share (the shipped outdoor model fine-tuned, one thread, seed 5, the held-out sequence as val).
outdoor_lever_args() {
  common=(--init-from models/footpath_outdoor.onnx --height "$H" --width "$W" --decoder-channels "$DECODER"
          --batch-size 8 --lr 5e-4 --warmup-steps 20 --dice-weight 1.0 --seed 5 --threads 1
          --steps "$1" --ckpt-every 50 --no-progress --resume auto --time-limit "$TIME_LIMIT"
          --val-data "$CV_HELDOUT")
}

# Does dressing the simulator in real photographs move the outdoor model on real streets? The
# shipped outdoor model fine-tuned side by side (one thread each, the same steps and seed) on
# outdoor_train + CamVid without the held-out sequence, or on the same worlds dressed in tiles cut
# from those CamVid frames (make_photo_textures; the held-out sequence is never cut), scored on
# the held-out sequence and the synthetic test sets.
photo_lever() {
  local tiles=$WORK/photo_textures
  [ -d "$tiles/pavement" ] || scripts/make_photo_textures --data "$CAMVID;split=train;exclude=0006R0" \
      --data "$CAMVID;split=val" --out "$tiles"
  outdoor_sets
  mk outdoor_photo_train --kind outdoor --count 800 --seed 1 --val-fraction 0.1 --photo-textures "$tiles" --photo-p 0.7
  local common
  outdoor_lever_args "${PHOTO_STEPS:-400}"
  for s in "${CV_TRAIN[@]}"; do common+=(--data "$s"); done
  nice -n 10 scripts/train_segmentation "${common[@]}" --data "$D/outdoor_train;split=train" \
    --output "$WORK/lever_outdoor_plain" > "$WORK/lever_outdoor_plain.train.out" 2>&1 &
  local a=$!
  nice -n 10 scripts/train_segmentation "${common[@]}" --data "$D/outdoor_photo_train;split=train" \
    --output "$WORK/lever_outdoor_photo" > "$WORK/lever_outdoor_photo.train.out" 2>&1 &
  local b=$!
  wait $a; wait $b
  score_levers photo_lever "$CV_HELDOUT" "$CV_HELDOUT $D/outdoor_test $D/outdoor_scenarios_test" \
    lever_outdoor_plain lever_outdoor_photo
}

# Does the low-camera warp help the outdoor model on real frames, and does it matter where the
# warp puts the camera? photo_lever's plain run (the shipped outdoor model, outdoor_train + CamVid
# without the held-out sequence, 200 steps in its recorded run) again with CamVid's frames warped
# to a low camera half of the time: a random sideways step, or a step onto the pavement
# (--viewpoint-aim-p 1). Scored on the held-out sequence, the real corridors (real
# ground seen by a low camera) and the synthetic test sets.
viewpoint_lever() {
  outdoor_sets; real_sets
  local common
  outdoor_lever_args "${VIEW_STEPS:-200}"
  common+=(--data "$D/outdoor_train;split=train" --viewpoint-p 0.5)
  for s in "${CV_TRAIN[@]}"; do common+=(--data "$s;horizon=0.45"); done
  nice -n 10 scripts/train_segmentation "${common[@]}" \
    --output "$WORK/lever_outdoor_view" > "$WORK/lever_outdoor_view.train.out" 2>&1 &
  local a=$!
  nice -n 10 scripts/train_segmentation "${common[@]}" --viewpoint-aim-p 1 \
    --output "$WORK/lever_outdoor_aimed" > "$WORK/lever_outdoor_aimed.train.out" 2>&1 &
  local b=$!
  wait $a; wait $b
  score_levers viewpoint_lever "$CV_HELDOUT" "$CV_HELDOUT $D/real_indoor $D/outdoor_test $D/outdoor_scenarios_test" \
    lever_outdoor_view lever_outdoor_aimed
}

# The generated worlds of the navigation's generalisation runs (evaluate_navigation --random-worlds),
# ten views each: random_outdoor_920-939 (whose closed-loop failures 931 and 938 are soil and mulch
# taken for footpath) and 940-979 (not looked at before they were scored).
nav_world_sets() {
  local w1 w2
  w1=$(seq -s, -f 'random_outdoor_%g' 920 939)
  w2=$(seq -s, -f 'random_outdoor_%g' 940 979)
  mk outdoor_nav_worlds_920 --kind scenarios --scenarios "$w1" --count 200 --seed 301 --val-fraction 0
  mk outdoor_nav_worlds_940 --kind scenarios --scenarios "$w2" --count 400 --seed 302 --val-fraction 0
}

# Do more worlds on bare ground (soil, mulch: the grounds whose colours brick, paving and asphalt
# paths share) fix the grounds taken for footpath? The shipped outdoor model fine-tuned with stage
# 3's data plus 160 such worlds (seed 6), 600 steps at lr 3e-4, two threads, scored on the
# navigation's worlds, held-out bare-ground worlds (seed 103) and the usual test sets.
grounds_lever() {
  outdoor_sets; real_sets; nav_world_sets
  mk outdoor_extra --kind outdoor --count 3200 --seed 5 --val-fraction 0.05
  mk outdoor_bare_ground_train --kind outdoor --grounds soil,mulch --count 1600 --seed 6 --val-fraction 0.05
  mk outdoor_bare_ground_test --kind outdoor --grounds soil,mulch --count 240 --seed 103 --val-fraction 0
  local cv=()
  for _ in 1 2 3 4 5; do cv+=(--data "$CAMVID;split=train;$CV"); done
  nice -n 10 scripts/train_segmentation --init-from models/footpath_outdoor.onnx \
    --data "$D/outdoor_train;split=train" --data "$D/outdoor_extra;split=train" \
    --data "$D/outdoor_bare_ground_train;split=train" "${cv[@]}" \
    --val-data "$D/outdoor_bare_ground_train;split=val" --val-data "$CAMVID;split=val;$CV" \
    --output "$WORK/outdoor_grounds" --height "$H" --width "$W" --decoder-channels "$DECODER" --batch-size 8 \
    --steps "${GROUNDS_STEPS:-600}" --lr 3e-4 --warmup-steps 20 --dice-weight 1.0 --seed 8 --threads 2 \
    --time-limit "$TIME_LIMIT" --ckpt-every 50 --no-progress --resume auto > "$WORK/outdoor_grounds.train.out" 2>&1
  local specs="$D/outdoor_nav_worlds_920 $D/outdoor_nav_worlds_940 $D/outdoor_bare_ground_test $(test_specs outdoor)"
  score_levers grounds_lever "$CAMVID;split=val;$CV" "$specs" outdoor_grounds
  for spec in $specs; do
    echo "shipped $(spec_name "$spec"): $(scripts/evaluate_segmentation --model models/footpath_outdoor.onnx --data "$spec" --quiet | grep '^overall')"
  done | tee -a "$WORK/grounds_lever.txt"
}

# A short name for a spec's result files: the folder, and for CamVid its part.
spec_name() {
  case $1 in
    *prefix=0006R0*) echo camvid_0006R0;;
    *split=val*) echo "$(basename "${1%%;*}")_val";;
    *) basename "${1%%;*}";;
  esac
}

export_models() {
  # The last checkpoint, not the best on val (val does not select the model). The parity check
  # runs on real camera images (CamVid val) for both models.
  for k in $(kinds); do
    scripts/export_onnx "$(shipped_checkpoint "$k")" --output "models/footpath_$k.onnx" \
      --parity-data "$CAMVID;split=val;$CV" --parity-images 16 --report "$WORK/$k.export.json"
  done
}

evaluate() {
  for k in $(kinds); do
    real_sets
    for spec in $(test_specs "$k"); do
      name=$(spec_name "$spec")
      by=(); [ -f "${spec%%;*}/sources.txt" ] && by=(--by-source)  # per scenario (make_dataset's sources.txt)
      scripts/evaluate_segmentation --model "models/footpath_$k.onnx" --data "$spec" "${by[@]}" --quiet \
        --json "$WORK/eval_${k}_on_$name.json" | tee "$WORK/eval_${k}_on_$name.txt"
    done
  done
}

# The model card's accuracy-against-input-size table: the shipped outdoor weights exported at
# other sizes (the U-Net is fully convolutional), on the held-out worlds and CamVid val.
sizes() {
  for hw in 256x320 192x256 160x224 128x160; do
    local m=$WORK/outdoor_${hw}.onnx
    scripts/export_onnx "$(shipped_checkpoint outdoor)" --output "$m" --height "${hw%x*}" --width "${hw#*x}" \
      --parity-data "$CAMVID;split=val;$CV" --parity-images 4
    for spec in "$D/outdoor_test" "$CAMVID;split=val;$CV"; do
      echo "$hw $(basename "${spec%%;*}"): $(scripts/evaluate_segmentation --model "$m" --data "$spec" --quiet | grep '^overall')"
    done
  done | tee "$WORK/sizes.txt"
}

# The shipped indoor model's last stages: stage 2's export -> indoor_real -> indoor_balanced ->
# indoor_glass_weighted (shipped_checkpoint).
indoor_last_stages() {
  [ "$WHICH" = outdoor ] || { indoor_real; indoor_balanced; indoor_glass_weighted; }
}

mkdir -p "$WORK"
case $STAGE in
  datasets) datasets;;
  train) train;;
  finetune) finetune;;
  stage3) stage3;;
  export) export_models;;
  evaluate) evaluate;;
  sizes) sizes;;
  real) real_sets;;
  recipes) recipes;;
  indoor_levers) indoor_levers;;
  indoor_real) indoor_real;;
  indoor_balanced) indoor_balanced;;
  indoor_glass_weighted) indoor_glass_weighted;;
  indoor_side_walls) indoor_side_walls;;
  photo_lever) photo_lever;;
  viewpoint_lever) viewpoint_lever;;
  grounds_lever) grounds_lever;;
  all) datasets; train; finetune; stage3; indoor_last_stages; export_models; evaluate;;
  *) echo "usage: $0 [datasets|real|recipes|indoor_levers|indoor_real|indoor_balanced|indoor_glass_weighted|indoor_side_walls|photo_lever|viewpoint_lever|grounds_lever|train|finetune|stage3|export|evaluate|sizes|all] [outdoor|indoor|both]" >&2; exit 2;;
esac
