"""The paper's Fig. 6 layout for one frame of an edit made by the expression flow alone:
left margin the original 3D shape above the modified one; top the original frame and the
warped (edited) frame; bottom the flow's X and Y components inside the face matte.

  flow_figure.py -o OUT.png --frame N --original F.exr --edited E.exr --flow FLOW.exr \
      --shape-original S.png --shape-edited S2.png [--crop X,Y,W,H] [--title TEXT]

The flow is mien flow's backward map (docs/formats.md): output pixel p samples the source at
p + (X, Y); shown in pixels on a diverging scale, zero white, outside the matte grey."""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from frames import read_display_rgb, read_pixels, save_figure  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for name in ("out", "original", "edited", "flow", "shape-original", "shape-edited"):
        p.add_argument(*([f"--{name}"] + (["-o"] if name == "out" else [])), required=True)
    p.add_argument("--frame", type=int, required=True)
    p.add_argument("--crop")
    p.add_argument("--title", default="")
    return p.parse_args()


def cropped(pixels, crop):
    if not crop:
        return pixels
    x, y, w, h = crop
    return pixels[y:y + h, x:x + w]


def shape_on_white(path):
    """mien model render's RGBA (alpha = coverage) over white."""
    rgba = read_pixels(path)
    alpha = rgba[:, :, 3:4] if rgba.shape[2] > 3 else np.ones_like(rgba[:, :, :1])
    return rgba[:, :, :3] * alpha + (1 - alpha)


def main():
    a = parse_args()
    crop = [int(v) for v in a.crop.split(",")] if a.crop else None
    flow = cropped(read_pixels(a.flow), crop)
    matte = flow[:, :, 3] > 0.5
    limit = max(0.5, float(np.abs(flow[:, :, :2][matte]).max()) if matte.any() else 1.0)

    fig = plt.figure(figsize=(9.0, 5.6), dpi=100)
    grid = fig.add_gridspec(2, 3, width_ratios=[0.62, 1, 1])
    for r, (path, label) in enumerate(((a.shape_original, "original shape"),
                                       (a.shape_edited, "modified shape (Eq. 25)"))):
        ax = fig.add_subplot(grid[r, 0])
        ax.imshow(shape_on_white(path))
        ax.set_title(label, fontsize=9)
        ax.axis("off")
    for c, (path, label) in enumerate(((a.original, "original"), (a.edited, "warped by the flow"))):
        ax = fig.add_subplot(grid[0, c + 1])
        ax.imshow(cropped(read_display_rgb(path), crop), interpolation="lanczos")
        ax.set_title(f"{label}, frame {a.frame}", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad((0.8, 0.8, 0.8))
    for c, axis in enumerate("XY"):
        ax = fig.add_subplot(grid[1, c + 1])
        component = np.ma.masked_where(~matte, flow[:, :, c])
        shown = ax.imshow(component, cmap=cmap, vmin=-limit, vmax=limit, interpolation="nearest")
        ax.set_title(f"flow {axis} (px), frame {a.frame}", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
        bar = fig.colorbar(shown, ax=ax, fraction=0.046, pad=0.02)
        bar.set_label(f"{axis} displacement, px", fontsize=8)
        bar.ax.tick_params(labelsize=7)
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout(pad=0.4)
    save_figure(fig, a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
