"""Write requirements.lock: the container's runtime dependencies, pinned.

Resolves the project's runtime dependencies (pyproject.toml's ``dependencies``, no
extras) in a fresh virtual environment and writes every installed distribution
with its exact version, so that the image built from the Dockerfile (which installs
with ``--constraint requirements.lock``) gets the versions the tests ran with. Run
it again after changing the dependencies: ``python scripts/lock.py``.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
LOCK = ROOT / "requirements.lock"
HEADER = ("# The container's runtime dependencies, pinned: written by scripts/lock.py from\n"
          "# pyproject.toml's dependencies (python 3.11). Do not edit by hand.\n")


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        venv = pathlib.Path(tmp) / "venv"
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        python = str(venv / "bin" / "python")
        subprocess.run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                        str(ROOT)], check=True)
        frozen = subprocess.run([python, "-m", "pip", "freeze", "--exclude",
                                 "suspension-attitude"], check=True, capture_output=True,
                                text=True).stdout
    lines = sorted(line for line in frozen.splitlines() if line and "==" in line)
    LOCK.write_text(HEADER + "\n".join(lines) + "\n")
    print(f"wrote {LOCK.relative_to(ROOT)}: {len(lines)} pins")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
