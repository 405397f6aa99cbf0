"""Write the 8-bit image as PNG, whole or not at all."""
import io

from rayscope.core.files import write_whole


def png_bytes(image):
    from PIL import Image
    encoded = io.BytesIO()
    Image.fromarray(image, "RGB").save(encoded, format="PNG")
    return encoded.getvalue()


def save_png(image, path, what="the image"):
    write_whole(path, png_bytes(image), what)
