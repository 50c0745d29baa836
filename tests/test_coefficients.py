"""Coefficient files: reading, writing, round trips, resampling and every malformed-file path."""

from __future__ import annotations

from pathlib import Path

import hypothesis
import hypothesis.strategies as st
import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES, LIVE_LINK_CSV_NAMES, LIVE_LINK_POSE_NAMES, suffix_name
from facekit.coefficients import (
    OPENROBOEXP_NAMES,
    CoefficientSequence,
    livelink_timecode,
    read_coefficients,
    resample,
    write_coefficients,
)
from facekit.errors import CoefficientFileError, InvalidChoiceError, OutputError

CLIPS = ("jobs_speech_1", "mawanglang", "song_1")


def random_sequence(frames: int = 40, *, head: bool = True, seed: int = 0) -> CoefficientSequence:
    rng = np.random.default_rng(seed)
    time = np.cumsum(rng.uniform(0.01, 0.05, frames)) + 0.123
    values = rng.uniform(-0.05, 1.05, (frames, 51))
    pose = rng.uniform(-0.3, 0.3, (frames, 3)) if head else None
    return CoefficientSequence(time, values, 30.0, pose)


def write_text(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


# --------------------------------------------------------------------------- shared data


@pytest.mark.parametrize("clip", CLIPS)
def test_reads_openroboexp_clips(speech_dir: Path, clip: str) -> None:
    path = speech_dir / f"{clip}.openroboexp.txt"
    sequence = read_coefficients(path)
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    assert sequence.num_frames == len(rows)
    assert sequence.rate_hz == 25.0
    np.testing.assert_array_equal(sequence.time, [float(r[1]) / 1000 for r in rows])
    for name in ("jawOpen", "mouthSmileLeft", "eyeBlinkRight", "mouthLeft", "browInnerUp"):
        column = header.index(suffix_name(name)) + 11
        np.testing.assert_array_equal(sequence.channel(name), [float(r[column]) for r in rows])
    assert sequence.head_pose is not None and sequence.head_pose.shape == (len(rows), 3)
    # the paper model's output has real speech motion in the jaw
    assert sequence.channel("jawOpen").max() > 0.2


def test_openroboexp_header_order_matches_the_shared_files(speech_dir: Path) -> None:
    for clip in CLIPS:
        header = (speech_dir / f"{clip}.openroboexp.txt").read_text().splitlines()[0]
        assert header.split(",")[1:] == [suffix_name(n) for n in OPENROBOEXP_NAMES]


def test_shared_clip_resamples_to_other_rates(speech_dir: Path) -> None:
    sequence = read_coefficients(speech_dir / "song_1.openroboexp.txt")
    fine = resample(sequence, 100.0)
    assert fine.rate_hz == 100.0
    # every fourth 100 Hz frame lands on an original 25 Hz frame
    np.testing.assert_allclose(
        fine.values[::4], sequence.values[: len(fine.values[::4])], atol=1e-12
    )
    back = resample(fine, 25.0)
    np.testing.assert_allclose(back.values, sequence.values, atol=1e-12)


# --------------------------------------------------------------------------- round trips


def test_facekit_csv_round_trips_exactly(tmp_path: Path) -> None:
    sequence = random_sequence()
    path = write_coefficients(tmp_path / "c.csv", sequence)
    again = read_coefficients(path)
    np.testing.assert_array_equal(again.time, sequence.time)
    np.testing.assert_array_equal(again.values, sequence.values)
    assert again.head_pose is not None and sequence.head_pose is not None
    np.testing.assert_array_equal(again.head_pose, sequence.head_pose)
    assert path.read_text().splitlines()[0].split(",")[:3] == ["time", *BLENDSHAPE_NAMES[:2]]


def test_facekit_csv_without_head_pose(tmp_path: Path) -> None:
    sequence = CoefficientSequence.from_rate(np.full((5, 51), 0.25), 25.0)
    again = read_coefficients(write_coefficients(tmp_path / "c.csv", sequence))
    assert again.head_pose is None
    assert again.rate_hz == 25.0
    np.testing.assert_array_equal(again.values, sequence.values)


def test_livelink_round_trip(tmp_path: Path) -> None:
    sequence = random_sequence(90)
    path = write_coefficients(tmp_path / "take.csv", sequence, format="livelink")
    header = path.read_text().splitlines()[0].split(",")
    assert header == ["Timecode", "BlendShapeCount", *LIVE_LINK_CSV_NAMES, *LIVE_LINK_POSE_NAMES]
    again = read_coefficients(path, timecode_fps=60.0)
    # the timecode keeps a thousandth of a 1/60 s frame: half of that is the rounding error
    np.testing.assert_allclose(again.time, sequence.time - sequence.time[0], atol=0.5 / 60e3)
    np.testing.assert_array_equal(again.values, sequence.values)
    assert again.head_pose is not None and sequence.head_pose is not None
    np.testing.assert_array_equal(again.head_pose, sequence.head_pose)
    # 90 frames span more than a second, so the inferred timecode rate is the written one
    np.testing.assert_allclose(read_coefficients(path).time, again.time)


def test_openroboexp_round_trip(tmp_path: Path) -> None:
    sequence = random_sequence(12)
    path = write_coefficients(tmp_path / "x.txt", sequence, format="openroboexp")
    again = read_coefficients(path)
    np.testing.assert_allclose(again.time, sequence.time, rtol=1e-15)
    np.testing.assert_array_equal(again.values, sequence.values)
    assert again.head_pose is not None and sequence.head_pose is not None
    np.testing.assert_allclose(again.head_pose, sequence.head_pose, rtol=1e-12)


def test_write_is_atomic_and_leaves_no_temporary_files(tmp_path: Path) -> None:
    target = tmp_path / "c.csv"
    target.write_text("old contents\n")
    write_coefficients(target, random_sequence())
    assert [p.name for p in tmp_path.iterdir()] == ["c.csv"]
    assert target.read_text().startswith("time,")


def test_write_creates_a_missing_folder_and_refuses_a_folder_target(tmp_path: Path) -> None:
    written = write_coefficients(tmp_path / "new" / "c.csv", random_sequence())
    assert read_coefficients(written).num_frames == 40
    with pytest.raises(OutputError, match="is a folder"):
        write_coefficients(tmp_path / "new", random_sequence())


def test_write_unknown_format() -> None:
    with pytest.raises(InvalidChoiceError, match="facekit, livelink, openroboexp"):
        write_coefficients("x.csv", random_sequence(), format="fbx")


# --------------------------------------------------------------------------- facekit CSV


def test_facekit_subset_and_other_spellings(tmp_path: Path) -> None:
    path = write_text(
        tmp_path / "c.csv",
        "time,jawOpen,MouthSmileLeft,eyeBlink_R,tongueOut\n0,0.5,0.25,1,0.9\n0.04,0.6,0.3,0,0.9\n",
    )
    sequence = read_coefficients(path)
    np.testing.assert_array_equal(sequence.channel("jawOpen"), [0.5, 0.6])
    np.testing.assert_array_equal(sequence.channel("mouthSmileLeft"), [0.25, 0.3])
    np.testing.assert_array_equal(sequence.channel("eyeBlinkRight"), [1.0, 0.0])
    assert np.count_nonzero(sequence.values) == 5
    assert sequence.rate_hz == 25.0


def test_facekit_unknown_column_lists_valid_names(tmp_path: Path) -> None:
    path = write_text(tmp_path / "c.csv", "time,jawOpen,smirk\n0,0,0\n")
    with pytest.raises(CoefficientFileError, match=r"line 1: unknown column 'smirk'.*mouthClose"):
        read_coefficients(path)


def test_facekit_repeated_column(tmp_path: Path) -> None:
    path = write_text(tmp_path / "c.csv", "time,jawOpen,JawOpen\n0,0,0\n")
    with pytest.raises(CoefficientFileError, match="repeats"):
        read_coefficients(path)


def test_facekit_partial_head_pose(tmp_path: Path) -> None:
    path = write_text(tmp_path / "c.csv", "time,jawOpen,HeadYaw\n0,0,0\n")
    with pytest.raises(CoefficientFileError, match="HeadPitch"):
        read_coefficients(path)


# --------------------------------------------------------------------------- Live Link Face


def livelink_text(stamps: list[str]) -> str:
    header = ["Timecode", "BlendShapeCount", *LIVE_LINK_CSV_NAMES, *LIVE_LINK_POSE_NAMES]
    rows = [",".join(header)]
    for k, stamp in enumerate(stamps):
        values = ["0"] * len(LIVE_LINK_CSV_NAMES)
        values[LIVE_LINK_CSV_NAMES.index("JawOpen")] = str(k / 10)
        pose = ["0.1", "-0.2", "0.05", *["0"] * 6]
        rows.append(",".join([stamp, "61", *values, *pose]))
    return "\n".join(rows) + "\n"


def test_livelink_app_file_with_timecodes(tmp_path: Path) -> None:
    stamps = [f"23:59:59:{f:02d}.000" for f in range(56, 60)] + ["00:00:00:00.500"]
    path = write_text(tmp_path / "take.csv", livelink_text(stamps))
    sequence = read_coefficients(path)  # frame numbers reach 59: a 60 fps timecode
    np.testing.assert_allclose(sequence.time, [0, 1 / 60, 2 / 60, 3 / 60, 4.5 / 60])
    np.testing.assert_allclose(sequence.channel("jawOpen"), [0, 0.1, 0.2, 0.3, 0.4])
    assert sequence.head_pose is not None
    np.testing.assert_allclose(sequence.head_pose[0], [0.1, -0.2, 0.05])


def test_livelink_bad_timecode(tmp_path: Path) -> None:
    path = write_text(tmp_path / "take.csv", livelink_text(["00:00:00:00.000", "12:61:00:01"]))
    with pytest.raises(CoefficientFileError, match=r"line 3: timecode '12:61:00:01'.*HH:MM:SS"):
        read_coefficients(path)


def test_livelink_frame_beyond_given_rate(tmp_path: Path) -> None:
    path = write_text(tmp_path / "take.csv", livelink_text(["00:00:00:00.000", "00:00:00:40.0"]))
    with pytest.raises(CoefficientFileError, match="timecode rate 30"):
        read_coefficients(path, timecode_fps=30.0)


def test_livelink_wrong_column(tmp_path: Path) -> None:
    text = livelink_text(["00:00:00:00.000"]).replace("JawOpen", "JawOpened", 1)
    with pytest.raises(CoefficientFileError, match=r"unknown column 'JawOpened'; valid: .*JawOpen"):
        read_coefficients(write_text(tmp_path / "t.csv", text))
    text = livelink_text(["00:00:00:00.000"]).replace("BlendShapeCount", "Count", 1)
    with pytest.raises(CoefficientFileError, match="column 2 is 'Count'"):
        read_coefficients(write_text(tmp_path / "t.csv", text), format="livelink")


def test_livelink_columns_are_read_by_name(tmp_path: Path) -> None:
    # another tool's export: a few columns, another order, no pose
    text = "Timecode,BlendShapeCount,MouthSmileLeft,JawOpen\n00:00:00:00.000,2,0.25,0.5\n"
    sequence = read_coefficients(write_text(tmp_path / "t.csv", text))
    assert sequence.channel("jawOpen")[0] == 0.5 and sequence.channel("mouthSmileLeft")[0] == 0.25
    assert sequence.head_pose is None


# --------------------------------------------------------------------------- malformed files


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("", "empty file"),
        ("\n\n", "empty file"),
        ("time,jawOpen\n", "header only"),
        ("time,jawOpen\n0,0.1\n0.04\n", r"line 3: 1 fields, expected 2.*truncated"),
        ("time,jawOpen\n0,0.1\n0.04,0.2,0.3\n", "line 3: 3 fields"),
        ("time,jawOpen\n0,0.1\n0.04,abc\n", r"line 3: field 2 \(jawOpen\) is 'abc'"),
        ("time,jawOpen\n0,nan\n", r"line 2: field 2 \(jawOpen\) is 'nan'"),
        ("time,jawOpen\n0,0\ninf,0\n", "line 3: field 1 \\(time\\) is 'inf'"),
        ("time,jawOpen\n0,0\n0.04,0\n0.04,0\n", r"line 4: time 0.04 s does not increase"),
        ("time,jawOpen\n0.1,0\n0.0,0\n", "line 3: time 0.0 s does not increase"),
        ("frame,jawOpen\n0,0\n", "unrecognised header starting 'frame'"),
        ("time,jawOpen\n0,0\n40,0\n80,0\n", r"frames are 40 s apart.*in seconds\?"),
        ("time,jawOpen\n0,0\n1e-5,0\n", r"\(100000 Hz\)"),
        (
            "bs,jawOpen\nk,0" + ",0" * 10 + ",0.5\nx,40" + ",0" * 10 + ",0.5\n",
            "line 3: .*start with 'k'",
        ),
        ("bs,jawOpen,foo\n", r"field 3 'foo' is not a blendshape name"),
        ("bs,jawOpen\nk,0,0,0,0,0,0,0,0,0\n", r"line 2: 10 fields, expected 13"),
    ],
)
def test_malformed_files_name_file_and_line(tmp_path: Path, text: str, match: str) -> None:
    path = write_text(tmp_path / "bad.csv", text)
    with pytest.raises(CoefficientFileError, match=match) as error:
        read_coefficients(path)
    assert str(path) in str(error.value)


def test_truncated_shared_file(tmp_path: Path, speech_dir: Path) -> None:
    text = (speech_dir / "song_1.openroboexp.txt").read_text()
    path = write_text(tmp_path / "cut.txt", text[: len(text) // 2])
    with pytest.raises(CoefficientFileError, match=r"cut.txt, line \d+: \d+ fields, expected 64"):
        read_coefficients(path)


def test_missing_file_directory_and_binary(tmp_path: Path) -> None:
    with pytest.raises(CoefficientFileError, match="no such coefficient file"):
        read_coefficients(tmp_path / "none.csv")
    with pytest.raises(CoefficientFileError, match="is a directory"):
        read_coefficients(tmp_path)
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"\xff\xfe\x00\x81time")
    with pytest.raises(CoefficientFileError, match="not a text CSV"):
        read_coefficients(binary)


def test_forced_format_mismatch(tmp_path: Path) -> None:
    path = write_text(tmp_path / "c.csv", "time,jawOpen\n0,0\n")
    with pytest.raises(CoefficientFileError, match="OpenRoboExp files start 'bs'"):
        read_coefficients(path, format="openroboexp")
    with pytest.raises(InvalidChoiceError, match="auto, facekit, livelink, openroboexp"):
        read_coefficients(path, format="bvh")


# --------------------------------------------------------------------------- the sequence type


def test_sequence_validation() -> None:
    good = np.zeros((3, 51))
    with pytest.raises(CoefficientFileError, match=r"\(T, 51\)"):
        CoefficientSequence(np.arange(3.0), np.zeros((3, 50)), 25.0)
    with pytest.raises(CoefficientFileError, match="strictly increase"):
        CoefficientSequence(np.array([0.0, 0.1, 0.1]), good, 25.0)
    bad = good.copy()
    bad[1, 4] = np.nan
    with pytest.raises(CoefficientFileError, match="frame 1"):
        CoefficientSequence(np.arange(3.0), bad, 25.0)
    with pytest.raises(CoefficientFileError, match="head_pose"):
        CoefficientSequence(np.arange(3.0), good, 25.0, np.zeros((3, 2)))
    with pytest.raises(CoefficientFileError, match="T >= 1"):
        CoefficientSequence(np.zeros(0), np.zeros((0, 51)), 25.0)
    with pytest.raises(CoefficientFileError, match="rate_hz"):
        CoefficientSequence(np.arange(3.0), good, 0.0)
    sequence = CoefficientSequence(np.arange(3.0), good, 25.0)
    with pytest.raises(ValueError, match="read-only"):
        sequence.values[0, 0] = 1.0
    with pytest.raises(CoefficientFileError, match="not driven"):
        sequence.channel("tongueOut")


# --------------------------------------------------------------------------- resampling


def test_resample_is_exact_for_linear_motion_at_any_rate() -> None:
    rng = np.random.default_rng(1)
    time = np.sort(rng.uniform(0, 2, 50))
    time[0] = 0.0
    slopes = rng.normal(size=51)
    sequence = CoefficientSequence(time, np.outer(time, slopes) + 0.1, 60.0)
    out = resample(sequence, 25.0)
    assert out.rate_hz == 25.0
    np.testing.assert_allclose(np.diff(out.time), 0.04, atol=1e-12)
    assert out.time[-1] <= time[-1]
    assert out.time[-1] > time[-1] - 0.04
    np.testing.assert_allclose(out.values, np.outer(out.time, slopes) + 0.1, atol=1e-12)


def test_resample_keeps_last_frame_on_grid_and_head_pose() -> None:
    sequence = CoefficientSequence.from_rate(
        np.linspace(0, 1, 61)[:, None] * np.ones(51), 60.0, head_pose=np.ones((61, 3))
    )
    out = resample(sequence, 25.0)
    assert out.num_frames == 26
    np.testing.assert_allclose(out.values[-1], 1.0)
    assert out.head_pose is not None
    np.testing.assert_allclose(out.head_pose, 1.0)


def test_resample_single_frame() -> None:
    sequence = CoefficientSequence(np.array([3.0]), np.full((1, 51), 0.5), 25.0)
    out = resample(sequence, 100.0)
    assert out.num_frames == 1 and out.time[0] == 3.0


@pytest.mark.parametrize("rate", [0.0, -25.0, float("nan"), float("inf"), 1e6])
def test_resample_rejects_bad_rates(rate: float) -> None:
    with pytest.raises(CoefficientFileError, match="resampling rate"):
        resample(random_sequence(), rate)


def test_livelink_timecode_carries_and_short_takes_default_to_60_fps(tmp_path: Path) -> None:
    assert livelink_timecode(0.0) == "00:00:00:00.000"
    assert livelink_timecode(1 / 60 * 59.99999) == "00:00:01:00.000"  # rounds into the next second
    assert livelink_timecode(3661.5, 30.0) == "01:01:01:15.000"
    # a take shorter than a second cannot show its rate: 60 fps is assumed
    path = write_text(tmp_path / "short.csv", livelink_text(["10:00:00:00.000", "10:00:00:12.000"]))
    np.testing.assert_allclose(read_coefficients(path).time, [0.0, 0.2])
    np.testing.assert_allclose(read_coefficients(path, timecode_fps=24.0).time, [0.0, 0.5])


# --------------------------------------------------------------------------- poses, timestamps


def test_eye_rotations_round_trip_in_facekit_and_livelink(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    eyes = rng.uniform(-0.4, 0.4, (30, 6))
    sequence = CoefficientSequence.from_rate(
        rng.uniform(0, 1, (30, 51)), 60.0, head_pose=rng.uniform(-0.2, 0.2, (30, 3)), eye_pose=eyes
    )
    again = read_coefficients(write_coefficients(tmp_path / "c.csv", sequence))
    assert again.eye_pose is not None
    np.testing.assert_array_equal(again.eye_pose, eyes)
    header = (tmp_path / "c.csv").read_text().splitlines()[0].split(",")
    assert header[-9:] == list(LIVE_LINK_POSE_NAMES)
    live = read_coefficients(write_coefficients(tmp_path / "l.csv", sequence, format="livelink"))
    assert live.eye_pose is not None and live.head_pose is not None
    np.testing.assert_array_equal(live.eye_pose, eyes)
    # resampling keeps both poses
    out = resample(live, 25.0)
    assert out.head_pose is not None and out.eye_pose is not None
    assert out.eye_pose.shape == (out.num_frames, 6)


def test_facekit_partial_eye_rotation(tmp_path: Path) -> None:
    path = write_text(tmp_path / "c.csv", "time,jawOpen,LeftEyeYaw\n0,0,0\n")
    with pytest.raises(CoefficientFileError, match="RightEyeRoll"):
        read_coefficients(path)


def test_negative_timestamps_are_refused_everywhere(tmp_path: Path) -> None:
    text = "time,jawOpen\n" + "".join(f"{(k - 49) / 25},0.5\n" for k in range(50))
    with pytest.raises(CoefficientFileError, match=r"line 2: time starts at -1.96 s.*>= 0"):
        read_coefficients(write_text(tmp_path / "n.csv", text))
    with pytest.raises(CoefficientFileError, match="frame 0: time starts at"):
        CoefficientSequence.from_rate(np.zeros((3, 51)), 25.0, start_s=-0.5)


@pytest.mark.parametrize("last", [1e5, 1e7, 1e9, 1e12])
def test_a_timestamp_outlier_is_refused_before_resampling(tmp_path: Path, last: float) -> None:
    rows = [f"{k / 25},0.5" for k in range(10)] + [f"{last!r},0.5"]
    path = write_text(tmp_path / "o.csv", "time,jawOpen\n" + "\n".join(rows) + "\n")
    with pytest.raises(CoefficientFileError, match=r"o.csv, line 12: .*outlier"):
        read_coefficients(path)


def test_gap_and_duration_bounds() -> None:
    # a few dropped frames are fine, a thousand in a row are not
    time = np.concatenate([np.arange(20) / 25, 20 / 25 + 5 / 25 + np.arange(20) / 25])
    assert CoefficientSequence(time, np.zeros((40, 51)), 25.0).num_frames == 40
    time[-1] += 1000 / 25 * 1.01
    with pytest.raises(CoefficientFileError, match=r"frame 39: .*gap of .* frames"):
        CoefficientSequence(time, np.zeros((40, 51)), 25.0)
    # two frames a day apart: the duration bound
    with pytest.raises(CoefficientFileError, match="at most a day"):
        CoefficientSequence(np.array([0.0, 1.0, 2.0, 90000.0]), np.zeros((4, 51)), 1.0)


def test_chunked_reading_keeps_rows_and_line_numbers(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from facekit.coefficients import csv_table

    monkeypatch.setattr(csv_table, "CHUNK_ROWS", 7)
    sequence = random_sequence(60)
    path = write_coefficients(tmp_path / "c.csv", sequence)
    again = read_coefficients(path)
    np.testing.assert_array_equal(again.values, sequence.values)
    np.testing.assert_array_equal(again.time, sequence.time)
    lines = path.read_text().splitlines()
    lines[30] = lines[30].replace(",", ",x", 1)  # line 31 of the file, in the fifth chunk
    lines.insert(10, "")  # a blank line shifts the numbering
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(CoefficientFileError, match=r"line 32: field 2 \(eyeBlinkLeft\) is 'x"):
        read_coefficients(path)


def test_a_read_sequence_is_not_copied_on_construction(tmp_path: Path) -> None:
    sequence = read_coefficients(write_coefficients(tmp_path / "c.csv", random_sequence()))
    assert not sequence.values.flags.writeable
    rebuilt = CoefficientSequence(sequence.time, sequence.values, sequence.rate_hz)
    assert rebuilt.values is sequence.values  # read-only input: kept, not copied
    mine = np.zeros((3, 51))
    made = CoefficientSequence.from_rate(mine, 25.0)
    mine[0, 0] = 1.0  # the caller's array stays writable and the sequence does not change
    assert made.values[0, 0] == 0.0


@pytest.mark.parametrize(("delimiter", "name"), [(";", "semicolons"), ("\t", "tabs")])
def test_other_delimiters_are_named(tmp_path: Path, delimiter: str, name: str) -> None:
    text = delimiter.join(["time", "jawOpen"]) + "\n" + delimiter.join(["0", "0.5"]) + "\n"
    with pytest.raises(CoefficientFileError, match=f"separated by {name}"):
        read_coefficients(write_text(tmp_path / "d.csv", text))


def test_to_rate_is_the_one_resampling_rule() -> None:
    from facekit.coefficients import on_grid, to_rate

    even = CoefficientSequence.from_rate(np.full((50, 51), 0.5), 25.0, start_s=1.0)
    assert to_rate(even, 25.0) is even
    assert on_grid(even, 25.0) and not on_grid(even, 30.0)
    # a nominal rate that agrees but timestamps that jitter: resampled onto the grid
    jitter = even.time + np.random.default_rng(0).uniform(-2e-3, 2e-3, 50)
    jitter[0] = even.time[0]
    jittered = CoefficientSequence(jitter, even.values, 25.0)
    out = to_rate(jittered, 25.0)
    assert out is not jittered and on_grid(out, 25.0)
    # float rounding of k / rate is on the grid
    drift = CoefficientSequence(np.cumsum(np.full(5000, 0.04)) - 0.04, np.zeros((5000, 51)), 25.0)
    assert to_rate(drift, 25.0).time is drift.time


# --------------------------------------------------------------------------- any bytes


@hypothesis.settings(max_examples=200, deadline=None)
@hypothesis.given(
    data=st.one_of(
        st.binary(max_size=400),
        st.lists(
            st.sampled_from(
                [
                    "time",
                    "jawOpen",
                    "HeadYaw",
                    "0",
                    "0.04",
                    "-1",
                    "nan",
                    "1e300",
                    "k",
                    "bs",
                    "Timecode",
                    "BlendShapeCount",
                    "00:00:00:01.000",
                    ",",
                    ";",
                    "\n",
                    "\r\n",
                    "x",
                ]
            ),
            max_size=60,
        ).map(lambda parts: "".join(parts).encode()),
    )
)
def test_any_bytes_give_a_sequence_or_a_coefficient_file_error(data: bytes) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "any.csv"
        path.write_bytes(data)
        try:
            sequence = read_coefficients(path)
        except CoefficientFileError:
            return
        assert sequence.values.shape == (sequence.num_frames, 51)
        assert np.all(np.isfinite(sequence.values)) and sequence.time[0] >= 0


def test_head_and_eye_angles_beyond_half_a_turn_are_refused(tmp_path: Path) -> None:
    from facekit.coefficients.sequence import MAX_POSE_ANGLE_RAD

    frames = 4
    values = np.zeros((frames, 51))
    time = np.arange(frames) / 25.0
    head = np.zeros((frames, 3))
    head[2, 0] = 100.0  # degrees given as radians
    with pytest.raises(CoefficientFileError, match=r"^head_pose: HeadYaw is 100 rad at frame 2"):
        CoefficientSequence(time, values, 25.0, head_pose=head)
    eyes = np.zeros((frames, 6))
    eyes[1, 4] = -1e6
    with pytest.raises(CoefficientFileError, match=r"eye_pose: .* is -1e\+06 rad at frame 1"):
        CoefficientSequence(time, values, 25.0, eye_pose=eyes)
    # from a file too: a Live Link CSV with its head yaw at 1e6
    turned = CoefficientSequence(time, values, 25.0, head_pose=np.full((frames, 3), 0.5))
    path = tmp_path / "take.csv"
    write_coefficients(path, turned, format="livelink")
    text = path.read_text().replace("0.5", "1000000.0", 1)
    path.write_text(text)
    with pytest.raises(CoefficientFileError, match="rad at frame 0"):
        read_coefficients(path)
    # half a turn is still a pose
    edge = np.full((frames, 3), MAX_POSE_ANGLE_RAD)
    assert CoefficientSequence(time, values, 25.0, head_pose=edge).head_pose is not None
