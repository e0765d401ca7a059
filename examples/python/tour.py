# A notebook-style tour of the dancecut Python package (docs/python.md). Plain Python with `# %%`
# cells: VS Code, Spyder and Jupytext run it cell by cell; `python3 tour.py [FILE.bvh]` runs it
# whole (from a build tree: PYTHONPATH=build/python). Needs numpy; pandas and matplotlib are used
# when present.

# %% Read a take: the skeleton and its frames
import os
import sys

import numpy as np

import dancecut

here = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "data", "cmu_05_02.bvh")
m = dancecut.read(path)
print(m)
print("first joints:", list(zip(m.joint_names[:5], m.parents[:5])))
print("channels", m.channels.shape, "first columns", m.channel_names[:4])
print("body:", m.body)

# %% World positions: frames x points x 3, in file units
xyz = m.positions()
head = m.joint_names.index("Head") if "Head" in m.joint_names else len(m.joint_names) - 1
up = "xyz".index(m.body["up"])
print("head height over the take: %.2f to %.2f body heights"
      % (xyz[:, head, up].min() / m.body["height"], xyz[:, head, up].max() / m.body["height"]))

# %% The signals the segmentation reads, one value per frame
f = dancecut.features(m)
sym = f["symmetric"][f["analysed"]].mean()
steps = len(f["left_landings"]) + len(f["right_landings"])
print("arms symmetric %.0f %% of the time, %d foot landings, %d Weight Effort minima"
      % (100 * sym, steps, len(f["effort_minima"])))

# %% Tempo from the motion
t = dancecut.tempo(m)
print("tempo %.1f BPM (confidence %.2f), count 0 at %.2f s, %d beats"
      % (t["bpm"], t["bpm_origin"]["confidence"], t["count0_s"], len(t["beat_times_s"])))

# %% Choreography units on the counts (the tempo estimated, or given: bpm=..., start=...)
s = dancecut.segment(m)
print(s)
for r in s.to_records():
    print("  %s-%s  %6.2f-%6.2f s  cues: %s" % (r["start_label"], r["end_label"], r["start_s"], r["end_s"],
                                            r["cues"] or "-"))

# %% As a table (pandas), and a figure (matplotlib), when installed
try:
    print(s.to_dataframe()[["start_count", "end_count", "start_s", "end_s", "cues", "score"]])
except ImportError as e:
    print(e)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(10, 3))
    ax.plot(f["time_s"], f["left_elbow_deg"], label="left elbow")
    ax.plot(f["time_s"], f["right_elbow_deg"], label="right elbow")
    for b in s.boundaries:
        ax.axvline(b["time_s"], color="k", lw=0.8)
    ax.set_xlabel("s")
    ax.set_ylabel("deg")
    ax.legend()
    fig.savefig(os.path.join(os.environ.get("TMPDIR", "/tmp"), "dancecut_tour.png"))
except ImportError:
    pass
