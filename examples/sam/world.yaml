# The SAM apartment: the home of the seed paper's scenario (bring the migralgine from the kitchen
# table to the person in the living room). Format: docs/world.md. Coordinates are metres in the
# map frame of map.yaml (the flat's south-west corner is (0, 0)); angles are radians.
map: map.yaml
via_radius: 0.4       # a route passing this close to a third waypoint goes through it

robot:
  start: pt1
  heading: abm         # the seed's single angle object
  radius: 0.35
  speed: 0.2           # m/s, the seed's speed
  arm_speed: 0.05
  arm:                 # the gripper's named poses, in the robot's frame, and its reach
    reach: 0.8         # metres from the base's centre on the floor plane (the MANUS: about 0.8 m)
    poses:
      - {name: rest,      position: ptr3, rotation: rotr3, xyz: [0.10, 0.00, 0.40], rpy: [0, 1.571, 0]}
      - {name: transport, position: ptrt, rotation: rotrt, xyz: [0.25, 0.00, 0.60], rpy: [0, 0.785, 0]}
      - {name: drop,      position: ptrd, rotation: rotrd, xyz: [0.55, 0.00, 0.45], rpy: [0, 1.571, 0]}
      - {name: hand_over, position: ptrh, rotation: rotrh, xyz: [0.60, 0.10, 0.95], rpy: [0, 0, 0]}
    roles:
      start: rest               # where the arm is when the robot starts
      person_takes: hand_over   # released here in front of the person, the item is hers

person:
  name: Mrs Martin
  waypoint: pt5        # in front of her armchair

rooms:
  - {name: kitchen,     area: [[0, 4.5], [5, 4.5], [5, 8], [0, 8]]}
  - {name: bathroom,    area: [[5, 4.5], [7.5, 4.5], [7.5, 8], [5, 8]]}
  - {name: bedroom,     area: [[7.5, 4.5], [12, 4.5], [12, 8], [7.5, 8]]}
  - {name: corridor,    area: [[0, 3.5], [12, 3.5], [12, 4.5], [0, 4.5]]}
  - {name: hall,        area: [[0, 0], [5, 0], [5, 3.5], [0, 3.5]]}
  - {name: living-room, area: [[5, 0], [12, 0], [12, 3.5], [5, 3.5]]}

doors:                 # a polygon over each doorway; a closed door blocks it
  - {name: kitchen-door,     rooms: [kitchen, corridor],  open: true, area: [[3.0, 4.45], [4.0, 4.45], [4.0, 4.65], [3.0, 4.65]]}
  - {name: bathroom-door,    rooms: [bathroom, corridor], open: true, area: [[6.0, 4.45], [7.0, 4.45], [7.0, 4.65], [6.0, 4.65]]}
  - {name: bedroom-door,     rooms: [bedroom, corridor],  open: true, area: [[8.5, 4.45], [9.5, 4.45], [9.5, 4.65], [8.5, 4.65]]}
  - {name: hall-door,        rooms: [hall, corridor],     open: true, area: [[1.5, 3.35], [2.5, 3.35], [2.5, 3.55], [1.5, 3.55]]}
  - {name: living-door,      rooms: [living-room, corridor], open: true, area: [[8.5, 3.35], [9.5, 3.35], [9.5, 3.55], [8.5, 3.55]]}
  - {name: hall-living-door, rooms: [hall, living-room],  open: true, area: [[4.95, 1.0], [5.15, 1.0], [5.15, 2.0], [4.95, 2.0]]}

forbidden:             # the base never drives its centre into these
  - {name: rug,      area: [[6.6, 0.9], [8.4, 0.9], [8.4, 2.2], [6.6, 2.2]]}
  - {name: doorstep, area: [[0.1, 0.1], [1.0, 0.1], [1.0, 0.9], [0.1, 0.9]]}

waypoints:             # pose: [x, y, theta]; theta is where the base faces on arrival
  - {name: pt1, pose: [1.0, 5.3, 0.0]}       # the robot's dock, in the kitchen
  - {name: pt2, pose: [2.4, 5.6, 1.571]}     # in front of the kitchen table
  - {name: pt3, pose: [3.5, 4.0, 0.0]}       # corridor, at the kitchen door
  - {name: pt4, pose: [9.0, 4.0, -1.571]}    # corridor, at the living-room and bedroom doors
  - {name: pt5, pose: [10.2, 1.8, -0.6]}     # in front of the person's armchair
  - {name: pt6, pose: [9.1, 6.9, 1.571]}     # in front of the bedroom shelf
  - {name: pt7, pose: [4.2, 6.7, 1.571]}     # in front of the kitchen counter
  - {name: pt8, pose: [6.5, 5.6, 1.571]}     # in the bathroom
  - {name: pt9, pose: [2.5, 2.0, 0.0]}       # in the entrance hall

scenes:                # where things lie; the base works at a scene from its waypoint
  - name: table
    waypoint: pt2
    approach: {position: ptr1, rotation: rotr1, xyz: [0.45, 0.00, 0.55], rpy: [0, 1.2, 0]}
  - name: counter
    waypoint: pt7
    approach: {position: ptr5, rotation: rotr5, xyz: [0.45, 0.00, 0.75], rpy: [0, 1.2, 0]}
  - name: shelf
    waypoint: pt6
    approach: {position: ptr4, rotation: rotr4, xyz: [0.40, 0.00, 0.90], rpy: [0, 0.9, 0]}

items:
  - name: migralgine
    label: migraine tablets
    icon: "💊"
    scene: table
    approach: {position: ptr2, rotation: rotr2, xyz: [0.60, 0.05, 0.50], rpy: [0, 1.571, 0]}
  - name: glass
    label: glass of water
    icon: "🥛"
    scene: counter
    approach: {position: ptr6, rotation: rotr6, xyz: [0.55, -0.05, 0.70], rpy: [0, 1.571, 0]}
  - name: book
    label: book
    icon: "📖"
    scene: shelf
    approach: {position: ptr7, rotation: rotr7, xyz: [0.50, 0.00, 0.85], rpy: [0, 1.571, 0]}
    at: [0.95, 0.00, 0.85]   # deep on the shelf: out of the arm's reach from pt6, the base moves closer
