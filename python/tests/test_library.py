"""dancecut.Library reads what `dancecut index` wrote, and refuses files that are no library."""
import shutil
import sqlite3

import numpy as np
import pytest

import dancecut

from conftest import run_cli


@pytest.fixture(scope="module")
def library(cli, example, tmp_path_factory):
    root = tmp_path_factory.mktemp("lib")
    (root / "takes").mkdir()
    shutil.copy(example, root / "takes" / "cmu_05_02.bvh")
    db = root / "library.sqlite"
    run_cli(cli, "index", root / "takes", "--db", db, "--bpm", "125", "--start", "0.6")
    return db


def test_takes_and_segments(library, example):
    with dancecut.Library(library) as lib:
        assert lib.meta["format"] == "dancecut-library"
        assert lib.pose_points[0] == "left_elbow" and len(lib.pose_points) == 10
        takes = lib.takes()
        assert len(takes) == 1 and takes[0]["status"] == "ok" and takes[0]["bpm"] == 125
        assert lib.schema_version == 2 and takes[0]["cut_source"] == "automatic"
        segs = lib.segments(takes[0]["id"])
        # The same take segmented in-process at the same tempo: the same units.
        s = dancecut.segment(dancecut.read(example), bpm=125, start=0.6)
        assert [(r["start_count"], r["end_count"]) for r in segs] == [(x["start_count"], x["end_count"]) for x in s]
        assert all(r["take_path"] == takes[0]["path"] for r in segs)
        assert lib.segments() == segs


def test_descriptor_blobs_decode(library):
    with dancecut.Library(library) as lib:
        d = lib.descriptors()
        segs = {s["id"]: s for s in lib.segments()}
        assert len(d) == len(segs)
        for r in d:
            counts = segs[r["segment_id"]]["counts"]
            assert r["pose"].shape == (counts * 4, 10, 3)
            assert r["search_key"].shape == (8, 4, 3)
            assert r["first_pose"].shape == (10, 3) and r["first_root_velocity"].shape == (3,)
            # The mirror is the pose danced left for right: sides swapped, x negated.
            mirrored = r["pose"][:, [5, 6, 7, 8, 9, 0, 1, 2, 3, 4], :] * np.array([-1, 1, 1], np.float32)
            np.testing.assert_allclose(r["pose_mirror"], mirrored, atol=1e-6)


def test_reads_a_version_1_file_as_automatic_cuts(library, tmp_path):
    old = tmp_path / "v1.sqlite"
    shutil.copy(library, old)
    db = sqlite3.connect(old)
    db.execute("ALTER TABLE takes DROP COLUMN cut_source")
    db.execute("ALTER TABLE takes DROP COLUMN segments_document")
    db.execute("UPDATE meta SET value = '1' WHERE key = 'schema_version'")
    db.commit()
    db.close()
    with dancecut.Library(old) as lib:
        assert lib.schema_version == 1
        assert [t["cut_source"] for t in lib.takes()] == ["automatic"]
        assert len(lib.segments()) > 0


def test_refuses_a_newer_schema(library, tmp_path):
    new = tmp_path / "v9.sqlite"
    shutil.copy(library, new)
    db = sqlite3.connect(new)
    db.execute("UPDATE meta SET value = '9' WHERE key = 'schema_version'")
    db.commit()
    db.close()
    with pytest.raises(ValueError, match="schema version 9"):
        dancecut.Library(new)


def test_refuses_what_is_no_library(tmp_path):
    with pytest.raises(FileNotFoundError):
        dancecut.Library(tmp_path / "absent.sqlite")
    other = tmp_path / "other.sqlite"
    db = sqlite3.connect(other)
    db.execute("CREATE TABLE meta (key TEXT, value TEXT)")
    db.execute("INSERT INTO meta VALUES ('format', 'something-else')")
    db.commit()
    db.close()
    with pytest.raises(ValueError, match="no dancecut library"):
        dancecut.Library(other)
    text = tmp_path / "text.sqlite"
    text.write_text("hello")
    with pytest.raises(ValueError, match="no dancecut library"):
        dancecut.Library(text)
