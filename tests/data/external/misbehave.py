#!/usr/bin/env python3
# Test planner (tests/experiments_external_test.cpp): fails the way argv[1] says, one mode per
# failure class of planners/EXTERNAL.md.
import json
import os
import signal
import sys
import time

mode = sys.argv[1]
if mode == "sleep":  # deaf to SIGTERM from the start: only the SIGKILL that follows ends it
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
request = json.load(sys.stdin)
first = request["workspace"]["parts"][0]["outer"][0]
if mode == "exit3":
    sys.stderr.write("misbehave: giving up on purpose\n")
    sys.exit(3)
elif mode == "kill9":
    os.kill(os.getpid(), signal.SIGKILL)
elif mode == "sleep":
    time.sleep(120)
elif mode == "garbage":
    print("these are not the guards you are looking for")
elif mode == "nan":
    print(json.dumps({"guards": [[float("nan"), 0.0]]}))
elif mode == "pair":
    print(json.dumps({"guards": [first, [1.0, "two"]]}))
elif mode == "far":
    print(json.dumps({"guards": [first, [1e9, 0]]}))
elif mode == "flood":  # beyond the 64 MiB cap on standard output
    sys.stdout.write("[" * (65 << 20))
elif mode == "few":
    print(json.dumps({"guards": [first]}))
else:
    sys.exit("misbehave: unknown mode " + mode)
