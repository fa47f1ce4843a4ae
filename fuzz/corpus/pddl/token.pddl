
(define (domain token) (:requirements :strips)
  (:predicates (token) (left) (right))
  (:action go-left :precondition (token) :effect (and (not (token)) (left)))
  (:action go-right :precondition (token) :effect (and (not (token)) (right))))

@@@
(define (problem both) (:domain token) (:init (token)) (:goal (and (left) (right))))