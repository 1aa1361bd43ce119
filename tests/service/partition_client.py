"""A long-lived c2g.Client on a test host planning at 4 Hz through a fault window of the network_test (a 5 s partition
of its host, or seconds of random UDP loss on both hosts).

Prints one line of JSON: answers, failures, latency p50/p99/max (ms) and the recovery time after the heal (from the
end of the window to the first answer). Every call is bounded (call_timeout); goals differ per call, so a reply crossed with
another call's shows as a wrong last waypoint.
usage: partition_client.py DOMAIN LISTEN PEER SECURITY WORKSPACE HEAL_FILE CALLS
"""

import json
import os
import sys
import time

import c2g

domain, listen, peer, security, workspace, heal_file, calls = sys.argv[1:8]
calls = int(calls)
with c2g.Client(domain=int(domain), listen=listen, peers=[peer], security=security, connect_timeout=30,
                call_timeout=20) as client:
    ws = client.load_workspace("planar2", workspace)
    lat, failures, crossed, answered_at = [], [], 0, []
    for i in range(calls):
        goal = [-2.0 + 0.01 * i, 1.0]
        t0 = time.monotonic()
        try:
            r = client.plan(ws, [0.5, 0.3], goal, planner="astar", call_timeout=20)
            ok = r.status == "ok"
            if ok and [round(x, 9) for x in r.trajectory[-1].tolist()] != [round(x, 9) for x in goal]:
                crossed += 1
        except c2g.Error as e:
            ok = False
            failures.append(str(e)[:120])
        t1 = time.monotonic()
        if ok:
            lat.append((t1 - t0) * 1000)
            answered_at.append(time.time())
        time.sleep(max(0.0, 0.25 - (t1 - t0)))
    heal = float(open(heal_file).read()) if os.path.exists(heal_file) else None
    after = [t for t in answered_at if heal is not None and t >= heal]
    lat.sort()
    pick = lambda q: round(lat[min(len(lat) - 1, int(q * len(lat)))], 1) if lat else None
    print(json.dumps({"calls": calls, "answers": len(lat), "failures": failures[:3], "crossed": crossed,
                      "p50_ms": pick(0.5), "p99_ms": pick(0.99), "max_ms": round(lat[-1], 1) if lat else None,
                      "recovery_s": round(after[0] - heal, 2) if after else None}))
