"""Reading frames for the figures: EXR (scene-linear, as fetch-data.sh writes them) turned
display-referred with the sRGB transfer curve (IEC 61966-2-1), or PNG as it is."""
import numpy as np
import OpenImageIO as oiio


def srgb_from_linear(linear):
    """The sRGB encoding of linear values, clipped to [0, 1] (a display shows no more)."""
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def read_pixels(path):
    """All channels of the first subimage as float32 (H, W, C); a clear error naming the file."""
    image = oiio.ImageInput.open(path)
    if image is None:
        raise SystemExit(f"figures: error: {path}: {oiio.geterror()}")
    pixels = image.read_image(format=oiio.FLOAT)
    image.close()
    if pixels is None:
        raise SystemExit(f"figures: error: {path}: cannot read pixels")
    return np.asarray(pixels, dtype=np.float32)


def read_display_rgb(path):
    """R, G, B for display: EXR through the sRGB curve, 8-bit images as stored."""
    pixels = read_pixels(path)[:, :, :3]
    return srgb_from_linear(pixels) if path.lower().endswith(".exr") else np.clip(pixels, 0, 1)


def frame_path(pattern, frame):
    """shot.####.exr or shot.%04d.exr with frame filled in."""
    if "%" in pattern:
        return pattern % frame
    hashes = pattern.count("#")
    return pattern.replace("#" * hashes, f"{frame:0{hashes}d}")


def save_figure(fig, path):
    """The figure as an RGB PNG (no alpha channel; zlib at its best): they are committed."""
    import io

    from PIL import Image

    buffer = io.BytesIO()
    fig.savefig(buffer, dpi=100, format="png")
    buffer.seek(0)
    Image.open(buffer).convert("RGB").save(path, optimize=True)
