#!/usr/bin/env python3
"""The largest joint position error of `cut --format gltf|vmd` clips against the source frames
they come from, in body heights (issue 15: within 1e-4 of the body height).

    dancecut cut TAKE.bvh [tempo options] --format gltf -o clips/
    python3 bench/io/clip_error.py path/to/dancecut TAKE.bvh clips/

Every clip's joint positions (`dancecut positions`) are compared with the source's frames
[source_begin, source_end) of index.json; the body height is `dancecut info`'s. Needs numpy
(Debian's python3-numpy).
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    dc, source, clips = sys.argv[1:4]
    info = json.loads(subprocess.run([dc, "info", "--json", source], capture_output=True, text=True, check=True).stdout)
    height = info["body"]["height"]
    with tempfile.TemporaryDirectory() as tmp:
        src_npy = os.path.join(tmp, "source.npy")
        subprocess.run([dc, "positions", source, "-o", src_npy], check=True)
        src = np.load(src_npy)
        index = json.load(open(os.path.join(clips, "index.json")))
        worst = 0.0
        for c in index["clips"]:
            clip_npy = os.path.join(tmp, "clip.npy")
            subprocess.run([dc, "positions", os.path.join(clips, c["file"]), "-o", clip_npy], check=True,
                           stderr=subprocess.DEVNULL)
            got = np.load(clip_npy)
            f = c["frames"]
            want = src[f["source_begin"]:f["source_end"]]
            if got.shape != want.shape:
                raise SystemExit(f"{c['file']}: shape {got.shape}, the source frames are {want.shape}")
            worst = max(worst, float(np.linalg.norm(got - want, axis=2).max()))
    print(f"{len(index['clips'])} clips of {source}: body height {height:.3f} units, largest joint position "
          f"error {worst:.3e} units = {worst / height:.2e} body heights")


if __name__ == "__main__":
    main()
