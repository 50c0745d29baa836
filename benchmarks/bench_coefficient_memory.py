"""Peak memory of reading a long coefficient file (issue 15: a 1e6-row CSV peaked at 2.4 GB).

Usage::

    python benchmarks/bench_coefficient_memory.py [--rows 1000000] [--channels 51]

Writes a facekit CSV of ``--rows`` frames at 60 Hz (``--channels`` channels, 3 decimals, like
a Live Link export) to a temporary folder, then reads it with ``read_coefficients`` in a fresh
child process and prints the child's peak RSS beside the file's size and the size of the
arrays the reader must return (the floor any reader needs). A second child reads the same
file with ``numpy.loadtxt`` for scale.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from facekit.arkit import BLENDSHAPE_NAMES

CHILD = """
import resource, sys, time
start = time.perf_counter()
{body}
elapsed = time.perf_counter() - start
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, elapsed)
"""


def child_peak_mb(body: str) -> tuple[float, float]:
    """(peak RSS [MB], seconds) of ``body`` run in a fresh interpreter."""
    result = subprocess.run(
        [sys.executable, "-c", CHILD.format(body=body)], capture_output=True, text=True, check=True
    )
    peak, seconds = result.stdout.split()[-2:]
    return float(peak), float(seconds)


def write_file(path: Path, rows: int, channels: int) -> None:
    rng = np.random.default_rng(0)
    names = BLENDSHAPE_NAMES[:channels]
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(",".join(["time", *names]) + "\n")
        block = 100_000
        for first in range(0, rows, block):
            count = min(block, rows - first)
            table = np.column_stack(
                [(first + np.arange(count)) / 60.0, rng.uniform(0, 1, (count, channels))]
            )
            np.savetxt(stream, table, fmt=["%.6f"] + ["%.3f"] * channels, delimiter=",")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--channels", type=int, default=51)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "long.csv"
        started = time.perf_counter()
        write_file(path, args.rows, args.channels)
        size_mb = path.stat().st_size / 1e6
        print(
            f"file: {args.rows} rows x {args.channels} channels, {size_mb:.0f} MB "
            f"(written in {time.perf_counter() - started:.1f} s)"
        )
        floor_mb = args.rows * (51 + 1) * 8 / 1e6
        baseline, _ = child_peak_mb("import numpy")
        print(f"python + numpy alone: {baseline:.0f} MB")
        peak, seconds = child_peak_mb(
            f"from facekit.coefficients import read_coefficients\n"
            f"s = read_coefficients({str(path)!r})\nassert s.num_frames == {args.rows}"
        )
        print(
            f"read_coefficients: peak RSS {peak:.0f} MB in {seconds:.1f} s "
            f"(result arrays {floor_mb:.0f} MB: time + (T, 51) values)"
        )
        peak, seconds = child_peak_mb(
            f"import numpy as np\nnp.loadtxt({str(path)!r}, delimiter=',', skiprows=1)"
        )
        print(f"numpy.loadtxt of the same file: peak RSS {peak:.0f} MB in {seconds:.1f} s")


if __name__ == "__main__":
    main()
