"""Make every picture of docs/lesson.md again, each by the command written above it.

    python docs/make_lesson.py            (from the repository's root, after the README's install)

A command is a line `    $ rayscope --screenshot docs/lesson/NAME.png ...`; the picture under it
must be the file it writes. The guide cannot drift from the app: each picture is what the command
makes today, and a picture without its command is an error.
"""
import os
import re
import shlex
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GUIDE = os.path.join(ROOT, "docs", "lesson.md")
COMMAND = re.compile(r"^    \$ (rayscope .*)$")
PICTURE = re.compile(r"!\[[^\]]*\]\((lesson/[^)]+\.png)\)")


def commands(text):
    """[(argv after 'rayscope', the PNG it writes)] in the guide's order."""
    found = []
    for line in text.splitlines():
        m = COMMAND.match(line)
        if m:
            argv = shlex.split(m.group(1))[1:]
            found.append((argv, argv[argv.index("--screenshot") + 1]))
    return found


def check(text):
    """Every picture has its command and every command its picture; returns the commands."""
    made = commands(text)
    written = {os.path.relpath(out, "docs") for _, out in made}
    shown = set(PICTURE.findall(text))
    if written != shown:
        raise SystemExit(f"lesson.md: pictures without a command: {sorted(shown - written)}; "
                         f"commands without a picture: {sorted(written - shown)}")
    return made


def main():
    with open(GUIDE, encoding="utf-8") as f:
        made = check(f.read())
    os.makedirs(os.path.join(ROOT, "docs", "lesson"), exist_ok=True)
    for argv, out in made:
        start = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "rayscope", *argv], cwd=ROOT,
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(f"rayscope {shlex.join(argv)}: exit {done.returncode}: {done.stderr.strip()}")
        print(f"{out}  {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
