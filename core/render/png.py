"""Write the 8-bit image as PNG, whole or not at all."""
import io

from rayscope.core.files import write_whole


def save_png(image, path):
    from PIL import Image
    encoded = io.BytesIO()
    Image.fromarray(image, "RGB").save(encoded, format="PNG")
    write_whole(path, encoded.getvalue(), "the image")
