#!/usr/bin/env python3
# Test planner (tests/experiments_external_test.cpp): writes the request it received, byte for
# byte, to the file params["echo_to"], says so on standard error, and answers the guards in
# params["guards"] with params["stats"] as its stats.
import json
import sys

data = sys.stdin.buffer.read()
request = json.loads(data)
params = request["params"]
with open(params["echo_to"], "wb") as out:
    out.write(data)
sys.stderr.write("echo: received %d bytes\n" % len(data))
json.dump({"guards": params["guards"], "stats": params.get("stats", {})}, sys.stdout)
