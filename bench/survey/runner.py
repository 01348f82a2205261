#!/usr/bin/python3
"""Run `matmesh mat` on every input of a manifest and classify the outcome.

usage: runner.py MATMESH OUT_TSV MANIFEST [MANIFEST...] [--jobs 2] [--timeout 60]

Columns of OUT_TSV: family, file, rc, seconds, maxrss_kb, class, pattern, stderr (first error line).
class: ok | rejected (reader/validator, exit 1 without "medial axis of region") | engine (exit 1,
"medial axis of region K: ...") | internal (exit 1, "internal error") | crash (other exit / signal) |
timeout | badjson (exit 0 but the output is not a matmesh-mat document).
"""
import argparse
import csv
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor


def pattern_of(msg):
    m = re.search(r"medial axis of region \d+: (.*)$", msg)
    text = m.group(1) if m else re.sub(r"^error: [^:]*: ", "", msg)
    text = re.sub(r", near \([^)]*\)", "", text)
    text = re.sub(r"\(its elements[^)]*\)", "(its elements ...)", text)
    text = re.sub(r"at \([^)]*\)", "at (X)", text)
    text = re.sub(r"-?\d+(\.\d+)?(e[-+]?\d+)?", "N", text)
    return text.strip()


def run_one(binary, path, timeout, workdir):
    out = os.path.join(workdir, f"out_{threading.get_ident()}.json")
    if os.path.exists(out):
        os.unlink(out)
    with tempfile.TemporaryFile() as err:
        t0 = time.monotonic()
        p = subprocess.Popen([binary, "mat", path, "-o", out], stdout=subprocess.DEVNULL, stderr=err,
                             start_new_session=True)
        timed_out = [False]

        def kill():
            timed_out[0] = True
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

        timer = threading.Timer(timeout, kill)
        timer.start()
        _, status, ru = os.wait4(p.pid, 0)
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        dt = time.monotonic() - t0
        err.seek(0)
        stderr = err.read().decode("utf-8", "replace")
    lines = [l for l in stderr.splitlines() if l.startswith("error:")]
    first = lines[0] if lines else (stderr.strip().splitlines()[-1] if stderr.strip() else "")
    rc = p.returncode
    if timed_out[0]:
        cls = "timeout"
    elif rc == 0:
        cls = "ok"
        try:
            with open(out) as fh:
                doc = json.load(fh)
            if doc.get("format") != "matmesh-mat" or not doc.get("branches"):
                cls = "badjson"
        except Exception:
            cls = "badjson"
    elif rc == 1 and "medial axis of region" in first:
        cls = "engine"
    elif rc == 1 and "internal error" in first:
        cls = "internal"
    elif rc == 1 and first.startswith("error:"):
        cls = "rejected"
    else:
        cls = "crash"
    if os.path.exists(out):
        os.unlink(out)
    pat = pattern_of(first) if cls not in ("ok",) else ""
    return rc, dt, ru.ru_maxrss, cls, pat, first.replace("\t", " ")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("out")
    ap.add_argument("manifests", nargs="+")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    items = []
    for m in a.manifests:
        family = os.path.basename(os.path.dirname(os.path.abspath(m)))
        with open(m) as fh:
            for row in csv.DictReader(fh, delimiter="\t"):
                fam = family
                if family == "glyphs":
                    fam = "glyphs-scaled" if row["scale"] != "1" else "glyphs"
                items.append((fam, row["file"]))
    workdir = tempfile.mkdtemp(prefix="matmesh-survey-")
    results = [None] * len(items)
    done = [0]
    lock = threading.Lock()

    def job(i):
        fam, path = items[i]
        results[i] = (fam, path) + run_one(a.binary, path, a.timeout, workdir)
        with lock:
            done[0] += 1
            if done[0] % 200 == 0:
                print(f"  {done[0]}/{len(items)}", file=sys.stderr, flush=True)

    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        list(ex.map(job, range(len(items))))
    with open(a.out, "w") as fh:
        fh.write("family\tfile\trc\tseconds\tmaxrss_kb\tclass\tpattern\tstderr\n")
        for r in results:
            fh.write("\t".join(str(x) for x in r[:3]) + f"\t{r[3]:.3f}\t" + "\t".join(str(x) for x in r[4:]) + "\n")
    os.rmdir(workdir)


if __name__ == "__main__":
    main()
