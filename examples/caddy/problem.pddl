; Help Mr Okafor make tea, in the Okafor bungalow (world.yaml): the kettle on, his cup (on the
; side table beside his armchair) brought to the worktop, and he is told when the water is ready.
; Written by hand until the package's binding writes it from the home (binding.yaml): drive times
; in seconds are the route planner's lengths on map.pgm at 0.3 m/s, rounded; the kitchen door is
; closed and motorised.
(define (problem make-tea)
  (:domain caddy)
  (:objects
    dock chair hallway stove dining - waypoint
    kitchen-door - door
    cup plate - item
    side-table worktop dining-table - place
    kettle - appliance)
  (:init
    (robot-at dock) (robot-free) (tray-empty)
    (person-at chair)
    (place-at side-table chair) (place-at worktop stove) (place-at dining-table dining)
    (lies-on cup side-table) (lies-on plate side-table)
    (appliance-at kettle worktop) (switched-off kettle)
    (door-closed kitchen-door) (motorised kitchen-door) (= (door-opening-time kitchen-door) 8)
    (route dock chair) (= (drive-time dock chair) 18)
    (route chair dock) (= (drive-time chair dock) 18)
    (route dock hallway) (= (drive-time dock hallway) 5)
    (route hallway dock) (= (drive-time hallway dock) 5)
    (route chair hallway) (= (drive-time chair hallway) 18)
    (route hallway chair) (= (drive-time hallway chair) 18)
    (route chair dining) (= (drive-time chair dining) 33)
    (route dining chair) (= (drive-time dining chair) 33)
    (route dining stove) (= (drive-time dining stove) 20)
    (route stove dining) (= (drive-time stove dining) 20)
    (route-through hallway stove kitchen-door) (= (drive-time hallway stove) 15)
    (route-through stove hallway kitchen-door) (= (drive-time stove hallway) 15)
    (route-through dock stove kitchen-door) (= (drive-time dock stove) 21)
    (route-through stove dock kitchen-door) (= (drive-time stove dock) 21)
    (route-through chair stove kitchen-door) (= (drive-time chair stove) 34)
    (route-through stove chair kitchen-door) (= (drive-time stove chair) 34)
    (= (total-cost) 0))
  (:goal (and (told-ready kettle) (presented cup worktop)))
  (:metric minimize (total-cost)))
