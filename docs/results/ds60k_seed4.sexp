;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "lamp")
  (character_digest "13e16aa836c4d3ca")
  (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
  (task
    (name "hop")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (goal_sensor "allotment"))
  (sim
    (backend "pybullet")
    (dt 0.004166666666666667)
    (gravity 9.81)
    (solver_iterations 5)
    (floor_friction 0.8)
    (self_collision false)
    (settle_time 0.25))
  (fitness
    (phase "sqrt")
    (phase_clock "generations")
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.5)
      (fall 1.0)
      (neutral 0.25))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05))
  (origin
    (run "lamp_hop_tuned")
    (seed 4)
    (generation 51)
    (fitness 0.4517214382337485)
    (population 250)
    (generations 60)
    (luxogp "0.1.0"))
  (joint j0 (% (+ s0 s0)
               (* (+ (ifltz (* (+ goal_met vx) (* a2 vy))
                            (ifltz s0 vz (% (ifltz vy px a2) (% vz goal_dist)))
                            (* py vy))
                     (- (* (- vy a0) (% a2 a0)) (- (ifltz py a0 goal_dist) px)))
                  (* (% (* (- goal_dist goal_dist) (- a0 a0))
                        (- (ifltz 4.723501124896963 goal_dist goal_dist)
                           (ifltz a0 vy pz)))
                     (ifltz (+ py vy)
                            (ifltz (* (* py vy) (+ py -5.15305958852155))
                                   (- pz px)
                                   (+ goal_dist px))
                            (* (* py vy) (+ py -5.15305958852155)))))))
  (joint j1 (ifltz 8.853889634332091
                   pz
                   (ifltz pz
                          vy
                          (ifltz pz
                                 vy
                                 (- (ifltz pz
                                           vy
                                           (- (- (- (- (- (- (ifltz pz
                                                                    vy
                                                                    (- (- (ifltz pz
                                                                                 vy
                                                                                 (ifltz pz
                                                                                        vy
                                                                                        (- px
                                                                                           t)))
                                                                          t)
                                                                       t))
                                                             t)
                                                          t)
                                                       t)
                                                    t)
                                                 t)
                                              t))
                                    t)))))
  (joint j2 (+ (+ (+ (* px px) (* a2 px)) goal_met)
               (+ (* a2 px)
                  (+ (+ (+ (* a2 px)
                           (+ (+ (* px px) (+ (+ (* px px) (* a2 px)) (* a2 px)))
                              (* a2 px)))
                        (+ px (* a2 px)))
                     (+ (* px px) (* a2 px)))))))
