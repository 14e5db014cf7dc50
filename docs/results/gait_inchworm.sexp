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
    (name "hop")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (goal_sensor "allotment")
    (end_on_fall false)
    (pace 0.1))
  (sim
    (backend "mujoco")
    (dt 0.0010416666666666667)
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
    (run "tools/gait_search.py aim")
    (character "inchworm")
    (clock "[10.915485, 17.000878, 30.0, 12.370455, -5.622348, 5.137919, 50.80943, -37.626391, 5.330213, 63.758095, 18.067893, 5.291971]")
    (range "0.04 0.16")
    (s0 0.6)
    (reach 16.0)
    (stop 1.0))
  (joint seg2_seg3 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 0.0 (* 10.915 t)))
                                 (- 30.0
                                    (* 17.001
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0)))
                                 (+ 30.0
                                    (* 17.001
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0))))
                          0.0))
  (joint seg3_seg4 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 5.138 (* 10.915 t)))
                                 (- -5.622
                                    (* 12.37
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0)))
                                 (+ -5.622
                                    (* 12.37
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0))))
                          0.0))
  (joint seg2_seg1 (ifltz (+ px 1.0)
                          (ifltz (sin (+ 5.33 (* 10.915 t)))
                                 (- -37.627
                                    (* 50.809
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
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
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0)))
                                 (+ 18.068
                                    (* 63.758
                                       (ifltz (- goal_dist 6.4)
                                              (+ 0.6 (% goal_dist 16.0))
                                              1.0))))
                          0.0)))
