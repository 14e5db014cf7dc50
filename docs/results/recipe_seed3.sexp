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
    (goal_sensor "allotment")
    (end_on_fall false)
    (pace 0.1))
  (sim
    (backend "mujoco")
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
      (fall 3.0)
      (neutral 0.25))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "lamp_hop")
    (seed 3)
    (generation 50)
    (fitness 0.2464028785538631)
    (population 250)
    (generations 60)
    (luxogp "0.1.0"))
  (joint j0 (% (ifltz (- (* a2 a2) (% (+ px pz) (ifltz vz a1 vx)))
                      (- (ifltz (% goal_met s0)
                                (% -14.412415917446674 vy)
                                (ifltz py a2 (% vz goal_met)))
                         (- (* a1 py)
                            (* (+ (% vz goal_met) (* a2 a2))
                               (+ (- (% a2 t) (ifltz py a0 vz)) (- a1 a1)))))
                      (* t vy))
               (* (ifltz vz
                         (- (+ (* (- (+ py vz) (* s0 (ifltz py a2 (% vz goal_met))))
                                  (% vz goal_met))
                               vz)
                            (* s0 t))
                         (* (% vz goal_met) (- a1 a1)))
                  (+ (- (% a2 t) (ifltz py a0 vz)) (* px vz)))))
  (joint j1 (+ (- py vy) (+ a0 (+ a0 a0))))
  (joint j2 (* (+ px
                  (- (+ px
                        (+ px
                           (+ px
                              (+ px
                                 (- (+ px (+ (- px s0) (ifltz (ifltz a0 a0 vy) a0 vy)))
                                    s0)))))
                     s0))
               (- (ifltz a2 (+ (+ px px) vz) a2) s0))))
