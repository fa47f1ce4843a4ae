(define (domain hand) (:requirements :strips :action-costs)
  (:predicates (on-table) (held) (given))
  (:functions (total-cost))
  (:action grasp :precondition (on-table) :effect (and (not (on-table)) (held) (increase (total-cost) 2147483647)))
  (:action give :precondition (held) :effect (and (not (held)) (given) (increase (total-cost) 1))))
@@@
(define (problem h1) (:domain hand) (:init (on-table)) (:goal (and (given) (on-table))) (:metric minimize (total-cost)))
