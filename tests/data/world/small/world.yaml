# A corridor a - b - c with a store room d behind a closed door: small enough to check by hand.
map: map.yaml
robot:
  start: a
  heading: abm
  radius: 0.2          # less than half a cell: no inflation
  arm:
    poses:
      - {name: rest, position: ptr3, rotation: rotr3}
      - {name: transport, position: ptrt, rotation: rotrt}
      - {name: drop, position: ptrd, rotation: rotrd}
      - {name: hand_over, position: ptrh, rotation: rotrh}
    roles: {start: rest, person_takes: hand_over}
person: {name: Bob, waypoint: c}
rooms:
  - {name: corridor, area: [[0, 1], [10, 1], [10, 2], [0, 2]]}
  - {name: store, area: [[0, 3], [10, 3], [10, 4], [0, 4]]}
doors:
  - {name: store-door, open: false, rooms: [corridor, store], area: [[2, 2], [3, 2], [3, 3], [2, 3]]}
waypoints:
  - {name: a, pose: [0.5, 1.5, 0]}
  - {name: b, pose: [4.5, 1.5, 1.571]}
  - {name: c, pose: [9.5, 1.5, 0]}
  - {name: d, pose: [2.5, 3.5, 0]}
scenes:
  - {name: table, waypoint: b, approach: {position: ptr1, rotation: rotr1}}
items:
  - {name: migralgine, scene: table, approach: {position: ptr2, rotation: rotr2}}
  - {name: cup, waypoint: d, approach: {position: ptr4, rotation: rotr4}}
