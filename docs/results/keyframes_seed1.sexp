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
    (params
      (keys
        (-
          (t 0.4)
          (joints
            (j0 20.0)
            (j1 -25.0)
            (j2 25.0))
          (weight 1.0))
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
      (fall 1.0)
      (neutral 0.25)
      (keys 3.0))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05))
  (origin
    (run "lamp_keyframes")
    (seed 1)
    (generation 25)
    (fitness 2.233419258591402)
    (population 250)
    (generations 30)
    (luxogp "0.1.0")
    (config "configs/lamp_keyframes.yaml"))
  (joint j0 (+ (ifltz (% goal_met px) (% goal_met px) (% goal_met px))
               (ifltz (% goal_met px) (- (% goal_met px) goal_met) (* a2 goal_met))))
  (joint j1 (+ (ifltz s0
                      (ifltz vy
                             (ifltz vx
                                    a1
                                    (ifltz s0 a1 (ifltz vx a1 -21.45039039491467)))
                             a1)
                      (- a1 a1))
               (ifltz vx a1 -36.45580924797371)))
  (joint j2 (ifltz (- (ifltz a1 (* a0 a2) goal_met) vx)
                   (ifltz goal_dist a0 25.121312616767383)
                   (* (ifltz a1 (* a0 a2) goal_met) (+ a1 a2)))))
