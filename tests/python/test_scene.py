"""c2g.Scene: in-process planning from Python, against the contract of `c2g plan --json` (docs/contract.md)."""

import json
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import c2g
from conftest import C2G_BIN, SOURCE_DIR, block_image

START, GOAL = [0.5, 0.3], [-2.0, 1.0]


@pytest.fixture(scope="module")
def scene(image_file):
    return c2g.Scene("planar2", str(image_file))


def tool_plan(image_file, planner):
    out = subprocess.run(
        [C2G_BIN, "plan", "--local", "--robot", "planar2", "--workspace", str(image_file), "--start",
         ",".join(map(str, START)), "--goal", ",".join(map(str, GOAL)), "--planner", planner, "--json"],
        check=False, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_the_learned_planner_uses_the_shipped_model_and_the_default_is_astar(scene):
    assert scene.plan(START, GOAL).planner == "astar"  # kDefaultPlanner: needs no model
    r = scene.plan(START, GOAL, planner="c2g")
    assert r.status == "ok" and r.ok, r
    assert r.planner == "c2g"
    assert "network" in r.time_ms and r.time_ms["total"] > 0
    assert scene.model_dir.endswith("models/planar2")
    t = r.trajectory
    assert t.dtype == np.float64 and t.ndim == 2 and t.shape[1] == 2 and t.shape[0] >= 2
    assert t[0].tolist() == START and t[-1].tolist() == GOAL  # exactly
    assert r.length == pytest.approx(np.linalg.norm(np.diff(t, axis=0), axis=1).sum(), abs=1e-9)
    assert r.verified


@pytest.mark.parametrize("planner", ["c2g", "astar", "dijkstra"])
def test_python_plan_equals_the_tools_plan(scene, image_file, planner):
    py = scene.plan(START, GOAL, planner=planner)
    tool = tool_plan(image_file, planner)
    assert tool["status"] == py.status == "ok"
    assert tool["planner"] == py.planner
    np.testing.assert_array_equal(np.array(tool["trajectory"]), py.trajectory)
    assert tool["length"] == pytest.approx(py.length, rel=0, abs=1e-12)
    assert (tool["verified"], tool["repaired"]) == (py.verified, py.repaired)


def test_cmap_is_the_tools_npy(scene, image_file, tmp_path):
    out = tmp_path / "c.npy"
    subprocess.run([C2G_BIN, "cmap", "--local", "--robot", "planar2", "--workspace", str(image_file), "--out",
                    str(out)], check=True, capture_output=True)
    m = scene.cmap()
    assert m.dtype == np.uint8 and m.shape == (64, 64)
    np.testing.assert_array_equal(np.load(out), m)
    # q = (0, 0) points the arm along +x through the block; q0 = pi/2 points up, away from it.
    assert m[32, 32] == 1 and m[48, 32] == 0


def test_numpy_images_are_workspaces(scene):
    from_array = c2g.Scene("planar2", block_image())
    np.testing.assert_array_equal(from_array.cmap(), scene.cmap())
    occupancy = block_image() == 0  # bool: True = obstacle
    np.testing.assert_array_equal(c2g.Scene("planar2", occupancy).cmap(), scene.cmap())
    assert from_array.plan(START, GOAL).trajectory.tolist() == scene.plan(START, GOAL).trajectory.tolist()


def test_planning_outcomes_are_statuses_not_exceptions(scene):
    r = scene.plan([0.0, 0.0], GOAL, planner="astar")  # link 1 along +x through the block
    assert r.status == "start_in_collision" and not r.ok
    assert "start" in r.message and r.trajectory.shape == (0, 2)
    assert scene.plan([0.0, 9.0], GOAL, planner="astar").status == "out_of_limits"
    assert scene.plan([0.5, 0.3, 0.1], GOAL, planner="astar").status == "bad_request"
    assert scene.plan(START, GOAL, planner="no-such-planner").status == "bad_request"


def test_bad_input_raises_input_error(image_file, tmp_path):
    with pytest.raises(c2g.InputError, match="no shipped robot"):
        c2g.Scene("planar9", str(image_file))
    with pytest.raises(ValueError):  # c2g.InputError is a ValueError
        c2g.Scene("planar2", str(tmp_path / "missing.png"))
    with pytest.raises(c2g.InputError, match="start"):
        c2g.Scene("planar2", str(image_file)).plan("abc", GOAL)
    with pytest.raises(c2g.Error):
        c2g.Scene("planar2", np.zeros((4, 4, 4), np.uint8))


def test_workspace_keywords_are_the_field_list(image_file):
    # The keywords are the fields of params/include/c2g/params/workspace_params.hpp, with their names and checks.
    with pytest.raises(c2g.InputError, match="unknown keyword 'mmp'.*known: mpp, threshold"):
        c2g.Scene("planar2", str(image_file), mmp=0.01)
    with pytest.raises(c2g.InputError, match="cam_pos: expected 3 numbers"):
        c2g.Scene("planar2", str(image_file), cam_pos=[1, 2])
    with pytest.raises(c2g.InputError, match="metres per pixel"):
        c2g.Scene("planar2", str(image_file), mpp=-1.0)
    with pytest.raises(c2g.InputError, match="unknown keyword 'velocity_scale'"):
        c2g.Scene("planar2", str(image_file)).plan(START, GOAL, timing=True, velocity_scale=0.5)
    # A coarser pixel is another workspace: the obstacle moves, so the C-map changes; a camera field does not.
    fine = c2g.Scene("planar2", str(image_file)).cmap()
    assert (c2g.Scene("planar2", str(image_file), mpp=1 / 200).cmap() != fine).any()
    assert (c2g.Scene("planar2", str(image_file), max_range=2.0, cam_pos=(1, 2, 3)).cmap() == fine).all()
    assert "max_range = 5 (m): depth:" in c2g.Scene.__doc__


def test_the_robot_keywords_are_the_robot_list(image_file):
    # base= is the row of params/include/c2g/params/robot_params.hpp: x, y[, z], checked as a robot file's base.
    # q = 0 points link 1 into the block from the file's base, and past it from y = 0.9 m.
    assert c2g.Scene("planar2", str(image_file)).plan([0.0, 0.0], GOAL, planner="astar").status == "start_in_collision"
    moved = c2g.Scene("planar2", str(image_file), base=(0.5, 0.9))
    assert moved.plan([0.0, 0.0], GOAL, planner="astar").ok
    assert (moved.cmap() != c2g.Scene("planar2", str(image_file), base=(0.5, 0.9, 0.0)).cmap()).sum() == 0
    with pytest.raises(c2g.InputError, match=r"base: expected x, y\[, z\]"):
        c2g.Scene("planar2", str(image_file), base=[1.0])
    with pytest.raises(c2g.InputError, match="the robot base's y = nan"):
        c2g.Scene("planar2", str(image_file), base=(0.5, float("nan")))
    assert "base = None (m):" in c2g.Scene.__doc__


def test_without_a_model_the_learned_planner_says_how_to_give_one(image_file):
    bare = c2g.Scene("planar2", str(image_file), model=False)
    assert bare.model_dir == ""
    r = bare.plan(START, GOAL, planner="c2g")
    assert r.status == "bad_request" and "model=" in r.message
    assert bare.plan(START, GOAL, planner="astar").ok


def test_cost_to_go_is_zero_at_the_goal_and_inf_in_collision(scene):
    f = scene.cost_to_go(GOAL)
    assert f.shape == (64, 64)
    goal_cell = tuple(int((q - lo) / (hi - lo) * 64) for q, (lo, hi) in zip(GOAL, scene.joint_limits))
    assert f[goal_cell] == 0
    assert np.isinf(f[scene.cmap() == 1]).all()
    assert np.isfinite(f[scene.cmap() == 0]).any()


def test_render_writes_the_labelled_picture(scene, tmp_path):
    out = tmp_path / "scene.png"
    scene.render(str(out), scene.plan(START, GOAL))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_import_loads_no_opencv_until_a_scene_draws(image_file, tmp_path):
    """`import c2g` and planning load no OpenCV; the render library opens on the first PNG. (BLAS is not looked for:
    numpy, which the module returns arrays of, loads Debian's libblas.so.3 itself.)"""
    script = f"""
import sys
sys.path.insert(0, {str(pathlib.Path(c2g.__file__).parents[1])!r})
import c2g
def loaded():
    with open("/proc/self/maps") as f:
        return sorted({{l.split("/")[-1].strip() for l in f if "libopencv" in l or "libc2g_render" in l}})
s = c2g.Scene("planar2", {str(image_file)!r})
r = s.plan({START!r}, {GOAL!r})
print(loaded())
s.render({str(tmp_path / "late.png")!r}, r)
print(loaded())
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    before, after = out.stdout.strip().splitlines()[-2:]
    assert before == "[]", before
    assert "libc2g_render.so.0.1.0" in after and "libopencv_core" in after, after
    assert (tmp_path / "late.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_readme_example_runs(tmp_path, monkeypatch):
    """The README's Python example, as written there, with a non-interactive matplotlib."""
    readme = (SOURCE_DIR / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    exec(compile(code, "README.md", "exec"), {})
    assert (tmp_path / "c2g_path.png").stat().st_size > 0


def test_a_urdf_robot_plans_like_the_yaml_one_it_copies():
    """desk2 is planar2 written as a URDF: same capsules, so the same C-map and the same A* path."""
    img = np.full((256, 256), 255, np.uint8)
    img[100:140, 200:230] = 0
    urdf, yaml = c2g.Scene("desk2", img), c2g.Scene("planar2", img)
    assert (urdf.cmap() == yaml.cmap()).all()
    a = urdf.plan([0.5, 0.3], [-2.0, 1.0], planner="astar")
    b = yaml.plan([0.5, 0.3], [-2.0, 1.0], planner="astar")
    assert a.status == "ok" and a.verified
    np.testing.assert_array_equal(a.trajectory, b.trajectory)


def test_timed_plan_is_numpy_arrays_within_the_limits():
    img = np.full((256, 256), 255, np.uint8)
    img[100:140, 200:230] = 0
    scene = c2g.Scene("planar2", img)
    r = scene.plan([0.5, 0.3], [-2.0, 1.0], planner="astar", timing=True, velocity_scaling=0.5)
    assert r.status == "ok" and r.timed is not None
    t = r.timed
    assert t.q.shape == t.qd.shape == t.qdd.shape == (len(t.t), 2)
    assert t.t[0] == 0 and abs(t.t[-1] - t.duration) < 1e-12
    np.testing.assert_array_equal(t.q[0], r.trajectory[0])
    np.testing.assert_array_equal(t.q[-1], r.trajectory[-1])
    assert not t.qd[0].any() and not t.qd[-1].any()
    # planar2.yaml: max_velocity 2.0 and 2.5 rad/s, scaled by 0.5
    assert (np.abs(t.qd) <= np.array([1.0, 1.25]) * (1 + 1e-9)).all()
    assert scene.plan([0.5, 0.3], [-2.0, 1.0], planner="astar").timed is None
    bad = scene.plan([0.5, 0.3], [-2.0, 1.0], planner="astar", timing=True, sample_period=0)
    assert bad.status == "bad_request" and "sample period" in bad.message


def test_planner_settings_by_name(scene):
    short = scene.plan(START, GOAL, planner="rrtconnect", smooth=False, seed=7, settings={"simplify": 1})
    long = scene.plan(START, GOAL, planner="rrtconnect", smooth=False, seed=7, settings={"simplify": 0})
    assert short.ok and long.ok and long.length > short.length
    bad = scene.plan(START, GOAL, planner="astar", settings={"max_lazy_rounds": 0})
    assert bad.status == "bad_request" and "max_lazy_rounds" in bad.message


def test_an_arm_without_a_model_of_its_own_gets_the_model_of_its_joint_count(image_file, tmp_path):
    """A URDF robot (desk2, which has no model of its own) and a drawn arm both plan with models/joints-2."""
    subprocess.run([C2G_BIN, "arms", "--joints", "2", "--held-out", "--count", "1", "--seed", "5", "--out",
                    str(tmp_path)], check=True, capture_output=True)
    for robot in ("desk2", str(tmp_path / "arm-000.yaml")):
        s = c2g.Scene(robot, str(image_file))
        assert s.model_dir.endswith("models/joints-2"), s.model_dir
        r = s.plan(START, GOAL, planner="c2g")
        assert r.planner == "c2g" and r.status != "bad_request", r  # the learned planner ran
        if robot == "desk2":  # planar2's geometry: START and GOAL are free and joined
            assert r.status == "ok" and r.verified, r


def test_the_descent_walks_around_an_obstacle_tip_where_the_learned_value_rises():
    """planar2 starts beside the tip of a thin C-obstacle with its goal behind it: the shortest path goes round the
    tip, where the smoothed network's value first rises, so the plain descent stops at a local minimum. The boundary
    walk (c2g_planner.cpp, walk_boundary) leaves it and the path is verified; boundary_steps 0 turns the walk off.
    The case depends on the shipped planar2 weights: a retrained model may not stall here (then pick another)."""
    img = np.full((128, 128), 255, np.uint8)
    for y0, y1, x0, x1 in [(98, 121, 3, 13), (45, 52, 42, 62), (89, 113, 3, 26), (17, 36, 15, 26)]:
        img[y0:y1, x0:x1] = 0
    scene = c2g.Scene("planar2", img)
    start, goal = [-2.3071071049800045, -1.325359400733194], [-2.3071071049800045, 2.994330497952771]
    assert scene.plan(start, goal, planner="astar").ok  # a path exists
    plain = scene.plan(start, goal, planner="c2g-raw", settings={"boundary_steps": 0})
    assert plain.status == "no_solution" and "local minimum" in plain.message, plain
    walked = scene.plan(start, goal, planner="c2g-raw")
    assert walked.status == "ok" and walked.verified, walked
    t = walked.trajectory
    assert t[0].tolist() == start and t[-1].tolist() == goal
    # It goes on from where the plain descent stopped: the same steps up to the stall, then the walk.
    stalled = plain.trajectory
    assert len(t) > len(stalled) and np.array_equal(t[:len(stalled)], stalled)


def test_the_descent_glides_along_the_block_to_every_goal_behind_it():
    """The README's near-contact example (benchmarks/near_contact.py): goals behind the block, reached by sliding
    along its face. After a slide the descent glides on along the slide's direction with doubling certified steps
    (c2g_planner.cpp); stepping h at a time instead stalled on one of these goals, and took a waypoint per half cell."""
    scene = c2g.Scene("planar2", block_image())
    for i in range(10):
        goal = [-2.0, 1.0 + 0.05 * i]
        r = scene.plan([0.5, 0.3], goal, planner="c2g-raw")
        assert r.status == "ok" and r.verified, (goal, r)
        assert len(r.trajectory) <= 28, (goal, len(r.trajectory))  # 34-42 waypoints before the glide
