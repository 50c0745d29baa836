"""``facekit simulate --no-skin`` on a 60 000-frame file (40 min at 25 Hz), start-up included.

Usage::

    python benchmarks/bench_runtime_simulate.py [--spec DIR] [--frames 60000] [--dynamics]

Without ``--spec`` the synthetic default-face-sized robot of ``bench_runtime.py`` is saved to a
temporary folder first. The coefficient file is the paper model's speech clips tiled (or a
smooth random stream), written as a facekit CSV. Prints the wall time of the subprocess
(target <= 20 s) next to the time ``python -c pass`` takes on this machine now, as a baseline
for how loaded it is.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_runtime import speech_coefficients, synthetic_face_spec

from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.spec import save_spec


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path)
    parser.add_argument("--frames", type=int, default=60000)
    parser.add_argument("--dynamics", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        spec_dir = args.spec
        if spec_dir is None:
            spec_dir = work / "robot"
            save_spec(synthetic_face_spec(), spec_dir)
        values, source = speech_coefficients(args.frames)
        csv = work / "long.csv"
        write_coefficients(csv, CoefficientSequence.from_rate(values, 25.0))
        print(f"{args.frames} frames from {source}; {csv.stat().st_size / 1e6:.1f} MB CSV")
        env = dict(os.environ)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        baseline = time.perf_counter() - start
        command = [
            sys.executable, "-c", "import sys; from facekit.cli import main; sys.exit(main())",
            "simulate", str(spec_dir), str(csv),
            "-o", str(work / "out.npz"), "--no-skin", *(["--dynamics"] if args.dynamics else []),
        ]  # fmt: skip
        start = time.perf_counter()
        result = subprocess.run(command, env=env, capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        print(result.stdout.strip() or result.stderr.strip())
        if result.returncode != 0:
            print(result.stderr, file=sys.stderr)
            return result.returncode
        with np.load(work / "out.npz") as data:
            assert data["commands"].shape[0] == args.frames
        print(
            f"facekit simulate --no-skin{' --dynamics' if args.dynamics else ''}: {elapsed:.2f} s "
            f"wall for {args.frames} frames (target <= 20 s); python start-up alone {baseline:.2f} s; "
            f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
