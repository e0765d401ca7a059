"""dancecut.read and Motion: the channels are the file's numbers, shared without a copy; the
positions are forward kinematics (bones keep their lengths); errors carry file, line and message."""
import gc
import threading
import time

import numpy as np
import pytest

import dancecut

from conftest import SOURCE_DIR, cli_json, run_cli


def bvh_motion_block(path):
    """Frames, frame time and the first and last rows of the MOTION block, parsed here by hand."""
    with open(path) as f:
        lines = f.read().splitlines()
    at = next(i for i, l in enumerate(lines) if l.strip().startswith("Frames:"))
    frames = int(lines[at].split(":")[1])
    frame_time = float(lines[at + 1].split(":")[1])
    rows = [l for l in lines[at + 2:] if l.strip()]
    return frames, frame_time, np.array(rows[0].split(), float), np.array(rows[-1].split(), float)


def test_read_matches_the_file(example, motion):
    frames, frame_time, first, last = bvh_motion_block(example)
    assert motion.num_frames == len(motion) == frames
    assert motion.frame_time == pytest.approx(frame_time)
    assert motion.fps == pytest.approx(1.0 / frame_time)
    assert motion.channels.shape == (frames, first.size)
    np.testing.assert_allclose(motion.channels[0], first, rtol=0, atol=1e-12)
    np.testing.assert_allclose(motion.channels[-1], last, rtol=0, atol=1e-12)
    assert len(motion.channel_names) == first.size
    assert motion.channel_names[:3] == ["Hips.Xposition", "Hips.Yposition", "Hips.Zposition"]


def test_skeleton_agrees_with_cli_info(cli, example, motion):
    info = cli_json(cli, "info", example, "--json")
    assert len(motion.joint_names) == info["points"]
    assert motion.num_frames == info["frames"]
    assert motion.channels.shape[1] == info["channels"]
    assert sum(motion.end_sites) == info["end_sites"]
    parents = motion.parents
    assert parents[0] == -1 and all(p < i for i, p in enumerate(parents))
    assert motion.joint_names[0] == "Hips" and "LeftToeBase_End" in motion.joint_names


def test_channels_are_a_read_only_view(motion):
    a, b = motion.channels, motion.channels
    assert np.shares_memory(a, b)  # both views of the motion's own buffer
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1.0


def test_channels_keep_the_motion_alive(example):
    ch = dancecut.read(example).channels
    gc.collect()
    frames, _, first, _ = bvh_motion_block(example)
    np.testing.assert_allclose(ch[0], first, rtol=0, atol=1e-12)


def test_positions_are_forward_kinematics(motion):
    p = motion.positions()
    assert p.shape == (motion.num_frames, len(motion.joint_names), 3)
    assert p.flags.c_contiguous and p.dtype == np.float64
    # Root: its position channels plus its OFFSET.
    np.testing.assert_allclose(p[:, 0, :], motion.channels[:, :3] + motion.offsets[0], atol=1e-9)
    # Every bone keeps its OFFSET's length in every frame (CMU has no position channels below the root).
    for i, parent in enumerate(motion.parents):
        if parent < 0:
            continue
        length = np.linalg.norm(p[:, i, :] - p[:, parent, :], axis=1)
        np.testing.assert_allclose(length, np.linalg.norm(motion.offsets[i]), rtol=1e-9, atol=1e-9)


def test_fps_override(example):
    m = dancecut.read(example, fps=60)
    assert m.fps == pytest.approx(60.0)
    assert any("fps=" in w for w in m.warnings)


def test_body(motion):
    b = motion.body
    assert b["up"] == "y" and b["joint_convention"] == "cmu"
    assert 0 < b["leg_length"] < b["height"]


def test_missing_file_raises_with_the_file(tmp_path):
    path = tmp_path / "nope.bvh"
    with pytest.raises(dancecut.Error) as e:
        dancecut.read(path)
    assert e.value.code == "io"
    assert e.value.file == str(path)
    assert str(path) in str(e.value)


def test_syntax_error_carries_file_and_line(tmp_path, example):
    with open(example) as f:
        lines = f.read().splitlines()
    lines[5] = "    OFFSET 0.0 oops 0.0"
    bad = tmp_path / "bad.bvh"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(dancecut.Error) as e:
        dancecut.read(bad)
    assert e.value.file == str(bad)
    assert e.value.line == 6
    assert e.value.code == "syntax"
    assert e.value.message and e.value.message in str(e.value)
    assert str(e.value).startswith("%s:6:" % bad)


def test_bad_fps_is_a_value_error(example):
    with pytest.raises(dancecut.Error) as e:
        dancecut.read(example, fps=-5)
    assert e.value.code == "value"


def test_gil_is_released_while_reading(example):
    """While one thread analyses, another runs Python: with the GIL held it could not tick at all."""
    ticks = []
    done = threading.Event()

    def work():
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < 0.3:
            dancecut.features(dancecut.read(example))
        done.set()

    t = threading.Thread(target=work)
    start = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - start
    # The main thread ticks about once a millisecond; holding the GIL in C++ would stall it for the
    # whole analysis (hundreds of ms). Ask for a tenth of the ideal tick count.
    assert elapsed >= 0.3
    assert len(ticks) > 0.1 * elapsed / 0.001


def test_reads_gltf_through_the_same_entry_point(cli, example, tmp_path, motion):
    """The CLI's glTF clips read back by dancecut.read (io/motion_file.h picks the reader)."""
    import json
    import os
    from conftest import run_cli
    run_cli(cli, "cut", example, "--bpm", "125", "--start", "0.6", "--format", "gltf", "-o", tmp_path / "clips")
    index = json.loads((tmp_path / "clips" / "index.json").read_text())
    clips = sorted(p for p in os.listdir(tmp_path / "clips") if p.endswith(".glb"))
    assert clips, index
    m = dancecut.read(tmp_path / "clips" / clips[0])
    assert m.num_frames > 1 and m.fps == pytest.approx(motion.fps, rel=1e-3)
    assert set(n for n in motion.joint_names if not n.endswith("_End")) <= set(m.joint_names)
    assert m.positions().shape == (m.num_frames, len(m.joint_names), 3)


MMD = SOURCE_DIR / "tests" / "unit" / "data" / "mmd"


def test_a_vmd_reads_on_its_model_as_the_cli_does(cli):
    vmd, pmx = str(MMD / "dance.vmd"), str(MMD / "model.pmx")
    info = cli_json(cli, "info", vmd, "--model", pmx, "--json")
    m = dancecut.read(vmd, model=pmx)
    assert m.num_frames == info["frames"]
    assert m.fps == pytest.approx(info["frame_rate"]["header_fps"])
    assert len(m.joint_names) == info["points"]
    with pytest.raises(dancecut.Error, match="--model"):
        dancecut.read(vmd)
    with pytest.raises(dancecut.Error):
        dancecut.read(vmd, model=pmx, fps=60.0)  # a VMD's frames are MMD's 30 fps


def test_a_keyed_animation_is_sampled_at_fps_and_chosen_by_animation(cli, example, tmp_path):
    run_cli(cli, "cut", example, "--format", "gltf", "-o", tmp_path / "clips")
    glb = str(sorted((tmp_path / "clips").glob("*.glb"))[0])
    info = cli_json(cli, "info", glb, "--json")
    m = dancecut.read(glb)
    assert m.num_frames == info["frames"]
    key_fps = info["animations"][0]["key_fps"]
    assert m.fps == pytest.approx(key_fps, rel=1e-6)
    # Sampled at half the key rate: the same duration in about half the frames (not a relabelled rate).
    half = dancecut.read(glb, fps=key_fps / 2)
    assert half.fps == pytest.approx(key_fps / 2, rel=1e-6)
    assert (half.num_frames - 1) / half.fps == pytest.approx((m.num_frames - 1) / m.fps, abs=2.0 / key_fps)
    assert half.num_frames == cli_json(cli, "info", glb, "--fps", str(key_fps / 2), "--json")["frames"]
    assert dancecut.read(glb, animation=0).num_frames == m.num_frames
    with pytest.raises(dancecut.Error, match="animation"):
        dancecut.read(glb, animation="no such animation")
