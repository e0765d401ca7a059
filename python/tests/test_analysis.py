"""features, tempo and segment give what the CLI gives for the same file and options."""
import csv
import io
import json
import math
import struct
import wave

import numpy as np
import pytest

import dancecut

from conftest import cli_json, run_cli


def test_features_match_the_cli_csv(cli, example, motion):
    f = dancecut.features(motion)
    n = motion.num_frames
    rows = list(csv.DictReader(io.StringIO(run_cli(cli, "features", example, "--csv").stdout)))
    assert len(rows) == n
    for name in ("left_elbow_deg", "right_elbow_deg", "left_toe_speed_leg_per_s", "right_toe_height_leg",
                 "weight_effort_smooth_rad_per_s"):
        assert f[name].shape == (n,)
        want = np.array([float(r[name]) if r[name] != "" else np.nan for r in rows])
        # The CSV rounds: each value may differ by half a unit of its last printed digit.
        ulp = np.array([10.0 ** -len(r[name].partition(".")[2]) for r in rows])
        got = f[name]
        assert np.array_equal(np.isnan(got), np.isnan(want)), name
        ok = ~np.isnan(want)
        assert np.all(np.abs(got[ok] - want[ok]) <= 0.5 * ulp[ok] * (1 + 1e-9) + 1e-12), name
    for name in ("symmetric", "left_contact", "analysed"):
        assert f[name].dtype == np.bool_
        np.testing.assert_array_equal(f[name], [r[name] == "1" for r in rows], err_msg=name)
    landings = [i for i, r in enumerate(rows) if r["left_landing"] == "1"]
    np.testing.assert_array_equal(f["left_landings"], landings)
    assert f["left_wrist_body_leg"].shape == (n, 3)
    assert np.isnan(f["left_elbow_deg"][0])  # frame 0 is the reference pose, left out


def test_features_options_reach_the_analysis(motion):
    loose = dancecut.features(motion, symmetry_threshold_deg=170.0)
    strict = dancecut.features(motion, symmetry_threshold_deg=1.0)
    assert loose["symmetric_raw"].sum() > strict["symmetric_raw"].sum()
    with pytest.raises(TypeError, match="unknown option 'no_such'"):
        dancecut.features(motion, no_such=1.0)
    with pytest.raises(dancecut.Error) as e:
        dancecut.features(motion, alpha_s=-1.0)
    assert e.value.code == "value" and "alpha" in e.value.message


def test_tempo_matches_the_cli(cli, example, motion):
    t = dancecut.tempo(motion)
    assert t == cli_json(cli, "tempo", example, "--format", "json")
    assert 60 <= t["bpm"] <= 200 and t["beat_times_s"][0] == pytest.approx(t["count0_s"])


def click_track(path, bpm, seconds, rate=22050):
    """A WAV of short 1 kHz clicks on every beat, starting at 0.5 s."""
    samples = np.zeros(int(seconds * rate))
    for k in range(int((seconds - 0.5) * bpm / 60.0)):
        at = int((0.5 + k * 60.0 / bpm) * rate)
        n = np.arange(min(400, samples.size - at))
        samples[at:at + n.size] += 0.8 * np.sin(2 * math.pi * 1000 * n / rate) * np.exp(-n / 80.0)
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(struct.pack("<%dh" % samples.size, *(samples * 32767).astype(int)))


def test_tempo_from_audio_alone(cli, tmp_path):
    song = tmp_path / "clicks.wav"
    click_track(song, 125.0, 12.0)
    t = dancecut.tempo(audio=song)
    assert t["bpm"] == pytest.approx(125.0, abs=1.0)
    assert t == cli_json(cli, "tempo", "--audio", song, "--format", "json")


def test_tempo_needs_something():
    with pytest.raises(dancecut.Error) as e:
        dancecut.tempo()
    assert e.value.code == "usage"


@pytest.mark.parametrize("args,kwargs", [
    ((), {}),  # tempo estimated from the motion
    (("--bpm", "125", "--start", "0.6", "--method", "okada2015"), {"bpm": 125, "start": 0.6, "method": "okada2015"}),
    (("--bpm", "125", "--start", "0.6", "--beta", "0.4", "--score-threshold", "1"),
     {"bpm": 125, "start": 0.6, "beta_beats": 0.4, "score_threshold": 1.0}),
])
def test_segment_is_the_cli_json(cli, example, motion, args, kwargs):
    s = dancecut.segment(motion, **kwargs)
    assert s.data == cli_json(cli, "segment", example, "--format", "json", *args)


def test_segment_objects(motion):
    s = dancecut.segment(motion, bpm=125, start=0.6)
    assert s.tempo["source"] == "manual" and s.tempo["bpm"] == 125
    assert len(s) == len(s.segments) > 0
    assert s.segments[0]["start_count"] == 0
    assert s.segments[-1]["end_count"] == s.tempo["counts"] - 1
    assert all(a["end_count"] == b["start_count"] for a, b in zip(s.segments, s.segments[1:]))
    records = s.to_records()
    assert [r["start_frame"] for r in records] == [x["start_frame"] for x in s]
    by_count = {b["count"]: b for b in s.boundaries}
    for r in records[1:]:
        assert r["cues"] == "+".join(by_count[r["start_count"]]["cues"])


def test_segment_dataframe(motion):
    pd = pytest.importorskip("pandas")
    s = dancecut.segment(motion, bpm=125, start=0.6)
    df = s.to_dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == len(s)
    assert {"start_count", "end_count", "start_s", "end_s", "cues", "score"} <= set(df.columns)
    assert (df["end_s"] > df["start_s"]).all()


def test_segment_errors(motion):
    with pytest.raises(dancecut.Error) as e:
        dancecut.segment(motion, method="nope")
    assert e.value.code == "usage" and "okada2015" in e.value.message
    with pytest.raises(dancecut.Error) as e:
        dancecut.segment(motion, bpm=125, start=0.6, phrase=5)
    assert e.value.code in ("usage", "value") and e.value.file == motion.source
