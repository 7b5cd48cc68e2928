#!/usr/bin/env python3
"""Times the derivation of the lambda-2 criterion for every time step of a mesh.

For each time step, `facetray render` of a tiny constant-sampling scene whose field is
lambda2(VELOCITY); the "loading field" step it reports on stderr is the time to read the
velocity and derive lambda-2 from its Green-Gauss gradient (the render itself is 16x16).

    tools/time_lambda2.py [--facetray build/facetray] [--times T ...] MESH VELOCITY
    tools/time_lambda2.py ../shared/data/hotRoomDual U
    tools/time_lambda2.py "gen:poly?cells=1000000" velocity
"""
import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mesh")
    parser.add_argument("velocity")
    parser.add_argument("--facetray", default="build/facetray")
    parser.add_argument("--times", nargs="+", help="only these time steps (default: every one)")
    args = parser.parse_args()
    mesh = args.mesh if args.mesh.startswith("gen:") else str(Path(args.mesh).resolve())
    info = json.loads(subprocess.run([args.facetray, "info", mesh, "--json"], check=True, capture_output=True,
                                     text=True).stdout)
    print(f"{mesh}: {info['cells']} cells, {len(info['time_steps'])} time steps", flush=True)
    times = []
    with tempfile.TemporaryDirectory() as work:
        scene = Path(work) / "scene.json"
        for step in args.times or info["time_steps"]:
            scene.write_text(json.dumps({"data": {"path": mesh, "field": f"lambda2({args.velocity})", "time": step},
                                         "render": {"size": [16, 16], "sampling": "constant"}}))
            run = subprocess.run([args.facetray, "render", str(scene), "-o", str(Path(work) / "out.png")],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"time step {step}: {run.stderr.strip()}")
            seconds = float(re.search(r"loading field: done in ([0-9.]+) s", run.stderr).group(1))
            times.append(seconds)
            print(f"  time {step}: {seconds:.2f} s", flush=True)
    print(f"all {len(times)} steps: {sum(times):.2f} s, median {statistics.median(times):.2f} s per step")


if __name__ == "__main__":
    main()
