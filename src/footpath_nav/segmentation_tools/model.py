"""The footpath U-Net (ResNet18 encoder, segmentation_models_pytorch) and its checkpoints."""

import hashlib
import os

import torch

DEFAULT_DECODER = (256, 128, 64, 32, 16)   # smp's default decoder_channels
SLIM_DECODER = (64, 32, 16, 16, 8)


def parse_channels(text):
    """'64,32,16,16,8' -> (64, 32, 16, 16, 8); 'default' / 'slim' are accepted too."""
    if text in ("default", "smp"):
        return DEFAULT_DECODER
    if text == "slim":
        return SLIM_DECODER
    values = tuple(int(v) for v in text.split(","))
    if len(values) != 5 or min(values) <= 0:
        raise ValueError("decoder channels must be 5 positive integers, e.g. 64,32,16,16,8; got %r" % text)
    return values


def build_model(decoder_channels=SLIM_DECODER, classes=2, encoder="resnet18"):
    """U-Net with a randomly initialised encoder (no pretrained weights can be downloaded here)."""
    import segmentation_models_pytorch as smp
    return smp.Unet(encoder_name=encoder, encoder_weights=None, classes=classes,
                    decoder_channels=tuple(decoder_channels))


def model_config(args_like):
    return {
        "encoder": args_like["encoder"],
        "decoder_channels": list(args_like["decoder_channels"]),
        "classes": 2,
        "input_height": int(args_like["input_height"]),
        "input_width": int(args_like["input_width"]),
    }


def load_checkpoint(path, map_location="cpu"):
    """-> (model in eval mode, checkpoint dict). The dict's 'config' has the architecture,
    input size and normalisation the model was trained with."""
    ckpt = torch.load(path, map_location=map_location)
    if not isinstance(ckpt, dict) or "model" not in ckpt or "config" not in ckpt:
        raise ValueError("%s is not a checkpoint of scripts/train_segmentation" % path)
    cfg = ckpt["config"]
    model = build_model(cfg["decoder_channels"], cfg.get("classes", 2), cfg.get("encoder", "resnet18"))
    model.load_state_dict(ckpt["model"])
    model.eval()
    return model, ckpt


def file_sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def atomic_save(obj, path):
    tmp = path + ".tmp"
    torch.save(obj, tmp)
    os.replace(tmp, path)
