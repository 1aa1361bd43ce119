"""Fixtures of the c2g Python tests: the repository, the c2g tool, a workspace image, and a real `c2g serve` on
loopback (a DDS domain of its own). CTest sets PYTHONPATH (build/python), C2G_BIN and C2G_SOURCE_DIR."""

import fcntl
import os
import pathlib
import random
import subprocess
import sys
import time

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("C2G_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
C2G_BIN = os.environ.get("C2G_BIN", str(SOURCE_DIR / "build" / "bin" / "c2g"))

if "c2g" not in sys.modules:  # run by hand from the repository: use the build tree's package
    sys.path.insert(0, str(SOURCE_DIR / "build" / "python"))


def block_image():
    """1 m x 1 m at 256 px (the planar arm's default mpp): a block right of the base, the rest free."""
    img = np.full((256, 256), 255, np.uint8)
    img[100:140, 200:230] = 0
    return img


@pytest.fixture(scope="session")
def image_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("ws") / "ws.pgm"
    img = block_image()
    path.write_bytes(b"P5\n256 256\n255\n" + img.tobytes())
    return path


_domain_locks = []  # open lock files: the domains stay ours while the tests run


def unused_domain():
    """A DDS domain of our own: its lock file taken as the service tests take theirs (/tmp/c2g-domain-N.lock,
    server/src/server_process.cpp) and none of its Fast DDS ports (7400 + 250 d + 10 ...) bound on this machine."""
    bound = set()
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            for line in pathlib.Path(table).read_text().splitlines()[1:]:
                bound.add(int(line.split()[1].rsplit(":", 1)[1], 16))
        except OSError:
            pass
    rng = random.Random(os.getpid() ^ int(time.time() * 1e6))
    for _ in range(1000):
        d = rng.randint(1, 200)
        if any(7400 + 250 * d + p in bound for p in range(10, 250)):
            continue
        f = open(f"/tmp/c2g-domain-{d}.lock", "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        _domain_locks.append(f)
        return d
    raise RuntimeError("no free DDS domain for the tests")


@pytest.fixture(scope="module")
def server():
    """A `c2g serve` child on a DDS domain of its own; yields the domain. Stopped with SIGTERM."""
    domain = unused_domain()
    env = dict(os.environ, C2G_DOMAIN_ID=str(domain))
    proc = subprocess.Popen(
        [C2G_BIN, "serve", "--domain", str(domain), "--id", "pytest-server",
         "--robots-dir", str(SOURCE_DIR / "models" / "robots"), "--models-dir", str(SOURCE_DIR / "models")],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(0.5)
    if proc.poll() is not None:
        pytest.fail("c2g serve exited: " + proc.stderr.read().decode())
    yield domain
    proc.terminate()
    try:
        assert proc.wait(timeout=30) == 0, "c2g serve did not exit cleanly on SIGTERM"
    finally:
        if proc.poll() is None:
            proc.kill()
