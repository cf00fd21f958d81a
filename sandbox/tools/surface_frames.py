#!/usr/bin/env python3
"""Before/after frames of the liquid surface for every shipped scene.

For each scene in scenes/, runs the sandbox headless twice to the same simulated time, once
with the surface as Marching Cubes makes it ("surface": {"smoothing": 0}) and once as
shipped (smoothed, docs/SURFACE.md), and writes the two last frames side by side to
docs/render/<scene>.png. Same frames, same camera, only the smoothing differs.
With --spray the pair is without and with the diffuse spray and foam
("surface": {"spray": {"enabled": false}} against as shipped), written to
docs/render/<scene>_spray.png.

  python3 sandbox/tools/surface_frames.py [--build build] [--out docs/render] [--scene NAME]... [--spray]

The time of each scene's frame is in TIMES (a moment after the first splash).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

# Simulated time of the compared frame [s]: after the first impact, while the surface moves.
TIMES = {
    "default": 0.4,
    "drop_into_pool": 0.9,
    "several_drops": 0.9,
    "shaken_container": 0.8,
    "pouring_stream": 0.5,
    "dam_break": 0.5,
    "dam_break_reference": 0.6,
    "resting_tank": 0.5,
}
# With --spray: the moment of the splash.
SPRAY_TIMES = {"drop_into_pool": 0.7}
WIDTH, HEIGHT = 640, 360


def render(exe, scene_path, seconds, out):
    cmd = [exe, scene_path, "--headless", "-q", "--no-audio", "--no-mp4", "--no-trace", "--snapshots-every", "0",
           "--frames-every", str(seconds), "-d", str(seconds), "--width", str(WIDTH), "--height", str(HEIGHT),
           "-j", "2", "-o", out]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"surface_frames: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    frames = sorted(f for f in os.listdir(os.path.join(out, "frames")) if f.endswith(".png"))
    return os.path.join(out, "frames", frames[-1])


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.path.join(root, "build"))
    p.add_argument("--out", default=os.path.join(root, "docs", "render"))
    p.add_argument("--scene", action="append", help="scene name (default: all in TIMES)")
    p.add_argument("--spray", action="store_true", help="compare without and with spray instead of smoothing")
    a = p.parse_args()
    exe = os.path.join(a.build, "sandbox", "app", "minnaert-sandbox")
    if not os.access(exe, os.X_OK):
        sys.exit(f"surface_frames: no sandbox at {exe} (build first, or give --build)")
    os.makedirs(a.out, exist_ok=True)
    for name in a.scene or sorted(TIMES):
        src = os.path.join(root, "scenes", name + ".json")
        with open(src) as f:
            scene = json.load(f)
        t = (SPRAY_TIMES if a.spray else TIMES).get(name, TIMES.get(name, 0.5))
        with tempfile.TemporaryDirectory() as tmp:
            raw = dict(scene)
            if a.spray:
                raw["surface"] = dict(scene.get("surface", {}), spray={"enabled": False})
            else:
                raw["surface"] = dict(scene.get("surface", {}), smoothing=0)
            raw_path = os.path.join(tmp, name + ".json")
            with open(raw_path, "w") as f:
                json.dump(raw, f)
            before = mpimg.imread(render(exe, raw_path, t, os.path.join(tmp, "before")))
            after = mpimg.imread(render(exe, src, t, os.path.join(tmp, "after")))
        fig, axes = plt.subplots(1, 2, figsize=(2 * WIDTH / 100, HEIGHT / 100 + 0.35), dpi=100)
        titles = ("no spray", "spray and foam (as shipped)") if a.spray else ("Marching Cubes", "smoothed (as shipped)")
        for ax, img, title in ((axes[0], before, titles[0]), (axes[1], after, titles[1])):
            ax.imshow(img)
            ax.set_title(f"{name}, t = {t} s: {title}", fontsize=9)
            ax.axis("off")
        fig.subplots_adjust(left=0, right=1, bottom=0, top=0.93, wspace=0.01)
        path = os.path.join(a.out, name + ("_spray" if a.spray else "") + ".png")
        fig.savefig(path)
        plt.close(fig)
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
