"""Atomic file writes: write to a temporary file in the same folder, then rename.

:func:`check_writable_folder` and :func:`check_writable_file` check an output before the
long job that writes it, so that the job does not end in the error.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import signal
import stat
import tempfile
import threading
from collections.abc import Iterable, Iterator
from pathlib import Path

__all__ = ["atomic_write_bytes", "atomic_write_files", "atomic_write_text",
           "check_writable_file", "check_writable_folder", "leave_interrupts_to_parent",
           "remove_stale_temps", "signals_blocked", "signals_held"]

_UMASK_LOCK = threading.Lock()


def _umask() -> int:
    """The process's file-creation mask, read without changing it where the OS allows.

    Linux reports it in ``/proc/self/status`` (kernel 4.7 and later); elsewhere it is read by
    setting and restoring it (``os.umask`` has no read-only form), under a lock.
    """
    try:
        with open("/proc/self/status", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    with _UMASK_LOCK:
        mask = os.umask(0o077)
        os.umask(mask)
    return mask


def _final_mode(path: Path) -> int:
    """The permission bits the written file gets: an existing file's own, else those a plain
    ``open(path, "wb")`` would give a new file (``0o666`` less the umask).

    ``tempfile.mkstemp`` creates its file readable by the owner alone (``0o600``), which
    after the rename would leave every output unreadable to others, unlike any other tool.
    """
    try:
        st = os.stat(path)
    except OSError:
        return 0o666 & ~_umask()
    if stat.S_ISREG(st.st_mode):
        return stat.S_IMODE(st.st_mode)
    return 0o666 & ~_umask()


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` so that readers see either the old file or the whole new one.

    The parent folder is created if needed (and removed again, if this made it, when the
    write fails). The file gets the permission bits of the file it replaces, or those of a
    newly created file (``0o666`` less the umask). On any error the temporary file is
    removed and nothing is left at ``path``'s name that was not there before.
    """
    path = Path(path)
    made: list[Path] = []
    try:
        _make_folders([path.parent], made)
        tmp = _write_temp(path, data)
        try:
            os.replace(tmp, path)
        except BaseException:
            _remove(tmp)
            raise
    except BaseException:
        _remove_folders(made)
        raise
    return path


def atomic_write_files(folder: str | os.PathLike[str], files: dict[str, bytes],
                       remove: Iterable[str] = ()) -> list[Path]:
    """Write every ``name -> bytes`` into ``folder`` (names may hold subfolders), all or
    none as far as the file system allows: every name is checked first (a folder where a
    file should go is an error before anything is written), every file is written to a
    temporary file beside it, and only once all are written are they renamed into place.
    On an error before the renames, every temporary file and every folder this made are
    removed, so nothing has changed.

    ``remove`` names files of an earlier write (relative to ``folder``) that this one
    replaces: those that ``files`` does not hold are deleted right after the renames, and
    the folders that leaves empty with them (a folder named in ``remove`` goes where it is
    left empty), all with the renames under :func:`signals_held`, so that an interrupt
    cannot leave old files beside new ones.
    """
    out = Path(folder)
    paths = [out / name for name in files]
    for path in paths:
        if path.is_dir():
            raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), str(path))
    gone = [out / name for name in dict.fromkeys(remove) if name not in files]
    made: list[Path] = []
    temps: list[str] = []
    renamed = False
    try:
        _make_folders([p.parent for p in paths], made)
        for path, data in zip(paths, files.values(), strict=True):
            temps.append(_write_temp(path, data))
        # Ctrl-C or SIGTERM during the renames would leave some new files beside old
        # ones: the signals wait until every file is in place and the old ones are gone
        with signals_held():
            for path, tmp in zip(paths, temps, strict=True):
                os.replace(tmp, path)
            renamed = True
            _remove_replaced(out, gone)
    except BaseException:
        for tmp in temps:  # those already renamed are gone by that name
            _remove(tmp)
        if not renamed:  # the folders made for the new files go with them
            _remove_folders(made)
        raise
    return paths


def _make_folders(folders: Iterable[Path], made: list[Path]) -> None:
    """Make each missing folder (and its missing parents), appending each made to
    ``made`` as it is made (outermost first), so that a failure or an interrupt part way
    leaves the caller the list of those to remove."""
    for folder in dict.fromkeys(folders):
        if folder.exists() and not folder.is_dir():  # as mkdir(exist_ok=True) says it
            raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), str(folder))
        missing = []
        p = folder
        while not p.exists() and p != p.parent:
            missing.append(p)
            p = p.parent
        for m in reversed(missing):
            try:
                m.mkdir()
            except FileExistsError:
                continue
            made.append(m)


def _remove_folders(made: list[Path]) -> None:
    """Remove the folders :func:`_make_folders` made, innermost first, where empty."""
    for folder in reversed(made):
        try:
            folder.rmdir()
        except OSError:
            pass


def _remove_replaced(folder: Path, gone: list[Path]) -> None:
    """Delete ``gone``'s files, then the folders under ``folder`` they leave empty (and
    those ``gone`` names, where empty)."""
    parents: set[Path] = set()
    for path in gone:
        if path.is_file() or path.is_symlink():
            path.unlink()
            parents.update(p for p in path.parents if folder in p.parents)
        elif path.is_dir():
            parents.add(path)
    for p in sorted(parents, key=lambda q: len(q.parts), reverse=True):
        if p.is_dir() and not any(p.iterdir()):
            p.rmdir()


#: The name :func:`_write_temp` gives a temporary file: ``.{name}.{8 random}.tmp``.
_TEMP_NAME = re.compile(r"\..+\.[A-Za-z0-9_]{8}\.tmp")


def remove_stale_temps(folder: str | os.PathLike[str], name: str = "*",
                       recursive: bool = True) -> int:
    """Delete the temporary files of atomic writes that never finished under ``folder``
    (a process killed between writing and renaming them, e.g. a worker the operating
    system stopped); returns how many. Only names of :func:`_write_temp`'s form are
    touched, of files matching ``name`` (a glob), in the folder alone or all below it
    (``recursive``). Call it where one job owns the files (a resumed data set's split),
    not where another process may be writing them."""
    n = 0
    where = Path(folder)
    pattern = f".{name}.*.tmp"
    for path in where.rglob(pattern) if recursive else where.glob(pattern):
        if _TEMP_NAME.fullmatch(path.name) and path.is_file():
            _remove(str(path))
            n += 1
    return n


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Hold SIGINT and SIGTERM back while the block runs: they are raised again, to
    their own handlers, right after it.

    Python runs signal handlers in the main thread only, so only the main thread's block
    can be interrupted by them; elsewhere this does nothing. (Blocking the signals with
    ``pthread_sigmask`` would not do: the process's other threads, torch's and OpenMP's,
    still take them and the main thread raises ``KeyboardInterrupt`` all the same.)
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    held = [s for s in (signal.SIGINT, signal.SIGTERM)
            if signal.getsignal(s) not in (signal.SIG_IGN, None)]
    before = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)
        for s in dict.fromkeys(caught):
            signal.raise_signal(s)


def leave_interrupts_to_parent() -> None:
    """In a worker process: ignore SIGINT and SIGTERM, which its parent handles (and then
    stops the worker itself). A worker killed by a signal sent to the whole process group
    can leave its pool's queues locked, a temporary file behind, or (torch's data loader)
    an error raised inside the parent's own interrupt handling."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)


@contextlib.contextmanager
def signals_blocked() -> Iterator[None]:
    """Block SIGINT and SIGTERM in this thread while the block runs: processes started in
    it inherit the mask across fork and exec, so workers are born deaf to Ctrl-C and to a
    SIGTERM sent to the process group (one killed while still starting printed its
    traceback), and this thread takes the signals again right after. Where the platform
    has no ``pthread_sigmask``, this does nothing (the workers' start must then call
    :func:`leave_interrupts_to_parent`)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _write_temp(path: Path, data: bytes) -> str:
    """``data`` in a new temporary file beside ``path`` with ``path``'s final mode, synced
    to disk; its name (removed again on an error)."""
    mode = _final_mode(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            if hasattr(os, "fchmod"):
                os.fchmod(f.fileno(), mode)
            else:  # Windows (Python < 3.13): only the read-only bit means anything there
                os.chmod(tmp, mode)
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except BaseException as exc:
        _remove(tmp)
        if isinstance(exc, OSError) and exc.filename is None and exc.errno is not None:
            # a full disk names no file
            raise OSError(exc.errno, exc.strerror, str(path)) from exc
        raise
    return tmp


def _remove(tmp: str) -> None:
    try:
        os.unlink(tmp)
    except FileNotFoundError:
        pass


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """UTF-8 text version of :func:`atomic_write_bytes`."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def check_writable_folder(path: str | os.PathLike[str], name: str = "") -> Path:
    """``path`` as a :class:`~pathlib.Path` once it can be written as a folder (it is one,
    or can be made under a writable one): checked before a long job that writes into it.

    Raises:
        ValueError: If it is not a path, is a file, or lies under a file or a folder that
            cannot be written.
    """
    if (not isinstance(path, str | os.PathLike) or not os.fspath(path)
            or "\0" in str(os.fspath(path))):
        raise ValueError(f"{name or 'folder'}: expected a folder's path, got {path!r}")
    where = f"{name} {os.fspath(path)}" if name else os.fspath(path)
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"{where}: a file; expected a folder")
    above = p
    while not above.exists() and above != above.parent:
        above = above.parent
    if not above.is_dir() or not os.access(above, os.W_OK | os.X_OK):
        raise ValueError(f"{where}: cannot be written ({above} is not a writable folder)")
    return p


def check_writable_file(path: str | os.PathLike[str], suffix: str, name: str = "") -> Path:
    """``path`` as a :class:`~pathlib.Path` once it can be written as a ``suffix`` file:
    checked before a long job whose last step writes it, so that the job does not end in
    the error (and leaves no other output behind it).

    Args:
        path: The file to write (its folder may not exist yet).
        suffix: Its extension (``".png"``); both compared without case.
        name: What gives it (an option's name), put before the path in messages.

    Raises:
        ValueError: If it is not a path, has another suffix, is a folder, or no writable
            folder would hold it.
    """
    if (not isinstance(path, str | os.PathLike) or not os.fspath(path)
            or "\0" in str(os.fspath(path))):
        raise ValueError(f"{name or 'path'}: expected the path of a {suffix} file, got "
                         f"{path!r}")
    where = f"{name} {os.fspath(path)}" if name else os.fspath(path)
    p = Path(path)
    if p.suffix.lower() != suffix.lower() or p.is_dir():
        raise ValueError(f"{where}: expected the path of a {suffix} file to write")
    try:
        check_writable_folder(p.parent)
    except ValueError as err:
        raise ValueError(f"{where}: cannot be written ({err})") from None
    return p
