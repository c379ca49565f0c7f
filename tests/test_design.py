"""The ``design`` command of the CLI (the library tests are tests/test_design_*.py)."""
