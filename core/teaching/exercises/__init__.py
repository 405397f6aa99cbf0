"""The exercises: students write the lecture's formulas as Python functions, and the check says
which pixel a formula gets wrong, with its inputs, the student's value and the lecture's.

catalogue.py   the exercises (name, signature, what each asks, its slide, hint and scene)
pixels.py      what the renderer computes at each pixel of an exercise scene
cases.py       the calls each exercise's function gets at each pixel
reference.py   the lecture's answers, from the kernels' own code
values.py      a returned value read as the kind asked for; the tolerance
checker.py     one function checked, pixel by pixel; the student's errors as one line
results.py     what a check finds, as records that cross from the child process
student.py     a student's file read: its functions, or its syntax error
runner.py      a file checked in a child process, with time limits
clock.py       the time limit that stops the student's code where it runs
report.py      the check as the command line prints it
compose.py     the scene drawn with a student's function in place of the lecture's
images.py      the lecture's image, and the disagreeing pixels marked on it
html.py        a result as a notebook shows it
api.py         rayscope.exercise: check a function, list, start or check a file
template.py    the file `rayscope exercise start` writes
"""
