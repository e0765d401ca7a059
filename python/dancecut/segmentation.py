"""The result of :func:`dancecut.segment`: the ``dancecut-segments`` JSON document as Python objects."""
from __future__ import annotations

from typing import Any, Dict, Iterator, List


class Segmentation:
    """A segmentation: what ``dancecut segment --format json`` writes (docs/formats/segments-json.md).

    ``data`` is the whole document (a dict, as ``json.load`` gives it); the properties below are
    its parts. Iterating (and ``len``, ``[i]``) goes over the segments.
    """

    def __init__(self, data: Dict[str, Any]) -> None:
        if data.get("format") != "dancecut-segments":
            raise ValueError("not a dancecut-segments document (format %r)" % data.get("format"))
        self.data = data

    @property
    def method(self) -> str:
        """The method that cut it (``dancecut``, ``okada2015``, ...)."""
        return self.data["method"]

    @property
    def input(self) -> Dict[str, Any]:
        """``input``: path, content hash, frames, frame time, reference pose, body measures."""
        return self.data["input"]

    @property
    def tempo(self) -> Dict[str, Any]:
        """``tempo``: where the count grid came from, its bpm, count 0, phrases and ``count_times_s``."""
        return self.data["tempo"]

    @property
    def parameters(self) -> Dict[str, Any]:
        """``parameters``: every feature and segmentation threshold used, with its unit in its name."""
        return self.data["parameters"]

    @property
    def boundaries(self) -> List[Dict[str, Any]]:
        """``boundaries``: count, label (``P.C``), frame, time_s, cues and score of every cut."""
        return self.data["boundaries"]

    @property
    def segments(self) -> List[Dict[str, Any]]:
        """``segments``: the units between consecutive boundaries, covering the whole count grid."""
        return self.data["segments"]

    @property
    def diagnostics(self) -> Dict[str, Any]:
        """``diagnostics``: rule candidates, removed counts, landings, per-count scores."""
        return self.data.get("diagnostics", {})

    @property
    def warnings(self) -> List[str]:
        """What the reader found suspicious about the input (``input.warnings``)."""
        return list(self.data["input"].get("warnings", []))

    def __len__(self) -> int:
        return len(self.segments)

    def __iter__(self) -> Iterator[Dict[str, Any]]:
        return iter(self.segments)

    def __getitem__(self, i: int) -> Dict[str, Any]:
        return self.segments[i]

    def __repr__(self) -> str:
        return "<dancecut.Segmentation %s: %d segments, %d boundaries, %.6g BPM (%s)>" % (
            self.method, len(self.segments), len(self.boundaries), self.tempo["bpm"], self.tempo["source"])

    def to_records(self) -> List[Dict[str, Any]]:
        """One flat dict per segment: its counts, labels, frames and times, with the cues and score
        of the boundary it starts at (empty cues and score 0 for the first segment when count 0
        is no boundary)."""
        starts = {b["count"]: b for b in self.boundaries}
        records = []
        for i, s in enumerate(self.segments):
            b = starts.get(s["start_count"])
            r = {"segment": i}
            r.update(s)
            r["cues"] = "+".join(b["cues"]) if b else ""
            r["score"] = b["score"] if b else 0.0
            records.append(r)
        return records

    def to_dataframe(self):  # -> pandas.DataFrame
        """:meth:`to_records` as a pandas DataFrame, one row per segment (needs pandas: Debian's
        python3-pandas)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("Segmentation.to_dataframe needs pandas (Debian: apt-get install python3-pandas); "
                              "to_records() gives the same rows as dicts") from e
        return pd.DataFrame.from_records(self.to_records())
