map: room.yaml
via_radius: 0.3
robot:
  start: p1
  radius: 0.1
  arm:
    poses:
      - {name: rest, position: pr, rotation: rr}
      - {name: transport, position: pt, rotation: rt, xyz: [0.2, 0, 0.5], rpy: [0, 0.7, 0]}
      - {name: drop, position: pd, rotation: rd}
      - {name: hand_over, position: ph, rotation: rh}
    roles: {start: rest, person_takes: hand_over}
person: {name: Ann, waypoint: p3}
rooms:
  - {name: den, area: [[0, 0], [3, 0], [3, 2], [0, 2]]}
doors:
  - {name: den-door, open: false, rooms: [den], area: [[2, 0.2], [2.2, 0.2], [2.2, 1.8], [2, 1.8]]}
forbidden:
  - {name: rug, area: [[0.5, 1.4], [1, 1.4], [1, 1.8]]}
waypoints:
  - {name: p1, pose: [0.4, 0.5, 0]}
  - {name: p2, pose: [1.5, 0.5, 1.57]}
  - {name: p3, pose: [2.6, 1.0, 3.14], room: den}
scenes:
  - {name: desk, waypoint: p2, approach: {position: pa, rotation: ra}}
items:
  - {name: pen, label: blue pen, icon: "🖊", scene: desk, approach: {position: pb, rotation: rb}}
  - {name: cup, waypoint: p1, approach: {position: pc, rotation: rc}}
