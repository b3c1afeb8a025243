#!/usr/bin/env python3
"""Writes examples/maps/office.pgm + office.yaml: a 12 m x 8 m office at 0.05 m/cell (map_server format).

A main room (x 0..8 m) and a side room (x 8..12 m) joined by a 1 m doorway, outer walls 0.10 m thick,
and a few furniture blocks. Pixels follow ROS map_saver: 254 free, 0 occupied. Origin (lower-left pixel)
at (0, 0). Run from the repository root: python3 scripts/make_office_map.py
"""
import os

RES = 0.05
WIDTH_M, HEIGHT_M = 12.0, 8.0
W, H = round(WIDTH_M / RES), round(HEIGHT_M / RES)

# Axis-aligned occupied boxes in world metres: (x0, y0, x1, y1), half-open on cells.
WALL = 0.10
BOXES = [
    (0.0, 0.0, WIDTH_M, WALL),                 # south wall
    (0.0, HEIGHT_M - WALL, WIDTH_M, HEIGHT_M), # north wall
    (0.0, 0.0, WALL, HEIGHT_M),                # west wall
    (WIDTH_M - WALL, 0.0, WIDTH_M, HEIGHT_M),  # east wall
    (8.0, 0.0, 8.0 + WALL, 3.5),               # partition, south of the doorway
    (8.0, 4.5, 8.0 + WALL, HEIGHT_M),          # partition, north of the doorway (door y 3.5..4.5)
    (2.0, 5.0, 3.2, 5.8),                      # meeting table
    (4.5, 2.0, 5.7, 2.8),                      # desk
    (WALL, 1.0, 0.6, 2.5),                     # cabinet along the west wall
    (6.0, 6.0, 6.4, 6.4),                      # pillar
    (10.0, 6.8, 11.6, 7.9),                    # sofa in the side room
    (9.5, 1.0, 10.7, 1.6),                     # side-room desk
]


def main():
    grid = [[254] * W for _ in range(H)]  # grid[my][mx], my = 0 at the bottom
    for x0, y0, x1, y1 in BOXES:
        for my in range(round(y0 / RES), round(y1 / RES)):
            for mx in range(round(x0 / RES), round(x1 / RES)):
                grid[my][mx] = 0
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = os.path.join(here, "..", "examples", "maps")
    with open(os.path.join(out_dir, "office.pgm"), "wb") as f:
        f.write(b"P5\n# emonav example office, 0.05 m/pixel\n%d %d\n255\n" % (W, H))
        for my in reversed(range(H)):  # image rows run top to bottom
            f.write(bytes(grid[my]))
    with open(os.path.join(out_dir, "office.yaml"), "w") as f:
        f.write("image: office.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")


if __name__ == "__main__":
    main()
