# The small corridor with the arm's reach, an item lying out of reach, and faults.
map: map.yaml
robot:
  start: a
  radius: 0.2
  arm:
    reach: 0.7
    poses:
      - {name: rest, position: ptr3, rotation: rotr3, xyz: [0.1, 0, 0.4]}
      - {name: transport, position: ptrt, rotation: rotrt}
      - {name: drop, position: ptrd, rotation: rotrd, xyz: [0.5, 0, 0.3]}
      - {name: hand_over, position: ptrh, rotation: rotrh}
    roles: {start: rest, person_takes: hand_over}
person: {waypoint: c}
waypoints:
  - {name: a, pose: [0.5, 1.5, 0]}
  - {name: b, pose: [1.5, 1.5, 1.571]}
  - {name: c, pose: [2.5, 1.5, 0]}
scenes:
  - {name: table, waypoint: b, approach: {position: ptr1, rotation: rotr1, xyz: [0.4, 0, 0.6]}}
items:
  - {name: book, scene: table, approach: {position: ptr2, rotation: rotr2, xyz: [0.5, 0, 0.6]}, at: [1.1, 0, 0.6]}
faults:
  - door-closed=hall@3
  - arm-fails
  - object-missing=book@1.5
