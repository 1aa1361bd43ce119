"""c2g.Client against a real `c2g serve` on loopback: load, plan, cmap, and errors carrying the server's message."""

import numpy as np
import pytest

import c2g
from conftest import unused_domain

START, GOAL = [0.5, 0.3], [-2.0, 1.0]


@pytest.fixture(scope="module")
def client(server):
    with c2g.Client(domain=server, connect_timeout=30) as cl:
        yield cl


@pytest.fixture(scope="module")
def workspace(client, image_file):
    return client.load_workspace("planar2", str(image_file))


def test_the_server_announces_itself(client):
    servers = client.servers()
    assert [s["server_id"] for s in servers] == ["pytest-server"]
    assert "planar2" in servers[0]["robots"] and "c2g" in servers[0]["planners"]
    assert servers[0]["protocol"] == 3
    assert servers[0]["default_timeout_s"] > 0 and servers[0]["max_timeout_s"] >= servers[0]["default_timeout_s"]


def test_plan_through_the_server_equals_the_in_process_plan(client, workspace, image_file):
    assert workspace.startswith("ws-")
    r = client.plan(workspace, START, GOAL, planner="c2g")
    assert r.status == "ok" and r.verified and r.server_id == "pytest-server", r
    assert r.trajectory.shape[1] == 2 and r.trajectory[0].tolist() == START and r.trajectory[-1].tolist() == GOAL
    assert "round_trip" in r.time_ms
    local = c2g.Scene("planar2", str(image_file)).plan(START, GOAL, planner="c2g")
    np.testing.assert_array_equal(r.trajectory, local.trajectory)


def test_several_goals_give_one_result_each(client, workspace):
    rs = client.plan(workspace, START, [GOAL, [1.0, 1.0], [0.0, 0.0]], planner="astar")
    assert [r.status for r in rs] == ["ok", "ok", "goal_in_collision"]
    assert rs[2].message


def test_timed_plan_through_the_server_equals_the_in_process_one(client, workspace, image_file):
    r = client.plan(workspace, START, GOAL, planner="astar", timing=True, acceleration_scaling=0.5)
    assert r.status == "ok" and r.timed is not None, r
    local = c2g.Scene("planar2", str(image_file)).plan(START, GOAL, planner="astar", timing=True,
                                                       acceleration_scaling=0.5)
    np.testing.assert_array_equal(r.trajectory, local.trajectory)
    assert r.timed.duration == local.timed.duration
    for name in ("t", "q", "qd", "qdd"):
        np.testing.assert_array_equal(getattr(r.timed, name), getattr(local.timed, name))
    assert client.plan(workspace, START, GOAL, planner="astar").timed is None
    bad = client.plan(workspace, START, GOAL, planner="astar", timing=True, velocity_scaling=2.0)
    assert bad.status == "bad_request" and "velocity scaling" in bad.message


def test_cmap_through_the_server_is_the_in_process_one(client, workspace, image_file):
    m = client.cmap(workspace)
    assert m.dtype == np.uint8 and m.shape == (64, 64)
    np.testing.assert_array_equal(m, c2g.Scene("planar2", str(image_file)).cmap())


def test_numpy_upload_and_robot_file_upload(client, image_file):
    from conftest import SOURCE_DIR, block_image
    by_array = client.load_workspace(str(SOURCE_DIR / "models" / "robots" / "planar2.yaml"), block_image())
    np.testing.assert_array_equal(client.cmap(by_array), c2g.Scene("planar2", str(image_file)).cmap())


def test_a_urdf_robot_file_travels_with_its_urdf_and_mesh(client, image_file, tmp_path):
    import shutil
    from conftest import SOURCE_DIR
    src, robots = SOURCE_DIR / "models" / "robots", tmp_path / "robots"  # package://robots/... finds the mesh
    (robots / "meshes").mkdir(parents=True)
    shutil.copy(src / "desk6.urdf", robots)
    shutil.copy(src / "meshes" / "forearm.stl", robots / "meshes")
    (robots / "my_arm.yaml").write_text((src / "desk6.yaml").read_text() + "# my copy\n")
    ws = client.load_workspace(str(robots / "my_arm.yaml"), str(image_file), extrude=0.1)
    r = client.plan(ws, [0, 0.8, 0.3], [2, 0.8, 0.3], planner="astar")
    assert r.status == "ok" and r.verified, r


def test_error_statuses_raise_with_the_servers_message(client):
    with pytest.raises(c2g.ServiceError) as e:
        client.plan("ws-not-loaded", START, GOAL)
    assert e.value.status == "unknown_workspace"
    assert "ws-not-loaded" in str(e.value)
    with pytest.raises(c2g.ServiceError) as e:
        client.load_workspace("no-such-robot", b"P5\n1 1\n255\n\xff", kind="image")
    assert e.value.status == "bad_request" and "no-such-robot" in str(e.value)
    assert isinstance(e.value, c2g.Error)


def test_no_reply_in_time_raises_timeout_error(client, workspace):
    # 100 goals of rrt take the server tens of milliseconds: a late wake-up of the waiting client (a loaded machine)
    # cannot find the reply already there, as it could for one quick plan.
    with pytest.raises(c2g.TimeoutError) as e:
        client.plan(workspace, START, [GOAL] * 100, planner="rrt", call_timeout=1e-4)
    assert e.value.status == "timeout"
    assert isinstance(e.value, TimeoutError)


def test_no_server_raises_connect_error():
    with pytest.raises(c2g.ConnectError, match="no c2g server"):
        c2g.Client(domain=unused_domain(), connect_timeout=0.3)
