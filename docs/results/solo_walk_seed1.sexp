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
    (name "hop")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (params
      (goal_sensor "allotment")
      (end_on_fall false)
      (pace 0.1)))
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
      (still 0.5)
      (fall 3.0)
      (neutral 0.25))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "solo_walk")
    (seed 1)
    (generation 22)
    (fitness 0.5950945430468035)
    (population 250)
    (generations 60)
    (luxogp "0.1.0")
    (config "configs/solo_walk.yaml")
    (start_from "../docs/results/clock_hop_solo_aimed.sexp"))
  (joint FL_HFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 0.0 (* 5.543 t)))
                              (- -15.0
                                 (* 11.985
                                    (ifltz (* 11.985
                                              (ifltz (- goal_dist 7.5)
                                                     (+ 0.7 (+ 0.7 (% goal_dist 25.0)))
                                                     1.0))
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0)))
                              (+ -15.0
                                 (* 11.985
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0))))))
  (joint FR_HFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 4.594 (* 5.543 t)))
                              (- -2.693
                                 (* 18.932
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0)))
                              (+ -2.693
                                 (* 18.932
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0))))))
  (joint HL_HFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 1.06 (* 5.543 t)))
                              (- -5.429
                                 (* 13.706
                                    (ifltz (* 13.706 (+ 1.06 (* 5.543 t)))
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0)))
                              (sin (+ 1.06 (* 5.543 t))))))
  (joint HR_HFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 3.105 (* 5.543 t)))
                              (- 7.376
                                 (* 6.447
                                    (- 7.376
                                       (* 6.447
                                          (ifltz (- goal_dist 7.5)
                                                 (+ 0.7 (% goal_dist 25.0))
                                                 1.0)))))
                              (+ 7.376
                                 (* 6.447
                                    (ifltz (- goal_dist 7.5) (% goal_dist 25.0) 1.0))))))
  (joint FL_KFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 1.606 (* 5.543 t)))
                              (- -2.182
                                 (* 16.547
                                    (ifltz (- goal_dist 7.5)
                                           (ifltz (- goal_dist 7.5)
                                                  (+ 0.7 (% goal_dist 25.0))
                                                  1.0)
                                           1.0)))
                              (+ -2.182
                                 (* 16.547
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0))))))
  (joint FR_KFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 2.759 (* 5.543 t)))
                              (- 6.498
                                 (* 8.357
                                    (ifltz (- goal_dist 1.2)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0)))
                              (+ 6.498
                                 (* 8.357
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0))))))
  (joint HL_KFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 5.4 (* 5.543 t)))
                              (- -0.829
                                 (* 29.521 (ifltz (- goal_dist 7.5) (+ 0.7 -0.829) 1.0)))
                              (+ -0.829
                                 (* 29.521
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0))))))
  (joint HR_KFE (ifltz (- goal_dist 1.2)
                       0.0
                       (ifltz (sin (+ 4.903 (* 5.543 t)))
                              (- 15.985
                                 (* 32.557
                                    (ifltz (- goal_dist 7.5)
                                           (+ 0.7 (% goal_dist 25.0))
                                           1.0)))
                              (+ 15.985 (- vy t))))))
