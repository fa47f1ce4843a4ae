; The SAM domain: a mobile base with a 6-DOF MANUS arm, a gripper ("clamp") and an optical barrier.
; Reconstructed from Table 1 of the seed paper (OCR text). What was changed, and why:
;  - OCR damage mended: "7?a", "?0", "?o0", "“rot", "“?rot", "“?a" -> ?a, ?o, ?rot; "(-action" ->
;    "(:action"; "mobile- base", "evt- selected- object" -> mobile-base, evt-selected-object;
;    one stray closing parenthesis at the end of choose-object-in-scene removed.
;  - One name per fact: the seed writes the transport pose as both arm-transportation and
;    arm-transport (-> arm-transport), the clamp as open-clamp, clamp-open, not-open-clamp and
;    not-clamp-open (-> clamp-open and not-clamp-open, the names its text uses), and the arm pose
;    once in French as bras-pose (-> arm-pose).
;  - Graspable things are typed `item`, not `object`: `object` is PDDL's root type, so under the
;    seed's typing every point, angle and scene would also be a graspable object.
;  - Approach poses are given for scenes and items alike: (either scene item).
;  - close-clamp-on-object consumes the barrier and selection events and takes the item off its
;    waypoint and scene: without that a second grasp could skip the barrier check, and an item
;    would be in two places at once.
;  - :action-costs: driving costs the drive time of the path (a static function of the problem),
;    every other action costs 1. With unit drive times this is the seed's plan length.
;  - Scenes have a place: (scene-at ?s ?pt) is the waypoint the base stands at to work at the scene,
;    and the arm can face a scene only from there (the seed lets it face the table from anywhere).
;  - Added for the apartment's other scenarios: handing an item to the person (the arm's
;    hand-over pose in front of the person's mouth, at the person's waypoint) and putting an item
;    on a scene; (in-scene ?o ?s) says which scene an item lies in, and a grasp takes it off.
;  - Doors, for replanning when one is found closed: a drive whose route crosses a door is a
;    (path-through ?from ?to ?door) and needs the door open; the arm can push a door open from a
;    waypoint next to its handle (door-handle), which costs the door's opening time. So the
;    planner chooses between opening a door and driving round by the time each takes.
;  - Only an empty clamp opens (clamp-empty): the seed lets open-clamp run on a held item, and a
;    two-item plan then "grasped" the second item with the first still in the clamp.
; The seed's "strict STRIPS" encoding (not-clamp-open instead of a negated clamp-open) is kept.
(define (domain sam)
  (:requirements :strips :typing :action-costs)
  (:types point2D point3D rotation3D angle scene item door - object)
  (:predicates
    (mobile-base ?pt - point2D ?a - angle)          ; the base stands at ?pt, heading ?a
    (path ?from ?to - point2D)                      ; the base can drive from ?from to ?to
    (path-through ?from ?to - point2D ?d - door)    ; ... and its route crosses door ?d
    (door-open ?d - door)
    (door-closed ?d - door)
    (door-handle ?d - door ?pt - point2D)           ; from ?pt the arm reaches ?d's handle
    (arm-pose ?pt - point3D ?r - rotation3D)        ; the gripper's current pose
    (arm-transport ?pt - point3D ?r - rotation3D)   ; the pose for driving around
    (arm-drop ?pt - point3D ?r - rotation3D)        ; the pose for putting an item down
    (arm-hand-over ?pt - point3D ?r - rotation3D)   ; the pose in front of the person's mouth
    (approach-x-y-z ?x - (either scene item) ?pt - point3D)
    (approach-rx-ry-rz ?x - (either scene item) ?r - rotation3D)
    (clamp-open)
    (not-clamp-open)
    (clamp-holds ?o - item)
    (clamp-empty)                                   ; the clamp holds nothing
    (position ?o - item ?pt - point2D)
    (scene-at ?s - scene ?pt - point2D)             ; the base works at scene ?s from ?pt
    (in-scene ?o - item ?s - scene)                 ; ?o lies in scene ?s
    (person-at ?pt - point2D)                       ; the robot serves the person from ?pt
    (person-holds ?o - item)                        ; the person has taken ?o from the gripper
    (usr-selected-zone ?s - scene ?o - item)        ; the person points ?o out in scene ?s
    (evt-selected-object ?o - item)                 ; the camera has recognised the chosen item
    (evt-optical-barrier-crossed))                  ; an item is between the jaws
  (:functions
    (drive-time ?from ?to - point2D) - number
    (door-opening-time ?d - door) - number
    (total-cost) - number)

  (:action move-mobile-base
    :parameters (?pt1 - point2D ?pt2 - point2D ?pt - point3D ?r - rotation3D ?a - angle)
    :precondition (and (mobile-base ?pt1 ?a) (path ?pt1 ?pt2)
                       (arm-transport ?pt ?r) (arm-pose ?pt ?r) (not-clamp-open))
    :effect (and (mobile-base ?pt2 ?a) (not (mobile-base ?pt1 ?a))
                 (increase (total-cost) (drive-time ?pt1 ?pt2))))

  (:action move-through-door
    :parameters (?pt1 - point2D ?pt2 - point2D ?d - door ?pt - point3D ?r - rotation3D ?a - angle)
    :precondition (and (mobile-base ?pt1 ?a) (path-through ?pt1 ?pt2 ?d) (door-open ?d)
                       (arm-transport ?pt ?r) (arm-pose ?pt ?r) (not-clamp-open))
    :effect (and (mobile-base ?pt2 ?a) (not (mobile-base ?pt1 ?a))
                 (increase (total-cost) (drive-time ?pt1 ?pt2))))

  (:action open-door
    :parameters (?d - door ?p - point2D ?a - angle ?pt - point3D ?r - rotation3D)
    :precondition (and (door-closed ?d) (door-handle ?d ?p) (mobile-base ?p ?a)
                       (arm-transport ?pt ?r) (arm-pose ?pt ?r) (not-clamp-open))
    :effect (and (door-open ?d) (not (door-closed ?d))
                 (increase (total-cost) (door-opening-time ?d))))

  (:action arm-position-for-drop
    :parameters (?pt - point3D ?rot - rotation3D ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (arm-pose ?pt ?rot) (arm-drop ?pt2 ?rot2))
    :effect (and (not (arm-pose ?pt ?rot)) (arm-pose ?pt2 ?rot2) (increase (total-cost) 1)))

  (:action arm-position-in-front-of-scene
    :parameters (?s - scene ?pt2 - point3D ?rot2 - rotation3D ?pt - point3D ?rot - rotation3D
                 ?p - point2D ?a - angle)
    :precondition (and (approach-x-y-z ?s ?pt) (approach-rx-ry-rz ?s ?rot)
                       (arm-pose ?pt2 ?rot2) (not-clamp-open)
                       (scene-at ?s ?p) (mobile-base ?p ?a))
    :effect (and (arm-pose ?pt ?rot) (not (arm-pose ?pt2 ?rot2)) (increase (total-cost) 1)))

  (:action arm-position-in-front-of-object
    :parameters (?o - item ?pt2 - point3D ?rot2 - rotation3D ?pt - point3D ?rot - rotation3D)
    :precondition (and (approach-x-y-z ?o ?pt) (approach-rx-ry-rz ?o ?rot)
                       (arm-pose ?pt2 ?rot2) (not-clamp-open))
    :effect (and (arm-pose ?pt ?rot) (not (arm-pose ?pt2 ?rot2)) (increase (total-cost) 1)))

  (:action arm-position-for-transportation
    :parameters (?pt1 - point3D ?rot1 - rotation3D ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (arm-pose ?pt1 ?rot1) (arm-transport ?pt2 ?rot2))
    :effect (and (not (arm-pose ?pt1 ?rot1)) (arm-pose ?pt2 ?rot2) (increase (total-cost) 1)))

  ; Only an empty clamp opens: opening it on an item would let the item fall where the plan
  ; does not know it.
  (:action open-clamp
    :parameters ()
    :precondition (and (not-clamp-open) (clamp-empty))
    :effect (and (not (not-clamp-open)) (clamp-open) (increase (total-cost) 1)))

  (:action drop-object
    :parameters (?o - item ?pt - point2D ?a - angle ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (clamp-holds ?o) (mobile-base ?pt ?a)
                       (arm-drop ?pt2 ?rot2) (arm-pose ?pt2 ?rot2))
    :effect (and (not (clamp-holds ?o)) (clamp-empty) (not (not-clamp-open))
                 (clamp-open) (position ?o ?pt) (increase (total-cost) 1)))

  (:action close-clamp
    :parameters ()
    :precondition (clamp-open)
    :effect (and (not (clamp-open)) (not-clamp-open) (increase (total-cost) 1)))

  (:action blindly-move-gripper-towards-object
    :parameters (?o - item ?pt - point3D ?r - rotation3D ?pto - point2D ?a - angle)
    :precondition (and (arm-pose ?pt ?r) (evt-selected-object ?o)
                       (approach-x-y-z ?o ?pt) (approach-rx-ry-rz ?o ?r)
                       (position ?o ?pto) (mobile-base ?pto ?a) (clamp-open))
    :effect (and (evt-optical-barrier-crossed) (increase (total-cost) 1)))

  (:action close-clamp-on-object
    :parameters (?o - item ?pt - point3D ?r - rotation3D ?pto - point2D ?a - angle ?s - scene)
    :precondition (and (arm-pose ?pt ?r) (evt-selected-object ?o)
                       (approach-x-y-z ?o ?pt) (approach-rx-ry-rz ?o ?r)
                       (position ?o ?pto) (mobile-base ?pto ?a) (in-scene ?o ?s)
                       (clamp-open) (evt-optical-barrier-crossed))
    :effect (and (not-clamp-open) (not (clamp-open)) (clamp-holds ?o) (not (clamp-empty))
                 (not (evt-optical-barrier-crossed)) (not (position ?o ?pto))
                 (not (in-scene ?o ?s)) (not (evt-selected-object ?o))
                 (increase (total-cost) 1)))

  (:action choose-object-in-scene
    :parameters (?s - scene ?o - item ?pt - point3D ?r - rotation3D)
    :precondition (and (approach-x-y-z ?s ?pt) (approach-rx-ry-rz ?s ?r)
                       (arm-pose ?pt ?r) (usr-selected-zone ?s ?o))
    :effect (and (evt-selected-object ?o) (increase (total-cost) 1)))

  (:action arm-position-for-hand-over
    :parameters (?pt - point3D ?rot - rotation3D ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (arm-pose ?pt ?rot) (arm-hand-over ?pt2 ?rot2))
    :effect (and (not (arm-pose ?pt ?rot)) (arm-pose ?pt2 ?rot2) (increase (total-cost) 1)))

  (:action hand-over-object
    :parameters (?o - item ?p - point2D ?a - angle ?pt - point3D ?rot - rotation3D)
    :precondition (and (clamp-holds ?o) (mobile-base ?p ?a) (person-at ?p)
                       (arm-hand-over ?pt ?rot) (arm-pose ?pt ?rot))
    :effect (and (not (clamp-holds ?o)) (clamp-empty) (person-holds ?o) (not (not-clamp-open)) (clamp-open)
                 (increase (total-cost) 1)))

  (:action place-object-in-scene
    :parameters (?o - item ?s - scene ?p - point2D ?a - angle ?pt - point3D ?rot - rotation3D)
    :precondition (and (clamp-holds ?o) (scene-at ?s ?p) (mobile-base ?p ?a)
                       (approach-x-y-z ?s ?pt) (approach-rx-ry-rz ?s ?rot) (arm-pose ?pt ?rot))
    :effect (and (not (clamp-holds ?o)) (clamp-empty) (in-scene ?o ?s) (position ?o ?p)
                 (not (not-clamp-open)) (clamp-open) (increase (total-cost) 1))))
