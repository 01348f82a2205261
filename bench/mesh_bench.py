#!/usr/bin/python3
"""The mesh benchmark of issue 20 (bench/README.md, "The mesh benchmark").

Our mesher (`matmesh mesh`, or the same chain in-process through the library where the command line
does not have `mesh` yet: matmesh-bench-ours-mesh) against CGAL's refine_Delaunay_mesh_2 (20.7 degrees,
matmesh-bench-cgal-mesh) and Gmsh's Frontal-Delaunay on one thread (matmesh-bench-gmsh-mesh), each a
whole process reading the same Triangle .poly file. Every run's wall time and peak resident set come
from the kernel's accounting of that child (os.wait4's rusage), its triangles and quality from the JSON
line (peers) or the --stats file (ours) it writes, all measured by matmesh::meshQuality.

Two kinds of inputs, generated deterministically (seeded) by matmesh-bench-mesh-input from the medial
axis benchmark's generator (bench/inputs.cpp):
  (a) many triangles per boundary element: a square plate with 2 x 2 square holes and a 32-vertex star,
      with --max-size H = 1/800 of the larger side (the same H for every mesher) and H chosen for about
      1e5, 1e6 and 1e7 triangles (1e7 for ours and CGAL only);
  (b) boundary-dominated, no size input: plates with 32 x 32 and 100 x 100 square holes, star polygons
      of 1e4 and 1e5 vertices with blunt corners (mesh_input.cpp wavyStar).
Medians over rounds in which the meshers alternate, 5 runs where a mesher's first run took under
--small-seconds, 3 otherwise. Writes bench/results/mesh.json (every run) and mesh.md (the tables).

    /usr/bin/python3 bench/mesh_bench.py                 # builds build-bench (-j2), runs everything
    /usr/bin/python3 bench/mesh_bench.py --only b --meshers ours,cgal --no-write
    /usr/bin/python3 bench/mesh_bench.py --help
"""

import argparse
import datetime
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESHERS = ["ours", "cgal", "gmsh"]
TARGETS = ["matmesh-cli", "matmesh-bench-mesh-input", "matmesh-bench-ours-mesh", "matmesh-bench-cgal-mesh",
           "matmesh-bench-gmsh-mesh"]


# ---------------------------------------------------------------------------------------------- inputs

# (name, family, n for bench/inputs.cpp, what); n for the plates is 4 + 4 g^2 (g x g holes).
SHAPES = {
    "plate-4": ("plate-squares", 4 + 4 * 4, "square plate, 2 x 2 square holes"),
    "star-32": ("star", 32, "star polygon, 32 vertices"),
    "plate-1024": ("plate-squares", 4 + 4 * 1024, "square plate, 32 x 32 square holes"),
    "plate-10000": ("plate-squares", 4 + 4 * 10000, "square plate, 100 x 100 square holes"),
    "star-1e4": ("wavy-star", 10000, "wavy star polygon (blunt corners), 10^4 vertices"),
    "star-1e5": ("wavy-star", 100000, "wavy star polygon (blunt corners), 10^5 vertices"),
}


def max_size_for(shape, target_triangles):
    """The edge bound H whose equilateral triangles (area sqrt(3)/4 H^2) would tile the shape's area
    `target_triangles` times: the same H for every mesher, whose own triangle counts then differ (CGAL
    takes H as a bound, Gmsh and ours as a target spacing)."""
    return math.sqrt(4 * shape["area"] / (math.sqrt(3) * target_triangles))


def cases(shapes, args):
    """Every (input, size) of the sweep, in order, as dicts."""
    out = []
    if "a" in args.only:
        for name in (n for n in ("plate-4", "star-32") if n in shapes):
            s = shapes[name]
            side = max(s["bbox"][2] - s["bbox"][0], s["bbox"][3] - s["bbox"][1])
            sizes = [("1e5", max_size_for(s, 1e5)), ("L/800", side / 800), ("1e6", max_size_for(s, 1e6))]
            if args.max_triangles >= 1e7:
                sizes.append(("1e7", max_size_for(s, 1e7)))
            for label, h in sizes:
                meshers = [m for m in args.meshers if not (m == "gmsh" and label == "1e7")]
                out.append({"kind": "a", "input": name, "size": label, "max_size": h, "meshers": meshers})
    if "b" in args.only:
        for name in (n for n in ("plate-1024", "plate-10000", "star-1e4", "star-1e5") if n in shapes):
            out.append({"kind": "b", "input": name, "size": "none", "max_size": 0.0, "meshers": list(args.meshers)})
    return out


# ------------------------------------------------------------------------------------------ processes

def run_measured(cmd, stdout_path, stderr_path, timeout_s):
    """Runs cmd as a child and returns (status, wall seconds, peak RSS in MB): the wall time from the fork
    to the reaping, the peak from the kernel's accounting of that child alone (ru_maxrss, KiB). A child
    still running after timeout_s is killed: status "timeout"."""
    with open(stdout_path, "wb") as out, open(stderr_path, "wb") as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        timed_out = threading.Event()

        def kill():
            timed_out.set()
            try:
                os.kill(proc.pid, 9)
            except ProcessLookupError:
                pass

        timer = threading.Timer(timeout_s, kill)
        timer.start()
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        timer.cancel()
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    if timed_out.is_set():
        return "timeout", wall, usage.ru_maxrss / 1024.0
    if proc.returncode < 0:
        return "crash (signal %d)" % -proc.returncode, wall, usage.ru_maxrss / 1024.0
    if proc.returncode != 0:
        return "error", wall, usage.ru_maxrss / 1024.0
    return "ok", wall, usage.ru_maxrss / 1024.0


def tail(path, lines=3):
    try:
        with open(path, errors="replace") as f:
            return " | ".join(f.read().strip().splitlines()[-lines:])
    except OSError:
        return ""


class Runner:
    def __init__(self, args, build, work):
        self.args, self.build, self.work = args, build, work
        self.ours_mode = args.ours
        if self.ours_mode == "auto":
            # `matmesh --help` lists the subcommands, one per line: is `mesh` among them?
            tool = os.path.join(build, "matmesh")
            probe = subprocess.run([tool, "--help"], capture_output=True, text=True) if os.path.exists(tool) else None
            has_mesh = probe is not None and any(l.split()[:1] == ["mesh"] for l in probe.stdout.splitlines() if l.startswith("  "))
            self.ours_mode = "cli" if has_mesh else "inprocess"

    def command(self, mesher, path, h, tag):
        size = ["--max-size", repr(h)] if h > 0 else []
        if mesher == "ours" and self.ours_mode == "cli":
            return [os.path.join(self.build, "matmesh"), "mesh", path, "-o", tag + ".msh", "--stats",
                    tag + ".stats.json"] + size
        if mesher == "ours":
            return [os.path.join(self.build, "matmesh-bench-ours-mesh"), path, "-o", tag + ".msh"] + size
        return [os.path.join(self.build, "matmesh-bench-%s-mesh" % mesher), path] + size

    def figures(self, mesher, tag):
        """The mesher's figures in the peers' JSON layout."""
        if mesher == "ours" and self.ours_mode == "cli":
            with open(tag + ".stats.json") as f:
                s = json.load(f)
            sec = s.get("seconds", {})
            meshing = sum(sec.get(k, 0.0) for k in ("prepare", "mat", "decompose", "mesh"))
            return {"mesher": "ours", "triangles": s["triangles"], "nodes": s["nodes"],
                    "min_angle_deg": s["min_angle_deg"], "max_angle_deg": s["max_angle_deg"],
                    "mean_radius_ratio": s["mean_radius_ratio"], "min_radius_ratio": s["min_radius_ratio"],
                    "area": s.get("mesh_area"), "seconds": meshing, "stage_seconds": sec,
                    "subdomains": s.get("subdomains")}
        with open(tag + ".out") as f:
            lines = [l for l in f.read().splitlines() if l.strip().startswith("{")]
        return json.loads(lines[-1])

    def run_once(self, mesher, case, path, run):
        tag = os.path.join(self.work, "%s-%s-%s-%d" % (case["input"], case["size"].replace("/", "_"), mesher, run))
        for ext in (".msh", ".stats.json", ".out"):
            if os.path.exists(tag + ext):
                os.remove(tag + ext)
        timeout = self.args.gmsh_timeout if mesher == "gmsh" else self.args.timeout
        cmd = self.command(mesher, path, case["max_size"], tag)
        status, wall, peak = run_measured(cmd, tag + ".out", tag + ".err", timeout)
        r = {"run": run, "status": status, "wall_s": wall, "peak_mb": peak}
        if status == "ok":
            try:
                r["figures"] = self.figures(mesher, tag)
                if not r["figures"].get("triangles"):
                    r["status"], r["message"] = "error", "no triangles"
            except (OSError, ValueError, KeyError) as e:
                r["status"], r["message"] = "error", "unreadable figures: %s" % e
        elif status != "timeout":
            r["message"] = tail(tag + ".err")
        if os.path.exists(tag + ".msh") and not self.args.keep_meshes:
            os.remove(tag + ".msh")  # a 1e7-triangle .msh is a gigabyte
        sys.stderr.write("  %-5s run %d: %s %.3f s, %.0f MB%s\n" % (
            mesher, run + 1, r["status"], wall, peak,
            ", %d triangles" % r["figures"]["triangles"] if "figures" in r else
            (": " + r.get("message", "")) if r["status"] == "error" else ""))
        return r


def measure(runner, case, path, skip):
    """Rounds of runs, the meshers alternating within each round so that a slow spell of the shared
    machine hits all of them; a mesher stops at its first failure or timeout."""
    args = runner.args
    cells = {m: {"runs": [], "wanted": args.runs_small, "status": "ok"} for m in case["meshers"]}
    for m in case["meshers"]:
        if m in skip:
            cells[m].update(status="skipped", message=skip[m], wanted=0)
    for rnd in range(max(args.runs_small, args.runs)):
        for m in case["meshers"]:
            c = cells[m]
            if c["status"] != "ok" or len(c["runs"]) >= c["wanted"]:
                continue
            r = runner.run_once(m, case, path, rnd)
            c["runs"].append(r)
            if r["status"] != "ok":
                c["status"], c["message"] = r["status"], r.get("message", "")
                continue
            if rnd == 0 and r["wall_s"] >= args.small_seconds:
                c["wanted"] = args.runs_long if r["wall_s"] >= args.long_seconds else args.runs
    return cells


# ---------------------------------------------------------------------------------------------- figures

def med(xs):
    return statistics.median(xs) if xs else None


def summarize(cell):
    ok = [r for r in cell["runs"] if r["status"] == "ok"]
    if cell["status"] != "ok" or not ok:
        return None
    f = ok[0]["figures"]  # the meshes are deterministic: the first run's figures
    wall = med([r["wall_s"] for r in ok])
    peak = med([r["peak_mb"] for r in ok])
    s = {"runs": len(ok), "triangles": f["triangles"], "nodes": f["nodes"], "wall_s": wall,
         "meshing_s": med([r["figures"]["seconds"] for r in ok]), "peak_mb": peak,
         "triangles_per_s": f["triangles"] / wall, "us_per_triangle": 1e6 * wall / f["triangles"],
         "bytes_per_triangle": peak * 1048576 / f["triangles"]}
    for k in ("min_angle_deg", "max_angle_deg", "mean_radius_ratio", "min_radius_ratio"):
        s[k] = f[k]
    stages = {}
    for r in ok:
        for k, v in (r["figures"].get("stage_seconds") or {}).items():
            stages.setdefault(k, []).append(v)
    s["stage_seconds"] = {k: med(v) for k, v in stages.items()}
    return s


def paired(a, b):
    """The median over the rounds of a's wall time over b's in the same round."""
    q = [ra["wall_s"] / rb["wall_s"] for ra, rb in zip(a["runs"], b["runs"])
         if ra["status"] == "ok" and rb["status"] == "ok"]
    return med(q)


def fmt_s(x):
    if x is None:
        return ""
    return "%.0f" % x if x >= 100 else "%.1f" % x if x >= 10 else "%.2f" % x if x >= 1 else "%.3f" % x


def fmt_n(n):
    return "{:,}".format(n).replace(",", " ")


def fmt_rate(x):
    if x >= 1e6:
        return "%.2f M" % (x / 1e6)
    return "%.0f k" % (x / 1e3) if x >= 1e4 else "%.1f k" % (x / 1e3)


def cell_status(cell):
    if cell["status"] == "timeout":
        t = max(r["wall_s"] for r in cell["runs"]) if cell["runs"] else 0
        return "timeout (%.0f s)" % t
    if cell["status"] == "skipped":
        return "skipped: " + cell.get("message", "")
    return "**%s**: %s" % (cell["status"], cell.get("message", "")[:120])


def markdown(meta, results, shapes):
    out = []
    w = out.append
    w("# The mesh benchmark (issue 20)\n")
    w("Generated by `bench/mesh_bench.py` (bench/README.md, \"The mesh benchmark\"), %s, commit %s%s." % (
        meta["date"], meta["commit"][:7], " (with uncommitted changes)" if meta["dirty"] else ""))
    w("%s; %d CPUs, %s; load average %.2f at the start, %.2f at the end; %.0f s in all. Ours: %s. "
      "CGAL %s, Gmsh %s.\n" % (meta["cpu"], meta["nproc"], meta["memory"], meta["load_start"],
                               meta["load_end"], meta["elapsed_s"], meta["ours"], meta["cgal"], meta["gmsh"]))
    w("Every figure is of a whole process (fork to exit): **s** the median wall time, **tri/s** triangles over "
      "it, **µs/tri** its inverse, **MB** the median peak resident set (ru_maxrss), **B/tri** that over the "
      "triangles. Quality by matmesh::meshQuality for every mesher: smallest and largest angle, mean and "
      "least radius ratio 2·r_in/r_circ. Medians of %d runs where the first took under %.0f s, of %d where "
      "it took under %.0f s, else of %d (the runs column); the meshers alternate within each round.\n" % (
          meta["options"]["runs_small"], meta["options"]["small_seconds"], meta["options"]["runs"],
          meta["options"]["long_seconds"], meta["options"]["runs_long"]))
    w("Inputs:\n")
    for name, s in shapes.items():
        w("- `%s`: %s (%s n=%d seed %d): %d vertices, %d holes, area %.4g, side %.4g" % (
            name, SHAPES[name][2], s["family"], s["n"], s["seed"], s["vertices"], s["holes"], s["area"],
            max(s["bbox"][2] - s["bbox"][0], s["bbox"][3] - s["bbox"][1])))
    w("")
    header = ("| input | H | mesher | runs | triangles | s | meshing s | tri/s | µs/tri | MB | B/tri | min ° | max ° "
              "| mean RR | min RR |\n| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
              "| ---: | ---: | ---: |")
    for kind, title in (("a", "## (a) Many triangles per boundary element (--max-size H, the same for all)"),
                        ("b", "## (b) Boundary-dominated, no size input")):
        rows = [r for r in results if r["kind"] == kind]
        if not rows:
            continue
        w(title + "\n")
        w("**meshing s** is the mesher's own time from the read input to the triangles (ours: prepare, medial "
          "axis, decomposition, mesh; CGAL: constrained triangulation and refinement; Gmsh: generate(2)).\n")
        w(header)
        for r in rows:
            hl = "%s (%.3g)" % (r["size"], r["max_size"]) if r["max_size"] > 0 else "none"
            for m in r["meshers"]:
                s = r["summary"].get(m)
                if s is None:
                    w("| %s | %s | %s | | %s ||||||||||" % (r["input"], hl, m, cell_status(r["cells"][m])))
                    continue
                w("| %s | %s | %s | %d | %s | %s | %s | %s | %.2f | %.0f | %.0f | %.1f | %.1f | %.3f | %.3f |" % (
                    r["input"], hl, m, s["runs"], fmt_n(s["triangles"]), fmt_s(s["wall_s"]), fmt_s(s["meshing_s"]),
                    fmt_rate(s["triangles_per_s"]), s["us_per_triangle"], s["peak_mb"], s["bytes_per_triangle"],
                    s["min_angle_deg"], s["max_angle_deg"], s["mean_radius_ratio"], s["min_radius_ratio"]))
        w("")
        w("Ours against CGAL (and Gmsh): ratios of the medians; *paired* is the median over the rounds of "
          "that round's ratio of wall times.\n")
        w("| input | H | tri/s ours/CGAL | s ours/CGAL | paired | B/tri ours/CGAL | min RR ours, CGAL | "
          "s ours/Gmsh | tri/s ours/Gmsh |\n| --- | --- | ---: | ---: | ---: | ---: | --- | ---: | ---: |")
        for r in rows:
            o, c, g = (r["summary"].get(m) for m in MESHERS)
            if o is None:
                continue
            hl = r["size"] if r["max_size"] > 0 else "none"
            cc = ["", "", "", "", ""]
            if c is not None:
                cc = ["%.2f" % (o["triangles_per_s"] / c["triangles_per_s"]), "%.2f" % (o["wall_s"] / c["wall_s"]),
                      "%.2f" % paired(r["cells"]["ours"], r["cells"]["cgal"]),
                      "%.2f" % (o["bytes_per_triangle"] / c["bytes_per_triangle"]),
                      "%.3f, %.3f" % (o["min_radius_ratio"], c["min_radius_ratio"])]
            gg = ["", ""]
            if g is not None:
                gg = ["%.2f" % (o["wall_s"] / g["wall_s"]), "%.2f" % (o["triangles_per_s"] / g["triangles_per_s"])]
            elif "gmsh" in r["cells"]:
                gg = [cell_status(r["cells"]["gmsh"]), ""]
            w("| %s | %s | %s |" % (r["input"], hl, " | ".join(cc + gg)))
        w("")
        if kind == "a":
            w("Time per triangle at the largest size against 1e5 (issue 20: ours within 1.3×):\n")
            w("| input | mesher | µs/tri at 1e5 | at the largest | ratio |\n| --- | --- | ---: | ---: | ---: |")
            for name in sorted({r["input"] for r in rows}):
                rs = [r for r in rows if r["input"] == name]
                for m in MESHERS:
                    ss = [(r["size"], r["summary"].get(m)) for r in rs if r["summary"].get(m)]
                    base = [s for lab, s in ss if lab == "1e5"]
                    if not base or len(ss) < 2:
                        continue
                    big = max(ss, key=lambda x: x[1]["triangles"])
                    w("| %s | %s | %.2f | %.2f (%s) | %.2f |" % (
                        name, m, base[0]["us_per_triangle"], big[1]["us_per_triangle"], big[0],
                        big[1]["us_per_triangle"] / base[0]["us_per_triangle"]))
            w("")
    stage_rows = [r for r in results if r["summary"].get("ours")]
    if stage_rows:
        w("## Where our time goes\n")
        w("Median seconds per stage of ours (%s), as the pipeline times them: read = the file read, prepare = "
          "tidy, validate, normalise, approximate curves, mat = computeMedialAxis, decompose, mesh = "
          "meshDecomposition (strips, smoothing, refinement), write = the .msh; *other* is the process's wall "
          "time less the stages (start, exit, the figures).\n" %
          meta["ours"])
        keys = ["read", "prepare", "mat", "decompose", "mesh", "write"]
        w("| input | H | wall s | " + " | ".join(keys) + " | other | mat share |\n| --- | --- | ---: | "
          + " | ".join("---:" for _ in keys) + " | ---: | ---: |")
        for r in stage_rows:
            s = r["summary"]["ours"]
            st = s["stage_seconds"]
            total = sum(st.get(k, 0.0) for k in keys)
            w("| %s | %s | %s | %s | %s | %.0f %% |" % (
                r["input"], r["size"], fmt_s(s["wall_s"]), " | ".join(fmt_s(st.get(k)) for k in keys),
                fmt_s(s["wall_s"] - total), 100 * st.get("mat", 0.0) / s["wall_s"]))
        w("")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------------------------- main

def git(*a):
    return subprocess.run(["git", "-C", ROOT] + list(a), capture_output=True, text=True).stdout.strip()


def first_line(path, key):
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(key):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return ""


def package_version(p):
    return subprocess.run(["dpkg-query", "-W", "-f=${Version}", p], capture_output=True, text=True).stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build-bench"))
    ap.add_argument("--no-build", action="store_true", help="use the binaries as they are")
    ap.add_argument("--ours", choices=["auto", "cli", "inprocess"], default="auto",
                    help="auto: the command line if it has `matmesh mesh`, else in-process")
    ap.add_argument("--only", default="ab", help="a, b or ab: which kind of inputs")
    ap.add_argument("--inputs", default="", help="comma-separated input names (default all of --only)")
    ap.add_argument("--sizes", default="", help="comma-separated size labels of (a): 1e5,L/800,1e6,1e7")
    ap.add_argument("--meshers", default="ours,cgal,gmsh")
    ap.add_argument("--max-triangles", type=float, default=1e7, help="below 1e7: no 1e7 runs")
    ap.add_argument("--runs", type=int, default=3, help="runs where the first takes --small-seconds or more")
    ap.add_argument("--runs-small", type=int, default=5)
    ap.add_argument("--small-seconds", type=float, default=5.0)
    ap.add_argument("--runs-long", type=int, default=3, help="runs where the first takes --long-seconds or more")
    ap.add_argument("--long-seconds", type=float, default=120.0)
    ap.add_argument("--timeout", type=float, default=600, help="seconds per run (ours, CGAL)")
    ap.add_argument("--gmsh-timeout", type=float, default=300, help="seconds per Gmsh run")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default="", help="inputs and outputs (default BUILD/mesh-bench)")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results"))
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--keep-meshes", action="store_true")
    ap.add_argument("--from-json", default="", help="only write the tables again from a mesh.json")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            doc = json.load(f)
        md = markdown(doc["meta"], doc["results"], doc["inputs"])
        print(md)
        if not args.no_write:
            with open(os.path.join(args.out, "mesh.md"), "w") as f:
                f.write(md)
        return
    args.meshers = [m for m in args.meshers.split(",") if m]
    for m in args.meshers:
        if m not in MESHERS:
            ap.error("unknown mesher " + m)

    build = os.path.abspath(args.build_dir)
    if not args.no_build:
        subprocess.run(["cmake", "-S", ROOT, "-B", build, "-DMATMESH_BENCH=ON", "-DMATMESH_VIEWER=OFF",
                        "-DMATMESH_TESTS=OFF", "-DCMAKE_BUILD_TYPE=Release"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run(["cmake", "--build", build, "-j2", "--target"] + TARGETS[1:], check=True)
        # The command line is built apart: where it does not build, ours runs in-process (--ours auto).
        if subprocess.run(["cmake", "--build", build, "-j2", "--target", TARGETS[0]]).returncode != 0:
            sys.stderr.write("matmesh (the command line) did not build: ours runs in-process\n")
            if os.path.exists(os.path.join(build, "matmesh")):
                os.remove(os.path.join(build, "matmesh"))
    work = os.path.abspath(args.work or os.path.join(build, "mesh-bench"))
    os.makedirs(work, exist_ok=True)
    runner = Runner(args, build, work)

    started = time.time()
    meta = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
            "cpu": first_line("/proc/cpuinfo", "model name"), "nproc": os.cpu_count(),
            "memory": first_line("/proc/meminfo", "MemTotal"), "kernel": platform.release(),
            "load_start": os.getloadavg()[0], "cgal": package_version("libcgal-dev"),
            "gmsh": package_version("libgmsh-dev"),
            "ours": "`matmesh mesh` (the command line)" if runner.ours_mode == "cli" else
                    "in-process through pipeline::run (matmesh-bench-ours-mesh), the command line not having `mesh`",
            "options": {k: v for k, v in vars(args).items()}}

    wanted = set(n for n in args.inputs.split(",") if n)
    shapes = {}
    for name, (family, n, _) in SHAPES.items():
        if wanted and name not in wanted:
            continue
        kind = "a" if name in ("plate-4", "star-32") else "b"
        if kind not in args.only:
            continue
        path = os.path.join(work, name + ".poly")
        res = subprocess.run([os.path.join(build, "matmesh-bench-mesh-input"), family, str(n), str(args.seed), path],
                             capture_output=True, text=True, check=True)
        shapes[name] = json.loads(res.stdout)

    sizes = set(s for s in args.sizes.split(",") if s)
    results = []
    gave_up = {}  # (input family, mesher) -> why larger inputs of the kind are skipped
    for case in cases(shapes, args):
        if case["input"] not in shapes or (case["kind"] == "a" and sizes and case["size"] not in sizes):
            continue
        sys.stderr.write("%s, H %s (%s): %s\n" % (case["input"], case["size"], "%.4g" % case["max_size"],
                                                  ", ".join(case["meshers"])))
        family = (case["kind"], shapes[case["input"]]["family"],
                  case["input"] if case["kind"] == "a" else "")
        skip = {m: gave_up[(family, m)] for m in case["meshers"] if (family, m) in gave_up}
        cells = measure(runner, case, os.path.join(work, case["input"] + ".poly"), skip)
        for m, c in cells.items():
            if c["status"] not in ("ok", "skipped") and (family, m) not in gave_up:
                gave_up[(family, m)] = "%s on %s %s" % (c["status"], case["input"], case["size"])
        case["cells"] = cells
        case["summary"] = {m: summarize(c) for m, c in cells.items()}
        results.append(case)

    meta["load_end"] = os.getloadavg()[0]
    meta["elapsed_s"] = time.time() - started
    md = markdown(meta, results, shapes)
    print(md)
    if not args.no_write:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "mesh.md"), "w") as f:
            f.write(md)
        with open(os.path.join(args.out, "mesh.json"), "w") as f:
            json.dump({"meta": meta, "inputs": shapes, "results": results}, f, indent=1)
            f.write("\n")
        sys.stderr.write("wrote %s/mesh.md and mesh.json\n" % args.out)


if __name__ == "__main__":
    main()
