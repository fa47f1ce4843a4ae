#!/usr/bin/env python3
"""Draws the SAM apartment's occupancy map (map.pgm, ROS map_server convention) from the
rectangles below. Edit them and run `python3 examples/sam/tools/make_map.py` to redraw.

The flat is 12 m x 8 m inside its outer walls, drawn at 5 cm per cell with half a metre of
unknown space around it; map.yaml puts the map's lower-left corner at (-0.5, -0.5), so the
flat's own corner is (0, 0) in the map frame. All coordinates are metres in that frame.

    y=8 +-----------------+-----------+--------------+
        |  kitchen        | bathroom  |  bedroom     |
        |  table counter  |           |  shelf  bed  |
  y=4.5 +----[kitchen]----+--[bath]---+--[bedroom]---+
        |                 corridor                   |
  y=3.5 +--[hall]---------+-----------[living]-------+
        |  entrance hall  [hall-living]  living room  |
        |  doorstep       |  rug/coffee table  person |
    y=0 +-----------------+------------------------------+
        x=0               x=5                          x=12
Doors (the bracketed openings) are drawn open: world.yaml has a polygon over each opening,
which the route planner blocks when that door is closed.
"""
import os

RESOLUTION = 0.05
MARGIN = 0.5
WIDTH_M, HEIGHT_M = 12.0, 8.0
FREE, OCCUPIED, UNKNOWN = 254, 0, 205
T = 0.1  # wall thickness

# Walls as rectangles (x0, y0, x1, y1).
WALLS = [
    (0.0, 0.0, WIDTH_M, T),                 # south outer wall
    (0.0, HEIGHT_M - T, WIDTH_M, HEIGHT_M),  # north outer wall
    (0.0, 0.0, T, HEIGHT_M),                # west outer wall
    (WIDTH_M - T, 0.0, WIDTH_M, HEIGHT_M),   # east outer wall
    (0.0, 4.5, WIDTH_M, 4.5 + T),           # between the corridor and the rooms to the north
    (0.0, 3.5 - T, WIDTH_M, 3.5),           # between the corridor and the rooms to the south
    (5.0, 4.5, 5.0 + T, HEIGHT_M),          # kitchen | bathroom
    (7.5, 4.5, 7.5 + T, HEIGHT_M),          # bathroom | bedroom
    (5.0, 0.0, 5.0 + T, 3.5),               # entrance hall | living room
]

# Openings cut through the walls (doorways), 1 m wide; world.yaml names a door over each.
OPENINGS = [
    (3.0, 4.4, 4.0, 4.7),   # kitchen-door
    (6.0, 4.4, 7.0, 4.7),   # bathroom-door
    (8.5, 4.4, 9.5, 4.7),   # bedroom-door
    (1.5, 3.3, 2.5, 3.6),   # hall-door (entrance hall <-> corridor)
    (8.5, 3.3, 9.5, 3.6),   # living-door (corridor <-> living room)
    (4.9, 1.0, 5.2, 2.0),   # hall-living-door (entrance hall <-> living room)
]

# Furniture the base must drive around.
OBSTACLES = [
    (1.6, 6.3, 3.2, 7.1),     # kitchen table (migralgine lies on it; pt2 faces it from the south)
    (3.4, 7.4, 5.0, 8.0),     # kitchen counter along the north wall
    (5.1, 6.6, 6.2, 7.9),     # bath tub
    (10.0, 5.0, 11.9, 7.0),   # bed
    (8.3, 7.55, 9.9, 7.9),    # shelf on the bedroom's north wall
    (7.0, 1.3, 8.0, 1.8),     # coffee table (on the rug)
    (10.9, 0.1, 11.9, 1.2),   # armchair where the person sits
    (5.6, 0.1, 6.8, 0.6),     # sideboard in the living room
    (0.1, 2.6, 0.6, 3.4),     # coat rack in the entrance hall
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

    def paint(rect, value):
        for r, c in cells(rect):
            grid[r][c] = value

    paint((0.0, 0.0, WIDTH_M, HEIGHT_M), FREE)
    for w in WALLS:
        paint(w, OCCUPIED)
    for o in OPENINGS:
        paint(o, FREE)
    for o in OBSTACLES:
        paint(o, OCCUPIED)

    header = "P5\n# SAM apartment, drawn by examples/sam/tools/make_map.py\n%d %d\n255\n" % (cols, rows)
    data = bytes(v for row in grid for v in row)
    tmp = out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode("ascii") + data)
    os.replace(tmp, out)
    print("wrote %s (%d x %d cells at %.2f m)" % (os.path.normpath(out), cols, rows, RESOLUTION))


if __name__ == "__main__":
    main()
