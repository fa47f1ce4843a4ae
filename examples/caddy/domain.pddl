; The caddy domain: a mobile base with a tray and no arm, in a home whose kitchen door is
; motorised and whose kettle the robot can switch on. The person loads the tray and unloads it:
; the robot asks them to put an item on it and to take it; it can also bring an item to a place
; and present it there, on its tray, for the person to take when they come. Helping to cook:
; the kettle switched on, the cup brought to the worktop, the person told when the water is ready.
;  - drives cost their drive time in seconds (a static function of the problem); a drive through
;    a door needs that door open; the home opens its motorised doors on the robot's request,
;    from anywhere, in the door's opening time.
;  - the tray carries one item at a time (tray-empty).
;  - present ends the robot's work: it waits where it presented the item (robot-free is gone),
;    so that the item stays where the goal says.
;  - the robot watches an appliance it waits for from the appliance's place (it has to be there
;    to tell the person the water is ready, and the cup is there).
(define (domain caddy)
  (:requirements :strips :typing :action-costs)
  (:types waypoint door item place appliance - object)
  (:predicates
    (robot-at ?w - waypoint)
    (robot-free)                                  ; it has not presented an item yet
    (route ?from ?to - waypoint)                  ; the base can drive from ?from to ?to
    (route-through ?from ?to - waypoint ?d - door) ; ... and its route crosses door ?d
    (door-open ?d - door)
    (door-closed ?d - door)
    (motorised ?d - door)                         ; the home opens ?d on the robot's request
    (tray-empty)
    (on-tray ?i - item)
    (lies-on ?i - item ?p - place)
    (place-at ?p - place ?w - waypoint)           ; the robot serves place ?p from ?w
    (person-at ?w - waypoint)                     ; the person is within reach of the tray at ?w
    (person-has ?i - item)
    (presented ?i - item ?p - place)              ; ?i waits on the tray at ?p
    (appliance-at ?k - appliance ?p - place)
    (switched-off ?k - appliance)
    (switched-on ?k - appliance)
    (told-ready ?k - appliance))                  ; the person was told ?k is ready
  (:functions
    (drive-time ?from ?to - waypoint) - number
    (door-opening-time ?d - door) - number
    (total-cost) - number)

  (:action drive
    :parameters (?from ?to - waypoint)
    :precondition (and (robot-at ?from) (robot-free) (route ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))
                 (increase (total-cost) (drive-time ?from ?to))))

  (:action drive-through
    :parameters (?from ?to - waypoint ?d - door)
    :precondition (and (robot-at ?from) (robot-free) (route-through ?from ?to ?d) (door-open ?d))
    :effect (and (robot-at ?to) (not (robot-at ?from))
                 (increase (total-cost) (drive-time ?from ?to))))

  (:action open-door
    :parameters (?d - door)
    :precondition (and (door-closed ?d) (motorised ?d))
    :effect (and (door-open ?d) (not (door-closed ?d))
                 (increase (total-cost) (door-opening-time ?d))))

  (:action switch-on
    :parameters (?k - appliance)
    :precondition (and (switched-off ?k))
    :effect (and (switched-on ?k) (not (switched-off ?k)) (increase (total-cost) 1)))

  ; The person puts the item they hold on the tray.
  (:action ask-to-load
    :parameters (?i - item ?w - waypoint)
    :precondition (and (robot-at ?w) (person-at ?w) (person-has ?i) (tray-empty))
    :effect (and (on-tray ?i) (not (person-has ?i)) (not (tray-empty)) (increase (total-cost) 3)))

  ; The person takes the item from a place within their reach and puts it on the tray.
  (:action ask-to-load-from
    :parameters (?i - item ?p - place ?w - waypoint)
    :precondition (and (robot-at ?w) (person-at ?w) (place-at ?p ?w) (lies-on ?i ?p) (tray-empty))
    :effect (and (on-tray ?i) (not (lies-on ?i ?p)) (not (tray-empty)) (increase (total-cost) 3)))

  ; The person takes the item from the tray.
  (:action ask-to-take
    :parameters (?i - item ?w - waypoint)
    :precondition (and (robot-at ?w) (person-at ?w) (on-tray ?i))
    :effect (and (person-has ?i) (tray-empty) (not (on-tray ?i)) (increase (total-cost) 3)))

  (:action present
    :parameters (?i - item ?p - place ?w - waypoint)
    :precondition (and (robot-at ?w) (place-at ?p ?w) (on-tray ?i) (robot-free))
    :effect (and (presented ?i ?p) (not (robot-free)) (increase (total-cost) 1)))

  ; Waits beside the appliance until it is ready, then tells the person.
  (:action tell-when-ready
    :parameters (?k - appliance ?p - place ?w - waypoint)
    :precondition (and (switched-on ?k) (appliance-at ?k ?p) (place-at ?p ?w) (robot-at ?w))
    :effect (and (told-ready ?k) (increase (total-cost) 1))))
