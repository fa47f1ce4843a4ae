(define (domain s) (:requirements :typing :adl)
  (:types hoist surface place area - object depot - place storearea - area area crate - surface object)
  (:predicates (on ?c - crate ?s - surface) (clear ?s - surface) (in ?a - area ?p - place))
  (:action move :parameters (?c - crate ?from ?to - surface)
    :precondition (and (on ?c ?from) (clear ?to)) :effect (and (not (on ?c ?from)) (on ?c ?to) (clear ?from) (not (clear ?to)))))
@@@
(define (problem s1) (:domain s) (:objects c - crate a1 a2 - storearea d - depot)
  (:init (on c a1) (clear a2) (in a1 d) (in a2 d)) (:goal (on c a2)))
