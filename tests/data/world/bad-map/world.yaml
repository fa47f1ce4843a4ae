# Its map's image is cut short.
map: map.yaml
robot:
  start: p1
  arm:
    rest: {position: pr, rotation: rr}
    transport: {position: pt, rotation: rt}
    drop: {position: pd, rotation: rd}
    hand_over: {position: ph, rotation: rh}
person: {waypoint: p1}
waypoints:
  - {name: p1, pose: [0.2, 0.2, 0]}
