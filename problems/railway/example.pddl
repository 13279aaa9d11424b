;; The six-point network of the DART paper (its Figure 1 and instance table).
;; A - B - {C, D} - E - F. B and E are junctions whose turnouts point to D at the start.
;; A-B and E-F are dual gauge, B-D and D-E broad, B-C and C-E meter. Station s1 has the platform
;; points C and D. t1 (broad, 1.0 km/min) runs A -> F and boards 2 min at D; t2 (meter,
;; 1.1 km/min) runs F -> A and boards 3 min at C. Switching a turnout takes 1 min.
;; The paper's Table 1 plan ends at 134:39 (mm:ss, rounded). By hand: t2 cannot leave C before
;; the B turnout is switched (71, after t1 reaches D at 70), then needs 70/1.1 min to A, so the
;; optimum is 71 + 63.636 = 134.636 min plus the epsilon-separations between dependent events.

(define (problem example)
  (:domain railway)
  (:objects
    a b c d e f - track-point
    t1 t2 - train
    s1 - station
    broad meter - gauge-type)
  (:init
    (train-at t1 a)
    (train-at t2 f)
    (train-gauge t1 broad)
    (train-gauge t2 meter)
    (train-going-up t1)
    (train-going-down t2)
    ;; active routing (turnouts at B and E set towards D) and the inactive branches
    (connected a b) (connected b a)
    (connected b d) (connected d b)
    (connected d e) (connected e d)
    (connected e f) (connected f e)
    (not-connected b c) (not-connected c b)
    (not-connected c e) (not-connected e c)
    (junction-point b) (turnout-alternatives b c d) (turnout-alternatives b d c)
    (junction-point e) (turnout-alternatives e c d) (turnout-alternatives e d c)
    ;; every segment is open, accessible and of its gauge, in both directions
    (track-accessible a b) (track-accessible b a) (track-clear a b) (track-clear b a)
    (track-accessible b c) (track-accessible c b) (track-clear b c) (track-clear c b)
    (track-accessible b d) (track-accessible d b) (track-clear b d) (track-clear d b)
    (track-accessible c e) (track-accessible e c) (track-clear c e) (track-clear e c)
    (track-accessible d e) (track-accessible e d) (track-clear d e) (track-clear e d)
    (track-accessible e f) (track-accessible f e) (track-clear e f) (track-clear f e)
    (track-gauge a b broad) (track-gauge b a broad)
    (track-gauge a b meter) (track-gauge b a meter)
    (track-gauge b c meter) (track-gauge c b meter)
    (track-gauge b d broad) (track-gauge d b broad)
    (track-gauge c e meter) (track-gauge e c meter)
    (track-gauge d e broad) (track-gauge e d broad)
    (track-gauge e f broad) (track-gauge f e broad)
    (track-gauge e f meter) (track-gauge f e meter)
    ;; orientation: up is from A towards F
    (upward a b) (downward b a)
    (upward b c) (downward c b)
    (upward b d) (downward d b)
    (upward c e) (downward e c)
    (upward d e) (downward e d)
    (upward e f) (downward f e)
    ;; points not occupied by a train
    (free b) (free c) (free d) (free e)
    ;; no disruption: neither train is blocked or has a damaged engine anywhere
    (train-not-blocked t1 a) (train-not-blocked t1 b) (train-not-blocked t1 c) (train-not-blocked t1 d) (train-not-blocked t1 e) (train-not-blocked t1 f)
    (engine-not-damaged t1 a) (engine-not-damaged t1 b) (engine-not-damaged t1 c) (engine-not-damaged t1 d) (engine-not-damaged t1 e) (engine-not-damaged t1 f)
    (train-not-blocked t2 a) (train-not-blocked t2 b) (train-not-blocked t2 c) (train-not-blocked t2 d) (train-not-blocked t2 e) (train-not-blocked t2 f)
    (engine-not-damaged t2 a) (engine-not-damaged t2 b) (engine-not-damaged t2 c) (engine-not-damaged t2 d) (engine-not-damaged t2 e) (engine-not-damaged t2 f)
    ;; passenger service
    (platform-at c s1) (platform-at d s1)
    (boarding-point t1 d) (boarding-point t2 c)
    (= (boarding-time t1 s1) 2) (= (boarding-time t2 s1) 3)
    ;; speeds (km/min), distances (km), slowdown factors, switching time (min)
    (= (train-speed t1) 1.0) (= (train-speed t2) 1.1)
    (= (distance a b) 60) (= (distance b a) 60) (= (slowdown a b) 0) (= (slowdown b a) 0)
    (= (distance b c) 10) (= (distance c b) 10) (= (slowdown b c) 0) (= (slowdown c b) 0)
    (= (distance b d) 10) (= (distance d b) 10) (= (slowdown b d) 0) (= (slowdown d b) 0)
    (= (distance c e) 15) (= (distance e c) 15) (= (slowdown c e) 0) (= (slowdown e c) 0)
    (= (distance d e) 15) (= (distance e d) 15) (= (slowdown d e) 0) (= (slowdown e d) 0)
    (= (distance e f) 40) (= (distance f e) 40) (= (slowdown e f) 0) (= (slowdown f e) 0)
    (= (turnout-time) 1))
  (:goal (and
    (train-at t1 f)
    (train-at t2 a)
    (passengers-boarded t1 d)
    (passengers-boarded t2 c)))
  (:metric minimize (total-time)))
