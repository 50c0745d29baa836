"""``python -m facekit.cli``: the same as the ``facekit`` command."""

from . import main

raise SystemExit(main())
