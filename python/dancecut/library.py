"""A unit library written by ``dancecut index``, read with Python's sqlite3 (docs/formats/library-sqlite.md).

Thin on purpose: the file is SQLite with a documented schema, so this class only opens it
read-only, checks the ``meta`` table, returns rows as dicts and decodes the float32 pose blobs into
numpy arrays. The search stays the CLI's (``dancecut search``).
"""
from __future__ import annotations

import os
import sqlite3
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Union

if TYPE_CHECKING:
    import numpy as np

#: The schema version ``dancecut index`` writes (``meta.schema_version``).
SCHEMA_VERSION = 2
#: The versions this reader reads: version 1 lacks ``takes.cut_source`` and
#: ``takes.segments_document``; its takes read as ``automatic`` cuts, as the CLI reads them.
READABLE_SCHEMA_VERSIONS = (1, 2)

# descriptors' float32 blobs and their shapes per row (counts known from the row).
_POSE_BLOBS = ("pose", "pose_mirror")
_JOIN_BLOBS = ("first_pose", "last_pose", "first_velocity", "last_velocity")
_ROOT_BLOBS = ("first_root_velocity", "last_root_velocity")


class Library:
    """A ``dancecut index`` library, opened read-only.

    ``meta``: the ``meta`` table as a dict. ``pose_points``: the points of every pose, in order.
    ``takes()``, ``segments(take_id=None)``, ``descriptors(segment_id=None)``: rows as dicts;
    descriptor blobs come back as numpy arrays (``pose``: samples x points x 3, leg lengths).
    ``query(sql, params)``: any read-only SQL. Use it as a context manager or call ``close()``.
    """

    def __init__(self, path: Union[str, "os.PathLike[str]"]) -> None:
        self.path = os.fspath(path)
        if not os.path.isfile(self.path):
            raise FileNotFoundError("%s: no such library file (write one with `dancecut index TAKES/ --db %s`)"
                                    % (self.path, self.path))
        uri = "file:%s?mode=ro" % self.path.replace("?", "%3f").replace("#", "%23")
        self._db = sqlite3.connect(uri, uri=True)
        self._db.row_factory = sqlite3.Row
        try:
            rows = self._db.execute("SELECT key, value FROM meta").fetchall()
        except sqlite3.DatabaseError as e:
            self._db.close()
            raise ValueError("%s: no dancecut library (%s)" % (self.path, e)) from e
        self.meta: Dict[str, str] = {r["key"]: r["value"] for r in rows}
        if self.meta.get("format") != "dancecut-library":
            self._db.close()
            raise ValueError("%s: no dancecut library (meta.format is %r, expected 'dancecut-library')"
                             % (self.path, self.meta.get("format")))
        version = int(self.meta.get("schema_version", "0"))
        if version not in READABLE_SCHEMA_VERSIONS:
            self._db.close()
            raise ValueError("%s: library schema version %d, this reader reads %s: use the dancecut that wrote "
                             "it, or index again into a new file"
                             % (self.path, version, " and ".join(map(str, READABLE_SCHEMA_VERSIONS))))
        self.schema_version = version
        self.pose_points: List[str] = self.meta.get("pose_points", "").split(",")

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> "Library":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        return "<dancecut.Library '%s': %d takes, %d segments>" % (self.path, self._count("takes"), self._count("segments"))

    def _count(self, table: str) -> int:
        return int(self._db.execute("SELECT COUNT(*) FROM %s" % table).fetchone()[0])

    def query(self, sql: str, params: Any = ()) -> List[Dict[str, Any]]:
        """Rows of any SQL statement as dicts (the file is open read-only)."""
        return [dict(r) for r in self._db.execute(sql, params)]

    def takes(self) -> List[Dict[str, Any]]:
        """Every take, by id: path, frames, fps, body measures, count grid, status, where its cut
        came from (``cut_source``: automatic, edited, file)..."""
        rows = self.query("SELECT * FROM takes ORDER BY id")
        if self.schema_version == 1:
            for r in rows:
                r.setdefault("cut_source", "automatic")
                r.setdefault("segments_document", "")
        return rows

    def segments(self, take_id: Optional[int] = None) -> List[Dict[str, Any]]:
        """Every unit (or one take's), in take then position order, with its take's path."""
        sql = "SELECT s.*, t.path AS take_path FROM segments s JOIN takes t ON t.id = s.take_id"
        if take_id is None:
            return self.query(sql + " ORDER BY s.take_id, s.position")
        return self.query(sql + " WHERE s.take_id = ? ORDER BY s.position", (take_id,))

    def descriptors(self, segment_id: Optional[int] = None) -> List[Dict[str, Any]]:
        """Every unit's descriptors (or one unit's), blobs decoded: ``pose`` and ``pose_mirror``
        (counts * 4 samples x points x 3), ``search_key`` (8 x 4 x 3), the join poses and
        velocities (points x 3), the root velocities (3,)."""
        sql = "SELECT * FROM descriptors"
        rows = self.query(sql + " ORDER BY segment_id") if segment_id is None else self.query(
            sql + " WHERE segment_id = ?", (segment_id,))
        points = len(self.pose_points)
        for r in rows:
            for k in _POSE_BLOBS:
                if r.get(k) is not None:
                    r[k] = _floats(r[k]).reshape(-1, points, 3)
            if r.get("search_key") is not None:
                r["search_key"] = _floats(r["search_key"]).reshape(8, 4, 3)
            for k in _JOIN_BLOBS:
                if r.get(k) is not None:
                    r[k] = _floats(r[k]).reshape(points, 3)
            for k in _ROOT_BLOBS:
                if r.get(k) is not None:
                    r[k] = _floats(r[k])
        return rows

    def to_dataframe(self, table: str = "segments"):  # -> pandas.DataFrame
        """``takes()`` or ``segments()`` as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        if table == "takes":
            return pd.DataFrame.from_records(self.takes())
        if table == "segments":
            return pd.DataFrame.from_records(self.segments())
        raise ValueError("table %r: expected 'takes' or 'segments'" % table)


def _floats(blob: bytes) -> "np.ndarray":
    import numpy as np
    return np.frombuffer(blob, "<f4")
