"""The one error a user sees: a place in the text and a sentence about it."""


class SceneError(Exception):
    """A problem with a scene, located at file:line:col.

    `str(error)` is the single line shown on stderr or under the editor:
    ``lesson.pov:7:12: unknown finish field 'phong_sise' (did you mean 'phong_size'?)``
    """

    def __init__(self, message, filename="<text>", line=1, col=1, offset=0, length=1):
        super().__init__(message)
        self.message = message
        self.filename = filename
        self.line = line
        self.col = col
        self.offset = offset      # character offset in the text, for underlining
        self.length = max(1, length)

    def __str__(self):
        return f"{self.filename}:{self.line}:{self.col}: {self.message}"


class RayscopeError(Exception):
    """Any other user-facing failure (bad output path, image too large): one line, no place."""
