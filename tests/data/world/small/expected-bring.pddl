; Written by hand from world.yaml beside it (not copied from midas's output):
;  - a-b is 4 m of straight corridor: 4 / 0.2 = 20 s; b-c is 5 m: 25 s;
;  - a-c runs through b (distance 0 < 0.4 m), so it gets no path of its own;
;  - d is behind the store-door: a-d and b-d run 2 m along the corridor to x = 2.5, then 2 m up
;    through the door: 4 m, 20 s, each a path-through the door (closed is a fact, not a lack of
;    route); c-d passes b, so it gets none;
;  - the cup lies at d with no scene: a position, but no in-scene nor selection;
;  - the store-door is closed; d is 1.0 m from its centre, within the default handle reach.
(define (problem bring-migralgine-to-the-person)
  (:domain sam)
  (:objects
    a b c d - point2D
    ptr3 ptrt ptrd ptrh ptr1 ptr2 ptr4 - point3D
    rotr3 rotrt rotrd rotrh rotr1 rotr2 rotr4 - rotation3D
    abm - angle
    table - scene
    migralgine cup - item
    store-door - door)
  (:init
    (mobile-base a abm)
    (arm-pose ptr3 rotr3)
    (not-clamp-open)
    (clamp-empty)
    (arm-transport ptrt rotrt)
    (arm-drop ptrd rotrd)
    (arm-hand-over ptrh rotrh)
    (approach-x-y-z table ptr1) (approach-rx-ry-rz table rotr1)
    (scene-at table b)
    (approach-x-y-z migralgine ptr2) (approach-rx-ry-rz migralgine rotr2)
    (position migralgine b) (in-scene migralgine table) (usr-selected-zone table migralgine)
    (approach-x-y-z cup ptr4) (approach-rx-ry-rz cup rotr4)
    (position cup d)
    (person-at c)
    (door-closed store-door)
    (door-handle store-door d)
    (path a b) (path b a) (path b c) (path c b)
    (path-through a d store-door) (path-through d a store-door)
    (path-through b d store-door) (path-through d b store-door)
    (= (drive-time a b) 20) (= (drive-time b a) 20)
    (= (drive-time a d) 20) (= (drive-time d a) 20)
    (= (drive-time b d) 20) (= (drive-time d b) 20)
    (= (drive-time b c) 25) (= (drive-time c b) 25)
    (= (door-opening-time store-door) 15)
    (= (total-cost) 0))
  (:goal (position migralgine c))
  (:metric minimize (total-cost)))
