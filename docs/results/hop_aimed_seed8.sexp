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
    (name "hop_flight")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (goal_sensor "allotment")
    (end_on_fall false)
    (pace 0.1)
    (params
      (min_flight 0.1)
      (max_take_offs 10.0)
      (lift 0.001)))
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
      (neutral 0.25)
      (chatter 0.5)
      (shuffle 0.5))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "lamp_hop_flight")
    (seed 8)
    (generation 2)
    (fitness 0.5256262090634308)
    (population 250)
    (generations 60)
    (luxogp "0.1.0")
    (start_from "../docs/results/clock_hop_lamp_aimed.sexp"))
  (joint j0 (ifltz (- goal_dist 1.089038406535941)
                   0.10257192409599472
                   (ifltz (sin (+ 0.007063525369782126 (* 5.89545049482209 t)))
                          (- 18.936508618668423
                             (* 16.62939735165037
                                (ifltz (- goal_dist 10.367714078485054)
                                       (+ 0.6403510734872552
                                          (% goal_dist 28.298485000082056))
                                       0.8543852752057044)))
                          (+ 21.831505046739313
                             (* 22.513301654000525
                                (ifltz (- goal_dist 8.679114721392454)
                                       (+ 0.7539381669219217
                                          (% goal_dist 34.35653647468831))
                                       0.9545593894784765))))))
  (joint j1 (ifltz (ifltz (- goal_dist 7.731633521069228)
                          (+ 0.5658656553452855 (% goal_dist 26.7344237185025))
                          0.916751173161042)
                   0.07009349074674234
                   (ifltz (sin (+ 0.6536059238627161 (* 3.644722348359342 t)))
                          (- -37.30761244577027
                             (* -0.07676222368821378
                                (ifltz (- goal_dist 5.902661397419383)
                                       (+ 0.6621624569264207
                                          (% goal_dist 39.46246919501011))
                                       0.9041805029910935)))
                          (+ -35.7615954349045
                             (* 0.14843869567999346
                                (ifltz (- goal_dist 8.875619808501602)
                                       (+ -33.862419595464594
                                          (* 0.06223059342818076
                                             (ifltz (- goal_dist 7.992450566823578)
                                                    (+ 0.6100516076301215
                                                       (% goal_dist 26.730089580311645))
                                                    0.9199680540307866)))
                                       1.1765215336820556))))))
  (joint j2 (ifltz (- goal_dist 1.1261339331951021)
                   0.05657086115706904
                   (ifltz (sin (+ 0.3312264946839005 (* 5.894774061736927 t)))
                          (- 7.703476467149178
                             (* 62.59479972337492
                                (ifltz (- goal_dist 12.32535546278616)
                                       (+ 0.545576855058528
                                          (% goal_dist 32.43979299322192))
                                       1.1050126277526415)))
                          (+ 8.939979318364912
                             (* 46.22376888107829
                                (ifltz (- goal_dist 6.897217044304326)
                                       (+ 0.6523267022188872
                                          (% goal_dist 26.292596634090174))
                                       1.218216052120429)))))))
