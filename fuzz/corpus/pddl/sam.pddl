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
;  - close-clamp-on-object consumes the barrier event and takes the item off its waypoint: without
;    that a second grasp could skip the barrier check, and an item would be in two places at once.
;  - :action-costs: driving costs the drive time of the path (a static function of the problem),
;    every other action costs 1. With unit drive times this is the seed's plan length.
; The seed's "strict STRIPS" encoding (not-clamp-open instead of a negated clamp-open) is kept.
(define (domain sam)
  (:requirements :strips :typing :action-costs)
  (:types point2D point3D rotation3D angle scene item - object)
  (:predicates
    (mobile-base ?pt - point2D ?a - angle)          ; the base stands at ?pt, heading ?a
    (path ?from ?to - point2D)                      ; the base can drive from ?from to ?to
    (arm-pose ?pt - point3D ?r - rotation3D)        ; the gripper's current pose
    (arm-transport ?pt - point3D ?r - rotation3D)   ; the pose for driving around
    (arm-drop ?pt - point3D ?r - rotation3D)        ; the pose for putting an item down
    (approach-x-y-z ?x - (either scene item) ?pt - point3D)
    (approach-rx-ry-rz ?x - (either scene item) ?r - rotation3D)
    (clamp-open)
    (not-clamp-open)
    (clamp-holds ?o - item)
    (position ?o - item ?pt - point2D)
    (usr-selected-zone ?s - scene ?o - item)        ; the person points ?o out in scene ?s
    (evt-selected-object ?o - item)                 ; the camera has recognised the chosen item
    (evt-optical-barrier-crossed))                  ; an item is between the jaws
  (:functions
    (drive-time ?from ?to - point2D) - number
    (total-cost) - number)

  (:action move-mobile-base
    :parameters (?pt1 - point2D ?pt2 - point2D ?pt - point3D ?r - rotation3D ?a - angle)
    :precondition (and (mobile-base ?pt1 ?a) (path ?pt1 ?pt2)
                       (arm-transport ?pt ?r) (arm-pose ?pt ?r) (not-clamp-open))
    :effect (and (mobile-base ?pt2 ?a) (not (mobile-base ?pt1 ?a))
                 (increase (total-cost) (drive-time ?pt1 ?pt2))))

  (:action arm-position-for-drop
    :parameters (?pt - point3D ?rot - rotation3D ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (arm-pose ?pt ?rot) (arm-drop ?pt2 ?rot2))
    :effect (and (not (arm-pose ?pt ?rot)) (arm-pose ?pt2 ?rot2) (increase (total-cost) 1)))

  (:action arm-position-in-front-of-scene
    :parameters (?s - scene ?pt2 - point3D ?rot2 - rotation3D ?pt - point3D ?rot - rotation3D)
    :precondition (and (approach-x-y-z ?s ?pt) (approach-rx-ry-rz ?s ?rot)
                       (arm-pose ?pt2 ?rot2) (not-clamp-open))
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

  (:action open-clamp
    :parameters ()
    :precondition (not-clamp-open)
    :effect (and (not (not-clamp-open)) (clamp-open) (increase (total-cost) 1)))

  (:action drop-object
    :parameters (?o - item ?pt - point2D ?a - angle ?pt2 - point3D ?rot2 - rotation3D)
    :precondition (and (clamp-holds ?o) (mobile-base ?pt ?a)
                       (arm-drop ?pt2 ?rot2) (arm-pose ?pt2 ?rot2))
    :effect (and (not (clamp-holds ?o)) (not (not-clamp-open))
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
    :parameters (?o - item ?pt - point3D ?r - rotation3D ?pto - point2D ?a - angle)
    :precondition (and (arm-pose ?pt ?r) (evt-selected-object ?o)
                       (approach-x-y-z ?o ?pt) (approach-rx-ry-rz ?o ?r)
                       (position ?o ?pto) (mobile-base ?pto ?a)
                       (clamp-open) (evt-optical-barrier-crossed))
    :effect (and (not-clamp-open) (not (clamp-open)) (clamp-holds ?o)
                 (not (evt-optical-barrier-crossed)) (not (position ?o ?pto))
                 (increase (total-cost) 1)))

  (:action choose-object-in-scene
    :parameters (?s - scene ?o - item ?pt - point3D ?r - rotation3D)
    :precondition (and (approach-x-y-z ?s ?pt) (approach-rx-ry-rz ?s ?r)
                       (arm-pose ?pt ?r) (usr-selected-zone ?s ?o))
    :effect (and (evt-selected-object ?o) (increase (total-cost) 1))))

@@@
; The problem behind the seed's Table 2: bring the migralgine from the table (at pt2) to pt5.
; The robot starts at pt1 with its arm in a resting pose (ptr3 rotr3) and its clamp closed; a
; corridor pt2..pt5 leads on from the table. Drive times are unit here, as the seed's durations.
(define (problem fetch-migralgine)
  (:domain sam)
  (:objects
    pt1 pt2 pt3 pt4 pt5 - point2D
    ptr1 ptr2 ptr3 ptrt ptrd - point3D
    rotr1 rotr2 rotr3 rotrt rotrd - rotation3D
    abm - angle
    table - scene
    migralgine - item)
  (:init
    (mobile-base pt1 abm)
    (arm-pose ptr3 rotr3)
    (not-clamp-open)
    (arm-transport ptrt rotrt)
    (arm-drop ptrd rotrd)
    (approach-x-y-z table ptr1) (approach-rx-ry-rz table rotr1)
    (approach-x-y-z migralgine ptr2) (approach-rx-ry-rz migralgine rotr2)
    (position migralgine pt2)
    (usr-selected-zone table migralgine)
    (path pt1 pt2) (path pt2 pt1) (path pt2 pt3) (path pt3 pt2)
    (path pt3 pt4) (path pt4 pt3) (path pt4 pt5) (path pt5 pt4)
    (= (drive-time pt1 pt2) 1) (= (drive-time pt2 pt1) 1)
    (= (drive-time pt2 pt3) 1) (= (drive-time pt3 pt2) 1)
    (= (drive-time pt3 pt4) 1) (= (drive-time pt4 pt3) 1)
    (= (drive-time pt4 pt5) 1) (= (drive-time pt5 pt4) 1)
    (= (total-cost) 0))
  (:goal (position migralgine pt5))
  (:metric minimize (total-cost)))
