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
    (seed 4)
    (generation 39)
    (fitness 0.5235108971244418)
    (population 250)
    (generations 60)
    (luxogp "0.1.0"))
  (joint j0 (% (ifltz (ifltz (% px goal_dist) py vy) py vy)
               (- (% px goal_dist) 15.227515124355147)))
  (joint j1 (+ (ifltz (ifltz (ifltz (ifltz vx 14.260753023081886 s0)
                                    (* (- (% s0 goal_dist) py)
                                       (- (ifltz 2.3816927465694215
                                                 vy
                                                 (ifltz (ifltz vx 16.736854037658222 s0)
                                                        vx
                                                        (ifltz 2.5493725046485523 vy px)))
                                          (- (- (% s0 goal_dist) py)
                                             (ifltz (ifltz vx 13.995347330150699 s0)
                                                    vx
                                                    (ifltz 2.716008780630761
                                                           vy
                                                           (- (% s0 goal_dist) py))))))
                                    (ifltz 2.0484416678300925 vy px))
                             vx
                             (ifltz 1.991055702431479
                                    vy
                                    (ifltz (ifltz vx 15.181538487299454 s0)
                                           vx
                                           (ifltz 2.532492036307579 vy px))))
                      (ifltz 2.438258705401955 vy px)
                      (ifltz 2.4619202215993417 vy px))
               (ifltz vx 13.361716651062851 s0)))
  (joint j2 (* (* (- vy s0) (- a2 vy))
               (* (* (* a2 vx) (ifltz goal_met a2 px)) (* (- vy s0) (- a2 vy))))))
