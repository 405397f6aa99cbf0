"""Write the 8-bit image as PNG, whole or not at all."""
import io
import zlib

from rayscope.core.files import write_whole

# zlib's fastest level, and its run-length strategy: a 1000 x 1000 render is encoded in half the
# time of Pillow's default (level 6), 60-80 against 130-210 ms here, for a file 4 % larger; the
# pixels are the same (PNG is lossless). What is left is mostly Pillow choosing each row's filter.
COMPRESS_LEVEL = 1
COMPRESS_TYPE = zlib.Z_RLE


class _PngBuffer(io.BytesIO):
    """Bytes in memory named as a PNG file: Pillow takes the format from the name and loads only its
    PNG plugin, where a format given by name first loads five (BMP, GIF, JPEG, PPM, PNG: 20-40 ms)."""
    name = "image.png"


def png_bytes(image):
    from PIL import Image
    encoded = _PngBuffer()
    Image.fromarray(image, "RGB").save(encoded, compress_level=COMPRESS_LEVEL, compress_type=COMPRESS_TYPE)
    return encoded.getvalue()


def save_png(image, path, what="the image"):
    write_whole(path, png_bytes(image), what)
