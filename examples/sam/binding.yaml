# How SAM's home becomes facts of the sam domain: SPARQL queries over the home graph, in the
# vocabulary of docs/home-graph.md (prefixes home:, rdf:, rdfs:, xsd: are declared). Each query of
# `objects` gives the objects of a type; each of `predicates` the true facts of a predicate, its
# variables being the predicate's arguments in order (ASK for a predicate without arguments); each
# of `functions` a function's arguments, then its value. `midas world query examples/sam '...'`
# runs one by hand.

objects:
  point2D: SELECT ?x WHERE { ?x a home:Waypoint }
  point3D: SELECT ?x WHERE { ?x a home:ArmPosition }
  rotation3D: SELECT ?x WHERE { ?x a home:ArmRotation }
  angle: SELECT ?x WHERE { ?x a home:Heading }
  scene: SELECT ?x WHERE { ?x a home:Scene }
  item: SELECT ?x WHERE { ?x a home:Item }
  door: SELECT ?x WHERE { ?x a home:Door }

predicates:
  mobile-base: SELECT ?pt ?a WHERE { home:robot home:atWaypoint ?pt ; home:heading ?a }
  # A route through no door is a plain path; through one, the move needs that door open.
  path: |
    SELECT ?from ?to WHERE {
      ?r a home:Route ; home:from ?from ; home:to ?to .
      OPTIONAL { ?r home:throughDoor ?d }
      FILTER (!BOUND(?d))
    }
  path-through: SELECT ?from ?to ?d WHERE { ?r a home:Route ; home:from ?from ; home:to ?to ; home:throughDoor ?d }
  door-open: SELECT ?d WHERE { ?d a home:Door ; home:isOpen true }
  door-closed: SELECT ?d WHERE { ?d a home:Door ; home:isOpen false }
  door-handle: SELECT ?d ?pt WHERE { ?d a home:Door ; home:handleReachableFrom ?pt }
  arm-pose: SELECT ?pt ?r WHERE { home:robot home:armPosition ?pt ; home:armRotation ?r }
  arm-transport: SELECT ?pt ?r WHERE { home:pose.transport home:posePosition ?pt ; home:poseRotation ?r }
  arm-drop: SELECT ?pt ?r WHERE { home:pose.drop home:posePosition ?pt ; home:poseRotation ?r }
  arm-hand-over: SELECT ?pt ?r WHERE { home:pose.hand_over home:posePosition ?pt ; home:poseRotation ?r }
  approach-x-y-z: SELECT ?x ?pt WHERE { ?x home:approachPosition ?pt }
  approach-rx-ry-rz: SELECT ?x ?r WHERE { ?x home:approachRotation ?r }
  clamp-open: ASK { home:robot home:gripperOpen true }
  not-clamp-open: ASK { home:robot home:gripperOpen false }
  clamp-holds: SELECT ?o WHERE { home:robot home:holds ?o }
  clamp-empty: ASK { home:robot a home:Robot . OPTIONAL { home:robot home:holds ?o } FILTER (!BOUND(?o)) }
  position: SELECT ?o ?pt WHERE { ?o a home:Item ; home:atWaypoint ?pt }
  scene-at: SELECT ?s ?pt WHERE { ?s a home:Scene ; home:atWaypoint ?pt }
  in-scene: SELECT ?o ?s WHERE { ?o a home:Item ; home:inScene ?s }
  person-at: SELECT ?pt WHERE { home:person home:servedAt ?pt }
  person-holds: SELECT ?o WHERE { home:person home:holds ?o }
  # The person's choice is scripted in simulation: every item in a scene is selectable there.
  usr-selected-zone: SELECT ?s ?o WHERE { ?o a home:Item ; home:inScene ?s }

functions:
  drive-time: SELECT ?from ?to ?t WHERE { ?r a home:Route ; home:from ?from ; home:to ?to ; home:driveTime ?t }
  door-opening-time: SELECT ?d ?t WHERE { ?d a home:Door ; home:openingTime ?t }
