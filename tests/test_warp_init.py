"""Warp starts without its banner or the expected no-driver warning; other output stays."""

from __future__ import annotations

import os
import subprocess
import sys

from clothwild.ops.warp_init import NO_DRIVER_WARNING, _filtered_native_stderr


def test_the_no_driver_line_is_dropped_and_the_rest_passed_on(capfd):
    def native() -> None:  # what Warp's C library does: fprintf(stderr, ...)
        os.write(2, f"{NO_DRIVER_WARNING}. GPU execution will not be available.\n".encode())
        os.write(2, b"Warp error: something else\n")

    _filtered_native_stderr(native)
    err = capfd.readouterr().err
    assert err == "Warp error: something else\n"


def test_anny_imports_without_warps_banner():
    code = ("from clothwild.ops.warp_init import init_warp; init_warp(); import anny; "
            "import warp; print('log level', warp.config.log_level)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300, check=True)
    assert "initialized" not in proc.stdout and "Devices" not in proc.stdout, proc.stdout
    assert proc.stdout.strip() == "log level 30"
    assert NO_DRIVER_WARNING not in proc.stderr, proc.stderr
