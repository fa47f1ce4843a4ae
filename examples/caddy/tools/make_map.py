#!/usr/bin/env python3
"""Draws the Okafor bungalow's occupancy map (map.pgm, ROS map_server convention) from the
rectangles below. Edit them and run `python3 examples/caddy/tools/make_map.py` to redraw.

The bungalow is 12 m x 8 m inside its outer walls, drawn at 5 cm per cell with half a metre of
unknown space around it; map.yaml puts the map's lower-left corner at (-0.5, -0.5), so the
bungalow's own corner is (0, 0) in the map frame. All coordinates are metres in that frame.

    y=8 +--------------+-------------------------------+
        | dining room  (arch)  kitchen   worktop kettle |
        |   table      |                                |
    y=4 +-(gap)--------+---------------------[kitchen]--+
        | living room          | entrance hall          |
        |  coffee table  side-table armchair (open)  dock |
    y=0 +----------------------+------------------------+
        x=0            x=5     x=7                     x=12
The kitchen door (bracketed) is motorised: the home opens it on the robot's request; it is
drawn open, and world.yaml has a polygon over it that the route planner blocks when it is
closed. The other openings have no door. Without the kitchen door the kitchen is reached the
long way, through the dining room and its arch.
"""
import os

RESOLUTION = 0.05
MARGIN = 0.5
WIDTH_M, HEIGHT_M = 12.0, 8.0
FREE, OCCUPIED, UNKNOWN = 254, 0, 205
T = 0.1  # wall thickness

WALLS = [
    (0.0, 0.0, WIDTH_M, T),                  # south outer wall
    (0.0, HEIGHT_M - T, WIDTH_M, HEIGHT_M),  # north outer wall
    (0.0, 0.0, T, HEIGHT_M),                 # west outer wall
    (WIDTH_M - T, 0.0, WIDTH_M, HEIGHT_M),   # east outer wall
    (0.0, 4.0 - T / 2, WIDTH_M, 4.0 + T / 2),  # the living room and hall | the dining room and kitchen
    (7.0 - T / 2, 0.0, 7.0 + T / 2, 4.0),    # living room | entrance hall
    (5.0 - T / 2, 4.0, 5.0 + T / 2, HEIGHT_M),  # dining room | kitchen
]

OPENINGS = [
    (0.4, 3.8, 1.6, 4.2),    # living room <-> dining room (no door)
    (6.8, 1.0, 7.2, 2.2),    # living room <-> entrance hall (no door)
    (9.9, 3.8, 11.1, 4.2),   # kitchen-door: entrance hall <-> kitchen (motorised)
    (4.8, 6.4, 5.2, 7.6),    # the arch: dining room <-> kitchen (no door)
]

OBSTACLES = [
    (5.8, 0.1, 6.9, 1.0),    # armchair where Mr Okafor sits
    (5.0, 0.1, 5.6, 0.6),    # side table beside it (his cup stands on it)
    (1.5, 5.5, 3.5, 6.5),    # dining table
    (6.0, 7.4, 11.9, 7.9),   # worktop along the kitchen's north wall (the kettle on it)
    (11.3, 0.1, 11.9, 0.9),  # the robot's charging dock's wall plate
    (2.0, 0.5, 3.0, 1.2),    # coffee table
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "..", "map.pgm")
    cols = round((WIDTH_M + 2 * MARGIN) / RESOLUTION)
    rows = round((HEIGHT_M + 2 * MARGIN) / RESOLUTION)
    grid = [[UNKNOWN] * cols for _ in range(rows)]

    def cells(rect):
        """The cells whose centre lies inside rect; row 0 is the top of the image."""
        x0, y0, x1, y1 = rect
        for r in range(rows):
            y = (rows - r - 0.5) * RESOLUTION - MARGIN
            if not (y0 <= y <= y1):
                continue
            for c in range(cols):
                x = (c + 0.5) * RESOLUTION - MARGIN
                if x0 <= x <= x1:
                    yield r, c

    for cell in cells((0.0, 0.0, WIDTH_M, HEIGHT_M)):
        grid[cell[0]][cell[1]] = FREE
    for rect in WALLS + OBSTACLES:
        for r, c in cells(rect):
            grid[r][c] = OCCUPIED
    for rect in OPENINGS:
        for r, c in cells(rect):
            grid[r][c] = FREE
    with open(out, "wb") as f:
        f.write(b"P5\n# the Okafor bungalow, drawn by tools/make_map.py\n%d %d\n255\n" % (cols, rows))
        f.write(bytes(v for row in grid for v in row))
    print(f"wrote {out}: {cols} x {rows} cells at {RESOLUTION} m")


if __name__ == "__main__":
    main()
