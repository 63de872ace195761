"""Export for OpenCV 4.6 DNN and the parity check that is part of every export.

OpenCV 4.6's ONNX importer needs: a fixed input shape, float32 initialisers (no FP16), and no
Identity nodes (which the legacy exporter can leave behind, e.g. around BatchNorm); the legacy
exporter of torch 1.13 at opset 11 gives a graph it loads."""

import json
import os

import numpy as np

from . import FOOTPATH_CLASS, MEAN, STD
from .cvinfer import CvSegmenter, make_blob, margin_from_logits

OPSET = 11
MAX_LOGIT_DIFF = 1e-3
MIN_MASK_AGREEMENT = 0.999


class ExportError(RuntimeError):
    pass


def check_size(width, height):
    if width <= 0 or height <= 0 or width % 32 or height % 32:
        raise ExportError("input size %dx%d (WxH): both sides must be positive multiples of 32 "
                          "(the U-Net downsamples 5 times)" % (width, height))


def strip_identity(model):
    """Remove Identity nodes by rewiring their consumers (and graph outputs) to their input."""
    graph = model.graph
    output_names = {o.name for o in graph.output}
    removed = 0
    for node in list(graph.node):
        if node.op_type != "Identity":
            continue
        src, dst = node.input[0], node.output[0]
        if dst in output_names:
            # Rename the producer's output instead, so the graph output keeps its name.
            for other in graph.node:
                for i, name in enumerate(other.output):
                    if name == src:
                        other.output[i] = dst
                for i, name in enumerate(other.input):
                    if name == src and other is not node:
                        other.input[i] = dst
        else:
            for other in graph.node:
                for i, name in enumerate(other.input):
                    if name == dst:
                        other.input[i] = src
        graph.node.remove(node)
        removed += 1
    return removed


def check_opencv_compatible(model):
    """Raise ExportError when the graph has what OpenCV 4.6 rejects."""
    from onnx import TensorProto
    problems = []
    for init in model.graph.initializer:
        if init.data_type == TensorProto.FLOAT16:
            problems.append("FP16 initialiser %s" % init.name)
    for node in model.graph.node:
        if node.op_type == "Identity":
            problems.append("Identity node %s" % node.name)
    dims = model.graph.input[0].type.tensor_type.shape.dim
    if len(dims) != 4 or any(d.dim_value <= 0 for d in dims):
        problems.append("input shape is not fixed")
    if problems:
        raise ExportError("ONNX graph not loadable by OpenCV 4.6 DNN: " + "; ".join(problems[:10]))


def export(model, path, width, height, metadata=None, opset=OPSET):
    """model: torch module (moved to CPU, eval mode). Writes path; returns the number of Identity
    nodes stripped."""
    import onnx
    import torch
    check_size(width, height)
    model = model.cpu().eval()
    dummy = torch.zeros(1, 3, height, width, dtype=torch.float32)
    tmp = path + ".export.tmp"
    import warnings
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore", torch.jit.TracerWarning)   # smp's size check, constant here
        torch.onnx.export(model, dummy, tmp, opset_version=opset, do_constant_folding=True,
                          input_names=["input"], output_names=["logits"], dynamic_axes=None,
                          training=torch.onnx.TrainingMode.EVAL)
    onnx_model = onnx.load(tmp)
    os.remove(tmp)
    removed = strip_identity(onnx_model)
    if metadata is not None:
        del onnx_model.metadata_props[:]
        prop = onnx_model.metadata_props.add()
        prop.key, prop.value = "footpath_nav", json.dumps(metadata, sort_keys=True)
    onnx.checker.check_model(onnx_model)
    check_opencv_compatible(onnx_model)
    onnx.save(onnx_model, path)
    return removed


def parity_check(model, onnx_path, images, width, height, threads=2, mean=MEAN, std=STD,
                 footpath_class=FOOTPATH_CLASS, max_logit_diff=MAX_LOGIT_DIFF,
                 min_mask_agreement=MIN_MASK_AGREEMENT):
    """OpenCV DNN against PyTorch on the same blobs (images: list of HxWx3 uint8 RGB).
    -> dict of results, with 'passed'. Masks compared at the network's output size."""
    import torch
    if not images:
        raise ExportError("parity check: no images")
    seg = CvSegmenter(onnx_path, width, height, threads=threads, mean=mean, std=std)
    model = model.cpu().eval()
    worst, agree, total = 0.0, 0, 0
    per_image = []
    for rgb in images:
        blob = make_blob(rgb, width, height, mean, std)
        with torch.no_grad():
            ref = model(torch.from_numpy(blob)).numpy()[0]
        out = seg.logits_from_blob(blob)
        if out.shape != ref.shape:
            raise ExportError("parity check: OpenCV output %s, PyTorch %s" % (out.shape, ref.shape))
        diff = float(np.abs(out - ref).max())
        m_ref = margin_from_logits(ref, footpath_class) >= 0
        m_out = margin_from_logits(out, footpath_class) >= 0
        same = int((m_ref == m_out).sum())
        worst = max(worst, diff)
        agree += same
        total += m_ref.size
        per_image.append((diff, same / m_ref.size))
    agreement = agree / total
    return {
        "images": len(images),
        "max_abs_logit_diff": worst,
        "mask_agreement": agreement,
        "max_logit_diff_limit": max_logit_diff,
        "min_mask_agreement_limit": min_mask_agreement,
        "passed": bool(worst <= max_logit_diff and agreement >= min_mask_agreement),
    }
