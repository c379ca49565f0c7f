"""The reproducibility check's probes run on the library as it is (``make check-repro``)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_the_cheap_probes_run_and_print_their_numbers():
    """The probes call the library's public API; a probe left behind by an API change fails
    here, not only in CI's check-repro. The envelope, design and scorecard probes (tens of
    seconds each) run in make check-repro only."""
    only = "draws,rankings,experiment,monte_carlo,sampled_indicators"
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "check_repro.py"), "--probe",
                          "--only", only], cwd=ROOT, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    rec = json.loads(out.stdout)
    assert set(only.split(",")) <= set(rec)
    for name in only.split(","):
        assert rec[name]["exact"] is not None and rec[name]["float"], name
