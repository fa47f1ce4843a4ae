# Its map's image is cut short.
map: map.yaml
robot:
  start: p1
  arm:
    poses:
      - {name: rest, position: pr, rotation: rr}
      - {name: transport, position: pt, rotation: rt}
      - {name: drop, position: pd, rotation: rd}
      - {name: hand_over, position: ph, rotation: rh}
    roles: {start: rest, person_takes: hand_over}
person: {waypoint: p1}
waypoints:
  - {name: p1, pose: [0.2, 0.2, 0]}
