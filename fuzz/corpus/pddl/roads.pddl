
(define (domain roads) (:requirements :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (length ?a ?b - place) - number (total-cost) - number)
  (:action drive :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b)))))

@@@

(define (problem detour) (:domain roads) (:objects a b c d e - place)
  (:init (at a) (road a b) (road a c) (road c d) (road d b) (road b e)
         (= (length a b) 10) (= (length a c) 1) (= (length c d) 1) (= (length d b) 1) (= (length b e) 0)
         (= (total-cost) 0))
  (:goal (at b)) (:metric minimize (total-cost)))
