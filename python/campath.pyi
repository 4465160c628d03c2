"""Keyframed camera paths: read and write scene files (load, parse, Document.save), bake a
path (Path) and evaluate, sample or export it. Bad input raises campath.Error.

Type stubs of the compiled module (python/src/*.cpp); units are scene units, seconds and degrees.
"""

import os
from typing import Iterator, Literal, Sequence, SupportsFloat, TypedDict

import numpy as np
import numpy.typing as npt

__version__: str

Vec3 = tuple[float, float, float]
# Any sequence of 3 numbers (tuple, list, NumPy array) where a vector is set.
Vec3Like = Sequence[SupportsFloat] | npt.NDArray[np.float64]
StrPath = str | os.PathLike[str]

ErrorCode = Literal[
    "invalid", "file_unreadable", "not_a_regular_file", "file_too_large", "malformed_json",
    "unsupported_encoding", "nesting_too_deep", "wrong_type", "not_finite", "out_of_range",
    "missing", "unknown_key", "duplicate_key", "unknown_value", "unsupported_version",
    "missing_version", "too_many", "over_budget", "segment_never_arrives", "segment_too_slow",
    "ambiguous_turn", "infeasible_duration",
]

class Error(ValueError):
    """Bad input (a scene file, a document value, an argument): a ValueError whose message is the
    diagnostic's one-line text ("a.json: keyframes[3].velocity: must be >= 0")."""

    # What kind of problem; stable across releases.
    code: ErrorCode
    # The file the problem is in ("" when the input did not come from a file).
    file: str
    # The keyframe (0-based) or segment (from keyframe i to i + 1) concerned, or None.
    keyframe: int | None
    segment: int | None
    # The scene-file field, relative to the keyframe when keyframe is set ("velocity",
    # "position[1]"), else from the document's root ("settings.easeFraction", "version"), or an
    # argument's name ("fps", "size", "format"); "" for the whole thing.
    field: str
    # 1-based line and column in file (malformed JSON only), or None.
    line: int | None
    column: int | None
    # What is wrong, in words meant for a person ("must be >= 0").
    message: str

class Keyframe:
    """One key of a camera path, as the user enters it. Units are scene units and seconds.
    A value type: Document.keyframes[i] is a copy; assign it back to change the document.
    Values are checked (campath.Error) when a Path is baked, a document saved or exported."""

    def __init__(
        self,
        *,
        position: Vec3Like = ...,
        look_at: Vec3Like = ...,
        velocity: float = ...,
        tangent_length: float = ...,
        fov: float = ...,
        roll: float = ...,
        duration: float | None = ...,
        hold: float = ...,
    ) -> None:
        """Keyword-only: any of the properties by name; the others keep their defaults
        (all 0, fov 60)."""
    @property
    def position(self) -> Vec3:
        """Camera position P (scene units), |x|, |y|, |z| <= 1e9."""
    @position.setter
    def position(self, value: Vec3Like) -> None: ...
    @property
    def look_at(self) -> Vec3:
        """Point the camera looks at, B (scene units). B == P is allowed: the view direction then
        falls back to the path direction."""
    @look_at.setter
    def look_at(self, value: Vec3Like) -> None: ...
    # Speed with which the camera passes this key, in scene units per second; in [0, 1e9].
    velocity: float
    # Length lambda of the Hermite tangent at this key (scene units); in [0, 1e9].
    tangent_length: float
    # Vertical field of view in degrees, in (0, 180); default 60.
    fov: float
    # Roll in degrees about the view direction by the right-hand rule (|roll| <= 1e6).
    roll: float
    # Pinned duration of the segment to the next key (seconds), in (0, 1e12], or None: it follows
    # from the velocities (which the bake solves so that a pin holds).
    duration: float | None
    # Rest at this key (seconds), in [0, 1e12]: arrive at speed 0, stay, leave from speed 0.
    hold: float
    def __eq__(self, other: object) -> bool: ...
    def __copy__(self) -> Keyframe: ...
    def __deepcopy__(self, memo: dict) -> Keyframe: ...

SpeedProfile = Literal["linear", "sine"]
TangentMode = Literal["view", "catmullRom"]
ViewInterpolation = Literal["slerp", "smooth", "lookAt"]
ArcLengthMethod = Literal["accurate", "table", "tableLerp", "midpoint", "variance"]
EndTangents = Literal["chord", "reflected"]

class Settings:
    """Settings of a whole path (the "settings" object of a scene file). Document.settings
    is a live view: setting its attributes changes the document. An unknown enumeration name
    raises campath.Error (code "unknown_value")."""

    def __init__(
        self,
        *,
        ease_fraction: float = ...,
        speed_profile: SpeedProfile = ...,
        tangent_mode: TangentMode = ...,
        view_interpolation: ViewInterpolation = ...,
        arc_length: ArcLengthMethod = ...,
        arc_length_samples: int = ...,
        midpoint_tolerance: float = ...,
        variance_tolerance: float = ...,
        tension: float = ...,
        duration: float | None = ...,
        closed: bool = ...,
        end_tangents: EndTangents = ...,
    ) -> None:
        """Keyword-only: any of the properties by name; the others keep their defaults."""
    # Fraction of a segment's duration spent at constant speed at each end, in [0, 0.5].
    ease_fraction: float
    # Ramp between the keys' speeds: "linear" or "sine" (zero acceleration at both ends).
    speed_profile: SpeedProfile
    # Tangent direction: "view" (the view direction) or "catmullRom" (towards the next key).
    tangent_mode: TangentMode
    # "slerp" (per segment), "smooth" (spherical cubic Bezier) or "lookAt" (the look-at point
    # follows a curve through the keys' lookAt points).
    view_interpolation: ViewInterpolation
    # How arc length is measured and inverted ("accurate" is the default).
    arc_length: ArcLengthMethod
    # Number of equal u-steps per segment for "table" and "tableLerp", in [1, 100000].
    arc_length_samples: int
    # "midpoint": split while the midpoint is farther than this from the chord (units), (0, 1e9].
    midpoint_tolerance: float
    # "variance": split while the integral of the squared distance to the chord exceeds this
    # (units^2), (0, 1e18].
    variance_tolerance: float
    # Kochanek-Bartels tension of "catmullRom" tangents, in [-1, 1] (0 = plain Catmull-Rom).
    tension: float
    # Total duration (seconds, holds included), in (0, 1e12], or None: the sum of the segments'.
    duration: float | None
    # A closed loop: one more segment from the last key back to the first.
    closed: bool
    # Tangents at the ends of an open "catmullRom" path: "chord" (default) or "reflected" (the
    # neighbour's tangent mirrored about the end chord: keys on a circle stay on it).
    end_tangents: EndTangents
    def __eq__(self, other: object) -> bool: ...
    def __copy__(self) -> Settings: ...
    def __deepcopy__(self, memo: dict) -> Settings: ...

class Keyframes:
    """The keyframes of a Document as a list-like view: len, indexing (negative from the end),
    iteration, append, insert, pop, remove, clear. Items are copies of the keys."""

    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> Keyframe:
        """A copy of keyframe index."""
    def __setitem__(self, index: int, keyframe: Keyframe) -> None:
        """Replaces keyframe index."""
    def __delitem__(self, index: int) -> None:
        """Removes keyframe index."""
    def __iter__(self) -> Iterator[Keyframe]:
        """Iterates over copies of the keys as they are now."""
    def append(self, keyframe: Keyframe) -> None:
        """Adds a key at the end."""
    def insert(self, index: int, keyframe: Keyframe) -> None:
        """Inserts a key before index (like list.insert)."""
    def pop(self, index: int = -1) -> Keyframe:
        """Removes and returns keyframe index (the last by default)."""
    def remove(self, keyframe: Keyframe) -> None:
        """Removes the first key equal to keyframe (ValueError if there is none)."""
    def clear(self) -> None:
        """Removes every key."""

class Document:
    """What the user edits and a scene file stores: the keyframe list and the path settings."""

    def __init__(self, keyframes: Sequence[Keyframe] = ..., settings: Settings = ...) -> None:
        """A document of the given keys (copied) and settings."""
    @property
    def keyframes(self) -> Keyframes:
        """The keyframes (a list-like view); assign a list of Keyframe to replace them."""
    @keyframes.setter
    def keyframes(self, value: Sequence[Keyframe]) -> None: ...
    @property
    def settings(self) -> Settings:
        """The path settings (a live view: its attributes change this document)."""
    @settings.setter
    def settings(self, value: Settings) -> None: ...
    def save(self, path: StrPath) -> None:
        """Checks every value (campath.Error for the first bad one), then writes the scene file
        atomically, keeping the previous version as PATH.bak. A failed write raises OSError."""
    def to_json(self) -> str:
        """The scene file text: JSON with "version" and every setting, 2-space indented."""
    def __eq__(self, other: object) -> bool: ...
    def __copy__(self) -> Document: ...
    def __deepcopy__(self, memo: dict) -> Document: ...

def load(path: StrPath) -> Document:
    """Reads and parses a scene file. Errors raise campath.Error naming the file and the place;
    warnings (unknown keys, no "version") are UserWarnings."""

def parse(text: str, source_name: str = "") -> Document:
    """Parses scene JSON text like load. source_name prefixes the place of malformed-JSON errors
    as "NAME:LINE:COLUMN"; every other error is placed by its JSON path."""

class Pose:
    """The camera at one moment of the animation (Path.evaluate)."""

    @property
    def position(self) -> Vec3:
        """Camera position (scene units)."""
    @property
    def look_at(self) -> Vec3:
        """position + look distance * forward: the interpolated center of interest."""
    @property
    def forward(self) -> Vec3:
        """Unit view direction."""
    @property
    def up(self) -> Vec3:
        """Unit up: the top of the image."""
    @property
    def right(self) -> Vec3:
        """Unit right = cross(forward, up)."""
    @property
    def fov(self) -> float:
        """Vertical field of view (degrees), interpolated linearly in u."""
    @property
    def roll(self) -> float:
        """Roll (degrees), interpolated linearly in u."""
    @property
    def speed(self) -> float:
        """Speed along the path (scene units per second) from the speed profile."""
    @property
    def segment(self) -> int:
        """Segment index (0 for paths of < 2 keys)."""
    @property
    def u(self) -> float:
        """Curve parameter in [0, 1] within the segment."""

class Segment:
    """Baked facts about one segment (from key i to key i + 1)."""

    @property
    def length(self) -> float:
        """Arc length L_i (scene units)."""
    @property
    def duration(self) -> float:
        """T_i = L_i / mean speed (seconds); 0 when L_i == 0 or both speeds are 0."""
    @property
    def start_time(self) -> float:
        """Time the camera passes key i (seconds)."""
    @property
    def view_turn_degrees(self) -> float:
        """Angle between the view directions at both keys."""

class Samples(TypedDict):
    """Path.sample: one row per frame."""

    time: npt.NDArray[np.float64]  # (n,) seconds
    position: npt.NDArray[np.float64]  # (n, 3)
    look_at: npt.NDArray[np.float64]  # (n, 3)
    forward: npt.NDArray[np.float64]  # (n, 3) unit
    up: npt.NDArray[np.float64]  # (n, 3) unit
    fov: npt.NDArray[np.float64]  # (n,) degrees

class Path:
    """A baked camera path: made from a copy of a Document (later changes to the document do
    not reach it), evaluated in O(log n). n keyframes give n - 1 segments; 0 keys is an empty
    path, 1 key a still camera of duration 0. Time t is clamped to [0, duration]."""

    def __init__(self, document: Document) -> None:
        """Checks and bakes the document: a bad value or a segment whose camera never arrives
        raises campath.Error; an ambiguous view turn is a UserWarning."""
    @property
    def duration(self) -> float:
        """Total duration in seconds (0 for fewer than 2 keys)."""
    @property
    def segments(self) -> list[Segment]:
        """The segments' facts (n - 1 for n keys)."""
    @property
    def document(self) -> Document:
        """A copy of the document the path is baked from (with update_keyframe's changes)."""
    def evaluate(self, t: float) -> Pose:
        """The pose at time t (seconds, clamped to [0, duration])."""
    def solved_velocity(self, index: int) -> float:
        """The velocity the path uses at keyframe index (units/s): the keyframe's, or the one
        solved for pinned durations, the total duration or a hold (0 at a hold)."""
    def sample(self, fps: float) -> Samples:
        """The poses at t = k / fps for every t <= duration, then t = duration (the frames of
        `camera-editor sample` and export) as NumPy float64 arrays. fps finite and > 0, at most
        10,000,000 frames (else campath.Error)."""
    def update_keyframe(self, index: int, keyframe: Keyframe) -> None:
        """Replaces keyframe index and re-bakes only the segments that read it. A bad value or
        a segment that would never arrive raises campath.Error and leaves the path unchanged."""

def export(
    document_or_path: Document | Path,
    out: StrPath,
    format: Literal["gltf", "nerfstudio", "csv", "chan"] = "gltf",
    fps: float = 30.0,
    size: tuple[int, int] = (1920, 1080),
) -> int:
    """Bakes document_or_path at fps and writes out in format: "gltf" (.glb when out ends with .glb,
    else .gltf with an embedded buffer) or "csv" at the frames of Path.sample, "nerfstudio"
    (camera_path.json, timed as nerfstudio's viewer writes it) or "chan" (Nuke .chan, whole frames). size (width, height), each in [1, 65536], gives the aspect
    ratio. Written atomically. Returns the number of frames. Bad arguments raise campath.Error
    (field "format", "size" or "fps"); a failed write raises OSError."""
