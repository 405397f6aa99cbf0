"""Make docs/lesson.md, and its pictures, from the lecture's lesson file (scenes/lecture.lesson).

    python docs/make_lesson.py             write docs/lesson.md and take every step's picture
    python docs/make_lesson.py --check     only check that docs/lesson.md is what the file makes
                                           and that every picture is there (no rendering)
    python docs/make_lesson.py --text      write docs/lesson.md, take no picture

(from the repository's root, with the Python that has Rayscope installed). The lesson file is the
one source: each step's text becomes a section of the guide, and its state (scene, pixel, view,
show, ...) the window's command line written above its picture, which takes that picture.
"""
import argparse
import os
import shlex
import subprocess
import sys
import textwrap
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GUIDE = os.path.join(ROOT, "docs", "lesson.md")
PICTURES = os.path.join("docs", "lesson")
WIDTH = 100


def picture(step):
    """The picture's path from the root: docs/lesson/NN-NAME.png."""
    name = step.picture or "-".join(step.title.lower().split())
    return f"{PICTURES}/{step.number:02d}-{name}.png"


def command(step):
    """The window's command line (after `rayscope`) that takes the step's picture."""
    from rayscope.core.teaching.lesson import screenshot_argv
    return screenshot_argv(step, picture(step), relative_to=ROOT)


def paragraphs(text, first_prefix=""):
    """The text's paragraphs, each wrapped to WIDTH columns."""
    parts = [p for p in text.split("\n\n") if p]
    if parts and first_prefix:
        parts[0] = first_prefix + parts[0]
    return [textwrap.fill(p, WIDTH, break_long_words=False, break_on_hyphens=False) for p in parts]


def guide(lesson):
    """The text of docs/lesson.md for `lesson`."""
    source = os.path.relpath(lesson.path, ROOT)
    out = [f"<!-- Made from {source} by `python docs/make_lesson.py`: edit that file, not this one. -->",
           f"# {lesson.title}", ""]
    about = (f"The lesson is the file `{source}`: `rayscope lesson` lists its steps, and "
             "[lesson-format.md](lesson-format.md) says how to write a lesson of your own. The "
             "picture of each step is made by the command above it (run from the repository's root; "
             "`python docs/make_lesson.py` takes them all again), so the pictures show the app as it is.")
    for p in paragraphs(lesson.intro + "\n\n" + about):
        out += [p, ""]
    for step in lesson.steps:
        out += [f"## {step.number}. {step.heading}", ""]
        for p in paragraphs(step.do):
            out += [p, ""]
        for p in paragraphs(step.point, "*Point out:* "):
            out += [p, ""]
        out += [f"    $ rayscope {shlex.join(command(step))}", "",
                f"![{step.caption or step.title}]({os.path.relpath(picture(step), 'docs')})", ""]
    return "\n".join(out).rstrip("\n") + "\n"


def check(lesson):
    """Problems that make docs/lesson.md not what the lesson makes: [one line each]."""
    problems = []
    made = guide(lesson)
    try:
        with open(GUIDE, encoding="utf-8") as f:
            written = f.read()
    except OSError as e:
        written = None
        problems.append(f"{GUIDE}: {e.strerror}")
    if written is not None and written != made:
        problems.append(f"{os.path.relpath(GUIDE, ROOT)} is not what {os.path.relpath(lesson.path, ROOT)} makes: "
                        "run `python docs/make_lesson.py`")
    pictures = [picture(s) for s in lesson.steps]
    if len(set(pictures)) != len(pictures):
        problems.append("two steps have the same picture name")
    problems += [f"{p}: missing (run `python docs/make_lesson.py`)" for p in pictures
                 if not os.path.isfile(os.path.join(ROOT, p))]
    return problems


def take_pictures(lesson):
    os.makedirs(os.path.join(ROOT, PICTURES), exist_ok=True)
    wanted = {os.path.basename(picture(s)) for s in lesson.steps}
    for old in os.listdir(os.path.join(ROOT, PICTURES)):          # pictures of steps no longer there
        if old.endswith(".png") and old not in wanted:
            os.remove(os.path.join(ROOT, PICTURES, old))
    for step in lesson.steps:
        argv = command(step)
        start = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "rayscope", *argv], cwd=ROOT, capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(f"rayscope {shlex.join(argv)}: exit {done.returncode}: {done.stderr.strip()}")
        print(f"{picture(step)}  {time.perf_counter() - start:.1f} s")


def main(argv=None):
    p = argparse.ArgumentParser(description="Make docs/lesson.md and its pictures from the lecture's lesson file.")
    p.add_argument("--check", action="store_true", help="only check that docs/lesson.md is what the file makes")
    p.add_argument("--text", action="store_true", help="write docs/lesson.md, take no picture")
    args = p.parse_args(argv)
    if not _importable():
        print("make_lesson.py: rayscope is not installed for this Python (use .venv/bin/python)", file=sys.stderr)
        return 2
    from rayscope.core.errors import RayscopeError, SceneError
    from rayscope.core.files import write_whole
    from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson
    try:
        lesson = read_lesson(LECTURE_LESSON)
        if args.check:
            problems = check(lesson)
            for line in problems:
                print(line, file=sys.stderr)
            return 1 if problems else 0
        write_whole(GUIDE, guide(lesson), "the guide")
        print(f"{os.path.relpath(GUIDE, ROOT)}: {len(lesson.steps)} steps")
        if not args.text:
            take_pictures(lesson)
    except (SceneError, RayscopeError) as e:
        print(str(e), file=sys.stderr)
        return 2
    return 0


def _importable():
    import importlib.util
    return importlib.util.find_spec("rayscope") is not None


if __name__ == "__main__":
    sys.exit(main())
