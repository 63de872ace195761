"""The training smoke run (two steps on tiny images), determinism, resume, and the export of its
result with the parity check (OpenCV DNN vs PyTorch), then evaluation of the exported model."""

import json
import os
import subprocess

import onnx
import pytest
import torch

from seg_fixtures import REPO
from footpath_nav.segmentation_tools import evaluate as E
from footpath_nav.segmentation_tools import export as X
from footpath_nav.segmentation_tools import train as T
from footpath_nav.segmentation_tools.model import load_checkpoint

SIZE = ["--height", "64", "--width", "96"]


def train(data, out, *extra):
    args = ["--data", data + ";split=train", "--val-data", data + ";split=val", "--output", str(out),
            "--batch-size", "2", "--epochs", "2", "--seed", "1", "--threads", "1", "--no-progress",
            "--log-every", "1", "--warmup-steps", "2", "--dice-weight", "1.0"] + SIZE + list(extra)
    assert T.main(args) == 0
    return out


def weights(path):
    return torch.load(path, map_location="cpu")["model"]


def same_weights(a, b):
    return all(torch.equal(a[k], b[k]) for k in a)


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    from seg_fixtures import write_dataset
    root = tmp_path_factory.mktemp("smoke")
    data = write_dataset(str(root / "data"))
    out = train(data, root / "run", "--max-steps", "2")
    return data, out


def test_smoke_two_steps(smoke):
    data, out = smoke
    ckpt = torch.load(out / "last.pt", map_location="cpu")
    assert ckpt["step"] == 2
    assert ckpt["config"]["input_height"] == 64 and ckpt["config"]["decoder_channels"] == [64, 32, 16, 16, 8]
    assert ckpt["config"]["pretrained"] is False
    log = (out / "train.log").read_text()
    assert "step 2/4" in log and "stopped by --max-steps 2" in log
    assert json.loads((out / "history.json").read_text())[0]["step"] == 2   # the end of epoch 1 (2 steps)
    assert (out / "best.pt").exists()


def test_steps_instead_of_epochs(smoke, tmp_path):
    """--steps 3 on 4 training images at batch 2: one and a half epochs, the schedule over 3 steps."""
    data, _ = smoke
    out = train(data, tmp_path / "steps", "--steps", "3", "--viewpoint-p", "0.5", "--camera-p", "0.5",
                "--dice-per-image")
    log = (out / "train.log").read_text()
    assert "3 steps in all" in log and "step 3/3" in log and "done at step 3/3" in log
    assert torch.load(out / "last.pt", map_location="cpu")["step"] == 3


def test_deterministic_and_resume_equals_uninterrupted(smoke, tmp_path):
    data, out = smoke
    again = train(data, tmp_path / "again", "--max-steps", "2")
    assert same_weights(weights(out / "last.pt"), weights(again / "last.pt"))
    part = train(data, tmp_path / "part", "--max-steps", "1")
    assert torch.load(part / "last.pt")["step"] == 1
    train(data, tmp_path / "part", "--max-steps", "2", "--resume", "auto")
    assert "resumed from" in (part / "train.log").read_text()
    assert same_weights(weights(out / "last.pt"), weights(part / "last.pt"))


def test_init_from_takes_the_weights_with_a_fresh_schedule(smoke, tmp_path):
    # Fine-tuning (train_shipped_models.sh: the outdoor model on CamVid after the synthetic set):
    # the weights come from the checkpoint; the step count, optimizer and schedule start afresh.
    # lr 0 keeps the weights as they were loaded.
    data, out = smoke
    run = train(data, tmp_path / "ft", "--max-steps", "1", "--lr", "0", "--init-from", str(out / "last.pt"))
    ckpt = torch.load(run / "last.pt", map_location="cpu")
    assert ckpt["step"] == 1  # not 3: a fresh schedule
    log = (run / "train.log").read_text()
    assert "initialised from the weights of" in log and "resumed" not in log
    src = weights(out / "last.pt")
    params = [k for k in src if "running_" not in k and "num_batches" not in k]  # BatchNorm statistics move
    assert all(torch.equal(src[k], ckpt["model"][k]) for k in params)
    scratch = weights(train(data, tmp_path / "scratch", "--max-steps", "1", "--lr", "0") / "last.pt")
    assert not all(torch.equal(src[k], scratch[k]) for k in params)  # not the seed's own initial weights


def test_resume_refuses_other_architecture(smoke, tmp_path):
    data, out = smoke
    args = ["--data", data, "--output", str(tmp_path / "x"), "--resume", str(out / "last.pt"),
            "--decoder-channels", "default", "--no-progress"] + SIZE
    assert T.main(args) == 2
    assert "decoder_channels" in (tmp_path / "x" / "train.log").read_text()


def test_export_passes_parity_and_evaluates(smoke, tmp_path, capsys):
    data, out = smoke
    onnx_path = tmp_path / "m.onnx"
    report = tmp_path / "parity.json"
    rc = X.main([str(out / "last.pt"), "--output", str(onnx_path), "--parity-data", data, "--report", str(report)])
    assert rc == 0, capsys.readouterr().err
    res = json.loads(report.read_text())
    assert res["passed"] and res["images"] == 6
    assert res["max_abs_logit_diff"] <= 1e-3 and res["mask_agreement"] >= 0.999
    m = onnx.load(str(onnx_path))
    assert not [n for n in m.graph.node if n.op_type == "Identity"]
    assert all(i.data_type == onnx.TensorProto.FLOAT for i in m.graph.initializer)
    dims = [d.dim_value for d in m.graph.input[0].type.tensor_type.shape.dim]
    assert dims == [1, 3, 64, 96]
    meta = json.loads({p.key: p.value for p in m.metadata_props}["footpath_nav"])
    assert meta["input_width"] == 96 and meta["footpath_class"] == 1 and meta["pretrained"] is False

    # evaluate the exported model through OpenCV DNN (the input size from its metadata)
    ev = tmp_path / "eval.json"
    assert E.main(["--model", str(onnx_path), "--data", data + ";split=val", "--json", str(ev), "--quiet"]) == 0
    summary = json.loads(ev.read_text())
    assert summary["overall"]["images"] == 2 and summary["info"]["input_width"] == 96
    assert 0.0 <= summary["overall"]["pooled"]["pixel_accuracy"] <= 1.0
    # a model exported at one size refuses another with a clear message
    assert E.main(["--model", str(onnx_path), "--data", data, "--width", "128", "--height", "64"]) == 2
    assert "fixed input of 96x64" in capsys.readouterr().err


def test_export_fails_when_parity_fails(smoke, tmp_path, capsys):
    data, out = smoke
    onnx_path = tmp_path / "bad.onnx"
    rc = X.main([str(out / "last.pt"), "--output", str(onnx_path), "--parity-data", data, "--max-logit-diff", "-1"])
    assert rc == 1
    assert "FAILED" in capsys.readouterr().err
    assert not onnx_path.exists()


def test_export_rejects_size_not_multiple_of_32(smoke, tmp_path, capsys):
    data, out = smoke
    rc = X.main([str(out / "last.pt"), "--output", str(tmp_path / "m.onnx"), "--parity-data", data,
                 "--width", "100"])
    assert rc == 1
    assert "multiples of 32" in capsys.readouterr().err


def test_export_at_other_size_and_cli_help(smoke, tmp_path):
    """The exported size may differ from the training size (the U-Net is fully convolutional);
    and the three executables answer --help from a shell with the package on PYTHONPATH (as
    `source install/setup.bash` gives) and Debian's python3 first (through the .venv re-exec)."""
    data, out = smoke
    onnx_path = tmp_path / "m128.onnx"
    assert X.main([str(out / "last.pt"), "--output", str(onnx_path), "--parity-data", data,
                   "--width", "128", "--height", "96", "--parity-images", "2"]) == 0
    model, _ = load_checkpoint(str(out / "last.pt"))
    assert not model.training
    for name in ("train_segmentation", "export_onnx", "evaluate_segmentation"):
        res = subprocess.run([os.path.join(REPO, "scripts", name), "--help"], capture_output=True, text=True,
                             env=dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""),
                                      PYTHONPATH=os.path.join(REPO, "src")))
        assert res.returncode == 0 and "usage: " + name in res.stdout, res.stderr


def test_soft_dice_loss():
    y = torch.tensor([[[1, 0], [255, 1]]])
    perfect = torch.tensor([[[[-20.0, 20.0], [0.0, -20.0]], [[20.0, -20.0], [0.0, 20.0]]]])
    assert float(T.soft_dice(perfect, y, torch)) == pytest.approx(0.0, abs=1e-6)
    wrong = -perfect
    # footpath pixels (0,0),(1,1) get p=0, background (0,1) p=1, the ignored one is left out:
    # 1 - (2*0 + 1) / (1 + 2 + 1)
    assert float(T.soft_dice(wrong, y, torch)) == pytest.approx(0.75, abs=1e-6)


def test_init_from_an_exported_onnx(smoke, tmp_path, capsys):
    # A shipped model whose checkpoint is gone can be fine-tuned: the export folded BatchNorm into
    # the convs, and --init-from MODEL.onnx re-splits it on training images. Eval mode must give
    # the exported function back; train mode (batch statistics) must not throw it away, as loading
    # the folded weights with an identity BatchNorm would.
    from footpath_nav.segmentation_tools.onnx_tools import parity_check
    from footpath_nav.segmentation_tools.onnx_weights import load_onnx_weights
    data, out = smoke
    onnx_path = tmp_path / "m.onnx"
    assert X.main([str(out / "last.pt"), "--output", str(onnx_path), "--parity-data", data]) == 0
    pairs, _, _, _ = T.load_sets([data], 96, 64, T.make_logger(str(tmp_path / "l.log")))
    x = T.to_tensors(pairs, torch, "cpu")[0]
    resplit, cfg = load_onnx_weights(str(onnx_path), [x])
    identity, _ = load_onnx_weights(str(onnx_path))
    assert cfg["input_width"] == 96 and cfg["step"] == 2
    images = [rgb for rgb, _ in pairs]
    assert parity_check(resplit, str(onnx_path), images, 96, 64)["max_abs_logit_diff"] <= 1e-4
    assert parity_check(identity, str(onnx_path), images, 96, 64)["max_abs_logit_diff"] <= 1e-4
    with torch.no_grad():
        resplit.eval()
        want = resplit(x)       # the exported function
        resplit.train()
        got = resplit(x)        # batch statistics: on the calibration batch itself
        identity.train()
        bad = identity(x)       # they are the re-split's running statistics exactly
    assert float((got - want).abs().max()) < 1e-3
    assert float((bad - want).abs().max()) > 0.05

    # through the CLI (re-split on the 4 training images): lr 0 keeps the loaded weights
    run = train(data, tmp_path / "ft", "--max-steps", "1", "--lr", "0", "--init-from", str(onnx_path))
    log = (run / "train.log").read_text()
    assert "initialised from the weights of %s" % onnx_path in log and "BatchNorm re-split on 4" in log
    train_x = T.to_tensors(T.load_sets([data + ";split=train"], 96, 64, T.make_logger(str(tmp_path / "l.log")))[0],
                           torch, "cpu")[0]
    expected = load_onnx_weights(str(onnx_path), [train_x])[0].state_dict()
    tuned = weights(run / "last.pt")
    params = [k for k in tuned if "running_" not in k and "num_batches" not in k]  # statistics move
    assert all(torch.allclose(tuned[k], expected[k], atol=1e-6) for k in params)

    # an ONNX of another size is refused by name
    assert T.main(["--data", data, "--output", str(tmp_path / "y"), "--init-from", str(onnx_path),
                   "--height", "64", "--width", "128", "--no-progress"]) == 2
    assert "input_width=96" in (tmp_path / "y" / "train.log").read_text()


def test_dice_per_image_weighs_a_small_footpath():
    """Batch Dice hardly notices a missed small footpath next to a large one; per image it counts half."""
    y = torch.zeros(2, 8, 8, dtype=torch.long)
    y[0, :, :6] = 1                          # a large footpath, found
    y[1, 0, 0] = 1                           # one pixel, missed
    logits = torch.zeros(2, 2, 8, 8)
    logits[:, 1] = -20.0
    logits[0, 1, :, :6] = 20.0
    batch = float(T.soft_dice(logits, y, torch))
    per_image = float(T.soft_dice(logits, y, torch, per_image=True))
    assert batch < 0.02 and per_image > 20 * batch     # (the +1 smoothing halves a one-pixel miss)
