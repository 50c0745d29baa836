"""The Apple ARKit blendshape vocabulary: names, orders, aliases, mirror pairs and regions.

Every other module takes its blendshape names and orders from here.

* :data:`ARKIT_NAMES`: the 52 names in Apple's documentation order (camelCase).
* :data:`BLENDSHAPE_NAMES`: the 51 that facekit drives (all but ``tongueOut``), Apple's order.
* Live Link Face names come in two spellings: the CSV export's ``EyeBlinkLeft`` and the
  ``eyeBlink_L`` style of Unreal's pose assets and OpenRoboExp.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

from .errors import InvalidChoiceError

ARKIT_NAMES: tuple[str, ...] = (
    # left eye
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft",
    "eyeSquintLeft", "eyeWideLeft",
    # right eye
    "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
    "eyeSquintRight", "eyeWideRight",
    # mouth and jaw
    "jawForward", "jawLeft", "jawRight", "jawOpen",
    "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight",
    "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight",
    "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
    "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight",
    "mouthUpperUpLeft", "mouthUpperUpRight",
    # eyebrows
    "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight",
    # cheeks
    "cheekPuff", "cheekSquintLeft", "cheekSquintRight",
    # nose
    "noseSneerLeft", "noseSneerRight",
    # tongue
    "tongueOut",
)  # fmt: skip

#: The 51 blendshapes facekit drives (no tongue on the robot), in Apple's order.
BLENDSHAPE_NAMES: tuple[str, ...] = tuple(n for n in ARKIT_NAMES if n != "tongueOut")

#: Number of driven blendshapes (51).
NUM_BLENDSHAPES = len(BLENDSHAPE_NAMES)

#: Facial regions that a blendshape can belong to, by its name's prefix.
REGIONS: tuple[str, ...] = ("eye", "brow", "nose", "cheek", "mouth", "jaw")

#: Vertex regions: the blendshape regions plus "static" for skin no shape moves.
VERTEX_REGIONS: tuple[str, ...] = (*REGIONS, "static")

#: Column order of the Live Link Face app's CSV export (after Timecode, BlendShapeCount).
LIVE_LINK_CSV_NAMES: tuple[str, ...] = (
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft",
    "EyeSquintLeft", "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight",
    "EyeLookOutRight", "EyeLookUpRight", "EyeSquintRight", "EyeWideRight",
    "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel", "MouthPucker",
    "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
    "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft",
    "MouthStretchRight", "MouthRollLower", "MouthRollUpper", "MouthShrugLower",
    "MouthShrugUpper", "MouthPressLeft", "MouthPressRight", "MouthLowerDownLeft",
    "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
    "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff",
    "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut",
)  # fmt: skip

#: Head and eye pose columns that follow the blendshapes in a Live Link Face CSV.
LIVE_LINK_POSE_NAMES: tuple[str, ...] = (
    "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll",
    "RightEyeYaw", "RightEyePitch", "RightEyeRoll",
)  # fmt: skip


def require_arkit_name(name: str) -> str:
    """Return ``name`` if it is a canonical ARKit name, else raise InvalidChoiceError."""
    if name not in ARKIT_NAMES:
        raise InvalidChoiceError("ARKit blendshape name", name, ARKIT_NAMES)
    return name


def live_link_csv_name(name: str) -> str:
    """Live Link Face CSV spelling of an ARKit name: ``eyeBlinkLeft`` -> ``EyeBlinkLeft``."""
    require_arkit_name(name)
    return name[0].upper() + name[1:]


#: Shapes whose Left/Right is the direction of the motion, not a side of the face: the
#: ``_L``/``_R`` spelling keeps them unchanged.
DIRECTIONAL_NAMES: tuple[str, ...] = ("jawLeft", "jawRight", "mouthLeft", "mouthRight")


def suffix_name(name: str) -> str:
    """Unreal/OpenRoboExp spelling of an ARKit name: ``eyeBlinkLeft`` -> ``eyeBlink_L``;
    ``jawLeft``, ``jawRight``, ``mouthLeft`` and ``mouthRight`` keep their names."""
    require_arkit_name(name)
    if name in DIRECTIONAL_NAMES:
        return name
    if name.endswith("Left"):
        return name[: -len("Left")] + "_L"
    if name.endswith("Right"):
        return name[: -len("Right")] + "_R"
    return name


_ALIASES: dict[str, str] = {}
for _name in ARKIT_NAMES:
    # Some tools also write the directional shapes with suffixes (``jaw_L``); accept those too.
    _naive = (
        _name.replace("Left", "_L").replace("Right", "_R")
        if _name.endswith(("Left", "Right"))
        else _name
    )
    for _alias in (_name, live_link_csv_name(_name), suffix_name(_name), _naive):
        _ALIASES[_alias] = _name
        _ALIASES[_alias.lower()] = _name


def canonical_name(name: str) -> str:
    """Map any accepted spelling (ARKit, Live Link CSV, ``_L``/``_R``) to the ARKit name.

    Raises:
        InvalidChoiceError: ``name`` is no spelling of an ARKit blendshape.
    """
    found = _lookup(name)
    if found is None:
        raise InvalidChoiceError("ARKit blendshape name", name, ARKIT_NAMES)
    return found


def is_blendshape_name(name: str) -> bool:
    """True if ``name`` is any accepted spelling of an ARKit blendshape."""
    return _lookup(name) is not None


def _lookup(name: str) -> str | None:
    stripped = name.strip()
    return _ALIASES.get(stripped) or _ALIASES.get(stripped.lower())


#: How readers describe the spellings they accept, before the list of valid names.
ACCEPTED_SPELLINGS = "ARKit camelCase, or Live Link EyeBlinkLeft / eyeBlink_L spellings"


class NameMapping(NamedTuple):
    """What a list of blendshape names in some file or model means (:func:`map_names`).

    Attributes:
        canonical: one entry per input name: its ARKit name, or None where it is no spelling
            of an ARKit blendshape.
        unknown: positions of the inputs that are no spelling of an ARKit blendshape.
        repeated: (first, later) positions of inputs that name the same blendshape.
        undriven: positions of the inputs that name an ARKit shape facekit does not drive
            (``tongueOut``).

    Every tuple of positions is in input order.
    """

    canonical: tuple[str | None, ...]
    unknown: tuple[int, ...]
    repeated: tuple[tuple[int, int], ...]
    undriven: tuple[int, ...]

    def driven(self) -> dict[str, int]:
        """{ARKit name: input position} of the first spelling of every driven blendshape."""
        found: dict[str, int] = {}
        for position, name in enumerate(self.canonical):
            if name is not None and name in _DRIVEN and name not in found:
                found[name] = position
        return found


_DRIVEN = frozenset(BLENDSHAPE_NAMES)


def map_names(names: Iterable[str]) -> NameMapping:
    """Resolve names in any accepted spelling to ARKit names, with what is wrong among them.

    The one name-resolution rule of every reader (rig folders, glTF morph targets, rig npz,
    coefficient CSV headers, OpenRoboExp files, checkpoints); each raises its own error type
    from the result.

    Args:
        names: the names as the input spells them.

    Returns:
        The mapping; inputs are never rejected here.
    """
    canonical: list[str | None] = []
    unknown: list[int] = []
    repeated: list[tuple[int, int]] = []
    undriven: list[int] = []
    first: dict[str, int] = {}
    for position, name in enumerate(names):
        found = _lookup(name)
        canonical.append(found)
        if found is None:
            unknown.append(position)
            continue
        if found in first:
            repeated.append((first[found], position))
        else:
            first[found] = position
        if found not in _DRIVEN:
            undriven.append(position)
    return NameMapping(tuple(canonical), tuple(unknown), tuple(repeated), tuple(undriven))


def region_of(name: str) -> str:
    """Facial region of a blendshape, from its name's prefix (``tongueOut`` is ``mouth``)."""
    canonical = canonical_name(name)
    if canonical == "tongueOut":
        return "mouth"
    for region in REGIONS:
        if canonical.startswith(region):
            return region
    raise AssertionError(f"no region for {canonical}")  # every ARKit name has a prefix


def mirror_name(name: str) -> str:
    """The left/right mirror of a blendshape (``mouthLeft`` <-> ``mouthRight``); self if none."""
    canonical = canonical_name(name)
    if canonical.endswith("Left"):
        return canonical[: -len("Left")] + "Right"
    if canonical.endswith("Right"):
        return canonical[: -len("Right")] + "Left"
    return canonical


def side_of(name: str) -> str:
    """``"left"``, ``"right"`` or ``"centre"`` (the subject's own left and right)."""
    canonical = canonical_name(name)
    if canonical.endswith("Left"):
        return "left"
    if canonical.endswith("Right"):
        return "right"
    return "centre"


#: Left/right mirror pairs among the driven blendshapes, (left, right).
MIRROR_PAIRS: tuple[tuple[str, str], ...] = tuple(
    (n, mirror_name(n)) for n in BLENDSHAPE_NAMES if n.endswith("Left")
)


def blendshape_index(name: str) -> int:
    """Index of a blendshape in :data:`BLENDSHAPE_NAMES` (any accepted spelling)."""
    canonical = canonical_name(name)
    if canonical not in BLENDSHAPE_NAMES:
        raise InvalidChoiceError("driven blendshape name", name, BLENDSHAPE_NAMES)
    return BLENDSHAPE_NAMES.index(canonical)


def names_in_region(region: str) -> tuple[str, ...]:
    """The driven blendshapes of one region, in Apple's order."""
    if region not in REGIONS:
        raise InvalidChoiceError("region", region, REGIONS)
    return tuple(n for n in BLENDSHAPE_NAMES if region_of(n) == region)
