; The problem behind the seed's Table 2: bring the migralgine from the table (at pt2) to pt5.
; The robot starts at pt1 with its arm in a resting pose (ptr3 rotr3) and its clamp closed; a
; corridor pt2..pt5 leads on from the table. Drive times are unit here, as the seed's durations.
(define (problem fetch-migralgine)
  (:domain sam)
  (:objects
    pt1 pt2 pt3 pt4 pt5 - point2D
    ptr1 ptr2 ptr3 ptrt ptrd ptrh - point3D
    rotr1 rotr2 rotr3 rotrt rotrd rotrh - rotation3D
    abm - angle
    table - scene
    migralgine - item)
  (:init
    (mobile-base pt1 abm)
    (arm-pose ptr3 rotr3)
    (not-clamp-open)
    (clamp-empty)
    (arm-transport ptrt rotrt)
    (arm-drop ptrd rotrd)
    (arm-hand-over ptrh rotrh)
    (approach-x-y-z table ptr1) (approach-rx-ry-rz table rotr1)
    (approach-x-y-z migralgine ptr2) (approach-rx-ry-rz migralgine rotr2)
    (position migralgine pt2) (in-scene migralgine table) (scene-at table pt2)
    (person-at pt5)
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
