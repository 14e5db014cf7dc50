;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "solo")
  (character_digest "2c86553881290160")
  (terminals t a0 a1 a2 a3 a4 a5 a6 a7 s0 px py pz vx vy vz goal_met goal_dist)
  (task
    (name "hop_flight")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (params
      (goal_sensor "allotment")
      (end_on_fall false)
      (pace 0.1)
      (min_flight 0.1)
      (max_take_offs 10.0)
      (lift 0.001)
      (air "floor")
      (min_air 0.01)))
  (sim
    (backend "mujoco")
    (dt 0.004166666666666667)
    (gravity 9.81)
    (solver_iterations 5)
    (floor_friction 0.8)
    (self_collision false)
    (settle_time 0.25)
    (control_rate nil)
    (target_smoothing 0.0))
  (fitness
    (phase "sqrt")
    (phase_clock "generations")
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.1)
      (fall 3.0)
      (neutral 0.25)
      (chatter 0.5)
      (shuffle 2.0))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 1.0)
    (miss_radius 0.015))
  (origin
    (run "solo_hop_aimed")
    (seed 1)
    (generation 2)
    (fitness 1.2096571768241455)
    (population 150)
    (generations 20)
    (luxogp "0.1.0")
    (start_from "../docs/results/gait_solo.sexp"))
  (joint FL_HFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 0.0 (* 13.431 t)))
                              (- -6.695
                                 (* 11.277
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ -6.695
                                 (* 11.277
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint FR_HFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 0.0 (* 13.431 t)))
                              (- -6.695
                                 (* 11.277
                                    (ifltz (+ -6.695
                                              (* 11.277
                                                 (ifltz (- goal_dist 6.25)
                                                        (+ 0.5 (% goal_dist 12.5))
                                                        1.0)))
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ -6.695
                                 (* 11.277
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint HL_HFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 4.582 (* 13.431 t)))
                              (- 6.365
                                 (* 2.824
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ 6.365
                                 (* 2.824
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint HR_HFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 4.582 (* 13.431 t)))
                              (- 6.365
                                 (* 2.824
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ 6.365
                                 (* 2.824
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint FL_KFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 2.406 (* 13.431 t)))
                              (- -0.594
                                 (* 10.44
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ -0.594
                                 (* 10.44
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint FR_KFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 2.406 (* 13.431 t)))
                              (- -0.594
                                 (* 10.44
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ -0.594
                                 (* 10.44
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0))
  (joint HL_KFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 4.854 (* 13.431 t)))
                              (- 25.523
                                 (* 17.111
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ 25.523
                                 (* 17.111 (ifltz 12.5 (+ 0.5 (% goal_dist 12.5)) 1.0))))
                       0.0))
  (joint HR_KFE (ifltz (+ px 1.5)
                       (ifltz (sin (+ 4.854 (* 13.431 t)))
                              (- 25.523
                                 (* 17.111
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0)))
                              (+ 25.523
                                 (* 17.111
                                    (ifltz (- goal_dist 6.25)
                                           (+ 0.5 (% goal_dist 12.5))
                                           1.0))))
                       0.0)))
