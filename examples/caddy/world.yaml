# The Okafor bungalow: the home of caddy's scenario (help Mr Okafor make tea: the kettle switched
# on, his cup brought from beside his armchair to the kitchen worktop, and he is told when the
# water is ready). Format: docs/world.md. Coordinates are metres in the map frame of map.yaml
# (the bungalow's south-west corner is (0, 0)); angles are radians. Drawn by tools/make_map.py.
map: map.yaml
via_radius: 0.4

robot:
  start: dock
  heading: fwd
  radius: 0.3
  speed: 0.3           # m/s
  # caddy has no arm, so its arm has no poses; `reach` is how near the base drives to an item
  # it fetches (metres from its centre).
  arm:
    reach: 0.5

person:
  name: Mr Okafor
  waypoint: chair      # beside his armchair and its side table

rooms:
  - {name: living-room, area: [[0, 0], [7, 0], [7, 4], [0, 4]]}
  - {name: hall,        area: [[7, 0], [12, 0], [12, 4], [7, 4]]}
  - {name: dining-room, area: [[0, 4], [5, 4], [5, 8], [0, 8]]}
  - {name: kitchen,     area: [[5, 4], [12, 4], [12, 8], [5, 8]]}

doors:                 # the one door: motorised, kept closed (it is a fire door)
  - {name: kitchen-door, rooms: [hall, kitchen], open: false, opening_time: 8,
     area: [[9.9, 3.85], [11.1, 3.85], [11.1, 4.15], [9.9, 4.15]]}

waypoints:             # pose: [x, y, theta]
  - {name: dock,    pose: [10.6, 1.5, 0.0]}     # the robot's charging dock, in the hall
  - {name: chair,   pose: [5.3, 1.3, -1.571]}   # beside Mr Okafor's armchair, facing the side table
  - {name: hallway, pose: [10.5, 3.0, 1.571]}   # in the hall, in front of the kitchen door
  - {name: stove,   pose: [8.5, 6.8, 1.571]}    # in the kitchen, in front of the worktop and the kettle
  - {name: dining,  pose: [2.5, 7.2, 0.0]}      # in the dining room, north of the table

scenes:                # where things stand; the robot serves a scene from its waypoint
  - name: side-table
    waypoint: chair
    approach: {position: side-table-p, rotation: side-table-r, xyz: [0.4, 0, 0.5], rpy: [0, 0, 0]}
  - name: worktop
    waypoint: stove
    approach: {position: worktop-p, rotation: worktop-r, xyz: [0.4, 0, 0.9], rpy: [0, 0, 0]}
  - name: dining-table
    waypoint: dining
    approach: {position: dining-table-p, rotation: dining-table-r, xyz: [0.4, 0, 0.75], rpy: [0, 0, 0]}

items:
  - name: cup
    label: tea cup
    icon: "☕"
    scene: side-table
    approach: {position: cup-p, rotation: cup-r, xyz: [0.4, 0, 0.5], rpy: [0, 0, 0]}
  - name: plate
    label: plate
    icon: "🍽"
    scene: side-table
    approach: {position: plate-p, rotation: plate-r, xyz: [0.4, 0, 0.5], rpy: [0, 0, 0]}
