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


@pytest.mark.skipif(not os.path.exists(MODEL), reason="no shipped indoor model")
def test_panes_along_the_route(capsys):
    # every pane of indoor_glass (the door leaf and the glass side walls) as the route passes them,
    # the leaf's gap included: the shipped indoor model calls 13 % of their pixels and 25 % of their
    # lower thirds footpath (stage 2: 20 % and 38 %; models/README.md); this guards that gain
    mod = load_script("check_glass_leaf")
    assert mod.main(["--along-route", "0.5"]) == 0
    out = capsys.readouterr().out
    print(out)
    row = re.search(r"^\| indoor_glass \| (\d+) \| (\d+) \| (\d+) \| ([\d.]+) % \| ([\d.]+) % \|$", out, re.M)
    assert row, out
    geoms, frames, pixels, overall, lower = (float(v) for v in row.groups())
    assert geoms >= 2 and frames >= 20 and pixels > 100000, "the panes are in view along the route"
    assert overall <= 16 and lower <= 30, "more of the panes labelled footpath: %s" % (row.groups(),)
    with pytest.raises(SystemExit):
        mod.main(["--along-route", "0"])
