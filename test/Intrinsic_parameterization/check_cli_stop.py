#!/usr/bin/python3
"""Stop, time limit, SIGINT and batch guarantees of intrinsic_parameterize.

  check_cli_stop.py --tool EXE --evaluator uv_energy.py --mesh M --bad BAD --output DIR CHECK

CHECK is one of
  time_limit  a tiny --time-limit: exit 4, stats.json "stopped" / "time limit", uv.obj
              present, no inverted UV triangle (symmetric Dirichlet, checked by the
              independent evaluator), raw energy at most the start energy;
  stale       outputs of an earlier run in DIR, then a run on a bad mesh: exit 1 and
              none of them left;
  no_temp     a successful run leaves no temporary file in DIR and stats.json "ok";
  sigint      SIGINT (then SIGTERM in a second run) once the tool reports progress on
              stderr (so it is running): exit 4, "stopped" / "interrupted", a valid
              uv.obj. The signal follows an event, not a delay; a run that finished
              between its progress line and the signal exits 0, which is accepted and
              said.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

OUTPUTS = ["uv.obj", "uv.mtl", "checker.png", "intrinsic.obj", "intrinsic_lengths.txt",
           "layout.svg", "stats.json"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def stats(out):
    with open(os.path.join(out, "stats.json")) as f:
        return json.load(f)


def check_valid_uv(args, out, barrier=True):
    uv = os.path.join(out, "uv.obj")
    if not os.path.exists(uv):
        fail("no uv.obj after a stopped run")
    r = subprocess.run([sys.executable, args.evaluator, uv], capture_output=True, text=True)
    if r.returncode != 0:
        fail("uv_energy.py failed: " + r.stderr)
    e = json.loads(r.stdout)
    print("uv_energy.py: faces %d, inverted %d, degenerate %d, symmetric_dirichlet %s"
          % (e["faces"], e["inverted"], e["degenerate_uv"], e["symmetric_dirichlet"]))
    if barrier and (e["inverted"] != 0 or e["degenerate_uv"] != 0):
        fail("inverted or degenerate UV triangles in the stopped result")
    if barrier and not (e["symmetric_dirichlet"] < float("inf")):
        fail("non-finite symmetric Dirichlet energy")


def no_temporary_files(out):
    left = [f for f in os.listdir(out) if f.endswith(".tmp")]
    if left:
        fail("temporary files left: %s" % left)


def check_stopped(args, out, reason):
    s = stats(out)
    print("stats.json: status %s, stop_reason %s" % (s["status"], s.get("stop_reason")))
    if s["status"] != "stopped" or s.get("stop_reason") != reason:
        fail("expected status stopped (%s)" % reason)
    # one disk, or the charts of an atlas
    runs = [c["result"] if "result" in c else c for c in s["charts_detail"]] \
        if "charts_detail" in s else [s]
    stopped = 0
    for r in runs:
        print("  raw_energy %s, start_raw_energy %s" % (r["raw_energy"], r["start_raw_energy"]))
        if not (r["raw_energy"] <= r["start_raw_energy"]):
            fail("the stopped energy is above the start energy")
        stopped += r["iterations"]["stopped"] if "iterations" in r else r["stopped"]
    if stopped == 0:
        fail("no run says it was stopped")
    check_valid_uv(args, out)
    no_temporary_files(out)


def run(args, extra):
    cmd = [args.tool, args.mesh, "--output", args.output] + extra
    print("$ " + " ".join(cmd))
    return subprocess.run(cmd, capture_output=True, text=True)


def time_limit(args):
    r = run(args, ["--energy", "symmetric-dirichlet", "--time-limit", "0.000001"])
    print(r.stderr)
    if r.returncode != 4:
        fail("exit %d, expected 4" % r.returncode)
    if "stopped (time limit)" not in r.stderr:
        fail("stderr does not say 'stopped (time limit)'")
    check_stopped(args, args.output, "time limit")


def stale(args):
    os.makedirs(args.output, exist_ok=True)
    for name in OUTPUTS + ["uv.obj.tmp"]:
        with open(os.path.join(args.output, name), "w") as f:
            f.write("from an earlier run\n")
    cmd = [args.tool, args.bad, "--output", args.output]
    print("$ " + " ".join(cmd))
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stderr)
    if r.returncode != 1:
        fail("exit %d on a bad mesh, expected 1" % r.returncode)
    left = sorted(os.listdir(args.output))
    if left:
        fail("files of the earlier run left beside the failure: %s" % left)


def no_temp(args):
    r = run(args, ["--quiet"])
    if r.returncode != 0:
        fail("exit %d: %s" % (r.returncode, r.stderr))
    if r.stderr:
        fail("--quiet printed on stderr: " + r.stderr)
    no_temporary_files(args.output)
    if stats(args.output)["status"] != "ok":
        fail("status is not ok")
    for name in ["uv.obj", "uv.mtl", "layout.svg", "stats.json"]:
        if not os.path.exists(os.path.join(args.output, name)):
            fail("missing " + name)


def sigint(args):
    for sig in (signal.SIGINT, signal.SIGTERM):
        # symmetric Dirichlet with tolerance 0 on a mesh of 28k faces: runs for
        # many seconds (8 s at the default tolerance on an idle machine)
        cmd = [args.tool, args.mesh, "--output", args.output, "--tolerance", "0",
               "--min-flip-gain", "0"]
        print("$ " + " ".join(cmd) + "   (then %s)" % sig.name)
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        lines = []
        sent = False
        for line in p.stderr:  # progress lines come after ~1 s of running
            lines.append(line)
            if line.startswith("progress:") and not sent:
                p.send_signal(sig)
                sent = True
                sent_at = time.monotonic()
        code = p.wait()
        print("".join(lines[-6:]))
        if not sent:
            fail("no progress line on stderr before the run ended (exit %d)" % code)
        print("exit %d, %.2f s after the signal" % (code, time.monotonic() - sent_at))
        if code == 0:
            print("NOTE: the run finished between its progress line and %s; accepted"
                  % sig.name)
            continue
        if code != 4:
            fail("exit %d after %s, expected 4" % (code, sig.name))
        check_stopped(args, args.output, "interrupted")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--evaluator", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--bad", required=True)
    ap.add_argument("--output", required=True)
    ap.add_argument("check", choices=["time_limit", "stale", "no_temp", "sigint"])
    args = ap.parse_args()
    if os.path.isdir(args.output):
        for f in os.listdir(args.output):
            os.remove(os.path.join(args.output, f))
    globals()[args.check](args)
    print("OK")


if __name__ == "__main__":
    main()
