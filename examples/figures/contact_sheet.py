"""A contact sheet: rows of frame sequences (source, edits, overlays) at the same frames, each
tile labelled with its frame number and each row with what it shows. Frames are cropped to
the face and shown display-referred (sRGB).

  contact_sheet.py -o OUT.png --frames 2376,2400 --row "original=franck.####.exr" \
      [--row "alpha 0.4=edited.####.exr" ...] [--crop X,Y,W,H] [--title TEXT] [--width INCHES]
A row may name a frame other than the column's for a tile: "label=pattern@2392" shows frame
2392 of that pattern in every column (a key frame); "label=pattern=text 1;text 2;..." gives
that row's tiles their own labels (e.g. each frame's fit residual)."""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import numpy as np  # noqa: E402

from frames import frame_path, read_display_rgb, read_pixels, save_figure  # noqa: E402


def tile_pixels(path, crop):
    """Footage (EXR) cropped to the face; pictures with alpha (mesh renders) over white."""
    if path.lower().endswith(".exr"):
        pixels = read_display_rgb(path)
        if crop:
            x, y, w, h = crop
            pixels = pixels[y:y + h, x:x + w]
        return pixels
    pixels = read_pixels(path)
    if pixels.shape[2] < 4:
        return np.clip(pixels[:, :, :3], 0, 1)
    alpha = pixels[:, :, 3:4]
    return np.clip(pixels[:, :, :3] * alpha + (1 - alpha), 0, 1)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--out", required=True)
    p.add_argument("--frames", required=True, help="comma-separated frame numbers (the columns)")
    p.add_argument("--row", action="append", required=True, help="LABEL=PATTERN, top to bottom")
    p.add_argument("--crop", help="X,Y,W,H in pixels of the footage (EXR) frames (default: whole)")
    p.add_argument("--title", default="")
    p.add_argument("--width", type=float, default=9.0, help="figure width in inches (100 dpi)")
    p.add_argument("--tile-label", default="frame {frame}",
                   help="text under each tile; {frame} is the column's frame")
    return p.parse_args()


def main():
    a = parse_args()
    frames = [int(f) for f in a.frames.split(",")]
    rows = []
    for row in a.row:
        if "=" not in row:
            raise SystemExit(f"contact_sheet: error: --row '{row}' is not LABEL=PATTERN")
        label, pattern = row.split("=", 1)
        pattern, _, texts = pattern.partition("=")
        rows.append((label, pattern, texts.split(";") if texts else None))
    crop = [int(v) for v in a.crop.split(",")] if a.crop else None
    aspect = crop[3] / crop[2] if crop else None
    cols = len(frames)
    if aspect is None:
        first = read_display_rgb(frame_path(rows[0][1].split("@")[0], frames[0]))
        aspect = first.shape[0] / first.shape[1]
    # Placed by hand (inches): a column for the row labels, a strip under each tile for its
    # frame number, one for the title; matplotlib's tight layout let the labels overlap.
    left, gap, under, head = 0.3, 0.05, 0.22, (0.35 if a.title else 0.05)
    tile_w = (a.width - left - gap * cols) / cols
    tile_h = tile_w * aspect
    fig_h = head + len(rows) * (tile_h + under)
    fig = plt.figure(figsize=(a.width, fig_h), dpi=100)
    for r, (label, pattern, texts) in enumerate(rows):
        pattern, _, fixed = pattern.partition("@")
        bottom = fig_h - head - (r + 1) * (tile_h + under) + under
        for c, frame in enumerate(frames):
            shown = int(fixed) if fixed else frame
            pixels = tile_pixels(frame_path(pattern, shown), crop)
            ax = fig.add_axes([(left + c * (tile_w + gap)) / a.width, bottom / fig_h,
                               tile_w / a.width, tile_h / fig_h])
            ax.imshow(pixels, interpolation="lanczos", aspect="auto")
            ax.set_xticks([])
            ax.set_yticks([])
            text = texts[c] if texts and c < len(texts) else a.tile_label.format(frame=shown)
            ax.set_xlabel(text, fontsize=8, labelpad=2)
            if c == 0:
                ax.set_ylabel(label, fontsize=9)
    if a.title:
        fig.suptitle(a.title, fontsize=10, y=1 - 0.06 / fig_h)
    save_figure(fig, a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
