"""A long-lived secured c2g.Client on a test host with one server: it plans at 4 Hz, and after a quarter of the calls
asks the network_test (by writing the server's id to KILL_FILE) to SIGKILL the server and start it again. Calls while
it is down fail within their bound; the client must find the restarted server (a new participant, an empty cache),
reload the workspace itself, and plan again.

Prints one line of JSON: calls, answers, failures (first three), crossed (answers for another goal), killed,
outage_s (the longest time without an answer after the kill request, as the client saw it), after_kill (answers after
it), last_ok (answers among the last ten calls), p50/max latency of answers (ms).
usage: restart_client.py DOMAIN LISTEN PEER SECURITY WORKSPACE KILL_FILE CALLS
"""

import json
import sys
import time

import c2g

domain, listen, peer, security, workspace, kill_file, calls = sys.argv[1:8]
calls = int(calls)
with c2g.Client(domain=int(domain), listen=listen, peers=[peer], security=security, connect_timeout=30,
                call_timeout=5) as client:
    ws = client.load_workspace("planar2", workspace)
    lat, failures, ok_flags, crossed = [], [], [], 0
    killed, kill_t, answered_at = None, None, []
    for i in range(calls):
        goal = [-2.0 + 0.01 * i, 1.0]
        t0 = time.monotonic()
        ok = False
        try:
            r = client.plan(ws, [0.5, 0.3], goal, planner="astar", call_timeout=5)
            if r.status == "ok":
                ok = True
                lat.append((time.monotonic() - t0) * 1000)
                if [round(x, 9) for x in r.trajectory[-1].tolist()] != [round(x, 9) for x in goal]:
                    crossed += 1
                if kill_t is not None:
                    answered_at.append(time.monotonic())
            else:
                failures.append(r.status)
            if i == calls // 4 and killed is None and ok:
                killed, kill_t = r.server_id, time.monotonic()
                with open(kill_file, "w") as f:
                    f.write(killed)
        except c2g.Error as e:
            failures.append(str(e)[:120])
        ok_flags.append(ok)
        time.sleep(max(0.0, 0.25 - (time.monotonic() - t0)))
    lat.sort()
    marks = [kill_t] + answered_at if kill_t is not None else []
    outage = round(max((b - a for a, b in zip(marks, marks[1:])), default=0.0), 2) if answered_at else None
    print(json.dumps({"calls": calls, "answers": len(lat), "failures": failures[:3], "failed": len(failures),
                      "crossed": crossed, "killed": killed, "outage_s": outage, "after_kill": len(answered_at), "last_ok": sum(ok_flags[-10:]),
                      "p50_ms": round(lat[len(lat) // 2], 1) if lat else None,
                      "max_ms": round(lat[-1], 1) if lat else None}))
