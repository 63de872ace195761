"""Rendering fixes: path outlines (no overlapping coplanar pieces), surface texture coordinates,
the LiDAR's surface raster, the node's camera frame without labels, shadows on the path."""
import mujoco
import numpy as np
import pytest

from footpath_nav.sim import load_world
from footpath_nav.sim.core import Simulator
from footpath_nav.sim.groundtruth import SurfaceMap, SurfaceRaster, points_in_polygon
from footpath_nav.sim.mjcf import triangulate
from footpath_nav.sim.world import _polygon_area, path_outline, random_world


def _paths():
    ws = [load_world(n) for n in ("outdoor_grass", "outdoor_garden", "indoor_corners", "indoor_glass")]
    ws += [random_world(k, s) for k in ("indoor", "outdoor") for s in range(5)]
    return [s for w in ws for s in w["surfaces"] if s.get("path") and len(s["polygons"]) > 1]


def test_path_outline_is_the_union_of_its_pieces():
    rng = np.random.default_rng(0)
    paths = _paths()
    assert paths
    for s in paths:
        o = path_outline(*s["path"])
        assert o is not None
        tris = triangulate(o)
        area = sum(abs(_polygon_area([o[a], o[b], o[c]])) for a, b, c in tris)
        assert area == pytest.approx(abs(_polygon_area(o)), rel=1e-6)  # triangulation covers it
        p = np.array([q for poly in s["polygons"] for q in poly])
        lo, hi = p.min(0) - 0.5, p.max(0) + 0.5
        x, y = rng.uniform(lo[0], hi[0], 20000), rng.uniform(lo[1], hi[1], 20000)
        union = np.zeros(len(x), bool)
        for poly in s["polygons"]:
            union |= points_in_polygon(x, y, poly)
        agree = (points_in_polygon(x, y, o) == union).mean()
        assert agree > 0.995, (s["name"], agree)  # differs only where the arcs are sampled


def test_surface_meshes_use_their_texture_coordinates():
    sim = Simulator("outdoor_grass", camera=False, lidar=False)
    xml = sim.xml
    # texuniform makes the renderer ignore mesh texcoords (streaks); surfaces use their own materials.
    for line in xml.split("\n"):
        if 'type="mesh"' in line and "g_surf" in line:
            assert 'material="ms_' in line
        if '<material name="ms_' in line:
            assert 'texuniform="false"' in line
    # One mesh for the whole bent path: no coplanar overlaps at the joints.
    assert xml.count('<mesh name="surf') == 1


def test_surface_raster_agrees_with_polygons():
    w = load_world("outdoor_materials")
    exact, raster = SurfaceMap(w), SurfaceRaster(w)
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-15, 40, 50000), rng.uniform(-15, 15, 50000)
    assert (raster.lookup(x, y) == exact.surface_index(x, y)).mean() > 0.99


def test_node_frame_without_labels_keeps_glass_holes():
    sim = Simulator("indoor_glass", noise=True, seed=2)
    f = sim.camera_frame(segmentation=False)
    assert "label" not in f and "geom" not in f
    g = sim.camera_frame(segmentation=True)
    glass = np.isin(g["geom"], [i for i, k in enumerate(sim.geom_kind) if k == "glass"])
    assert glass.mean() > 0.02
    assert np.isnan(f["depth"][glass]).mean() > 0.4  # most glass pixels are holes either way
    sim.close()


def test_shadows_fall_across_the_path():
    """outdoor_shadows: with the sun's shadows on, the footpath in view is partly much darker."""
    w = load_world("outdoor_shadows")
    sim = Simulator(w, noise=False)
    sx, sy, syaw = w["start"]
    lit = []
    for shadows in (True, False):
        sim.camera.scn.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(shadows)
        f = sim.camera_frame(segmentation=True)
        lum = f["rgb"].astype(float).mean(-1)
        lit.append(lum[(f["label"] == 1) & np.isfinite(f["depth_true"])])
    with_sh, without = lit
    # Some footpath pixels are darkened by at least a quarter compared with no shadows.
    assert (with_sh < 0.75 * without).mean() > 0.1
    sim.close()
