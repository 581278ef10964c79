"""Starting NVIDIA Warp (Anny's skinning, :mod:`clothwild.ops.bvh_distance`) quietly.

``warp.init()`` prints a banner of six lines on stdout (version, devices, kernel cache)
and, on a machine without an NVIDIA driver (clothwild's CPU default, most laptops), a
native "Warp CUDA warning: Could not find or load the NVIDIA CUDA driver" line on stderr:
before this module every ``clothwild`` command opened with them. :func:`init_warp` starts
Warp once per process with its log level at warnings (unless the user changed it) and
the native stderr of the start-up read back, that one expected line dropped and
everything else Warp wrote there passed on.
"""

from __future__ import annotations

import os
import sys
import tempfile
import threading
from collections.abc import Callable

__all__ = ["init_warp"]

#: The start of the line Warp's native library writes where no CUDA driver loads.
NO_DRIVER_WARNING = "Warp CUDA warning: Could not find or load the NVIDIA CUDA driver"

_lock = threading.Lock()
_started = False


def init_warp() -> None:
    """``warp.init()`` without its banner or the no-driver warning (see the module
    docstring); a no-op after the first call. Call it before ``import anny`` (which
    starts Warp at import)."""
    global _started
    with _lock:
        if _started:
            return
        import warp

        if warp.config.log_level == warp.LOG_INFO:  # Warp's default: the banner
            warp.config.log_level = warp.LOG_WARNING
        _filtered_native_stderr(warp.init)
        _started = True


def _filtered_native_stderr(fn: Callable[[], object]) -> None:
    """``fn()`` with file descriptor 2 sent to a temporary file, whose text (less the
    :data:`NO_DRIVER_WARNING` line) is then written to ``sys.stderr``."""
    fd = 2  # the native library writes there, whatever ``sys.stderr`` is
    try:
        os.fstat(fd)
    except OSError:  # no file descriptor 2 (a daemon, some embeddings)
        fn()
        return
    sys.stderr.flush()
    saved = os.dup(fd)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), fd)
        try:
            fn()
        finally:
            os.dup2(saved, fd)
            os.close(saved)
            tmp.seek(0)
            text = tmp.read().decode("utf-8", errors="replace")
            kept = [line for line in text.splitlines(keepends=True)
                    if not line.startswith(NO_DRIVER_WARNING)]
            if kept:
                sys.stderr.write("".join(kept))
                sys.stderr.flush()
