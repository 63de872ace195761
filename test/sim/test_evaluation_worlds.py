"""Generated worlds for evaluating navigation in places nobody tuned on (random_KIND_SEED), and the
passability check that keeps them drivable."""
import copy

from footpath_nav.navigation_tools.tables import tables_markdown, world_kind
from footpath_nav.sim import load_world
from footpath_nav.sim.passability import passable
from footpath_nav.sim.world import EVALUATION_WORLD, random_world


def test_names_load_generated_worlds_deterministically():
    a = load_world("random_indoor_903")
    b = load_world("random_indoor_903")
    assert a["kind"] == "indoor" and a["name"] == "random_indoor_903"
    assert a["obstacles"] == b["obstacles"] and a["route"] == b["route"]
    assert load_world("random_outdoor_903")["kind"] == "outdoor"
    assert EVALUATION_WORLD.match("random_outdoor_12") and not EVALUATION_WORLD.match("random_park_1")


def test_walkers_only_with_pedestrians():
    assert load_world("random_outdoor_905", pedestrians=False)["pedestrians"] == []
    assert 1 <= len(load_world("random_outdoor_905", pedestrians=True)["pedestrians"]) <= 2


def test_every_evaluation_world_is_passable_and_indoor_ones_have_extras():
    indoor = [load_world("random_indoor_%d" % s) for s in range(900, 920)]
    outdoor = [load_world("random_outdoor_%d" % s) for s in range(900, 920)]
    assert all(passable(w) for w in indoor + outdoor)
    furniture = sum(o["type"] in ("table", "chair", "box", "plant", "pillar") for w in indoor for o in w["obstacles"])
    doors = sum(o["type"] == "glass" and o["height"] == 2.2 for w in indoor for o in w["obstacles"])
    assert furniture > 20 and doors > 3


def test_a_trial_seed_moves_the_start_only():
    a, b = load_world("random_indoor_901"), load_world("random_indoor_901", seed=2)
    assert a["obstacles"] == b["obstacles"] and a["start"] != b["start"]


def test_patch_paths_have_no_notch_at_their_bends():
    # Per-segment patches leave a wedge of lawn outside each bend: a narrow one is impassable.
    seeds = [s for s in range(900, 960) if random_world("outdoor", s)["surfaces"][0]["name"] == "patch"]
    assert seeds
    narrow = [s for s in seeds if not passable(random_world("outdoor", s))]
    assert narrow, "expected some narrow patch paths that the notch closes"
    for s in narrow:
        assert passable(load_world("random_outdoor_%d" % s))


def test_passability_sees_a_blocked_corridor():
    w = load_world("random_indoor_900", pedestrians=False)
    assert passable(w)
    route = w["route"]
    (x0, y0), (x1, y1) = route[0], route[1]
    mid = ((x0 + x1) / 2, (y0 + y1) / 2)
    blocked = copy.deepcopy(w)
    blocked["obstacles"].append(dict(type="box", pos=mid, yaw=0.0, size=(8.0, 8.0, 1.0), material="wood", line=0))
    assert not passable(blocked)


def test_tables_group_generated_worlds_by_kind():
    assert world_kind("random_indoor_7") == "indoor" and world_kind("indoor_glass") == "indoor"
    assert world_kind("random_outdoor_7") == "outdoor" and world_kind("outdoor_grass") == "outdoor"
    rs = [dict(world="random_indoor_%d" % s, mode="fused", pedestrians=False, success=True, duration=50.0,
               unsafe_time=0.0, collisions=0, assists=0) for s in range(10)]
    md = tables_markdown(rs)
    assert "### Indoor (10 worlds: random_indoor_0 ... random_indoor_9)" in md
    assert "| fused | no | 10 | 100.0 |" in md


def test_the_goal_lies_on_the_path_before_its_end():
    # On the path's end edge the footprint has no room on the footpath within the goal tolerance.
    for s in range(900, 910):
        w = load_world("random_outdoor_%d" % s, pedestrians=False)
        end = random_world("outdoor", s)["route"][-1]
        assert 1.9 < ((w["goal"][0] - end[0]) ** 2 + (w["goal"][1] - end[1]) ** 2) ** 0.5 < 2.1
        assert w["route"][-1] == w["goal"] and w["goal_relative"] == w["goal"]
