"""c2g: learned cost-to-go motion planning for low-DOF arms, from Python.

In this process (no server needed; the shipped model is used by default)::

    import c2g
    scene = c2g.Scene("planar2", "map.png", mpp=1 / 256)  # robot name or file; workspace path, bytes or array
    r = scene.plan([0.5, 0.3], [-2.0, 1.0])               # planner="astar" (the default); "c2g": learned
    r.status, r.trajectory, r.length, r.verified, r.time_ms
    cmap = scene.cmap()                                   # uint8 (n0, n1[, n2]), 1 = in collision

Through a running ``c2g serve`` (DDS on this machine)::

    with c2g.Client(domain=0) as client:
        ws = client.load_workspace("planar2", "map.png")
        r = client.plan(ws, [0.5, 0.3], [-2.0, 1.0], planner="c2g")
        cmap = client.cmap(ws)

Errors: c2g.InputError (bad arguments or files, also a ValueError), c2g.ServiceError (the server's status and
message), c2g.TimeoutError, c2g.ConnectError; all are c2g.Error.
"""

from ._c2g import (  # noqa: F401
    ConnectError,
    Error,
    InputError,
    Result,
    Scene,
    ServiceError,
    TimeoutError,
    default_model_dir,
    models_search_path,
    robot_file,
)

try:  # builds without the DDS service have no client
    from ._c2g import Client  # noqa: F401
except ImportError:
    pass

from ._c2g import __version__  # noqa: F401,E402
