#!/usr/bin/env python3
"""Draws docs/img/depth_camera.png: the overhead depth camera's parameters (docs/depth_camera.md).

Needs python3-matplotlib (apt-get install python3-matplotlib); only for re-drawing the picture, not for the build.
Usage: python3 scripts/depth_camera_figure.py [OUT.png]
The numbers are the demo's (scripts/demo.sh): 200 x 200 px, fx = fy = 200 px, cx = cy = 100 px, camera at
(0.5, 0.5, 1.0) m looking straight down (cam-rpy pi,0,0), table at z = 0, a 20 cm box, 2 cm voxels.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

OUT = sys.argv[1] if len(sys.argv) > 1 else "docs/img/depth_camera.png"
COLS = ROWS = 200
FX = FY = 200.0
CX = CY = 100.0
CAM = (0.5, 0.5, 1.0)
TABLE_Z = 0.0
VOXEL = 0.02
BOX_PX = (130, 40, 30, 30)  # u0, v0, width, height in pixels
BOX_MM = 800
MAX_RANGE = 1.15  # illustrative; the default is 5 m


def world_x(u, d):
    return CAM[0] + (u + 0.5 - CX) * d / FX


def world_y(v, d):
    return CAM[1] - (v + 0.5 - CY) * d / FY


fig, (side, image) = plt.subplots(1, 2, figsize=(13, 6.2), gridspec_kw={"width_ratios": [1.25, 1]})

# Side view: the plane y = 0.68 m through the box, x to the right, z up.
d_box = BOX_MM / 1000.0
box_x0 = world_x(BOX_PX[0] - 0.5, d_box)
box_x1 = world_x(BOX_PX[0] + BOX_PX[2] - 0.5, d_box)
box_top = CAM[2] - d_box
side.axhspan(TABLE_Z - 0.08, TABLE_Z, color="#c8a77a", zorder=0)
side.text(0.03, TABLE_Z - 0.05, "table (part of the robot model, z = table.z)", fontsize=9)
side.axhspan(TABLE_Z, TABLE_Z + VOXEL, color="#f2d27a", alpha=0.8, zorder=1)
side.annotate("readings at most one voxel above\nthe table (or below it) are the\ntable: no obstacle",
              xy=(0.12, TABLE_Z + VOXEL / 2), xytext=(0.03, 0.22), fontsize=9,
              arrowprops=dict(arrowstyle="->", color="0.3"))
# The frustum: columns 0 and COLS reach x = 0 and x = 1 m at the table.
for u in (-0.5, COLS - 0.5):
    side.plot([CAM[0], world_x(u, CAM[2] - TABLE_Z)], [CAM[2], TABLE_Z], color="0.55", lw=1, ls="--")
side.add_patch(patches.Rectangle((box_x0, TABLE_Z), box_x1 - box_x0, box_top - TABLE_Z, fc="#8aa9d6", ec="k"))
# The filled voxel column under each reading above the table.
z = TABLE_Z
while z < box_top - 1e-9:
    x = VOXEL * int(box_x0 / VOXEL)
    while x < box_x1 - 1e-9:
        side.add_patch(patches.Rectangle((x, z), VOXEL, VOXEL, fill=False, ec="#2b4c7e", lw=0.5))
        x += VOXEL
    z += VOXEL
side.annotate("a reading above the table\nfills its voxel column down\nto the table (2 cm voxels:\ndepth-resolution)",
              xy=(box_x1, 0.1), xytext=(1.0, 0.05), fontsize=9, arrowprops=dict(arrowstyle="->", color="0.3"))
# One ray: pixel u = 145 hits the box top; its reading d is the depth along the optical axis, in millimetres.
u_ray = 145
side.plot([CAM[0], world_x(u_ray, d_box)], [CAM[2], box_top], color="#c03030", lw=1.8)
side.annotate("", xy=(0.97, box_top), xytext=(0.97, CAM[2]), arrowprops=dict(arrowstyle="<->", color="#c03030"))
side.text(0.975, (CAM[2] + box_top) / 2, "reading d = 800 mm\n(depth along the\noptical axis)", color="#c03030",
          fontsize=9, va="center")
side.annotate("", xy=(0.93, TABLE_Z), xytext=(0.93, CAM[2]), arrowprops=dict(arrowstyle="<->", color="0.2"))
side.text(0.895, 0.74, "1000 mm", rotation=90, fontsize=9, color="0.2")
side.axhline(CAM[2] - MAX_RANGE, color="#7a3fa0", ls=":", lw=1.5)
side.text(0.03, CAM[2] - MAX_RANGE - 0.05, "z = cam_z - max_range: farther readings are skipped (default 5 m)",
          color="#7a3fa0", fontsize=9)
# The camera and its frame: optical axis z_c straight down, image x_c along +x (cam-rpy = pi, 0, 0).
side.plot(*CAM[::2], marker="s", ms=12, color="k")
side.annotate("", xy=(CAM[0], CAM[2] - 0.16), xytext=(CAM[0], CAM[2]),
              arrowprops=dict(arrowstyle="-|>", color="g", lw=2))
side.text(CAM[0] + 0.01, CAM[2] - 0.15, "$z_c$ (optical axis)", color="g", fontsize=9)
side.annotate("", xy=(CAM[0] + 0.14, CAM[2]), xytext=(CAM[0], CAM[2]),
              arrowprops=dict(arrowstyle="-|>", color="g", lw=2))
side.text(CAM[0] + 0.16, CAM[2], "$x_c$ (columns u)", color="g", fontsize=9, va="center")
side.text(CAM[0] - 0.04, CAM[2] + 0.05, "camera at cam-pos\n(0.5, 0.5, 1.0) m", fontsize=9, ha="right")
side.text(0.0, CAM[2] - 0.55, "field of view at the table:\n2 x cx / fx x 1 m = 1 m", fontsize=9, color="0.4")
side.set_xlim(-0.02, 1.32)
side.set_ylim(CAM[2] - MAX_RANGE - 0.1, 1.12)
side.set_aspect("equal")
side.set_xlabel("world x (m)")
side.set_ylabel("world z (m)")
side.set_title("side view (plane y = 0.68 m)")
side.grid(alpha=0.25)

# The image: column u to the right, row v down; row 0 is the top of the picture and looks at +y.
image.add_patch(patches.Rectangle((0, 0), COLS, ROWS, fc="#e8e0d0", ec="k"))
image.add_patch(patches.Rectangle(BOX_PX[:2], BOX_PX[2], BOX_PX[3], fc="#8aa9d6", ec="k"))
image.text(BOX_PX[0] - 2, BOX_PX[1] - 4, "800 mm (box top)", fontsize=9)
image.text(8, 190, "every other pixel: 1000 mm (table); 0 = no reading, skipped", fontsize=9)
image.plot(CX, CY, "r+", ms=16, mew=2)
image.text(CX + 5, CY - 5, "principal point (cx, cy) = (100, 100) px", color="r", fontsize=9)
image.annotate("", xy=(60, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="g", lw=2))
image.text(20, -4, "u (column): world +x", color="g", fontsize=9)
image.annotate("", xy=(0, 60), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="g", lw=2))
image.text(3, 66, "v (row): world -y", color="g", fontsize=9)
image.text(8, 124, "cam-rpy = (pi, 0, 0), straight down:\npixel (v, u) with reading d metres ->\n"
           "x = cam_x + (u + 0.5 - cx) d / fx\n"
           "y = cam_y - (v + 0.5 - cy) d / fy\n"
           "z = cam_z - d", fontsize=9, family="monospace", va="top")
image.set_xlim(-10, COLS + 10)
image.set_ylim(ROWS + 10, -14)  # rows grow downwards
image.set_aspect("equal")
image.set_xlabel("column u (px); fx = 200 px")
image.set_ylabel("row v (px), row 0 = top of the picture = +y; fy = 200 px")
image.set_title("the 16-bit depth image (millimetres), 200 x 200 px")

fig.suptitle("Overhead depth camera: intrinsics fx, fy, cx, cy (px), pose cam-pos (m) and cam-rpy (rad), "
             "max-range (m), depth-resolution (m)", fontsize=11)
fig.tight_layout()
fig.savefig(OUT, dpi=110)
print("wrote", OUT)
