"""`rayscope lesson [--file FILE]`: the steps of a lesson (the lecture's, or a teacher's own file),
one line each: number, slides, title, scene. Reading the file checks it whole, so a mistake in a
teacher's lesson is one line `file:line:col: message` (core/teaching/lesson.py, docs/lesson-format.md)."""
import shutil


def add_parser(sub):
    p = sub.add_parser("lesson", help="list a lesson's steps (the lecture's, or --file FILE)",
                       description="List the steps of a lesson: number, slides, title and scene.")
    p.add_argument("--file", metavar="FILE", help="a lesson file of your own (docs/lesson-format.md); "
                   "default: the lecture's")
    p.set_defaults(run=run)
    return p


def run(args):
    from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson
    lesson = read_lesson(args.file or LECTURE_LESSON)
    print(listing(lesson, shutil.get_terminal_size((100, 24)).columns))


def listing(lesson, width=100):
    """The lesson's title, its file, and one line per step."""
    steps = lesson.steps
    slides = max([len(s.slides) for s in steps] + [len("slides")])
    scene = max(len(s.scene_label) for s in steps)
    title_width = min(max(len(s.title) for s in steps), max(20, width - 3 - 2 - slides - 2 - 2 - scene))
    lines = [f"{lesson.title or 'A lesson'}: {len(steps)} step{'s' if len(steps) != 1 else ''}, from {lesson.path}",
             f"{'':>3}  {'slides':{slides}}  {'title':{title_width}}  scene"]
    for s in steps:
        title = s.title if len(s.title) <= title_width else s.title[:title_width - 3] + "..."
        lines.append(f"{s.number:>3}  {s.slides:{slides}}  {title:{title_width}}  {s.scene_label}")
    return "\n".join(line.rstrip() for line in lines)
