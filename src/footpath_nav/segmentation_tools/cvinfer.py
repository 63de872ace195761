"""OpenCV DNN inference with the pre- and post-processing of the C++ Segmenter
(src/perception/segmentation_io.cpp): resize (INTER_AREA when shrinking both sides, else
INTER_LINEAR) -> RGB (v/255 - mean)/std NCHW blob -> logits -> decision margin in log space ->
bilinear resize of the margin to the mask size -> footpath where margin >= 0."""

import json
import math

import cv2
import numpy as np

from . import FOOTPATH_CLASS, MEAN, STD


def resize_like_segmenter(image, width, height):
    if image.shape[1] == width and image.shape[0] == height:
        return image
    shrinking = width < image.shape[1] and height < image.shape[0]
    return cv2.resize(image, (width, height), interpolation=cv2.INTER_AREA if shrinking else cv2.INTER_LINEAR)


def make_blob(rgb, width, height, mean=MEAN, std=STD):
    """rgb: HxWx3 uint8 RGB -> 1x3xHxW float32, as makeInputBlob()."""
    resized = resize_like_segmenter(rgb, width, height).astype(np.float32)
    mean = np.asarray(mean, np.float32)
    std = np.asarray(std, np.float32)
    scale = 1.0 / (255.0 * std)
    offset = -mean / std
    blob = resized * scale + offset
    return np.ascontiguousarray(blob.transpose(2, 0, 1)[None], dtype=np.float32)


def margin_from_logits(logits, footpath_class=FOOTPATH_CLASS, threshold=0.5):
    """logits: CxHxW -> HxW margin, >= 0 where P(footpath) >= threshold (as scoresToMask())."""
    logits = np.asarray(logits, np.float32)
    if logits.shape[0] == 1:
        return logits[0] - math.log(threshold / (1.0 - threshold))
    top = logits.max(axis=0)
    lse = top + np.log(np.exp(logits - top).sum(axis=0))
    return logits[footpath_class] - lse - math.log(threshold)


def mask_from_logits(logits, size_wh=None, footpath_class=FOOTPATH_CLASS, threshold=0.5):
    """-> HxW bool footpath mask at size_wh (width, height), or at the logits' size."""
    margin = margin_from_logits(logits, footpath_class, threshold)
    if size_wh is not None and (margin.shape[1], margin.shape[0]) != tuple(size_wh):
        margin = cv2.resize(margin, tuple(size_wh), interpolation=cv2.INTER_LINEAR)
    return margin >= 0


def onnx_metadata(path):
    """The metadata_props export_onnx writes (input size, normalisation, ...), {} if none."""
    try:
        import onnx
    except ImportError:
        return {}
    model = onnx.load(path, load_external_data=False)
    meta = {p.key: p.value for p in model.metadata_props}
    if "footpath_nav" in meta:
        try:
            return json.loads(meta["footpath_nav"])
        except ValueError:
            return {}
    return {}


def onnx_input_size(path):
    """(width, height) of the fixed input shape of an ONNX model, or None when not fixed."""
    try:
        import onnx
    except ImportError:
        return None
    model = onnx.load(path, load_external_data=False)
    dims = model.graph.input[0].type.tensor_type.shape.dim
    if len(dims) == 4 and all(d.dim_value > 0 for d in dims[2:]):
        return int(dims[3].dim_value), int(dims[2].dim_value)
    return None


class CvSegmenter:
    def __init__(self, model_path, width, height, threads=2, mean=MEAN, std=STD,
                 footpath_class=FOOTPATH_CLASS, threshold=0.5):
        cv2.setNumThreads(int(threads))
        self.net = cv2.dnn.readNetFromONNX(model_path)
        self.net.setPreferableBackend(cv2.dnn.DNN_BACKEND_OPENCV)
        self.net.setPreferableTarget(cv2.dnn.DNN_TARGET_CPU)
        self.width, self.height = int(width), int(height)
        self.mean, self.std = mean, std
        self.footpath_class, self.threshold = footpath_class, threshold

    def logits_from_blob(self, blob):
        self.net.setInput(blob)
        return self.net.forward()[0]

    def logits(self, rgb):
        return self.logits_from_blob(make_blob(rgb, self.width, self.height, self.mean, self.std))

    def mask(self, rgb):
        """-> bool footpath mask at the image's size."""
        return mask_from_logits(self.logits(rgb), (rgb.shape[1], rgb.shape[0]), self.footpath_class, self.threshold)
