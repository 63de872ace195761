#!/usr/bin/env bash
# The worked example of docs/training.md, end to end: real street frames (CamVid's sequence 0006R0,
# where the shipped outdoor model finds a third of the pavement) played as a camera bag, frames
# extracted, pre-labelled by the shipped model, "corrected" (CamVid's own labels stand in for the
# person), imported, the shipped model fine-tuned on half of the frames and evaluated on the other
# half before and after.
#
#   bash scripts/training_example.sh [STEPS]      (default 150 fine-tuning steps, ~10 min on 2 cores; 0: labels only)
#
# Writes to $WORK (default output/training_example); never to models/.
set -eo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="$PWD/src${PYTHONPATH:+:$PYTHONPATH}"  # the footpath_nav package of this tree
STEPS=${1:-150}
WORK=${WORK:-output/training_example}
CAMVID=${CAMVID:-../shared/data/camvid}
MODEL=${MODEL:-models/footpath_outdoor.onnx}
PY=.venv/bin/python
mkdir -p "$WORK"

# 1. A camera bag: the sequence's 101 frames at 1 Hz on /camera/color/image_raw (rgb8).
[ -f "$WORK/street.bag" ] || $PY - "$CAMVID" "$WORK/street.bag" <<'PY'
import os, sys
import cv2, rosbag, rospy
from sensor_msgs.msg import Image
camvid, out = sys.argv[1], sys.argv[2]
stems = sorted(l.split()[1] for l in open(os.path.join(camvid, "splits.txt")) if l.split()[1].startswith("0006R0"))
with rosbag.Bag(out, "w") as bag:
    for i, stem in enumerate(stems):
        rgb = cv2.cvtColor(cv2.imread(os.path.join(camvid, "images", stem + ".jpg")), cv2.COLOR_BGR2RGB)
        m = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="rgb8", step=rgb.shape[1] * 3, data=rgb.tobytes())
        m.header.stamp = rospy.Time(1000 + i)
        m.header.frame_id = "camera_color_optical_frame"
        bag.write("/camera/color/image_raw", m, m.header.stamp)
print("training_example: %d frames in %s" % (len(stems), out))
PY

# 2. Frames to label: one per second of bag time, near-duplicates skipped.
rm -rf "$WORK/frames"
scripts/extract_frames "$WORK/street.bag" --topic /camera/color/image_raw --every 1.0 --out "$WORK/frames"

# 3. Pre-labels: the shipped model's masks as LabelMe polygons next to each frame.
scripts/prelabel_frames "$WORK/frames/images" --model "$MODEL"
scripts/import_labels --labelme "$WORK/frames/images" --out "$WORK/prelabels" --labels 'ground=footpath,not ground=background' \
  --unlabelled background

# 4. The person's corrections: here CamVid's own labels (pavement = ground) written over the
#    pre-labels as LabelMe polygons, with the pixels CamVid leaves unlabelled left unlabelled.
$PY - "$CAMVID" "$WORK/frames" <<'PY'
import csv, json, os, sys
import cv2
from footpath_nav.segmentation_tools import labels as L
camvid, frames = sys.argv[1], sys.argv[2]
stems = sorted(l.split()[1] for l in open(os.path.join(camvid, "splits.txt")) if l.split()[1].startswith("0006R0"))
rows = list(csv.DictReader(open(os.path.join(frames, "frames.csv"))))
for row in rows:
    stem = stems[int(round(float(row["stamp"]))) - 1000]
    truth = cv2.imread(os.path.join(camvid, "masks", stem + ".png"), cv2.IMREAD_UNCHANGED)
    path = os.path.join(frames, "images", row["stem"] + ".json")
    doc = json.load(open(path))
    shapes = L.mask_to_shapes(truth == 4)
    unl = L.mask_to_shapes(truth == 11, "unlabelled", "hole")   # outlines only: holes stay unlabelled
    doc["shapes"] = shapes + [s for s in unl if s["label"] == "unlabelled"]
    json.dump(doc, open(path, "w"), indent=1)
print("training_example: %d frames corrected" % len(rows))
PY
scripts/import_labels --labelme "$WORK/frames/images" --out "$WORK/mine" \
  --labels 'ground=footpath,not ground=background,unlabelled=ignore' --unlabelled background

# 5. Even frames to train on, odd frames to test on.
$PY - "$WORK/mine" <<'PY'
import os, sys
root = sys.argv[1]
stems = sorted(os.path.splitext(n)[0] for n in os.listdir(os.path.join(root, "images")))
with open(os.path.join(root, "splits.txt"), "w") as f:
    f.writelines("%s %s\n" % ("train" if i % 2 == 0 else "test", s) for i, s in enumerate(stems))
PY
echo "training_example: pre-labels against the corrected labels (what the person had to fix):"
scripts/evaluate_segmentation --predictions "$WORK/prelabels/masks" --data "$WORK/mine" --quiet | grep '^overall'

# 6. Fine-tune the shipped model, export with the parity gate, evaluate before and after.
[ "$STEPS" -gt 0 ] || exit 0
nice -n 10 scripts/train_segmentation --init-from "$MODEL" --data "$WORK/mine;split=train;horizon=0.45" \
  --val-data "$WORK/mine;split=test" --output "$WORK/finetune" --height 160 --width 224 --batch-size 8 \
  --epochs $(( (STEPS + 5) / 6 )) --max-steps "$STEPS" --lr 5e-4 --warmup-steps 10 --dice-weight 1.0 --dice-per-image \
  --viewpoint-p 0.3 --camera-p 0.5 --seed 0 --threads 2 --no-progress --resume auto
scripts/export_onnx "$WORK/finetune/last.pt" --output "$WORK/mine.onnx" --parity-data "$WORK/mine;split=test" \
  --parity-images 8
for m in "$MODEL" "$WORK/mine.onnx"; do
  echo "training_example: $m on the test frames: $(scripts/evaluate_segmentation --model "$m" --data "$WORK/mine;split=test" --quiet | grep '^overall')"
done
