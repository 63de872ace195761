"""scripts/import_labels: LabelMe JSON or CVAT XML polygons -> a training folder (images/, masks/)."""

import argparse
import os
import sys

import cv2

from . import IGNORE
from . import labels as L
from .data import DatasetError

DESCRIPTION = """Turn hand labels into the dataset folder format every tool here reads
(OUT/images/STEM.png, OUT/masks/STEM.png, OUT/label_map.txt, OUT/splits.txt):

  import_labels --labelme DIR_OR_FILES... --out OUT --labels 'ground=footpath,not ground=background'
  import_labels --cvat annotations.xml --images IMAGES_DIR --out OUT --labels 'sidewalk=footpath,*=background'

--labels maps each shape label to footpath, background or ignore ("*" for every other label;
without it an unknown label is an error naming the file and the shape). Shapes are drawn in
order, later over earlier (CVAT: by z_order). Pixels under no shape are ignored in training and
evaluation (--unlabelled background to count them as background). Every file is checked before
anything is written: a missing image, an unknown label or a polygon outside its image stops the
import with the file and the shape named."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="import_labels", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--labelme", nargs="+", metavar="PATH", help="LabelMe JSON files, or folders of them")
    src.add_argument("--cvat", metavar="XML", help="a CVAT 'for images 1.1' annotations.xml")
    ap.add_argument("--images", help="folder of the CVAT task's images (with --cvat)")
    ap.add_argument("--out", required=True, help="dataset folder to write (created; existing stems are replaced)")
    ap.add_argument("--labels", required=True, metavar="MAP",
                    help="LABEL=footpath|background|ignore,...; '*' for all other labels")
    ap.add_argument("--unlabelled", choices=("ignore", "background"), default="ignore",
                    help="what pixels under no shape are (default ignore)")
    ap.add_argument("--split", default="train", help="split name written to OUT/splits.txt (default train)")
    args = ap.parse_args(argv)
    if args.cvat and not args.images:
        ap.error("--cvat needs --images (the folder holding the task's images)")
    return args


def labelme_files(paths):
    files = []
    for p in paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, n) for n in os.listdir(p) if n.lower().endswith(".json"))
        elif os.path.exists(p):
            files.append(p)
        else:
            raise DatasetError("%s: no such file or folder" % p)
    if not files:
        raise DatasetError("no LabelMe .json files in %s" % ", ".join(paths))
    return files


def import_items(items, label_map, out, unlabelled=IGNORE, split="train"):
    """Check every item (image readable, labels known, shapes inside), then write them.
    -> list of stems written. Raises DatasetError before writing anything."""
    ready, seen = [], {}
    for item in items:
        rgb = item.load_rgb()
        mask = L.rasterise(item, label_map, unlabelled)
        if item.name in seen:
            raise DatasetError("%s and %s: two images named %r" % (seen[item.name], item.source, item.name))
        seen[item.name] = item.source
        ready.append((item.name, rgb, mask))
    os.makedirs(os.path.join(out, "images"), exist_ok=True)
    os.makedirs(os.path.join(out, "masks"), exist_ok=True)
    for stem, rgb, mask in ready:
        cv2.imwrite(os.path.join(out, "images", stem + ".png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        cv2.imwrite(os.path.join(out, "masks", stem + ".png"), mask)
    L.write_folder_label_map(out)
    splits_path = os.path.join(out, "splits.txt")
    lines = {}
    if os.path.exists(splits_path):
        with open(splits_path) as f:
            for line in f:
                parts = line.split()
                if len(parts) >= 2:
                    lines[parts[1]] = parts[0]
    for stem, _, _ in ready:
        lines[stem] = split
    with open(splits_path, "w") as f:
        f.writelines("%s %s\n" % (sp, st) for st, sp in sorted(lines.items()))
    return [stem for stem, _, _ in ready]


def main(argv=None):
    args = parse_args(argv)
    try:
        label_map = L.ShapeLabelMap(args.labels)
        if args.labelme:
            items = [L.read_labelme(f) for f in labelme_files(args.labelme)]
        else:
            items = L.read_cvat(args.cvat, args.images)
        stems = import_items(items, label_map, args.out, IGNORE if args.unlabelled == "ignore" else 0, args.split)
    except (DatasetError, ValueError) as e:
        print("import_labels: error: %s" % e, file=sys.stderr)
        return 2
    print("import_labels: %d images to %s (split %s)" % (len(stems), args.out, args.split))
    return 0
