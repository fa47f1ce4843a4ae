
(define (domain lamp) (:requirements :strips :negative-preconditions)
  (:predicates (on) (was-off) (done))
  (:action switch-on :precondition (not (on)) :effect (on))
  (:action switch-off :precondition (on) :effect (and (not (on)) (was-off)))
  (:action finish :precondition (and (on) (was-off)) :effect (done)))

@@@
(define (problem t) (:domain lamp) (:init) (:goal (done)))