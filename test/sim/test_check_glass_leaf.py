"""scripts/check_glass_leaf on the shipped indoor model: it finds indoor_glass's door leaf in the
render and reports how much of it the model calls footpath. From 2.5 m and from 1.2 m the model
sees the pane (the regression this guards: calling the floor behind it footpath, so that the
footpath scan's beams end behind the leaf and clear its marks); what it reports from 1 m is
today's limit (models/README.md), printed, not asserted."""
import os
import re

import pytest
from script_module import ROOT, load_script

MODEL = os.path.join(ROOT, "models", "footpath_indoor.onnx")


@pytest.mark.skipif(not os.path.exists(MODEL), reason="no shipped indoor model")
def test_leaf_labels_from_afar_and_near(capsys):
    mod = load_script("check_glass_leaf")
    assert mod.main(["--distances", "2.5,1.2,1.0", "--offsets", "0.3"]) == 0
    out = capsys.readouterr().out
    print(out)
    rows = re.findall(r"^\| 0 \| \w+ \| 0\.30 \| (\d\.\d) \| (\d+) \| (\d+) % \| (\d+) % \| \d+ % \|$", out, re.M)
    assert [r[0] for r in rows] == ["2.5", "1.2", "1.0"], out
    far, close, near = [tuple(int(v) for v in r[1:]) for r in rows]
    assert far[0] > 1000 and close[0] > 1000 and near[0] > 1000, "the leaf is in view from all three"
    assert far[1] <= 10 and far[2] <= 10, "from 2.5 m the leaf must be background: %s" % (far,)
    assert close[1] <= 10 and close[2] <= 10, "from 1.2 m the leaf must be background: %s" % (close,)
