# The Okafor bungalow's occupancy map, in the ROS map_server convention (drawn by tools/make_map.py).
image: map.pgm
resolution: 0.05
origin: [-0.5, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
