"""The ``facekit`` command line.

Each subcommand lives in its own module ``facekit.cli.<name>`` exposing ``HELP`` (one line),
``add_arguments(parser)`` and ``run(args) -> int``. Modules are imported only when their
subcommand runs, so ``facekit simulate`` never pays for importing torch.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import sys
from collections.abc import Sequence

from ..errors import FacekitError

#: Subcommand name -> (module, one-line help). Listed here so ``--help`` needs no imports.
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "demo": ("facekit.cli.demo", "run the whole story offline on the embedded defaults"),
    "design": ("facekit.cli.design", "design a robot face from a face rig and export its spec"),
    "inspect": ("facekit.cli.inspect", "show what facekit sees in a face rig before designing"),
    "simulate": ("facekit.cli.simulate", "drive a simulated robot with a coefficient file"),
    "play": ("facekit.cli.play", "play a coefficient file on a robot in real time"),
    "calibrate": ("facekit.cli.calibrate", "move one servo channel at a time to calibrate it"),
    "animate": ("facekit.cli.animate", "speech audio -> ARKit coefficients"),
    "train": ("facekit.cli.train", "train a speech-to-coefficients model"),
    "view": ("facekit.cli.view", "open the 3-D viewer or export a static HTML page"),
    "render": ("facekit.cli.render", "render a coefficient file on the robot face to MP4"),
}


def _available() -> dict[str, tuple[str, str]]:
    found = {}
    for name, (module, help_text) in SUBCOMMANDS.items():
        if importlib.util.find_spec(module) is not None:
            found[name] = (module, help_text)
    return found


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every installed subcommand."""
    parser = argparse.ArgumentParser(prog="facekit", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (_module, help_text) in _available().items():
        sub.add_parser(name, help=help_text, add_help=False)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``facekit`` console script; returns the exit status.

    0: done; 1: a facekit error (the message is printed, no traceback); 2: the command line is
    wrong (unknown command, none given, or a subcommand's own argument error); 130: Ctrl-C.
    """
    args_list = list(sys.argv[1:] if argv is None else argv)
    available = _available()
    if args_list[:1] in (["-h"], ["--help"]):
        build_parser().print_help()
        return 0
    if not args_list or args_list[0] not in available:
        parser = build_parser()
        parser.print_usage(sys.stderr)
        problem = f"unknown command {args_list[0]!r}" if args_list else "no command given"
        print(f"facekit: error: {problem}; valid: {', '.join(available)}", file=sys.stderr)
        return 2
    name = args_list[0]
    module = importlib.import_module(available[name][0])
    parser = argparse.ArgumentParser(prog=f"facekit {name}", description=available[name][1])
    module.add_arguments(parser)
    try:
        args = parser.parse_args(args_list[1:])
    except SystemExit as stop:  # argparse: --help (0) or a usage error (2, message printed)
        return 0 if stop.code is None else stop.code if isinstance(stop.code, int) else 2
    try:
        return int(module.run(args) or 0)
    except FacekitError as error:
        print(f"facekit {name}: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"facekit {name}: interrupted", file=sys.stderr)
        return 130
