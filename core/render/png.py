"""Write the 8-bit image as PNG, whole or not at all."""
import io

from rayscope.core.files import write_whole

# zlib's fastest level: a 1000 x 1000 render is written in half the time of Pillow's default (6),
# 60 against 120 ms here, for a file 5 to 9 % larger; the pixels are the same (PNG is lossless)
COMPRESS_LEVEL = 1


def png_bytes(image):
    from PIL import Image
    encoded = io.BytesIO()
    Image.fromarray(image, "RGB").save(encoded, format="PNG", compress_level=COMPRESS_LEVEL)
    return encoded.getvalue()


def save_png(image, path, what="the image"):
    write_whole(path, png_bytes(image), what)
