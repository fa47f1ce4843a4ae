(define (domain z) (:requirements :typing)
  (:types aircraft city)
  (:predicates (at?x - aircraft ?c - city) (ready?a - aircraft))
  (:action fly :parameters (?a - aircraft ?c1?c2 - city)
    :precondition (and (at?a ?c1) (ready?a)) :effect (and (not (at ?a?c1)) (at?a?c2))))
@@@
(define (problem z1) (:domain z) (:objects p - aircraft a b - city)
  (:init (at p a) (ready p)) (:goal (at p b)))
