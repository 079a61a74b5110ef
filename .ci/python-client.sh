#!/usr/bin/env bash
# The Python client (clients/python) against a live server with auth on:
# the generated layer matches openapi.yaml; `pip install` in a fresh venv;
# a short job through submit_and_wait with its trajectory as a DataFrame;
# then examples/table_6_3.py (the reduced grid: three chained points),
# which must write its PNG. Starts and stops its own server.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
work=$(mktemp -d)
server_pid=
cleanup() {
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

clients/python/generate.sh --check

python3 -m venv "$work/venv"
"$work/venv/bin/pip" install -q "./clients/python[plot,pandas]"
rm -rf clients/python/build clients/python/*.egg-info

cargo build -q --bin edlopt
bin=$root/target/debug/edlopt
db=$work/ci.db
token=$("$bin" token create --database "$db" --name python-ci --role editor | tail -1)
"$bin" serve --database "$db" --bind 127.0.0.1:0 --auth on --workers 2 \
  >"$work/stdout" 2>"$work/server.log" &
server_pid=$!
url=
for _ in $(seq 1 300); do
  url=$(sed -n 's/^edlopt listening on //p' "$work/stdout" | head -1)
  [ -n "$url" ] && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log"; exit 1; }
  sleep 0.1
done
[ -n "$url" ] || { echo "the server did not start"; cat "$work/server.log"; exit 1; }
export EDLOPT_URL=$url EDLOPT_TOKEN=$token

# Without the token the server refuses: the client says so.
EDLOPT_TOKEN= "$work/venv/bin/python" - <<'PY'
from edlopt_client import EdloptError, from_env
try:
    from_env().submit({"name": "x"})
except EdloptError as e:
    assert e.status == 401, e
else:
    raise SystemExit("a request without a token was accepted")
PY

"$work/venv/bin/python" - "$root/examples/glide_baseline.json" <<'PY'
import json, sys
from edlopt_client import from_env
case = json.load(open(sys.argv[1]))
case["solver"] = {"max_iterations": 3}
seen = []
ed = from_env()
result = ed.submit_and_wait(case, on_progress=seen.append)
df = ed.trajectory_frame(result)
assert seen and all("iteration" in p for p in seen), seen
assert {"t_s", "x_m", "y_m", "q_pa"} <= set(df.columns) and len(df) > 100, df.columns
assert abs(df["t_s"].iloc[0]) < 1e-9, df["t_s"].iloc[0]
print(f"submit_and_wait: {len(seen)} progress events, {len(df)} trajectory rows, mass {result['mass_kg']['total']:.2f} kg")
PY

# An entry_3dof case (Betts' Shuttle) through the same calls, its result
# read by the generated model too.
"$work/venv/bin/python" - "$root/examples/shuttle_max_crossrange.json" <<'PY'
import json, sys
from edlopt_client import from_env
from edlopt_client_api.models import EntryResult
case = json.load(open(sys.argv[1]))
seen = []
ed = from_env()
result = ed.submit_and_wait(case, on_progress=seen.append)
assert result["problem"] == "entry_3dof" and result["status"] == "converged", result["status"]
lat = result["final_state"]["latitude_deg"]
assert abs(lat - 34.1412) / 34.1412 < 1e-4, lat
assert seen and all(p["entry"]["round"] == 0 and p["mass_kg"] is None for p in seen), seen[:2]
typed = EntryResult.from_dict(result)
assert typed.objective_value == result["objective_value"], typed.objective_value
df = ed.trajectory_frame(result)
assert {"t_s", "altitude_m", "latitude_deg", "bank_deg"} <= set(df.columns) and len(df) > 50, df.columns
assert df["latitude_deg"].iloc[-1] == lat
print(f"entry_3dof submit_and_wait: {len(seen)} progress events, crossrange {lat:.4f} deg, {len(df)} trajectory rows")
PY

cd "$work"
SECONDS=0
"$work/venv/bin/python" "$root/clients/python/examples/table_6_3.py" --reduced
test "$(head -c 8 table_6_3.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" \
  || { echo "table_6_3.png is not a PNG"; exit 1; }
echo "table_6_3.py --reduced: ${SECONDS} s, $(stat -c %s table_6_3.png) bytes of PNG"
echo "python client: 4 passed, 0 failed"
