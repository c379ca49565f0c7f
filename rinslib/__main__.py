"""``python -m rinslib``: the command line of :mod:`rinslib.cli`."""
from .cli import main

raise SystemExit(main())
