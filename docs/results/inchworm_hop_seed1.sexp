;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "inchworm")
  (character_digest "dc204dfdf51863ca")
  (terminals t a0 a1 a2 a3 s0 px py pz vx vy vz goal_met goal_dist)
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
    (dt 0.0010416666666666667)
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
      (neutral 0.25)
      (chatter 0.5)
      (shuffle 0.5))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "inchworm_hop_aimed")
    (seed 1)
    (generation 18)
    (fitness 0.47751363203692043)
    (population 150)
    (generations 20)
    (luxogp "0.1.0")
    (start_from "../docs/results/gait_inchworm.sexp"))
  (joint seg2_seg3 (ifltz (+ px 1.0)
                          (ifltz (sin (+ (+ 0.0 (* 10.915 t)) (* 10.915 t)))
                                 (- 30.0
                                    (* 17.001
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0)))
                                 (+ 30.0
                                    (* 17.001
                                       (ifltz (- goal_dist
                                                 (- 30.0
                                                    (* 17.001
                                                       (ifltz (- goal_dist 6.4)
                                                              (+ 0.6 (% goal_dist 16.0))
                                                              1.0))))
                                              (% goal_dist 16.0)
                                              1.0))))
                          0.0))
  (joint seg3_seg4 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 5.138 (* 10.915 t)))
                                 (- -5.622
                                    (* 12.37
                                       (ifltz (* 12.37
                                                 (ifltz (- goal_dist 6.4)
                                                        (+ 0.6 (% goal_dist 16.0))
                                                        (* 12.37
                                                           (ifltz (- goal_dist 6.4)
                                                                  (+ 0.6
                                                                     (% goal_dist 16.0))
                                                                  1.0))))
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0)))
                                 (+ -5.622 (* 12.37 (+ 0.6 (% goal_dist 16.0)))))
                          0.0))
  (joint seg2_seg1 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 5.33 (* 10.915 t)))
                                 (- -37.627
                                    (* 50.809
                                       (ifltz (- goal_dist 6.4)
                                              (+ 5.33 (* 10.915 t))
                                              1.0)))
                                 (+ -37.627
                                    (* 50.809
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0))))
                          0.0))
  (joint seg1_seg0 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 5.292 (* 10.915 t)))
                                 (- 18.068
                                    (* 63.758
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% (- goal_dist 6.4) 16.0))
                                              1.0)))
                                 (+ 18.068
                                    (* 63.758
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0))))
                          0.0)))
