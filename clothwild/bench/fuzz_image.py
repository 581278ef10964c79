"""``python -m clothwild.bench.fuzz_image --inputs N``: fuzz :func:`clothwild.io.image.load_image`.

Generates ``N`` seeded inputs: random bytes, and bit-flipped, byte-overwritten, truncated,
spliced and header-patched copies of small valid images in several formats and modes
(PNG, JPEG with EXIF, animated GIF, BMP, TIFF, WebP, PPM). Each input goes through
``load_image``; the call must either return an RGB ``uint8`` ``(H, W, 3)`` C-contiguous
array or raise :class:`~clothwild.errors.ImageError`. Anything else is a *failure*; a call
taking over ``--hang-seconds`` (2 s) is a *hang* (an interval timer also interrupts calls
stuck in Python code after ``5 x`` that bound, where the platform has ``SIGALRM``).

Prints a short summary and, last, one JSON line
``{"inputs": N, "failures": K, "hangs": H, "seconds": S}``; exits 1 on any failure or hang.
"""

from __future__ import annotations

import argparse
import io
import json
import signal
import sys
import time
import traceback
import warnings
from collections import Counter
from collections.abc import Callable

import numpy as np

from clothwild.errors import ImageError
from clothwild.io.image import load_image


class _Timeout(Exception):
    """Raised by the interval timer inside a stuck ``load_image`` call."""


def seed_images(rng: np.random.Generator) -> list[tuple[str, bytes]]:
    """Small valid encoded images of several formats and modes, as ``(label, bytes)``."""
    from PIL import Image

    h, w = 24, 32
    rgb = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
    rgba = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    grey = rng.integers(0, 256, (h, w), dtype=np.uint8)
    grey16 = rng.integers(0, 65536, (h, w), dtype=np.uint16)
    out: list[tuple[str, bytes]] = []

    def save(label: str, img: Image.Image, fmt: str, **kw: object) -> None:
        buf = io.BytesIO()
        img.save(buf, format=fmt, **kw)
        out.append((label, buf.getvalue()))

    im_rgb = Image.fromarray(rgb)
    save("png-rgb", im_rgb, "PNG")
    save("png-rgba", Image.fromarray(rgba), "PNG")
    save("png-l", Image.fromarray(grey), "PNG")
    save("png-i16", Image.fromarray(grey16), "PNG")
    save("png-p", im_rgb.convert("P"), "PNG")
    save("png-1", Image.fromarray(grey).convert("1"), "PNG")
    exif = Image.Exif()
    exif[0x0112] = 6
    save("jpeg-rgb-exif", im_rgb, "JPEG", quality=85, exif=exif.tobytes())
    save("jpeg-l", Image.fromarray(grey), "JPEG")
    save("jpeg-progressive", im_rgb, "JPEG", progressive=True)
    frames = [Image.fromarray(np.roll(rgb, k, axis=1)).convert("P") for k in range(3)]
    buf = io.BytesIO()
    frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:], duration=50)
    out.append(("gif-animated", buf.getvalue()))
    save("bmp-rgb", im_rgb, "BMP")
    save("tiff-rgb", im_rgb, "TIFF")
    save("tiff-deflate", Image.fromarray(rgba), "TIFF", compression="tiff_adobe_deflate")
    save("webp-rgb", im_rgb, "WEBP", quality=80)
    save("ppm-rgb", im_rgb, "PPM")
    return out


def _mutate(rng: np.random.Generator, seeds: list[tuple[str, bytes]]) -> tuple[str, bytes]:
    """One fuzz input: random bytes or a mutated seed image, labelled by how it was made."""
    kind = int(rng.integers(0, 7))
    label, base = seeds[int(rng.integers(0, len(seeds)))]
    data = bytearray(base)
    if kind == 0:
        n = int(rng.integers(0, 2048))
        return "random", rng.integers(0, 256, n, dtype=np.uint8).tobytes()
    if kind == 1:  # bit flips
        for _ in range(int(rng.integers(1, 17))):
            pos = int(rng.integers(0, len(data)))
            data[pos] ^= 1 << int(rng.integers(0, 8))
        return f"bitflip:{label}", bytes(data)
    if kind == 2:  # overwrite a few bytes with random or extreme values
        for _ in range(int(rng.integers(1, 9))):
            pos = int(rng.integers(0, len(data)))
            data[pos] = int(rng.choice([0, 0xFF, 0x7F, 0x80, int(rng.integers(0, 256))]))
        return f"overwrite:{label}", bytes(data)
    if kind == 3:  # truncation
        return f"truncate:{label}", bytes(data[: int(rng.integers(0, len(data)))])
    if kind == 4:  # splice the head of one image onto the tail of another
        _, other = seeds[int(rng.integers(0, len(seeds)))]
        cut_a = int(rng.integers(0, len(data)))
        cut_b = int(rng.integers(0, len(other)))
        return f"splice:{label}", bytes(data[:cut_a]) + other[cut_b:]
    if kind == 5:  # patch header bytes (where sizes, depths and modes live)
        for _ in range(int(rng.integers(1, 5))):
            pos = int(rng.integers(0, min(64, len(data))))
            data[pos] = int(rng.integers(0, 256))
        return f"header:{label}", bytes(data)
    # insert or delete a run of bytes
    pos = int(rng.integers(0, len(data)))
    n = int(rng.integers(1, 64))
    if rng.random() < 0.5:
        del data[pos : pos + n]
    else:
        data[pos:pos] = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
    return f"insdel:{label}", bytes(data)


def _valid(out: object) -> bool:
    """Whether ``out`` is what ``load_image`` promises to return."""
    return (
        isinstance(out, np.ndarray)
        and out.dtype == np.uint8
        and out.ndim == 3
        and out.shape[2] == 3
        and out.shape[0] > 0
        and out.shape[1] > 0
        and out.flags.c_contiguous
    )


def run(
    inputs: int,
    seed: int = 0,
    hang_seconds: float = 2.0,
    log: Callable[[str], None] = print,
) -> dict[str, float | int]:
    """Fuzz ``load_image`` with ``inputs`` generated inputs; return the summary counts."""
    rng = np.random.default_rng(seed)
    seeds = seed_images(rng)
    use_alarm = hasattr(signal, "setitimer")
    previous = None
    if use_alarm:

        def _on_alarm(signum: int, frame: object) -> None:
            raise _Timeout()

        previous = signal.signal(signal.SIGALRM, _on_alarm)

    outcomes: Counter[str] = Counter()
    failures: list[str] = []
    hangs: list[str] = []
    slowest = (0.0, "")
    start = time.perf_counter()
    try:
        for i in range(inputs):
            label, data = _mutate(rng, seeds)
            t0 = time.perf_counter()
            if use_alarm:
                signal.setitimer(signal.ITIMER_REAL, 5 * hang_seconds)
            try:
                out = load_image(data)
                outcome = "ok" if _valid(out) else "invalid"
            except ImageError:
                outcome = "image_error"
            except _Timeout:
                outcome = "timeout"
            except Exception:  # the failures this harness exists to find
                outcome = "failure"
                failures.append(f"#{i} {label}:\n{traceback.format_exc()}")
            finally:
                if use_alarm:
                    signal.setitimer(signal.ITIMER_REAL, 0)
            dt = time.perf_counter() - t0
            if outcome == "invalid":
                failures.append(f"#{i} {label}: returned an invalid array")
            if dt > hang_seconds or outcome == "timeout":
                hangs.append(f"#{i} {label}: {dt:.2f} s")
            if dt > slowest[0]:
                slowest = (dt, f"#{i} {label}")
            outcomes[outcome] += 1
    finally:
        if use_alarm and previous is not None:
            signal.signal(signal.SIGALRM, previous)
    seconds = time.perf_counter() - start

    log(f"fuzz_image: {inputs} inputs from {len(seeds)} seed images, seed {seed}")
    for key in ("ok", "image_error", "failure", "invalid", "timeout"):
        if outcomes[key]:
            log(f"  {key:12s} {outcomes[key]}")
    log(f"  slowest      {slowest[0] * 1000:.1f} ms ({slowest[1]})")
    for text in failures[:5]:
        log(f"FAILURE {text}")
    for text in hangs[:5]:
        log(f"HANG {text}")
    return {
        "inputs": inputs,
        "failures": len(failures),
        "hangs": len(hangs),
        "seconds": round(seconds, 2),
    }


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit status (1 on any failure or hang)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inputs", type=int, default=10_000, help="how many inputs")
    parser.add_argument("--seed", type=int, default=0, help="random seed")
    parser.add_argument(
        "--hang-seconds", type=float, default=2.0, help="a call over this is a hang"
    )
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore", UserWarning)  # Pillow's "Corrupt EXIF data" and the like
    summary = run(args.inputs, seed=args.seed, hang_seconds=args.hang_seconds)
    print(json.dumps(summary))
    return 1 if summary["failures"] or summary["hangs"] else 0


if __name__ == "__main__":
    sys.exit(main())
