"""The machine a benchmark ran on, in one line: its figures are worth only as much as this.

The same scene's time moves by up to 2x between hours on a shared virtual machine, so every
benchmark names the CPU, the cores, numba's threads and the load averages when it ran.
"""
import datetime
import os
import platform


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def vector_width():
    """The widest SIMD the CPU offers (what the kernels' vector loops use), or ''."""
    try:
        with open("/proc/cpuinfo") as f:
            flags = next((line.split(":", 1)[1].split() for line in f if line.startswith("flags")), [])
    except OSError:
        return ""
    return next((name for flag, name in (("avx512f", "AVX-512"), ("avx2", "AVX2"), ("sse4_2", "SSE4.2"))
                 if flag in flags), "")


def load():
    """'1.02 0.95 0.97' (the 1, 5 and 15 minute load averages), or 'unknown'."""
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except (OSError, AttributeError):
        return "unknown"


def describe():
    import numba
    simd = vector_width()
    return (f"{cpu_model()}{', ' + simd if simd else ''}, {os.cpu_count()} CPUs, numba {numba.__version__} "
            f"on {numba.config.NUMBA_NUM_THREADS} threads, {platform.system()} {platform.release()}; "
            f"load average {load()} (1, 5, 15 min); "
            f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC")
