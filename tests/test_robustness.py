"""Determinism and interrupted runs: byte-identical outputs, no partial files."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from clothwild.cli import main


@pytest.fixture(scope="module")
def dirs(release_dirs):
    return release_dirs


def _argv(dirs: Path, out: Path, resolution: int) -> list[str]:
    return ["reconstruct-params", str(dirs / "p2p.json"), "-o", str(out),
            "--smpl-dir", str(dirs / "smpl"), "--smplicit-dir", str(dirs / "smplicit"),
            "--garments", "uppercloth,pants,shoes", "--resolution", str(resolution)]


def test_same_input_gives_byte_identical_files(dirs, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(_argv(dirs, a, 20)) == 0
    assert main(_argv(dirs, b, 20)) == 0
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupted_run_leaves_the_earlier_output_whole(dirs, tmp_path, sig):
    """A run interrupted while it decodes ends by the signal and leaves the folder as the
    earlier run wrote it: the same files, byte for byte, and no temporary file."""
    out = tmp_path / "out"
    assert main(_argv(dirs, out, 20)) == 0  # the earlier run's output
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    # the dense reference grid at 160^3 takes far longer (>30 s on any machine of this
    # kind) than the moment its decoding starts, when the signal is sent
    argv = ["-v", *_argv(dirs, out, 160), "--dense"]
    # a shell's background job inherits SIGINT ignored, and Python then keeps ignoring it:
    # give the child the default disposition, as a terminal would
    proc = subprocess.Popen([sys.executable, "-m", "clothwild", *argv],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    seen: list[bytes] = []
    started = threading.Event()

    def read_stderr() -> None:
        for line in proc.stderr:
            seen.append(line)
            if b"decoding" in line and b"dense" in line:
                started.set()

    reader = threading.Thread(target=read_stderr, daemon=True)
    reader.start()
    assert started.wait(120), b"".join(seen).decode()
    time.sleep(0.5)  # inside the grid's evaluation
    assert proc.poll() is None, "the run ended before the signal"
    proc.send_signal(sig)
    # the garments still decoding stop at their next field call (well under a second),
    # not at the end of the grid (minutes); the process then ends by the signal itself
    proc.wait(timeout=30)
    reader.join(timeout=10)
    err = b"".join(seen)
    assert proc.returncode == -sig, err.decode()
    assert b"interrupted" in err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # no .tmp either
