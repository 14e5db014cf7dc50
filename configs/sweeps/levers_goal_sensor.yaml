# Reliable skills, screening: the goal_met sensor that also sees an arrival in the rest window
# (task.params.goal_sensor: always), on the best arm so far (levers_tune.yaml: the tuned parameters, a 1 s
# rest window, constant tuning of the 3 best with 3,000 of the 25,000 cases). With the sensor as
# GP-97 has it, a controller that arrives after the allotment never sees goal_met switch on, so it
# cannot learn to stop on the X late; hits still count only within the allotment.
name: levers_goal_sensor
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000, gp.tune_top: 3, gp.tune_simulations: 3000}
vary: task.params.goal_sensor
values: [always]
seeds: [1, 2, 3, 4, 5]
