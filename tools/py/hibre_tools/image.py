"""Camera frames of any format (image_t.format): the one decoder of the
Python tools, as libs/image_codec is the C++ readers'. "gray8" (or "", as
in logs older than the field) is width * height raw gray bytes; "png" a PNG
file of the frame, decoded by Pillow (matplotlib's own image library)."""
import io


class FrameError(ValueError):
    """A frame that cannot be decoded: its message says why."""


def gray_pixels(img):
    """The frame of a decoded image_t as width * height bytes of 8-bit gray,
    row-major; FrameError for an unknown format, a size that is not the
    message's or a damaged PNG."""
    fmt = getattr(img, "format", "") or "gray8"
    w, h = img.width, img.height
    if w <= 0 or h <= 0 or w > 16384 or h > 16384:
        raise FrameError(f"frame dimensions {w}x{h} are not usable")
    data = bytes(img.data)
    if fmt == "gray8":
        if len(data) != w * h:
            raise FrameError(f"a gray8 frame {w}x{h} carries {len(data)} bytes, not width * height = {w * h}")
        return data
    if fmt == "png":
        from PIL import Image  # only when a frame is compressed
        try:
            with Image.open(io.BytesIO(data), formats=["PNG"]) as p:
                if p.size != (w, h):
                    raise FrameError(f"the PNG is {p.size[0]}x{p.size[1]}, the frame says {w}x{h}")
                if p.mode != "L":
                    raise FrameError(f"the PNG is not 8-bit gray (mode {p.mode})")
                return p.tobytes()
        except FrameError:
            raise
        except Exception as e:  # Pillow's errors for damaged files vary (OSError, SyntaxError...)
            raise FrameError(f"a damaged PNG: {e}") from None
    raise FrameError(f"unknown frame format '{fmt}' (known: gray8, png)")
