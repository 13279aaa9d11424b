;; DART, corrected: the model of domain.pddl with three of its quirks fixed (see README.md in
;; this directory). Same predicates, functions and actions, same vocabulary, so every instance
;; of domain.pddl runs against it; it needs :negative-preconditions and quantified conditions.
;;  1. A train may depart from any point that is not blocked for it and where its engine is not
;;     damaged (domain.pddl asks for train-not-blocked / engine-not-damaged facts at the point,
;;     which instances give only for a train's own two points).
;;  2. A rescue engine may not leave a point while a train stands there (domain.pddl's
;;     drive-engine frees the point under the damaged train it reached).
;;  3. drive-assisted-train checks that the hauled train runs on the track's gauge too.

(define (domain railway)
  (:requirements :strips :typing :numeric-fluents :durative-actions :negative-preconditions
                  :universal-preconditions)
  (:types track-point train gauge-type engine station)

  (:predicates
    ;; where the rolling stock is
    (train-at ?tr - train ?pt - track-point)
    (engine-at ?en - engine ?pt - track-point)
    ;; topology: the active turnout routing and its complement, segment availability, occupancy
    (connected ?from - track-point ?to - track-point)
    (not-connected ?from - track-point ?to - track-point)
    (track-accessible ?from - track-point ?to - track-point)
    (free ?pt - track-point)
    (junction-point ?pt - track-point)
    (turnout-alternatives ?jp - track-point ?alt1 - track-point ?alt2 - track-point)
    ;; gauge compatibility
    (train-gauge ?tr - train ?gt - gauge-type)
    (engine-gauge ?en - engine ?gt - gauge-type)
    (track-gauge ?from - track-point ?to - track-point ?gt - gauge-type)
    ;; disruption state and its complements
    (track-blocked ?from - track-point ?to - track-point)
    (track-clear ?from - track-point ?to - track-point)
    (train-blocked ?tr - train ?pt - track-point)
    (train-not-blocked ?tr - train ?pt - track-point)
    (engine-damaged ?tr - train ?pt - track-point)
    (engine-not-damaged ?tr - train ?pt - track-point)
    ;; passenger service
    (boarding-point ?tr - train ?pt - track-point)
    (passengers-boarded ?tr - train ?pt - track-point)
    (platform-at ?pt - track-point ?stn - station)
    ;; rescue engines
    (engine-free ?en - engine)
    (engine-attached ?en - engine ?tr - train)
    ;; direction, so a rescue engine approaches a disabled train against its heading
    (upward ?p1 - track-point ?p2 - track-point)
    (downward ?p1 - track-point ?p2 - track-point)
    (train-going-up ?tr - train)
    (train-going-down ?tr - train)
    (engine-going-up ?en - engine)
    (engine-going-down ?en - engine))

  (:functions
    (distance ?from - track-point ?to - track-point)
    (train-speed ?tr - train)
    (engine-speed ?en - engine)
    (slowdown ?from - track-point ?to - track-point)
    (boarding-time ?tr - train ?stn - station)
    (turnout-time)
    (train-blockage-time ?tr - train ?pt - track-point)
    (track-clear-time ?from - track-point ?to - track-point)
    (engine-attach-time ?en - engine))

  ;; ---- movement ---------------------------------------------------------------------------

  (:durative-action drive-train
    :parameters (?tr - train ?from - track-point ?to - track-point ?gt - gauge-type)
    :duration (= ?duration (/ (distance ?from ?to) (* (train-speed ?tr) (- 1 (slowdown ?from ?to)))))
    :condition (and
      (at start (train-at ?tr ?from))
      (at start (train-gauge ?tr ?gt))
      (at start (track-gauge ?from ?to ?gt))
      (at start (not (train-blocked ?tr ?from)))
      (at start (not (engine-damaged ?tr ?from)))
      (at start (track-clear ?from ?to))
      (at start (track-accessible ?from ?to))
      (over all (connected ?from ?to))
      (over all (free ?to))
      (at end (free ?to)))
    :effect (and
      (at start (not (train-at ?tr ?from)))
      (at start (free ?from))
      (at start (not (track-accessible ?from ?to)))
      (at start (not (track-accessible ?to ?from)))
      (at end (train-at ?tr ?to))
      (at end (not (free ?to)))
      (at end (track-accessible ?from ?to))
      (at end (track-accessible ?to ?from))))

  (:durative-action drive-engine
    :parameters (?en - engine ?from - track-point ?to - track-point ?gt - gauge-type)
    :duration (= ?duration (/ (distance ?from ?to) (* (engine-speed ?en) (- 1 (slowdown ?from ?to)))))
    :condition (and
      (at start (engine-at ?en ?from))
      (at start (engine-free ?en))
      (at start (engine-gauge ?en ?gt))
      (at start (track-gauge ?from ?to ?gt))
      (at start (track-clear ?from ?to))
      (at start (track-accessible ?from ?to))
      (at start (forall (?t - train) (not (train-at ?t ?from))))
      (over all (connected ?from ?to))
      (over all (free ?to))
      (at end (free ?to)))
    :effect (and
      (at start (not (engine-at ?en ?from)))
      (at start (free ?from))
      (at start (not (track-accessible ?from ?to)))
      (at start (not (track-accessible ?to ?from)))
      (at end (engine-at ?en ?to))
      (at end (not (free ?to)))
      (at end (track-accessible ?from ?to))
      (at end (track-accessible ?to ?from))))

  ;; ---- disruption recovery ----------------------------------------------------------------

  ;; A rescue engine heading down drives up to a disabled train heading up. Its destination is
  ;; occupied by the train, so it needs no free point there.
  (:durative-action drive-engine-to-damaged-up-train
    :parameters (?en - engine ?tr - train ?from - track-point ?to - track-point ?gt - gauge-type)
    :duration (= ?duration (/ (distance ?from ?to) (* (engine-speed ?en) (- 1 (slowdown ?from ?to)))))
    :condition (and
      (at start (engine-at ?en ?from))
      (at start (engine-free ?en))
      (at start (engine-gauge ?en ?gt))
      (at start (track-gauge ?from ?to ?gt))
      (at start (train-gauge ?tr ?gt))
      (at start (train-at ?tr ?to))
      (at start (engine-damaged ?tr ?to))
      (at start (upward ?from ?to))
      (at start (train-going-up ?tr))
      (at start (engine-going-down ?en))
      (at start (track-clear ?from ?to))
      (at start (track-accessible ?from ?to))
      (over all (connected ?from ?to))
      (over all (train-at ?tr ?to)))
    :effect (and
      (at start (not (engine-at ?en ?from)))
      (at start (free ?from))
      (at start (not (track-accessible ?from ?to)))
      (at start (not (track-accessible ?to ?from)))
      (at end (engine-at ?en ?to))
      (at end (engine-going-up ?en))
      (at end (not (engine-going-down ?en)))
      (at end (track-accessible ?from ?to))
      (at end (track-accessible ?to ?from))))

  ;; The mirror image: an engine heading up reaches a disabled train heading down.
  (:durative-action drive-engine-to-damaged-down-train
    :parameters (?en - engine ?tr - train ?from - track-point ?to - track-point ?gt - gauge-type)
    :duration (= ?duration (/ (distance ?from ?to) (* (engine-speed ?en) (- 1 (slowdown ?from ?to)))))
    :condition (and
      (at start (engine-at ?en ?from))
      (at start (engine-free ?en))
      (at start (engine-gauge ?en ?gt))
      (at start (track-gauge ?from ?to ?gt))
      (at start (train-gauge ?tr ?gt))
      (at start (train-at ?tr ?to))
      (at start (engine-damaged ?tr ?to))
      (at start (downward ?from ?to))
      (at start (train-going-down ?tr))
      (at start (engine-going-up ?en))
      (at start (track-clear ?from ?to))
      (at start (track-accessible ?from ?to))
      (over all (connected ?from ?to))
      (over all (train-at ?tr ?to)))
    :effect (and
      (at start (not (engine-at ?en ?from)))
      (at start (free ?from))
      (at start (not (track-accessible ?from ?to)))
      (at start (not (track-accessible ?to ?from)))
      (at end (engine-at ?en ?to))
      (at end (engine-going-down ?en))
      (at end (not (engine-going-up ?en)))
      (at end (track-accessible ?from ?to))
      (at end (track-accessible ?to ?from))))

  (:durative-action attach-engine
    :parameters (?en - engine ?tr - train ?pt - track-point)
    :duration (= ?duration (engine-attach-time ?en))
    :condition (and
      (at start (engine-at ?en ?pt))
      (at start (train-at ?tr ?pt))
      (at start (engine-free ?en))
      (at start (engine-damaged ?tr ?pt))
      (over all (engine-at ?en ?pt))
      (over all (train-at ?tr ?pt)))
    :effect (and
      (at start (not (engine-free ?en)))
      (at end (engine-attached ?en ?tr))))

  ;; The attached engine hauls the disabled train at the engine's speed; the train's own engine
  ;; stays damaged, so the damage moves with it.
  (:durative-action drive-assisted-train
    :parameters (?en - engine ?tr - train ?from - track-point ?to - track-point ?gt - gauge-type)
    :duration (= ?duration (/ (distance ?from ?to) (* (engine-speed ?en) (- 1 (slowdown ?from ?to)))))
    :condition (and
      (at start (engine-attached ?en ?tr))
      (at start (train-at ?tr ?from))
      (at start (engine-at ?en ?from))
      (at start (engine-gauge ?en ?gt))
      (at start (train-gauge ?tr ?gt))
      (at start (track-gauge ?from ?to ?gt))
      (at start (track-clear ?from ?to))
      (at start (not (train-blocked ?tr ?from)))
      (at start (track-accessible ?from ?to))
      (over all (connected ?from ?to))
      (over all (free ?to))
      (at end (free ?to)))
    :effect (and
      (at start (not (train-at ?tr ?from)))
      (at start (not (engine-at ?en ?from)))
      (at start (free ?from))
      (at start (not (engine-damaged ?tr ?from)))
      (at start (engine-not-damaged ?tr ?from))
      (at start (not (track-accessible ?from ?to)))
      (at start (not (track-accessible ?to ?from)))
      (at end (train-at ?tr ?to))
      (at end (engine-at ?en ?to))
      (at end (not (free ?to)))
      (at end (engine-damaged ?tr ?to))
      (at end (not (engine-not-damaged ?tr ?to)))
      (at end (track-accessible ?from ?to))
      (at end (track-accessible ?to ?from))))

  (:durative-action resolve-train-blockage
    :parameters (?tr - train ?pt - track-point)
    :duration (= ?duration (train-blockage-time ?tr ?pt))
    :condition (and
      (at start (train-blocked ?tr ?pt))
      (at start (train-at ?tr ?pt))
      (over all (train-at ?tr ?pt)))
    :effect (and
      (at end (not (train-blocked ?tr ?pt)))
      (at end (train-not-blocked ?tr ?pt))))

  (:durative-action clear-blocked-track
    :parameters (?from - track-point ?to - track-point)
    :duration (= ?duration (track-clear-time ?from ?to))
    :condition (at start (track-blocked ?from ?to))
    :effect (and
      (at end (not (track-blocked ?from ?to)))
      (at end (not (track-blocked ?to ?from)))
      (at end (track-clear ?from ?to))
      (at end (track-clear ?to ?from))))

  ;; ---- passenger service ------------------------------------------------------------------

  (:durative-action board-passengers
    :parameters (?tr - train ?stn - station ?pt - track-point)
    :duration (= ?duration (boarding-time ?tr ?stn))
    :condition (and
      (at start (train-at ?tr ?pt))
      (at start (boarding-point ?tr ?pt))
      (at start (platform-at ?pt ?stn))
      (over all (train-at ?tr ?pt)))
    :effect (at end (passengers-boarded ?tr ?pt)))

  ;; ---- infrastructure ---------------------------------------------------------------------

  ;; Switching a junction from ?alt1 to ?alt2: the old route is cut at once, the new one is
  ;; made when the switch completes; in between neither alternative is connected.
  (:durative-action turnout
    :parameters (?tp - track-point ?alt1 - track-point ?alt2 - track-point)
    :duration (= ?duration (turnout-time))
    :condition (and
      (at start (junction-point ?tp))
      (at start (turnout-alternatives ?tp ?alt1 ?alt2))
      (at start (connected ?tp ?alt1))
      (at start (not-connected ?tp ?alt2)))
    :effect (and
      (at start (not (connected ?tp ?alt1)))
      (at start (not (connected ?alt1 ?tp)))
      (at start (not-connected ?tp ?alt1))
      (at start (not-connected ?alt1 ?tp))
      (at end (connected ?tp ?alt2))
      (at end (connected ?alt2 ?tp))
      (at end (not (not-connected ?tp ?alt2)))
      (at end (not (not-connected ?alt2 ?tp))))))
