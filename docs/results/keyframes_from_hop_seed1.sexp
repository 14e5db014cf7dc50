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
    (name "keyframes")
    (duration 2.0)
    (hit_tolerance 0.015)
    (rest_time 0.5)
    (goal_sensor "allotment")
    (end_on_fall false)
    (params
      (keys
        (-
          (t 0.4)
          (joints
            (j0 20.0)
            (j1 -25.0)
            (j2 25.0))
          (weight 2.0))
        (-
          (t 0.7)
          (min_height 0.03)
          (weight 1.0))
        (-
          (t 1.5)
          (position "goal")
          (weight 1.0)))
      (angle_scale 30.0)
      (distance_scale 0.1)))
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
      (fall 3.0)
      (neutral 0.25)
      (keys 3.0))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05))
  (origin
    (run "lamp_keyframes")
    (seed 1)
    (generation 21)
    (fitness 0.9891585542856943)
    (population 250)
    (generations 30)
    (luxogp "0.1.0")
    (config "configs/lamp_keyframes.yaml")
    (start_from "../docs/results/fall3_seed1.sexp"))
  (joint j0 (+ goal_met goal_met))
  (joint j1 (+ (% vz 0.5290420715794578) a1))
  (joint j2 (ifltz (- a2 vx)
                   (ifltz a1
                          (- (- (- (- (ifltz a1
                                             (- (- (- (ifltz a1
                                                             (- (- (ifltz (- vz
                                                                             (+ a2 a1))
                                                                          (- vz
                                                                             (+ a2 a1))
                                                                          s0)
                                                                   (+ a2 a1))
                                                                (ifltz a1 goal_met vz))
                                                             goal_met)
                                                      (ifltz a1 (- a2 vx) vz))
                                                   (+ a2 a1))
                                                (ifltz a1 goal_met vz))
                                             goal_met)
                                      (ifltz a1 (- a2 vx) vz))
                                   (ifltz a1 goal_met vz))
                                (ifltz a1 goal_met vz))
                             (ifltz (* (ifltz a1
                                              (* (ifltz a1
                                                        (+ (+ (+ (ifltz a1 goal_met vz)
                                                                 px)
                                                              px)
                                                           px)
                                                        goal_met)
                                                 (+ a0 14.816960703832482))
                                              goal_met)
                                       (+ a0 16.45265030271254))
                                    goal_met
                                    vz))
                          goal_met)
                   (* (ifltz a1 (+ (+ (+ (ifltz a1 goal_met vz) px) px) px) goal_met)
                      (+ a0 10.228259559576733)))))
