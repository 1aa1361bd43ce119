"""A long-lived secured c2g.Client on a test host with two servers: it plans at 4 Hz, and after a few plans asks
the network_test (by writing the serving server's id to KILL_FILE) to SIGKILL the server that answered. Every call
is bounded; the client must move to the other server and reload the workspace itself.

Prints one line of JSON: answers, failures, which servers answered before and after, latency p50/p99/max (ms).
usage: failover_client.py DOMAIN LISTEN SECURITY WORKSPACE KILL_FILE CALLS PEER...
"""

import json
import sys
import time

import c2g

domain, listen, security, workspace, kill_file, calls = sys.argv[1:7]
peers = sys.argv[7:]
calls = int(calls)
with c2g.Client(domain=int(domain), listen=listen, peers=peers, security=security, connect_timeout=30,
                call_timeout=30) as client:
    deadline = time.monotonic() + 30
    while len(client.servers()) < 2 and time.monotonic() < deadline:
        time.sleep(0.2)
    ws = client.load_workspace("planar2", workspace)
    lat, failures, crossed, before, after = [], [], 0, set(), set()
    killed = None
    for i in range(calls):
        goal = [-2.0 + 0.01 * i, 1.0]
        t0 = time.monotonic()
        try:
            r = client.plan(ws, [0.5, 0.3], goal, planner="astar", call_timeout=30)
            if r.status == "ok":
                lat.append((time.monotonic() - t0) * 1000)
                (after if killed else before).add(r.server_id)
                if [round(x, 9) for x in r.trajectory[-1].tolist()] != [round(x, 9) for x in goal]:
                    crossed += 1
            else:
                failures.append(r.status)
            if i == calls // 4 and killed is None and r.status == "ok":
                killed = r.server_id
                with open(kill_file, "w") as f:
                    f.write(killed)
        except c2g.Error as e:
            failures.append(str(e)[:120])
        time.sleep(max(0.0, 0.25 - (time.monotonic() - t0)))
    lat.sort()
    pick = lambda q: round(lat[min(len(lat) - 1, int(q * len(lat)))], 1) if lat else None
    print(json.dumps({"calls": calls, "answers": len(lat), "failures": failures[:3], "crossed": crossed,
                      "killed": killed, "before": sorted(before), "after": sorted(after), "p50_ms": pick(0.5),
                      "p99_ms": pick(0.99), "max_ms": round(lat[-1], 1) if lat else None}))
