"""Trainable weights back from an exported model, so that a shipped ONNX can be fine-tuned when
its training checkpoint is gone (`train_segmentation --init-from MODEL.onnx`).

The export runs in eval mode with constant folding, which folds every BatchNorm into the Conv
before it: the ONNX holds W' = W * gamma / sigma and b' = beta - mu * gamma / sigma, and the four
BatchNorm numbers cannot be told apart any more. Loading W', b' with an identity BatchNorm gives
the exported function in eval mode, but training normalises by the batch's statistics, which
would then be W'x's own mean and variance instead of 0 and 1: the first step would throw the
learnt function away. So the BatchNorm is re-split on calibration images: with m, v the
per-channel mean and variance of W'x over them, running_mean = m, running_var = v,
gamma = sqrt(v + eps) and beta = m + b'. In eval mode that is W'x + b' again (exactly, up to
rounding); in training, on batches like the calibration images, it is close to it.
"""

import json

import numpy as np


class OnnxWeightsError(ValueError):
    pass


def onnx_config(onnx_model):
    """The training config export_onnx wrote into the metadata ('footpath_nav' key)."""
    meta = {p.key: p.value for p in onnx_model.metadata_props}
    if "footpath_nav" not in meta:
        raise OnnxWeightsError("no 'footpath_nav' metadata: not a model written by scripts/export_onnx")
    return json.loads(meta["footpath_nav"])


def _conv_bn_pairs(model, torch):
    """[(conv, batchnorm or None)] in registration order, which is also the order the convs run
    in (torchvision's BasicBlock runs conv1, conv2, then downsample; smp's decoder conv1, conv2)."""
    pairs = []
    for m in model.modules():
        if isinstance(m, torch.nn.Conv2d):
            pairs.append([m, None])
        elif isinstance(m, torch.nn.BatchNorm2d):
            if not pairs or pairs[-1][1] is not None:
                raise OnnxWeightsError("a BatchNorm2d that does not follow a Conv2d")
            pairs[-1][1] = m
    return pairs


def load_onnx_weights(path, calibration_inputs=None):
    """-> (model in train mode, config). calibration_inputs: an iterable of Nx3xHxW float tensors
    (normalised as the network input) on which BatchNorm is re-split; None leaves an identity
    BatchNorm (eval-mode equivalent only). Raises OnnxWeightsError when the graph does not match
    the U-Net its metadata names."""
    import onnx
    import torch
    from onnx import numpy_helper
    from .model import build_model

    onnx_model = onnx.load(path)
    cfg = onnx_config(onnx_model)
    model = build_model(cfg["decoder_channels"], cfg.get("classes", 2), cfg.get("encoder", "resnet18"))
    inits = {i.name: numpy_helper.to_array(i) for i in onnx_model.graph.initializer}
    convs = [n for n in onnx_model.graph.node if n.op_type == "Conv"]
    pairs = _conv_bn_pairs(model, torch)
    if len(convs) != len(pairs):
        raise OnnxWeightsError("%s has %d Conv nodes, the U-Net of its metadata %d" % (path, len(convs), len(pairs)))
    folded_bias = []
    with torch.no_grad():
        for k, (node, (conv, bn)) in enumerate(zip(convs, pairs)):
            if len(node.input) < 3 or node.input[1] not in inits or node.input[2] not in inits:
                raise OnnxWeightsError("Conv node %d (%s) has no constant weight and bias" % (k, node.name))
            w, b = np.array(inits[node.input[1]]), np.array(inits[node.input[2]])
            if tuple(w.shape) != tuple(conv.weight.shape):
                raise OnnxWeightsError("Conv node %d (%s): weight %s, the model's conv %s" %
                                       (k, node.name, tuple(w.shape), tuple(conv.weight.shape)))
            conv.weight.copy_(torch.from_numpy(w))
            if bn is None:
                if conv.bias is None:
                    raise OnnxWeightsError("Conv node %d: a bias where the model's conv has none" % k)
                conv.bias.copy_(torch.from_numpy(b))
            else:
                bn.weight.fill_(1.0)
                bn.bias.copy_(torch.from_numpy(b))
                bn.running_mean.zero_()
                bn.running_var.fill_(1.0 - bn.eps)
            folded_bias.append(torch.from_numpy(b))
    if calibration_inputs is not None:
        _resplit_batchnorm(model, pairs, folded_bias, calibration_inputs, torch)
    model.train()
    return model, cfg


def _resplit_batchnorm(model, pairs, folded_bias, inputs, torch):
    sums, sqs, counts, hooks = {}, {}, {}, []

    def hook(k):
        def fn(_module, _inp, out):
            o = out.detach().double()
            sums[k] = sums.get(k, 0) + o.sum(dim=(0, 2, 3))
            sqs[k] = sqs.get(k, 0) + (o * o).sum(dim=(0, 2, 3))
            counts[k] = counts.get(k, 0) + o.numel() // o.shape[1]
        return fn

    for k, (conv, bn) in enumerate(pairs):
        if bn is not None:
            hooks.append(conv.register_forward_hook(hook(k)))
    model.eval()
    with torch.no_grad():
        for x in inputs:
            model(x)
    for h in hooks:
        h.remove()
    if not counts:
        raise OnnxWeightsError("no calibration images")
    with torch.no_grad():
        for k, (conv, bn) in enumerate(pairs):
            if bn is None:
                continue
            m = sums[k] / counts[k]
            v = (sqs[k] / counts[k] - m * m).clamp_min(0)
            bn.running_mean.copy_(m.float())
            bn.running_var.copy_(v.float())
            bn.weight.copy_(torch.sqrt(v + bn.eps).float())
            bn.bias.copy_((m + folded_bias[k].double()).float())
