# How the Okafor bungalow becomes facts of the caddy domain: SPARQL queries over the home graph, in
# the vocabulary of docs/home-graph.md (prefixes home:, rdf:, rdfs:, xsd: are declared; format as
# examples/sam/binding.yaml). Each query of `objects` gives the objects of a type; each of
# `predicates` the true facts of a predicate, its variables being the predicate's arguments in
# order (ASK for a predicate without arguments); each of `functions` a function's arguments, then
# its value. Read by the home graph's binding (branch home-graph), not yet by `midas run`.
#
# The vocabulary has no appliances yet: the kettle, where it stands and its state are written as
# rows here (BIND) until it has (home:Appliance, home:standsOn, home:isOn). Rasqal reads no
# EXISTS: an absence is OPTIONAL with !BOUND.

objects:
  waypoint: SELECT ?x WHERE { ?x a home:Waypoint }
  door: SELECT ?x WHERE { ?x a home:Door }
  item: SELECT ?x WHERE { ?x a home:Item }
  place: SELECT ?x WHERE { ?x a home:Scene }
  appliance: SELECT ?x WHERE { BIND (home:kettle AS ?x) }

predicates:
  robot-at: SELECT ?w WHERE { home:robot home:atWaypoint ?w }
  # Nothing presented yet: a new plan starts with the robot free.
  robot-free: ASK { home:robot a home:Robot }
  route: |
    SELECT ?from ?to WHERE {
      ?r a home:Route ; home:from ?from ; home:to ?to .
      OPTIONAL { ?r home:throughDoor ?d }
      FILTER (!BOUND(?d))
    }
  route-through: SELECT ?from ?to ?d WHERE { ?r a home:Route ; home:from ?from ; home:to ?to ; home:throughDoor ?d }
  door-open: SELECT ?d WHERE { ?d a home:Door ; home:isOpen true }
  door-closed: SELECT ?d WHERE { ?d a home:Door ; home:isOpen false }
  # openable: the robot can have it opened (for caddy, the home's motor opens it).
  motorised: SELECT ?d WHERE { ?d a home:Door ; home:openable true }
  tray-empty: ASK { home:robot a home:Robot OPTIONAL { home:robot home:holds ?o } FILTER (!BOUND(?o)) }
  on-tray: SELECT ?o WHERE { home:robot home:holds ?o }
  lies-on: SELECT ?o ?s WHERE { ?o a home:Item ; home:inScene ?s }
  place-at: SELECT ?s ?w WHERE { ?s a home:Scene ; home:atWaypoint ?w }
  person-at: SELECT ?w WHERE { home:person home:servedAt ?w }
  person-has: SELECT ?o WHERE { home:person home:holds ?o }
  appliance-at: SELECT ?k ?s WHERE { BIND (home:kettle AS ?k) BIND (home:worktop AS ?s) }
  switched-off: SELECT ?k WHERE { BIND (home:kettle AS ?k) }

functions:
  drive-time: SELECT ?from ?to ?t WHERE { ?r a home:Route ; home:from ?from ; home:to ?to ; home:driveTime ?t }
  door-opening-time: SELECT ?d ?t WHERE { ?d a home:Door ; home:openingTime ?t }
