"""Write the 8-bit image as PNG."""
from rayscope.core.errors import RayscopeError


def save_png(image, path):
    from PIL import Image
    try:
        Image.fromarray(image, "RGB").save(path, format="PNG")
    except (OSError, ValueError) as e:
        reason = getattr(e, "strerror", None) or str(e)
        raise RayscopeError(f"{path}: cannot write the image: {reason}") from None
