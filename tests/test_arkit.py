"""The ARKit vocabulary: names, orders, aliases, mirror pairs and regions."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from facekit.arkit import (
    ARKIT_NAMES,
    BLENDSHAPE_NAMES,
    LIVE_LINK_CSV_NAMES,
    MIRROR_PAIRS,
    NUM_BLENDSHAPES,
    REGIONS,
    VERTEX_REGIONS,
    blendshape_index,
    canonical_name,
    is_blendshape_name,
    live_link_csv_name,
    map_names,
    mirror_name,
    names_in_region,
    region_of,
    require_arkit_name,
    side_of,
    suffix_name,
)
from facekit.errors import FacekitError, InvalidChoiceError


def test_52_arkit_names_51_driven_in_apples_order() -> None:
    assert len(ARKIT_NAMES) == 52
    assert len(set(ARKIT_NAMES)) == 52
    assert len(BLENDSHAPE_NAMES) == NUM_BLENDSHAPES == 51
    assert "tongueOut" in ARKIT_NAMES and "tongueOut" not in BLENDSHAPE_NAMES
    assert ARKIT_NAMES[:-1] == BLENDSHAPE_NAMES
    assert ARKIT_NAMES[:3] == ("eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft")
    assert ARKIT_NAMES[14:18] == ("jawForward", "jawLeft", "jawRight", "jawOpen")
    assert ARKIT_NAMES[-1] == "tongueOut"
    assert all(n[0].islower() for n in ARKIT_NAMES)


def test_live_link_csv_columns_are_a_permutation_of_the_arkit_names() -> None:
    assert len(LIVE_LINK_CSV_NAMES) == 52
    assert set(LIVE_LINK_CSV_NAMES) == {live_link_csv_name(n) for n in ARKIT_NAMES}
    canonical = [canonical_name(n) for n in LIVE_LINK_CSV_NAMES]
    assert sorted(canonical) == sorted(ARKIT_NAMES)
    # the app swaps Left/Right of jaw and mouth relative to Apple's documentation order
    assert LIVE_LINK_CSV_NAMES.index("JawRight") < LIVE_LINK_CSV_NAMES.index("JawLeft")
    assert LIVE_LINK_CSV_NAMES.index("MouthRight") < LIVE_LINK_CSV_NAMES.index("MouthLeft")


@pytest.mark.parametrize("name", ARKIT_NAMES)
def test_every_spelling_maps_back_to_the_arkit_name(name: str) -> None:
    csv = live_link_csv_name(name)
    suffixed = suffix_name(name)
    assert csv[0].isupper() and csv[1:] == name[1:]
    for spelling in (name, csv, suffixed, name.lower(), csv.upper(), f"  {suffixed}\t"):
        assert canonical_name(spelling) == name
        assert is_blendshape_name(spelling)
    assert canonical_name(canonical_name(name)) == name


def test_suffix_spelling_of_left_right_names() -> None:
    assert suffix_name("eyeBlinkLeft") == "eyeBlink_L"
    assert suffix_name("mouthSmileRight") == "mouthSmile_R"
    assert suffix_name("mouthLeft") == "mouthLeft"  # a direction, not a side
    assert suffix_name("jawRight") == "jawRight"
    assert suffix_name("jawOpen") == "jawOpen"
    assert canonical_name("browOuterUp_R") == "browOuterUpRight"
    assert canonical_name("jaw_L") == "jawLeft"


def test_aliases_are_unambiguous() -> None:
    spellings: dict[str, str] = {}
    for name in ARKIT_NAMES:
        for spelling in {name, live_link_csv_name(name), suffix_name(name)}:
            key = spelling.lower()
            assert spellings.setdefault(key, name) == name, key


def test_mirror_pairs() -> None:
    assert len(MIRROR_PAIRS) == 20
    lefts = {left for left, _ in MIRROR_PAIRS}
    rights = {right for _, right in MIRROR_PAIRS}
    assert lefts == {n for n in BLENDSHAPE_NAMES if n.endswith("Left")}
    assert rights == {n for n in BLENDSHAPE_NAMES if n.endswith("Right")}
    for left, right in MIRROR_PAIRS:
        assert mirror_name(left) == right and mirror_name(right) == left
        assert side_of(left) == "left" and side_of(right) == "right"
        assert region_of(left) == region_of(right)
    assert ("mouthLeft", "mouthRight") in MIRROR_PAIRS
    assert ("jawLeft", "jawRight") in MIRROR_PAIRS
    for centre in ("jawOpen", "cheekPuff", "browInnerUp", "mouthClose", "tongueOut"):
        assert mirror_name(centre) == centre
        assert side_of(centre) == "centre"
    assert mirror_name("eyeBlink_L") == "eyeBlinkRight"


@pytest.mark.parametrize("name", ARKIT_NAMES)
def test_region_of_every_name(name: str) -> None:
    region = region_of(name)
    assert region in REGIONS
    assert region_of(suffix_name(name)) == region
    if name == "tongueOut":
        assert region == "mouth"
    else:
        assert name.startswith(region)


def test_names_in_region_counts_cover_the_driven_set() -> None:
    counts = {region: len(names_in_region(region)) for region in REGIONS}
    assert counts == {"eye": 14, "brow": 5, "nose": 2, "cheek": 3, "mouth": 23, "jaw": 4}
    together = [n for region in REGIONS for n in names_in_region(region)]
    assert sorted(together) == sorted(BLENDSHAPE_NAMES)
    for region in REGIONS:
        names = names_in_region(region)
        assert list(names) == sorted(names, key=BLENDSHAPE_NAMES.index)  # Apple's order
    assert "tongueOut" not in names_in_region("mouth")
    assert (*REGIONS, "static") == VERTEX_REGIONS


def test_blendshape_index() -> None:
    for i, name in enumerate(BLENDSHAPE_NAMES):
        assert blendshape_index(name) == i
        assert blendshape_index(live_link_csv_name(name)) == i
    with pytest.raises(InvalidChoiceError, match="driven blendshape name") as info:
        blendshape_index("TongueOut")
    assert "tongueOut" not in info.value.valid
    assert len(info.value.valid) == 51


@pytest.mark.parametrize(
    "call",
    [canonical_name, region_of, mirror_name, side_of, require_arkit_name, live_link_csv_name,
     suffix_name, blendshape_index],
)  # fmt: skip
@pytest.mark.parametrize("bad", ["eyeBlinkMiddle", "", "jawopen_L", "smile"])
def test_unknown_names_raise_invalid_choice_listing_valid_names(call, bad: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InvalidChoiceError, match="valid choices: eyeBlinkLeft, ") as info:
        call(bad)
    error = info.value
    assert isinstance(error, FacekitError) and isinstance(error, ValueError)
    assert error.value == bad
    assert repr(bad) in str(error)
    assert "eyeBlinkLeft" in str(error) and "noseSneerRight" in str(error)
    assert "mouthSmileLeft" in error.valid


def test_require_arkit_name_wants_the_canonical_spelling() -> None:
    assert require_arkit_name("jawOpen") == "jawOpen"
    with pytest.raises(InvalidChoiceError, match="unknown ARKit blendshape name 'JawOpen'"):
        require_arkit_name("JawOpen")
    assert not is_blendshape_name("jawOpenLeft")


def test_names_in_unknown_region() -> None:
    with pytest.raises(InvalidChoiceError, match="unknown region 'lips'") as info:
        names_in_region("lips")
    assert info.value.valid == REGIONS
    with pytest.raises(InvalidChoiceError, match="unknown region 'static'; valid choices: eye,"):
        names_in_region("static")  # a vertex region, not a blendshape region


def test_map_names_resolves_every_spelling_and_reports_problems_by_position() -> None:
    names = ["EyeBlinkLeft", "jawOpen", "smile", "eyeBlink_L", "tongueOut", " JAWOPEN "]
    mapping = map_names(names)
    assert mapping.canonical == (
        "eyeBlinkLeft", "jawOpen", None, "eyeBlinkLeft", "tongueOut", "jawOpen",
    )  # fmt: skip
    assert mapping.unknown == (2,)
    assert mapping.repeated == ((0, 3), (1, 5))
    assert mapping.undriven == (4,)
    assert mapping.driven() == {"eyeBlinkLeft": 0, "jawOpen": 1}


def test_map_names_of_nothing_is_empty() -> None:
    mapping = map_names([])
    assert mapping == ((), (), (), ())
    assert mapping.driven() == {}


_SPELLINGS = [
    spelling
    for name in BLENDSHAPE_NAMES
    for spelling in (name, live_link_csv_name(name), suffix_name(name), name.upper())
]


@given(st.lists(st.one_of(st.sampled_from(_SPELLINGS), st.text(max_size=12)), max_size=20))
def test_map_names_agrees_with_the_single_name_rule(names: list[str]) -> None:
    mapping = map_names(names)
    assert len(mapping.canonical) == len(names)
    for position, (name, found) in enumerate(zip(names, mapping.canonical, strict=True)):
        assert (found is None) == (not is_blendshape_name(name))
        assert (position in mapping.unknown) == (found is None)
        if found is not None:
            assert found == canonical_name(name)
    seen = [c for c in mapping.canonical if c is not None]
    assert len(mapping.repeated) == len(seen) - len(set(seen))
    for first, later in mapping.repeated:
        assert first < later and mapping.canonical[first] == mapping.canonical[later]
    assert set(mapping.driven()) == {c for c in seen if c in BLENDSHAPE_NAMES}
