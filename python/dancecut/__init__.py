"""dancecut: cut dance motion capture into choreography units, from Python.

The same library the ``dancecut`` command runs, called in-process::

    import dancecut
    m = dancecut.read("dance.bvh")              # Motion: .fps, .joint_names, .parents, .channels
    xyz = m.positions()                         # numpy, frames x points x 3
    f = dancecut.features(m)                    # dict of numpy arrays, one value per frame
    t = dancecut.tempo(m)                       # the `dancecut tempo --format json` document
    s = dancecut.segment(m, bpm=130, start=2.8) # the `dancecut segment --format json` document
    s.to_dataframe()                            # one row per unit (needs pandas)
    lib = dancecut.Library("library.sqlite")    # a library written by `dancecut index`

Errors raise :class:`dancecut.Error` with ``.code``, ``.file``, ``.line``, ``.column`` and
``.message``. See docs/python.md.
"""
from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING, Any, Dict, Optional, Union

from . import _core
from ._core import Error, Motion, methods
from .library import Library
from .segmentation import Segmentation

__all__ = ["Error", "Library", "Motion", "Segmentation", "features", "methods", "read", "segment", "tempo"]
__version__ = "0.1.0"

if TYPE_CHECKING:  # numpy is imported when the first array is made, not by `import dancecut`
    import numpy as np

PathLike = Union[str, "os.PathLike[str]"]


def read(
    path: PathLike,
    fps: Optional[float] = None,
    joints: Optional[PathLike] = None,
    animation: Union[str, int] = "",
    model: Optional[PathLike] = None,
) -> Motion:
    """Read a motion file as every analysing ``dancecut`` command does.

    ``path``: a BVH, FBX, glTF (.gltf, .glb), Collada or MMD VMD file (docs/formats/motion-files.md).
    ``fps``: for a BVH, the capture's frame rate, replacing the header's; for FBX, glTF and Collada,
    the rate the keyed animation is sampled at (default: its key rate); refused for a VMD (the CLI's
    ``--fps``). ``joints``: a JSON file mapping body roles to joint names, for skeletons whose
    names dancecut does not know (the CLI's ``--joints``); the analyses of this motion use it.
    ``animation``: which animation of a multi-animation file, by its name or 0-based index (the
    CLI's ``--animation``; default the first). ``model``: the PMX model a VMD motion is evaluated
    on (the CLI's ``--model``; required for .vmd, refused otherwise).
    Position channels holding world coordinates are pinned to their OFFSET and a frame rate that
    makes the body move implausibly fast is reported, as by the CLI: both land in
    ``Motion.warnings``. Raises :class:`Error` (file, line, message) for a file that cannot be read.
    """
    return _core.read(path, fps, joints, str(animation), model)


def features(motion: Motion, **options: Union[float, int, bool]) -> Dict[str, np.ndarray]:
    """The per-frame signals the segmentation rules read (``dancecut features``), as numpy arrays.

    Per frame (length ``motion.num_frames``; NaN / False before the first analysed frame):
    ``time_s``, ``analysed``, ``left_elbow_deg``, ``right_elbow_deg``, ``symmetric_raw``,
    ``symmetric``, ``{left,right}_toe_speed_leg_per_s``, ``{left,right}_toe_accel_leg_per_s2``,
    ``{left,right}_toe_height_leg``, ``{left,right}_contact``, ``{left,right}_wrist_body_leg``
    (frames x 3), ``weight_effort_rad_per_s``, ``weight_effort_smooth_rad_per_s``,
    ``hip_height_leg``, ``heading_deg``, ``floor_a_body``, ``floor_b_body``, ``hip_sway_leg``,
    ``chest_twist_deg``, ``head_tilt_deg``. Events, as motion frame indices (int64):
    ``symmetry_switches``, ``{left,right}_landings``, ``{left,right}_takeoffs``, ``effort_minima``.

    ``options``: the thresholds by the names of the JSON's ``parameters.features`` block
    (``symmetry_threshold_deg=30``, ``alpha_s``, ``landing_speed_leg_per_s``, ...,
    ``include_reference_pose``); docs/features.md gives each default and its source.
    """
    return _core._features(motion, options)


def tempo(motion: Optional[Motion] = None, *, audio: Optional[PathLike] = None, audio_offset: float = 0.0,
          bpm: Optional[float] = None, min_bpm: float = 60.0, max_bpm: float = 200.0,
          shifts: bool = True) -> Dict[str, Any]:
    """Tempo, beats, count 0 and phrase phase, from the motion, the song (``audio=``), or both.

    Returns the ``dancecut tempo --format json`` document (docs/formats/tempo-json.md) as a dict:
    ``bpm``, ``count0_s``, ``beat_times_s``, ``phrase_start_beats``, confidences, ``notes``...
    ``audio_offset``: song time (s) at capture time 0. ``bpm``: a known tempo (beats are still
    tracked). ``min_bpm``/``max_bpm``: the search range. ``shifts``: look for 4-count phrase shifts.
    """
    return json.loads(_core._tempo(motion, audio, audio_offset, bpm, min_bpm, max_bpm, shifts))


def segment(motion: Motion, bpm: Optional[float] = None, start: Optional[float] = None,
            method: str = "dancecut", *, beats: Optional[PathLike] = None, audio: Optional[PathLike] = None,
            audio_offset: float = 0.0, phrase: int = 8, phrase_offset: Optional[int] = None,
            **options: Union[float, int, bool]) -> Segmentation:
    """Cut the motion into choreography units on the music's counts (``dancecut segment``).

    The tempo: ``bpm`` with ``start`` (time of count 0, s) is a fixed grid; either alone fixes
    that value and estimates the other; ``beats`` is a beat file; ``audio`` a song to estimate
    the beats from with the motion; none of them: estimated from the motion. ``phrase``: counts
    per phrase (8 or 4); ``phrase_offset``: count index of the first phrase start. ``method``:
    one of :data:`methods`. ``options``: feature and segmentation thresholds by the names of the
    JSON's ``parameters`` block (``beta_beats``, ``score_threshold``, ``symmetry_threshold_deg``...).

    Returns a :class:`Segmentation` holding exactly what ``dancecut segment --format json`` writes
    for the same file and options (docs/formats/segments-json.md).
    """
    return Segmentation(json.loads(_core._segment(motion, bpm, start, beats, audio, audio_offset, phrase,
                                                  phrase_offset, method, options)))
